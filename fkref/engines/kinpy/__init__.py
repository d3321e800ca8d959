"""kinpy: ``build_chain_from_urdf``, ``build_chain_from_mjcf``, ``build_chain_from_sdf``;
``Chain.forward_kinematics`` per pose.

How it is driven, and why:
- as its users do: ``kinpy.build_chain_from_urdf(text)``, ``build_chain_from_sdf(text)``
  (the urdf_parser_py SDF parser it carries: the top ``<model>``'s links and joints) or
  ``build_chain_from_mjcf(text, model_dir=the file's directory)`` (its own MJCF parser,
  a copy of dm_control's with an older schema, which keeps attributes as written: no
  MuJoCo compiler), then per pose ``chain.forward_kinematics({joint: value})``, which
  returns every link's ``Transform`` (position, quaternion w, x, y, z), made a matrix
  with ``Transform.matrix()``; float64 throughout (numpy and ``transformations``);
- MJCF: it names a body's frame ``<body>_frame``, whose link ``<body>`` is the body
  before its joints move it; each joint adds a frame ``<joint>_joint_frame`` whose link
  is ``<body>_child`` (``_child_child`` ...). The adapter reads a body from the frame
  its own ``build_serial_chain_from_mjcf`` resolves a body's name to, the last of its
  joints' frames (`MJCF_BODY_FRAME`); its poses are in the world frame, which it has no
  link for: the world body is the identity (`MJCF_WORLD_IDENTITY`). An unnamed joint
  is its "none" (fkref's ``joint#ID``);
- SDFormat: its root frame carries the root link's ``<pose>``, so its poses and its
  Jacobians' axes are the model frame's: the adapter re-expresses both in the root
  link's frame (`SDF_ROOT_FRAME`);
- mimic joints (URDF, SDFormat 1.11) are parsed but not followed: they are ordinary
  joint parameters, and the adapter drives them;
- it has no floating base: the adapter composes the base pose onto its link poses.
Jacobians ("world_aligned" only, the one frame it has): per link a
``kinpy.chain.SerialChain(chain, frame)`` (root to the link's frame: ``link + "_frame"``
for URDF and SDFormat, the resolved frame for MJCF; built once, what
``build_serial_chain_from_*`` builds without parsing the file again), then per pose
``SerialChain.jacobian(th)``: ``6 x n`` rows [linear; angular] in the root frame's axes
at the link's origin, for the path's joints, which the adapter maps to fkref's columns
(`column_map`: mimic joints folded into their masters'). It cannot build a serial chain
ending at the root frame (it searches the root's descendants only) and its
``calc_jacobian`` raises IndexError on a chain without a moving joint (``th[-0]`` of an
empty ``th``): those links have no joint column at all, so the adapter gives them the
empty ``(6, 0)`` joint Jacobian (zero columns). With a floating base the adapter turns
the columns into the world and adds the base's (the lever arm from the engine's own FK
of the link). No centre of mass.
Not adapted, so measured (each a finding, with its model): URDF: a missing ``<axis>``
defaults to (0, 0, 1), not the specification's (1, 0, 0); an ``<origin>`` under
``<link>`` (not URDF) moves that link. Prismatic (slide) motion is ``q * axis``, not
normalized. MJCF: ref ignored; a joint's pos puts its body at pos, several joints'
pos compounded; only quat of a body's orientations read (euler, axisangle, xyaxes,
zaxis ignored); ``<default>`` classes not applied; only the first body of
``<worldbody>`` read; unnamed joints share one value; its parser fails on a joint
without ``type=``, ``<frame>``, MuJoCo 3 attributes (actuatorfrcrange), unnamed bodies,
geoms without ``type=``, fromto capsules. SDFormat: as pytorch-kinematics' (the same
parser and builder, but a correct rpy): ``@relative_to``, joint poses,
``@expressed_in``, ``<use_parent_model_frame>`` and 1.4's model-frame axes ignored;
``<inertial>`` and ``<axis>`` required, continuous joints, nested models, joints to the
world and ``<world>`` fail. Its URDF parser rejects a ``<texture>`` without filename and
unknown transmissions, and a URDF without joints crashes it. Unsupported: planar, free
and ball joints (its joint map knows none of them).
The engine is imported by the loaders and the model they return only.

The package: `engine` (`KinpyEngine`: what the engine is, its notes on a model, the
loader of each format), `common` (`KinpyModel`, and what every format's loader shares:
the chain read (`read_chain`) and `finish`, which makes the `KinpyModel`), one loader
per format (`urdf`, `sdf`, `mjcf`), and `findings` (`FINDINGS`, `MJCF_FINDINGS`,
`SDF_FINDINGS`, read from ``findings.toml`` and urdf_parser_py_sdf's, where the findings
are stated).
"""

from fkref.engines.kinpy.engine import KinpyEngine

__all__ = ["KinpyEngine"]
