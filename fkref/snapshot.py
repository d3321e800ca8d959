"""A model against its own past: a golden file of what its kinematics are today, and the
comparison of the model with it (``fkref snapshot MODEL --out GOLDEN``, ``fkref check
MODEL --against GOLDEN``).

The golden file is small, deterministic and reviewable JSON (sorted keys, 12 significant
digits, one line per joint, link and pose): the joint table (type, parent, child, origin,
unit axis, limits, mimic), every link's mass and centre of mass, and every named link's
pose ``[x, y, z, qw, qx, qy, qz]`` at the five edge configurations (neutral, lower and
upper limits, two large angles). A change that the engines all agree on (a forearm made
10x longer, a turned joint, a moved centre of mass) is one the golden file catches.

`compare` names each difference beyond ``TOLERANCE``: a joint or link added or removed,
a joint field changed (an origin moved by how much), a mass or centre of mass changed,
a link moved at a configuration.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from fkref.errors import FkrefError

if TYPE_CHECKING:
    from fkref.robot import Robot

__all__ = ["SCHEMA_NAME", "SCHEMA_VERSION", "TOLERANCE", "SnapshotError", "Difference", "snapshot", "render",
           "read_snapshot", "compare"]

SCHEMA_NAME = "fkref-snapshot"
SCHEMA_VERSION = 1
# [m], [rad], [kg]: both sides are float64 maths of the same model, written to 12
# significant digits (a link 10 m out: 1e-11); 1e-9 is the float64 engines' tolerance.
TOLERANCE = 1e-9
CONFIGURATIONS = ("neutral", "lower limits", "upper limits", "large angle +", "large angle -")


class SnapshotError(FkrefError):
    """A golden file fkref cannot read (one line naming it)."""


@dataclass(frozen=True)
class Difference:
    what: str  # "joint j1 origin", "link arm mass", "link hand at neutral"
    before: Any
    after: Any
    amount: float  # how far: [m], [rad] or [kg] (inf for a change of kind)

    def text(self) -> str:
        size = "" if math.isinf(self.amount) else f" ({self.amount:.3g})"
        return f"{self.what}: {_short(self.before)} -> {_short(self.after)}{size}"


def _short(value: Any) -> str:
    return json.dumps(value) if not isinstance(value, str) else value


def _round(x: float) -> float:
    return float(f"{x:.12g}") if math.isfinite(x) else x


def _vector(values: Any) -> list[float]:
    return [_round(float(v)) for v in values]


def snapshot(robot: Robot, model: str) -> dict[str, Any]:
    """The golden data of ``robot`` (read from ``model``, recorded as given)."""
    from fkref.spatial import matrix_to_quat_wxyz

    joints = {}
    for j in robot.joints:
        joints[j.name] = {
            "type": j.type.value, "parent": j.parent, "child": j.child,
            "xyz": _vector(j.origin.xyz), "rpy": _vector(j.origin.rpy),
            **({"axis": _vector(j.axis)} if j.type.kind.has_axis else {}),
            **({"limits": [j.limits.lower, j.limits.upper]} if j.limits.lower is not None else {}),
            **({"mimic": {"joint": j.mimic.joint, "multiplier": j.mimic.multiplier, "offset": j.mimic.offset}}
               if j.mimic is not None else {}),
        }
    links = {}
    for link in robot.links:
        if link.auxiliary:
            continue
        entry: dict[str, Any] = {}
        if link.mass is not None:
            entry["mass"] = _round(link.mass)
        if link.inertial_origin is not None:
            entry["com"] = _vector(link.inertial_origin.xyz)
        links[link.name] = entry
    q = robot.edge_configurations()
    fk = robot.fk(q, batch_size=len(CONFIGURATIONS))
    poses: dict[str, dict[str, list[float]]] = {}
    for i, kind in enumerate(CONFIGURATIONS):
        poses[kind] = {}
        for name in robot.named_links:
            T = fk[name][i]
            poses[kind][name] = _vector([*T[:3, 3], *matrix_to_quat_wxyz(T[:3, :3])])
    return {"schema": SCHEMA_NAME, "schema_version": SCHEMA_VERSION, "model": model, "robot": robot.name,
            "format": robot.format, "root": robot.root_link, "joints": joints, "links": links, "poses": poses}


def render(data: dict[str, Any]) -> str:
    """The golden file's text: sorted, one line per joint, link and pose (diffs stay small)."""
    def block(mapping: dict[str, Any], indent: str) -> str:
        rows = [f'{indent}{json.dumps(k)}: {json.dumps(v, sort_keys=True)}' for k, v in sorted(mapping.items())]
        return "{\n" + ",\n".join(rows) + "\n" + indent[:-2] + "}"

    head = {k: data[k] for k in ("schema", "schema_version", "model", "robot", "format", "root")}
    parts = [f'  {json.dumps(k)}: {json.dumps(v)}' for k, v in head.items()]
    parts.append(f'  "joints": {block(data["joints"], "    ")}')
    parts.append(f'  "links": {block(data["links"], "    ")}')
    poses = ",\n".join(f'    {json.dumps(kind)}: {block(data["poses"][kind], "      ")}' for kind in CONFIGURATIONS
                       if kind in data["poses"])
    parts.append('  "poses": {\n' + poses + "\n  }")
    return "{\n" + ",\n".join(parts) + "\n}\n"


