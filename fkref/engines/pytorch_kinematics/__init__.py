"""pytorch-kinematics: ``build_chain_from_urdf``, ``build_chain_from_mjcf``'s steps, ``build_chain_from_sdf``;
batched ``forward_kinematics`` in float64.

How it is driven, and why:
- URDF: ``build_chain_from_urdf(text)``; SDFormat: ``build_chain_from_sdf(text)``, the
  urdf_parser_py SDF parser it vendors (the top ``<model>``'s links and joints only);
  MJCF: ``build_chain_from_mjcf``'s own steps (mjcf.py: the world body's frame, then
  ``_build_chain_recurse(MjModel, ...)``, then ``Chain``) on MuJoCo's model compiled from
  the file's path, where its ``from_xml_string`` of the text cannot find includes and
  assets relative to the file; MuJoCo's compiler does defaults, frames, angles in
  degrees, eulerseq and every orientation form for it. Its MJCF map from MjModel's
  joint types to its own is keyed by mujoco.mjtJoint, which MuJoCo 4's np.int32
  jnt_type no longer equals (KeyError on every joint): the adapter keys it by int while
  it builds (`MJCF_JOINT_TYPES_BY_INT`, the raw failure a finding a test reproduces);
- the chain is moved to float64 with ``.to(dtype=torch.float64)``; its joint origins
  were built in float32 at parse time, so it is off by about 1e-8 m on real robots:
  that is the engine's precision, and its tolerance says so;
- names: URDF and SDFormat links are its frames' names; MJCF bodies and joints are
  named as MjModel names them, "" when unnamed (fkref's ``body#ID``, ``joint#ID``): a
  frame name several frames share (unnamed bodies, a site named like a body) is a
  missing link, since its forward_kinematics returns one of them; a joint parameter
  several joints share takes the first one's value (its Chain reads that column);
- MJCF poses are in the world body's frame, as fkref's; SDFormat poses are in the model
  frame (its root frame carries the root link's ``<pose>``): the adapter re-expresses
  them in the root link's frame (`SDF_ROOT_FRAME`);
- mimic joints (URDF, SDFormat 1.11) are parsed but not followed: they are ordinary
  joint parameters, and the adapter drives them;
- it has no floating base: the adapter composes the base pose onto its link poses.
Jacobians ("world_aligned" only, the one frame it has): per link a
``SerialChain(Chain(path), link, dtype=torch.float64)``, ``path`` the chain's frames
from the root to that link, the first's offsets reset (what ``SerialChain(chain,
link)`` keeps of them, without its deep copy of the whole tree per link; its default
float32 fails on the float64 chain), built once, then batched
``SerialChain.jacobian(th)``: ``(B, 6, n)`` rows [linear; angular] in the root frame's
axes (the root link's for SDFormat too: SerialChain resets the root's offset) at the
link's origin, for the path's joints, which the adapter maps to fkref's columns
(`column_map`: mimic joints folded into their masters'). With a floating base the
adapter turns the columns into the world and adds the base's, the lever arm from the
pose ``ret_eef_pose=True`` returns (the engine's own FK). No Jacobian for a path over
150 frames deep (`SERIAL_DEPTH_LIMIT`). No centre of mass.
Not adapted, so measured (each a finding, with its model): URDF: a missing ``<axis>``
is (0, 0, 1), not the specification's (1, 0, 0). MJCF: a joint's ref is ignored
(qpos, not qpos - ref); a joint's pos moves its body and the bodies after it (no
Trans(-pos) after the motion); unnamed bodies and joints share the name "". SDFormat:
roll and yaw swapped in every ``<pose>``; ``@relative_to``, joint poses,
``@expressed_in``, ``<use_parent_model_frame>`` and 1.4's model-frame axes ignored; its
parser requires ``<inertial>`` and ``<axis>`` everywhere and fails on continuous
joints, nested models, joints to the world and ``<world>``. Unsupported: planar, free
and ball joints (`Support.check`, before loading), several joints in one MJCF
body (its reader raises; the adapter says so).
The engine (and torch) is imported by the loaders and the model they return only.

The package: `engine` (`PytorchKinematicsEngine`: what the engine is, its notes on a
model, the loader of each format), `common` (`PytorchKinematicsModel`, and what every
format's loader shares: `finish`, which makes the `PytorchKinematicsModel` of a float64
chain), one loader per format (`urdf`, `sdf`, `mjcf`), and `findings` (`FINDINGS`,
`MJCF_FINDINGS`, `SDF_FINDINGS`, read from ``findings.toml`` and urdf_parser_py_sdf's,
where the findings are stated).
"""

from fkref.engines.pytorch_kinematics.common import PytorchKinematicsModel
from fkref.engines.pytorch_kinematics.engine import PytorchKinematicsEngine

__all__ = ["PytorchKinematicsEngine", "PytorchKinematicsModel"]
