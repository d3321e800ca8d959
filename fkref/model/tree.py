"""Checks that links and joints form one tree, and orders it for kinematics.

The canonical order of links and joints is depth-first pre-order from the root, a
link's children taken in the document order of their joints.
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass

import numpy as np

from fkref.errors import URDFStructureError, format_choices
from fkref.model.elements import Joint, JointType, Link

__all__ = ["Edge", "Tree", "build_tree", "resolve_mimics", "MimicSource", "apply_mimics"]

# Mimic joints copy the value of a one-coordinate joint (`JointKind.mimic`).
_MIMIC_TYPES = ", ".join(t.value for t in JointType if t.kind.mimic)


@dataclass(frozen=True)
class Edge:
    """A joint as the tree walks it, from ``parent`` to ``child`` link.

    ``reversed`` is True when the walk goes from the joint's URDF child to its URDF
    parent (after re-rooting); then ``T_parent_child = (T_origin @ M(q))^-1``.
    """

    joint: Joint
    parent: str
    child: str
    reversed: bool = False


@dataclass(frozen=True)
class Tree:
    root: str
    link_order: tuple[str, ...]
    edges: tuple[Edge, ...]  # one per joint, each after the edge of its parent link


@dataclass(frozen=True)
class MimicSource:
    """A mimic joint's value, resolved to an independent joint: ``a * q[master] + b``."""

    master: str
    multiplier: float
    offset: float

    def value(self, master_value: np.ndarray) -> np.ndarray:
        return self.multiplier * master_value + self.offset


