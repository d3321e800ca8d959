"""Imported once by the workers' server (`pool._context`) before any worker forks:
loads fkref's one-thread compiled kernels (FK, Jacobians, centre of mass) from numba's
disk cache, so that no worker pays numba's start-up (about half a second) for its first
reference computation. Only one-thread kernels: running a parallel one would start
OpenMP's threads in the server, and a process forked after that can hang.
"""

from __future__ import annotations

from fkref.kinematics import threads
from fkref.readers.urdf.reader import parse_urdf

_TWO_LINKS = """<robot name="warm-up">
  <link name="base"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="tip"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="j" type="revolute"><parent link="base"/><child link="tip"/><origin xyz="0 0 1"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>"""


def warm_up() -> None:
    if threads.numba is None:  # pragma: no cover - numba is a dependency
        return
    robot = parse_urdf(_TWO_LINKS, "<fkref warm-up>")
    for model in (robot, robot.with_floating_base()):
        q = model.random_configuration(rng=0, batch_size=2)  # far below threads.PARALLEL_MIN_WORK
        model.fk(q)
        model.jacobians(q)
        model.center_of_mass_and_jacobian(q)


try:
    warm_up()
except Exception:  # noqa: BLE001 - only a head start: the server must start even if it fails (its preload
    pass  # lets nothing but ImportError through), and each worker then loads the kernels itself
