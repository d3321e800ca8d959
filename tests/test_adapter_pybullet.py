"""PyBullet's own URDF link frame (getLinkState entries 4 and 5) is float32.

`fkref.adapters.pybullet.LINK_FRAME_FLOAT32`: b3GetLinkState (PhysicsClientC_API.cpp)
computes ``worldLinkFramePosition/Orientation`` with b3Transform, which is float32 in
pybullet's build (no B3_USE_DOUBLE_PRECISION); the centre-of-mass pose it starts from is
float64. The adapter composes the link frame itself; this reproduces the finding through
PyBullet's public API on a two-link model.
"""

from __future__ import annotations

import os
import tempfile

import numpy as np
import pytest

pybullet = pytest.importorskip("pybullet")

URDF = """<robot name="t"><link name="a"/><link name="b"/>
<joint name="j" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0.1 0.2 0.3"/>
<axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint></robot>"""


def test_world_link_frame_is_float32() -> None:
    from pybullet_utils import bullet_client

    client = bullet_client.BulletClient(connection_mode=pybullet.DIRECT)
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "t.urdf")
        with open(path, "w") as f:
            f.write(URDF)
        body = client.loadURDF(path, useFixedBase=True)
    state = client.getLinkState(body, 0, computeForwardKinematics=True)
    com_position, link_frame_position = np.array(state[0]), np.array(state[4])
    # No inertial: the centre of mass is the link frame, exactly (0.1, 0.2, 0.3) in float64.
    assert np.abs(com_position - [0.1, 0.2, 0.3]).max() < 1e-15
    # Its own link frame is those numbers rounded to float32 (0.1 -> 0.10000000149011612).
    assert np.array_equal(link_frame_position, np.float32([0.1, 0.2, 0.3]).astype(np.float64))
    assert np.abs(link_frame_position - [0.1, 0.2, 0.3]).max() > 1e-9