def apply_mimics(mimics: dict[str, MimicSource], values: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Add every mimic joint's value to ``values`` (which holds their masters')."""
    for name, m in mimics.items():
        values[name] = m.value(values[m.master])
    return values


def _fail(source: str, message: str) -> URDFStructureError:
    return URDFStructureError(f"{source}: {message}")


def _check_unique(source: str, kind: str, names: list[str]) -> None:
    dupes = [n for n, c in Counter(names).items() if c > 1]
    if dupes:
        raise _fail(source, f"duplicate {kind} name {dupes[0]!r} ({kind} names must be unique)")


def build_tree(
    links: tuple[Link, ...], joints: tuple[Joint, ...], source: str, root: str | None = None
) -> Tree:
    """Validate the structure and walk it from ``root`` (default: the URDF root)."""
    if not links:
        raise _fail(source, "<robot> has no <link> (a robot needs at least one link)")
    link_names = [link.name for link in links]
    _check_unique(source, "link", link_names)
    _check_unique(source, "joint", [j.name for j in joints])
    known = set(link_names)
    parent_joint: dict[str, str] = {}
    for joint in joints:
        for role, name in (("parent", joint.parent), ("child", joint.child)):
            if name not in known:
                raise _fail(
                    source,
                    f"<joint name={joint.name!r}> {role} link {name!r} does not exist "
                    f"({format_choices(name, link_names)})",
                )
        if joint.parent == joint.child:
            raise _fail(source, f"<joint name={joint.name!r}> joins link {joint.child!r} to itself (a cycle)")
        if joint.child in parent_joint:
            raise _fail(
                source,
                f"link {joint.child!r} has two parents: it is the child of joints "
                f"{parent_joint[joint.child]!r} and {joint.name!r}",
            )
        parent_joint[joint.child] = joint.name
    urdf_roots = [n for n in link_names if n not in parent_joint]
    if not urdf_roots:
        raise _fail(source, "no root link: every link is a child, so the joints form a cycle")
    if len(urdf_roots) > 1:
        raise _fail(
            source,
            f"{len(urdf_roots)} root links {urdf_roots[:6]!r}: a URDF must be one tree "
            "with exactly one link that is no joint's child",
        )
    if root is None:
        root = urdf_roots[0]
    elif root not in known:
        raise _fail(source, f"no link {root!r} to root the tree at ({format_choices(root, link_names)})")

    # Undirected walk, so that any link can be the root.
    adjacent: dict[str, list[Edge]] = {n: [] for n in link_names}
    for joint in joints:
        adjacent[joint.parent].append(Edge(joint, joint.parent, joint.child, False))
        adjacent[joint.child].append(Edge(joint, joint.child, joint.parent, True))
    order: list[str] = []
    edges: list[Edge] = []
    seen = {root}
    stack: list[tuple[str, Edge | None]] = [(root, None)]
    while stack:
        link, via = stack.pop()
        order.append(link)
        if via is not None:
            edges.append(via)
        for edge in reversed(adjacent[link]):
            if edge.child not in seen:
                seen.add(edge.child)
                stack.append((edge.child, edge))
    if len(order) != len(link_names):
        # One root and one parent per link, yet unreachable links: they lie on a cycle.
        cut_off = [n for n in link_names if n not in seen]
        raise _fail(source, f"links {cut_off[:6]!r} are not reachable from root {root!r}: their joints form a cycle")
    return Tree(root=root, link_order=tuple(order), edges=tuple(edges))


def resolve_mimics(joints: tuple[Joint, ...], source: str) -> dict[str, MimicSource]:
    """Resolve every mimic joint (through chains of mimics) to an independent joint."""
    by_name = {j.name: j for j in joints}
    direct: dict[str, Joint] = {}
    for joint in joints:
        if joint.mimic is None or joint.type.nq == 0:
            continue  # a joint without coordinates (fixed) has no value to copy (talos' grippers carry such mimics)
        where = f"<joint name={joint.name!r}> <mimic joint={joint.mimic.joint!r}>"
        if not joint.type.kind.mimic:
            raise _fail(source, f"{where}: a {joint.type.value} joint cannot mimic (only {_MIMIC_TYPES})")
        master = by_name.get(joint.mimic.joint)
        if master is None:
            raise _fail(source, f"{where}: no such joint ({format_choices(joint.mimic.joint, by_name)})")
        if not master.type.kind.mimic:
            raise _fail(source, f"{where}: cannot follow a {master.type.value} joint (only {_MIMIC_TYPES})")
        direct[joint.name] = joint
    # Memoized and iterative: each joint is resolved once, from the end of its chain
    # back, so chains of any length load in linear time and without recursion.
    resolved: dict[str, MimicSource] = {}
    for name in direct:
        if name in resolved:
            continue
        chain = [name]  # unresolved mimics from ``name`` towards its master
        on_chain = {name: 0}
        current = direct[name].mimic.joint  # type: ignore[union-attr]
        while current in direct and current not in resolved:
            if current in on_chain:
                cycle = " -> ".join(chain[on_chain[current]:] + [current])
                raise _fail(source, f"mimic cycle {cycle} (a mimic must end at an independent joint)")
            on_chain[current] = len(chain)
            chain.append(current)
            current = direct[current].mimic.joint  # type: ignore[union-attr]
        end = resolved.get(current) or MimicSource(current, 1.0, 0.0)
        origin, multiplier, offset = end.master, end.multiplier, end.offset
        for joint_name in reversed(chain):
            mimic = direct[joint_name].mimic
            assert mimic is not None
            # value(joint) = m * value(next) + o, and value(next) = multiplier * q + offset.
            multiplier, offset = mimic.multiplier * multiplier, mimic.multiplier * offset + mimic.offset
            if not (math.isfinite(multiplier) and math.isfinite(offset)):
                raise _fail(
                    source,
                    f"<joint name={joint_name!r}> <mimic joint={mimic.joint!r}>: the mimic chain from {origin!r} "
                    f"overflows float64 here (multiplier {multiplier}, offset {offset}), so FK is undefined "
                    "(use smaller multipliers or offsets)",
                )
            resolved[joint_name] = MimicSource(origin, multiplier, offset)
    # Document order, as before memoization (apply_mimics and messages iterate it).
    return {name: resolved[name] for name in direct}
