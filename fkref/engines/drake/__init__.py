"""Drake (``pydrake``): URDF, MJCF and SDFormat through Drake's own parsers into a
continuous ``MultibodyPlant``.

How it is driven, and why:
- ``MultibodyPlant(time_step=0.0)``, as its users do; without a ``SceneGraph`` the
  parsers skip geometry, so meshes behind ``package://`` need no package map. URDF goes
  through ``Parser(plant).AddModelsFromString(text, "urdf")``; MJCF and SDFormat through
  ``Parser(plant).AddModels(path)`` when the file's name ends in ``.xml`` / ``.sdf``
  (Drake tells the format by it), so that includes resolve from the file's directory,
  else ``AddModelsFromString(text, "xml" | "sdf")`` (standard input, pipes). Body frames
  are the link (body) frames; a link named "world" (URDF, SDFormat's world joints,
  MJCF's world body) is Drake's world body;
- the root link would be a free body (URDF, SDFormat without a joint to the world): for
  a fixed base it is welded to the world at the identity (``WeldFrames``: fkref's poses
  are in the root link's frame), for a floating base a ``QuaternionFloatingJoint`` named
  after the base joint is added (positions ``qw, qx, qy, qz, x, y, z``, read through the
  joint's ``position_start`` and ``position_suffix``). MJCF's root is the world body:
  nothing to weld, and MJCF free joints are the free bodies Drake's parser leaves
  (``SetDefaultFloatingBaseBodyPose``): Finalize gives each a quaternion floating joint
  named after the body, which the adapter finds by its child body;
- names: URDF joints and links by name. SDFormat: every model is a model instance,
  nested ones named ``top::arm``, so fkref's ``arm::hand::link`` is body ``link`` of
  instance ``top::arm::hand``; Drake puts a joint in its child body's instance, not in
  the model that defines it (`SDF_JOINT_INSTANCES`). MJCF: by name, and the bodies and
  joints the file leaves unnamed (fkref's ``body#ID`` / ``joint#ID``, MuJoCo's ids) by
  Drake's own naming rule, replayed on the include-expanded document (`_mjcf_names`:
  ``body{N}`` counting its dummy bodies, ``{parent}-{child}`` for joints);
- values: hinge, slide (``ref`` included: Drake's parser shifts the joint frames and sets
  the default position, so MuJoCo's qpos are Drake's positions), revolute, continuous,
  prismatic: one position; a planar joint is a ``PlanarJoint`` in a frame F whose z is
  the URDF axis, moving along F's x and y. The specification leaves the in-plane axes
  open, so the adapter reads F off the joint and re-expresses fkref's ``(x, y)`` (along
  `fkref.spatial.plane_basis`) in F's axes; measured with drake 1.51.1, F's axes are
  plane_basis's (the smallest rotation taking z to the axis), so the map is the identity
  and no adaptation is listed. A ball joint (MJCF, SDFormat) is a ``BallRpyJoint``,
  positioned by roll-pitch-yaw angles: fkref's quaternion is converted by Drake's own
  ``RollPitchYaw(Quaternion)`` (`BALL_RPY`);
- a ``<mimic>`` becomes a coupler constraint, which only Drake's discrete SAP solver
  honours: ``SetPositions`` and kinematics ignore it, so the adapter drives mimic joints
  (SDFormat 1.11's ``<mimic>`` Drake does not read at all: the same);
- closed loops (SDFormat): fkref's FK is that of the spanning tree it keeps (the joints
  it leaves out are lint ``closed_loop``), and Drake's Finalize refuses loops; Drake is
  given the file's text without those joints (`CLOSED_LOOPS_CUT`; its ``RemoveJoint``
  refuses a plant with joint springs, as Cassie's);
- link poses are the plant's body poses output (``X_WB`` of every body at once) after
  ``SetPositions``, one pose at a time;
- link Jacobians are ``CalcJacobianSpatialVelocity(context, kV, body frame B, point,
  world, E)`` per pose and body: "world_aligned" at B's origin with E the world,
  "local" with E = B, "world" at the body-fixed point passing through the world origin
  (``CalcPointsPositions`` of the world origin in B) with E the world. Drake's rows are
  ``[angular; linear]`` and swapped (`SPATIAL_ROWS_SWAPPED`); its columns are its v,
  mapped by each joint's ``velocity_start``: a quaternion floating joint's v is
  ``(w_WB, v_WBo)``, both in world axes, swapped to fkref's ``(v, w)``
  (`FREE_VELOCITY_SWAPPED`), a ball joint's is ``w_FM`` in its frame F, fkref's ball
  velocity as it is, a planar joint's ``(vx, vy, wz)`` along F's axes (the planar map
  above), and mimic joints, independent coordinates in Drake, are folded into their
  masters' columns (`MIMIC_COLUMNS_FOLDED`);
- the centre of mass is ``CalcCenterOfMassPositionInWorld`` and
  ``CalcJacobianCenterOfMassTranslationalVelocity(context, kV, world, world)`` (of
  every body but the world body), columns as above; none for an MJCF model whose bodies
  without ``<inertial>`` take their mass from geoms (Drake does, as MuJoCo; fkref reads
  no geometry), nor when Drake's plant has no mass;
- the parsers' warnings (unsupported tags, non-physical inertias, joint friction...)
  go to Python's "drake" logger: the adapter collects them during a load
  (`DrakeModel.parser_warnings`) instead of letting them reach the terminal, and
  quotes the one that explains an unsupported model. A failed assertion inside Drake,
  which would abort a C++ program, pydrake raises as SystemExit: the adapter reports it
  as a failed load.
Not adapted, so reported (`FINDINGS`, `MJCF_SDF_FINDINGS`). URDF: a floating joint is not
supported (the parser drops the joint and leaves its child a free body); a ``<mimic>`` on
a fixed joint and a ``<transmission>`` naming a joint that does not exist fail the load;
a root link named "world" cannot float, nor has it any mass (the parser ignores its
``<inertial>``); an ``<inertial>`` of mass 0 with a non-zero inertia weighs 1 kg (the
parser's stand-in for a non-physical inertia). MJCF (MuJoCo's semantics are the
reference): ``<frame>`` is ignored with the bodies in it; the joints of a body with
several but the last are placed at the parent's frame, not the body's; a second
top-level ``<default>`` replaces class main's joint defaults; a ``zaxis`` within 1e-7
rad of +z is not snapped to the identity (1e-8 rad off); ``boundmass`` is ignored; an
``<inertial>`` of mass 0 and a ``name=""`` joint fail an assertion; only ``.obj``
meshes are read. SDFormat: a quaternion pose that is not of unit length moves the
origin; a relative ``<include>`` URI resolves from the working directory only; a
subnormal number fails the load.
The engine is imported by `DrakeEngine.load` only.

The package: `engine` (`DrakeEngine`: what the engine is, its notes on a model, the
loader of each format), `common` (`DrakeModel`, and what every format's loader shares:
Drake's parser, Finalize, the root's weld or floating joint, Drake's log), one loader
per format (`urdf`, `sdf`, `mjcf`), and `findings` (`FINDINGS`, `MJCF_SDF_FINDINGS`, read
from ``findings.toml``, where the findings are stated).
"""

from fkref.engines.drake.engine import DrakeEngine

__all__ = ["DrakeEngine"]
