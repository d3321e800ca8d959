"""MuJoCo: URDF through MuJoCo's own importer, body frames from ``mj_kinematics``,
Jacobians from ``mj_jacBody``, the centre of mass from ``subtree_com`` and
``mj_jacSubtreeCom``.

How it is driven, and why:
- visual and collision geometry is stripped before import (meshes referenced through
  ``package://`` fail to load, and FK needs no geometry);
- the URDF's inertials are kept (the centre of mass is compared), changed only where
  MuJoCo's compiler rejects them, each change an adaptation that keeps every mass and
  centre-of-mass offset the URDF gives: an inertia tensor with an eigenvalue below
  ``mjEPS`` (1e-14; zero, or negative by rounding or by mistake, in many real URDFs) has those
  eigenvalues raised to 1e-12 kg m^2; MuJoCo's ``balanceinertia`` makes tensors that
  break A + B >= C isotropic; a moving body (one with a joint) needs mass and
  principal inertias of at least ``mjMINVAL`` (1e-15), itself or through a static
  descendant, so a massless moving link gets 1e-12 kg (and 1e-12 kg m^2) at its
  origin, which moves the centre of mass by at most 1e-12 kg times a lever arm over
  the robot's mass. Should MuJoCo still reject the inertials, they are all replaced by
  valid ones (unit mass, as before COM was compared) and no centre of mass is
  compared. Body frames (``xpos``, ``xquat``) do not depend on inertia;
- ``<compiler fusestatic="false"/>`` keeps fixed-joint children as bodies, so their
  link frames exist;
- MuJoCo makes mimic joints independent degrees of freedom: the adapter drives them,
  and folds their Jacobian columns into their masters' (`column_map`);
- a floating base is a free joint added to the root body through ``MjSpec``
  (quaternion ``w, x, y, z``; its velocity is the root origin's linear velocity in world
  axes and the angular velocity in the body's axes, rotated to world axes for fkref's
  columns); a planar joint becomes joints ``NAME_TX``, ``NAME_TY``, ``NAME_RZ`` (slides
  along the plane basis, then the hinge: fkref's ``NAME:x``, ``NAME:y``, ``NAME:theta``);
- Jacobians: ``mj_jacBody`` after ``mj_kinematics`` and ``mj_comPos``, per pose and per
  body: ``"world_aligned"`` only (MuJoCo's Jacobians are of a point, in world axes);
  the centre of mass is ``subtree_com`` of the world body, its Jacobian
  ``mj_jacSubtreeCom`` of the world body (every body).
Not adapted, so reported: a floating joint below the top of the tree is unsupported,
and so is a floating base under a root link named "world" (MuJoCo's world body); the
inertial of a link named "world" lands on the world body, counted at the origin.
The engine is imported by the loaders and the model they return only.

The package: `engine` (`MujocoEngine`: what the engine is, its notes on a model, the
loader of each format), `common` (`MujocoModel`, the loaded model both formats' loaders
make), one loader per format (`urdf`, with `prepare_urdf`, the URDF as MuJoCo is fed it;
`mjcf`), and `findings` (`FINDINGS`, read from ``findings.toml``, where the findings are
stated).
"""

from fkref.engines.mujoco.common import MujocoModel
from fkref.engines.mujoco.engine import MujocoEngine
from fkref.engines.mujoco.urdf import prepare_urdf

__all__ = ["MujocoEngine", "MujocoModel", "prepare_urdf"]
