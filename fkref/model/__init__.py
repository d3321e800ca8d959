"""What a robot is: links and joints (`elements`), the joint-type table (`joints`), the
tree (`tree`) and configurations (`config`). Nothing here reads a file or computes a pose.

    from fkref.model import Joint, JointType, Limits, Link, Mimic, Origin
"""

from fkref.model.elements import Joint, JointType, Limits, Link, Mimic, Origin

__all__ = ["Joint", "JointType", "Limits", "Link", "Mimic", "Origin"]
