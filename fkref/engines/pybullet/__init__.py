"""PyBullet: ``loadURDF`` / ``loadMJCF`` / ``loadSDF`` into a private ``BulletClient(DIRECT)``,
link frames from ``getLinkStates``.

How it is driven, and why:
- one private ``bullet_client.BulletClient(connection_mode=pybullet.DIRECT)`` per loaded
  model (disconnected when the model is garbage-collected);
- URDF: ``loadURDF`` from a temporary file with ``useFixedBase=True`` (without it for a
  floating base) and no flags: fixed links are kept (``URDF_MERGE_FIXED_LINKS`` is
  opt-in), so every URDF link but the root is a PyBullet link, named after its parent
  joint's child. Visual and collision geometry is stripped first (meshes behind
  ``package://`` are not found from a temporary file, and FK needs no geometry; link
  frames do not depend on it). What the importer prints is captured, so a failed load
  reports its errors;
- MJCF and SDFormat: ``loadMJCF`` / ``loadSDF`` read the file from its own path (its
  meshes are relative to it; neither importer reads ``<include>``), or from a temporary
  file of its text when it has none or it is no regular file (standard input, a pipe:
  read once). Both importers are fragile: on valid files PyBullet's MJCF importer
  aborts (``std::logic_error`` on a limited joint without a ``range`` of its own) and
  its SDF importer segfaults (a link that is the child of two joints, a closed loop), so
  each file is first loaded by a throw-away ``python -c`` subprocess: a crash there is a
  `LoadFailed` naming the signal, never a crash of the caller. Each top-level MJCF
  ``<body>`` (and each top-level ``<geom>``, world geometry the adapter ignores) and
  each SDFormat ``<model>`` is a multibody of its own; a model that makes more than one
  (several top-level bodies) is `Unsupported`: PyBullet cannot join them;
- joints are set with ``resetJointState``; PyBullet ignores ``<mimic>`` (its parsers
  never read it), so the adapter drives mimic joints with their computed values.
  Neither the MJCF nor the SDF importer makes a spherical joint (an MJCF ball joint is
  dropped, SDFormat's ``ball`` is a type it does not know), so no ball joint is ever
  driven (``resetJointStateMultiDof``): such models are `Unsupported`;
- PyBullet's link and base poses are the centre of mass. ``getLinkStates(...,
  computeForwardKinematics=True)`` also gives the link frame
  (``worldLinkFramePosition/Orientation``, entries 4 and 5), but computed in float32
  (``b3GetLinkState``, see `LINK_FRAME_FLOAT32`); the adapter composes the same product
  in float64 from the float64 entries: ``T_world_com`` (0, 1) times the inverse local
  inertial pose (2, 3). The base's comes from ``getBasePositionAndOrientation`` and
  ``getDynamicsInfo``'s local inertial pose; for a floating base (URDF, SDFormat) and an
  MJCF top-level free joint the adapter sets the centre of mass that puts the base frame
  at the requested pose (``resetBasePositionAndOrientation``, quaternion x, y, z, w).
  Links without ``<inertial>`` get mass 1 and an identity inertial frame (frames
  unchanged). Poses are in the root link's frame (URDF, SDFormat: relative to the
  base) or in PyBullet's world (a floating base; MJCF, whose world body is PyBullet's
  world: ``BulletMJCFImporter::getRootTransformInWorld`` is the identity);
- Jacobians (world_aligned only: its one frame) with ``calculateJacobian(body, link,
  point, q, 0, 0)`` per link and pose, ``q`` the movable joints in PyBullet's order
  (mimic joints independent: their columns are folded into their masters'). It builds
  an inverse-dynamics tree (float64) of its own: the base's centre of mass at the
  identity whatever the base pose, body origins at the joint pivots. So the point is 0
  for a link (its pivot is the link origin), the base frame's origin in the base's
  centre-of-mass frame for the base; the rows are rotated from the base's
  centre-of-mass axes to fkref's frame; a floating base's 6 leading columns (angular,
  then linear velocity of the base's centre of mass, in its axes) are mapped to fkref's
  or, where no fkref joint drives the base (an SDFormat body, whose massive root makes
  it float; a massive MJCF top-level body without joints), dropped. A body without a
  moving joint gets none (calculateJacobian refuses it). It computes no centre of mass
  of the whole body.

MJCF, as ``BulletMJCFImporter`` (examples/Importers/ImportMJCFDemo) reads it:
- each body is a link named after it (an unnamed one ``link<model>_<n>``, its creation
  count: the adapter replays that count to find fkref's ``body#ID``); each joint is a
  link of its own (``link<model>_<n>``), then a fixed joint ``jointfix_*`` to the body
  (``parseBody``); a top-level body with a joint hangs from a massless root link it
  adds at the world's origin (a fixed base), a top-level body without one is the base
  itself. Unnamed joints get a process-wide counter (``joint<uid>_<link>_<n>``): the
  adapter maps every joint by its link, named ones checked by name;
- ``ref`` is never read (``parseJoint``): PyBullet's coordinate is 0 where the file
  poses the body, MuJoCo's qpos is ``ref`` there; the adapter feeds ``qpos - ref``
  (adaptation ``mjcf_ref_offset``). A joint's ``pos`` is read, for the first joint of a
  body right; with several joints each later joint and the body undo the first joint's
  ``pos``, not the previous one's (`_MJCF_MULTI_JOINT`);
- on bodies only ``pos`` and ``quat`` are read (``parseTransform``): ``euler``,
  ``axisangle``, ``xyaxes``, ``zaxis`` are ignored, so ``<compiler angle>`` (it
  converts hinge ``range`` only) and ``eulerseq`` have no effect on kinematics;
  numbers are parsed into float (``btArray<float>`` in ``parseVector3/4``): every
  ``pos``, ``quat`` and ``axis`` is rounded to float32 (`_MJCF_FLOAT32`); a joint without
  ``axis`` turns about x (MuJoCo: z), and a slide's axis is not normalized;
- defaults: only ``<default><joint limited>`` is read (``parseDefaults``), never a
  class's type, axis, pos, ref or range (``class``/``childclass`` bring nothing else);
  a joint without ``type`` (MuJoCo's default, hinge) and ``type="ball"`` make no joint
  at all: the link made for it becomes a second root and everything below it is
  dropped ("URDF file with multiple root links found"): `Unsupported`, as ``<frame>``
  (dropped with its contents) and ``<include>`` (never read) where they hold bodies;
- a top-level free joint (``<freejoint>`` is an unknown element, ``type="free"`` is
  skipped) leaves the body the base, floating when it has mass: the adapter sets it
  (``resetBasePositionAndOrientation``); a top-level body is placed with its centre of
  mass, not its frame, at its ``pos``/``quat`` (``ConvertURDF2Bullet``:
  ``setBaseWorldTransform(linkTransformInWorldSpace)`` without the inertial frame for
  MJCF), which the free joint's pose removes and a welded body keeps (`_MJCF_BASE_COM`).
SDFormat, as ``UrdfParser::loadSDF`` and ``ConvertURDF2Bullet`` (``CUF_USE_SDF``) read it:
- one multibody per ``<model>`` of the file (or of its ``<world>``), of that model's own
  ``<link>`` and ``<joint>`` elements: nested ``<model>`` and ``<include>`` are never
  read, ``ball`` joints are an unknown type (it knows URDF's ``spherical``), joints to
  ``world`` or to a ``<frame>`` find no link: `Unsupported`;
- link poses are taken in the model frame whatever ``@relative_to`` says; every joint
  frame is its child link's frame (``parent2joint = T_world_parent^-1 T_world_child``):
  ``<joint><pose>`` is never read (it reads URDF's ``<origin>``), ``<xyz>`` is taken in
  the child frame whatever ``@expressed_in`` or ``<use_parent_model_frame>`` say and in
  1.4 (its model frame); ``<pose>`` is ``x y z r p y`` only: ``@degrees`` and
  ``@rotation_format="quat_xyzw"`` are ignored (the last three numbers taken as
  roll, pitch, yaw); the root (mass 1 without ``<inertial>``) makes a floating body;
- ``<inertial>`` without ``<inertia>``, revolute and prismatic joints without
  ``<limit>`` are load errors (both optional in SDFormat).
Not adapted, so measured: prismatic motion scales with |axis| (the axis is never
normalized: UrdfParser::parseJoint, btMultiBody::setupPrismatic). Unsupported: floating
joints (made fixed, with a warning) and planar joints (its API cannot set them) in URDF,
bodies of 128 links or more below the root (state requests fail). A root link named
"world" without ``<inertial>`` weighs 0 and a massless base is fixed even with a
floating base: its Jacobians then lack the base's columns (measured). Its Jacobians
normalize a non-unit axis (its tree does), unlike its link poses: they agree on edge/axes.
PyBullet is built with ``BT_USE_DOUBLE_PRECISION``: float64 throughout (measured ~1e-15,
Jacobians ~3e-15), but for MJCF numbers, parsed as float32.
The engine is imported by `PybulletEngine.load` only.

The package: `engine` (`PybulletEngine`: what the engine is, its notes on a model, its
private client, the loader of each format), `common` (`PybulletModel`, and what every
format's loader shares: captured output, the crash probe, joint infos, `finish`), one
loader per format (`urdf`, `sdf`, `mjcf`), and `findings` (`FINDINGS`,
`MJCF_SDF_FINDINGS`, `LINK_FRAME_FLOAT32`, read from ``findings.toml``, where the
findings are stated).
"""

from fkref.engines.pybullet.engine import PybulletEngine

__all__ = ["PybulletEngine"]
