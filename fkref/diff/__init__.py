"""``fkref diff``'s library: two models compared by their kinematics (`compare`), and the
comparison rendered (`render`).

    from fkref.diff import diff, render_text
    result = diff(old_robot, new_robot, joint_map=[("elbow", "elbow_joint")])
    print(render_text(result)); result.equivalent
"""

from fkref.diff.compare import DEFAULT_POSES, DEFAULT_TOLERANCE, Change, DiffResult, LinkEffect, diff
from fkref.diff.render import render_html, render_json, render_markdown, render_text, to_json, verdict_text

__all__ = ["DEFAULT_POSES", "DEFAULT_TOLERANCE", "Change", "DiffResult", "LinkEffect", "diff", "render_html",
           "render_json", "render_markdown", "render_text", "to_json", "verdict_text"]