def read_snapshot(path: Path) -> dict[str, Any]:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise SnapshotError(f"{path}: cannot read the golden file: {exc.strerror or exc}") from None
    except (ValueError, UnicodeDecodeError) as exc:
        raise SnapshotError(f"{path}: not a golden file (JSON): {exc}") from None
    if not isinstance(data, dict) or data.get("schema") != SCHEMA_NAME:
        raise SnapshotError(f"{path}: not a golden file of fkref snapshot (no \"schema\": \"{SCHEMA_NAME}\")")
    if data.get("schema_version") != SCHEMA_VERSION:
        raise SnapshotError(f"{path}: golden file version {data.get('schema_version')!r}; this fkref reads "
                            f"{SCHEMA_VERSION} (write it again with fkref snapshot, or check --update)")
    for key in ("joints", "links", "poses"):
        if not isinstance(data.get(key), dict):
            raise SnapshotError(f"{path}: no {key!r} table")
    return data


def _distance(a: Any, b: Any) -> float:
    if not (isinstance(a, list) and isinstance(b, list) and len(a) == len(b)):
        return math.inf
    try:
        return math.sqrt(sum((float(x) - float(y)) ** 2 for x, y in zip(a, b)))
    except (TypeError, ValueError):
        return math.inf


def _pose_distance(a: Any, b: Any) -> float:
    """Position distance and rotation angle, the larger ([m] or [rad])."""
    if not (isinstance(a, list) and isinstance(b, list) and len(a) == len(b) == 7):
        return math.inf
    position = _distance(a[:3], b[:3])
    qa, qb = [float(x) for x in a[3:]], [float(x) for x in b[3:]]
    sign = 1.0 if sum(x * y for x, y in zip(qa, qb)) >= 0 else -1.0  # q and -q are one rotation
    # 2 atan2(|qa - qb|, |qa + qb|): exact near 0, where 2 acos(qa . qb) loses half the digits.
    apart = math.sqrt(sum((x - sign * y) ** 2 for x, y in zip(qa, qb)))
    together = math.sqrt(sum((x + sign * y) ** 2 for x, y in zip(qa, qb)))
    return max(position, 2 * math.atan2(apart, together))


def compare(golden: dict[str, Any], now: dict[str, Any], tolerance: float = TOLERANCE) -> list[Difference]:
    """Every difference between the golden data and the model's data now, beyond ``tolerance``."""
    out: list[Difference] = []

    def table(kind: str, before: dict[str, Any], after: dict[str, Any]) -> None:
        for name in sorted(set(before) | set(after)):
            if name not in after:
                out.append(Difference(f"{kind} {name}", "present", "removed", math.inf))
            elif name not in before:
                out.append(Difference(f"{kind} {name}", "absent", "added", math.inf))
            else:
                for field in sorted(set(before[name]) | set(after[name])):
                    a, b = before[name].get(field), after[name].get(field)
                    if a == b:
                        continue
                    if isinstance(a, (int, float)) and isinstance(b, (int, float)):
                        amount = abs(float(a) - float(b))
                    elif field in ("xyz", "rpy", "axis", "com"):
                        amount = _distance(a, b)
                    else:
                        amount = math.inf
                    if amount > tolerance:
                        out.append(Difference(f"{kind} {name} {field}", a, b, amount))

    table("joint", golden["joints"], now["joints"])
    table("link", golden["links"], now["links"])
    for kind in CONFIGURATIONS:
        before, after = golden["poses"].get(kind, {}), now["poses"].get(kind, {})
        for link in sorted(set(before) & set(after)):
            amount = _pose_distance(before[link], after[link])
            if amount > tolerance:
                out.append(Difference(f"link {link} at {kind}", before[link], after[link], amount))
    return out
