"""`Robot`: an immutable tree of links and joints, and the kinematics on it."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from fkref.errors import ConfigurationError, UnknownNameError, URDFStructureError, format_choices
from fkref.kinematics import compiled
from fkref.kinematics import jacobian as _jacobian
from fkref.kinematics import mass as _mass
from fkref.kinematics.compiled import CompiledFK
from fkref.kinematics.fk import FREE_BASE, forward_kinematics, joint_motion
from fkref.kinematics.fk_numpy import NumpyFK
from fkref.kinematics.frames import LinkPoses
from fkref.model import config as _config
from fkref.model.config import Configuration, Coordinate
from fkref.model.elements import Joint, JointType, Limits, Link
from fkref.model.tree import MimicSource, apply_mimics, build_tree, resolve_mimics
from fkref.spatial import make_transform

if TYPE_CHECKING:
    from fkref.kinematics.constraints import JointResidual
    from fkref.readers.lint import LintWarning

__all__ = ["Robot", "DEFAULT_FLOATING_BASE"]

DEFAULT_FLOATING_BASE = "root_joint"  # Pinocchio's name for its free-flyer root joint
# Robot.fk's methods; "fast" is the former name of "compiled", still used by benchmarks.
_METHODS = {"compiled": "compiled", "fast": "compiled", "numpy": "numpy", "plain": "plain"}


class Robot:
    """A kinematic tree. Build it with `fkref.load_urdf` / `fkref.parse_urdf`.

    Attributes:
        name: the ``<robot name>``.
        source: where it came from (a file path, or ``"<string>"``), for messages.
        format: the file's format, "urdf", "mjcf" or "sdf" (`fkref.readers.formats`).
        links, joints: as parsed, in document order.
        root_link: the link whose frame FK poses are expressed in (without floating base).
        floating_base: the name of the free joint attaching the root to the world, or None.
        link_names: every link, canonical order (depth-first from the root).
        joint_names: the independent joints (not fixed, not mimic), canonical order;
            the floating base first when there is one.
        loop_joints: joints the file has that close a kinematic loop (SDFormat allows
            them), left out of the tree: FK does not see them, `fkref.diff` does.
        world_root: whether the root is the format's world (MJCF's world body, an
            SDFormat model joined to ``world``), which cannot float: `with_floating_base`
            refuses it.
    """

    def __init__(
        self,
        name: str,
        links: tuple[Link, ...],
        joints: tuple[Joint, ...],
        *,
        source: str = "<string>",
        root: str | None = None,
        floating_base: str | None = None,
        warnings: tuple[LintWarning, ...] = (),
        format: str = "urdf",
        loop_joints: tuple[Joint, ...] = (),
        world_root: bool = False,
    ) -> None:
        self.name = name
        self.source = source
        self.format = format  # the model file's (`fkref.readers.formats`): engines read each differently
        # Specification violations that leave FK defined (see `fkref.readers.lint`), in file order.
        self.warnings: tuple[LintWarning, ...] = tuple(warnings)
        self.links = tuple(links)
        self.joints = tuple(joints)
        self.loop_joints = tuple(loop_joints)
        self.world_root = world_root
        self._tree = build_tree(self.links, self.joints, source, root)
        self.mimics: dict[str, MimicSource] = resolve_mimics(self.joints, source)
        self.root_link = self._tree.root
        self.floating_base = floating_base
        if floating_base is not None and floating_base in {j.name for j in self.joints}:
            raise URDFStructureError(f"{source}: floating base joint name {floating_base!r} is already a joint's name")
        coords = [Coordinate(floating_base, JointType.FLOATING, Limits())] if floating_base else []
        coords += [
            Coordinate(e.joint.name, e.joint.type, e.joint.limits, e.joint.default)
            for e in self._tree.edges
            if e.joint.nq > 0
        ]
        self._coords = tuple(coords)
        self.joint_names: tuple[str, ...] = tuple(c.name for c in coords)
        self.link_names: tuple[str, ...] = self._tree.link_order
        self._joints_by_name = {j.name: j for j in self.joints}
        self._links_by_name = {link.name: link for link in self.links}

    def __repr__(self) -> str:
        base = f", floating_base={self.floating_base!r}" if self.floating_base else ""
        return (
            f"Robot({self.name!r}, {len(self.links)} links, {len(self.joints)} joints, "
            f"nq={self.nq}, root={self.root_link!r}{base})"
        )

    # -- lookups ---------------------------------------------------------------------
    @cached_property
    def named_links(self) -> tuple[str, ...]:
        """The links the model file names, in ``link_names`` order: all but the
        auxiliary frames a reader adds (`fkref.model.Link.auxiliary`), which engines
        do not report and comparisons leave out."""
        auxiliary = {link.name for link in self.links if link.auxiliary}
        return tuple(name for name in self.link_names if name not in auxiliary)

    @cached_property
    def link_index(self) -> dict[str, int]:
        """Each link's position in ``link_names`` (and in ``fk(q).array``); shared, not
        to be modified (a plain dict, so that a robot still pickles)."""
        return {name: i for i, name in enumerate(self.link_names)}

    @cached_property
    def named_parents(self) -> dict[str, str | None]:
        """Each named link's nearest named ancestor (None at the root): the tree of
        ``named_links``, the auxiliary frames between skipped."""
        parent_of = {j.child: j.parent for j in self.joints}
        named = set(self.named_links)

        def nearest(link: str) -> str | None:
            parent = parent_of.get(link)
            while parent is not None and parent not in named:
                parent = parent_of.get(parent)
            return parent

        return {link: nearest(link) for link in self.named_links}

    @property
    def nq(self) -> int:
        """Length of the flat configuration vector."""
        return sum(c.nq for c in self._coords)

    @property
    def velocity_names(self) -> tuple[str, ...]:
        """The velocity coordinates (Jacobian columns), in ``coordinates`` order: each
        joint's ``JOINT_KINDS[type].velocity_names(name)``, the floating base first.
        Equal to ``joint_names`` when every joint has one coordinate."""
        return _jacobian.velocity_names(self)

    @property
    def nv(self) -> int:
        """Length of the velocity vector (a floating joint has nq 7 but nv 6)."""
        return sum(c.type.nv for c in self._coords)

    @property
    def mass(self) -> float:
        """Total mass [kg]: the sum of ``<inertial><mass>`` (links without one weigh 0)."""
        return _mass.mass(self)

    @property
    def coordinates(self) -> tuple[Coordinate, ...]:
        """Each independent joint's type and limits, in ``joint_names`` order."""
        return self._coords

    @property
    def frame(self) -> str:
        """The frame FK poses are expressed in."""
        return "world" if self.floating_base else self.root_link

    def joint(self, name: str) -> Joint:
        try:
            return self._joints_by_name[name]
        except KeyError:
            raise UnknownNameError(f"{self.source}: no joint {name!r} ({format_choices(name, self._joints_by_name)})") from None

    def link(self, name: str) -> Link:
        try:
            return self._links_by_name[name]
        except KeyError:
            raise UnknownNameError(f"{self.source}: no link {name!r} ({format_choices(name, self.link_names)})") from None

    # -- derived robots ----------------------------------------------------------------
    def with_floating_base(self, joint_name: str = DEFAULT_FLOATING_BASE) -> Robot:
        """The same robot with its root attached to the world by a free joint.

        The joint's value is ``(x, y, z, qw, qx, qy, qz)``, the root's pose in the world.
        A root that is the format's world (`world_root`) cannot float: `ConfigurationError`.
        """
        if self.world_root:
            raise ConfigurationError(
                f"{self.source}: a floating base: the root is the world ({self.root_link!r}), which does not move "
                f"in {self.format.upper()}; a body floats by its own free joint there, so leave out --floating-base")
        return Robot(self.name, self.links, self.joints, source=self.source, root=self.root_link,
                     floating_base=joint_name, warnings=self.warnings, format=self.format,
                     loop_joints=self.loop_joints)

    def reroot(self, link: str) -> Robot:
        """The same robot with ``link`` as the root of the tree.

        Joints between the old and the new root are walked backwards; every joint keeps
        its name and its value, so every relative link pose is unchanged.
        """
        self.link(link)
        return Robot(self.name, self.links, self.joints, source=self.source, root=link,
                     floating_base=self.floating_base, warnings=self.warnings, format=self.format,
                     loop_joints=self.loop_joints, world_root=self.world_root and link == self.root_link)

    # -- configurations -------------------------------------------------------------
    def neutral_configuration(self, batch_size: int | None = None) -> dict[str, np.ndarray]:
        """Every joint at its default (`fkref.model.Joint.default`, MJCF's qpos0), else
        at 0 (floating and ball joints at the identity)."""
        return _config.neutral(self._coords, batch_size, self.source)

    def random_configuration(
        self, rng: np.random.Generator | int | None = None, batch_size: int | None = None
    ) -> dict[str, np.ndarray]:
        """Uniform within limits; see `fkref.model.config.random` for unlimited joints."""
        return _config.random(self._coords, rng, batch_size, self.source)

    def edge_configurations(self) -> dict[str, np.ndarray]:
        """A batch of 5 edge-case poses: neutral, all at lower limits, all at upper
        limits, continuous joints at 10 pi + 0.3 and at -1000 rad. Huge or inverted
        limits: the ends of the sampling window instead (`fkref.model.config.edge_cases`)."""
        return _config.edge_cases(self._coords)

    def configuration_to_vector(self, q: Configuration) -> np.ndarray:
        """``(nq,)`` or ``(B, nq)``, joints in ``joint_names`` order, each its own coordinates."""
        return _config.to_vector(self._coords, q, self.source)

    def vector_to_configuration(self, vector: ArrayLike) -> dict[str, np.ndarray]:
        return _config.from_vector(self._coords, vector, self.source)

    def joint_values(
        self, q: Configuration, batch_size: int | None = None
    ) -> tuple[dict[str, np.ndarray], tuple[int, ...]]:
        """Values ``(B, nq)`` of every moving joint, mimic joints included, and the batch shape."""
        full, batch_shape = _config.normalize(self._coords, q, self.source, batch_size)
        return apply_mimics(self.mimics, full), batch_shape

    # -- kinematics -----------------------------------------------------------------
    def fk(self, q: Configuration | None = None, batch_size: int | None = None, method: str = "compiled", *,
           links: Sequence[str] | None = None, out: np.ndarray | None = None) -> LinkPoses:
        """Every link's pose ``T_frame_link`` for configuration ``q`` (omitted joints: their
        default, else neutral: `neutral_configuration`).

        Unbatched values give ``poses[link]`` of shape ``(4, 4)``; batched values of
        batch size B (or ``batch_size=B``, which broadcasts unbatched values) give
        ``(B, 4, 4)``; ``poses.array`` stacks all links. Three equal implementations
        (the tests hold them equal): ``method="compiled"`` (default; ``"fast"`` is an
        alias) the maths in machine code (`fkref.kinematics.compiled`, numba), or without numba
        the NumPy one; ``"numpy"`` reorganized for NumPy (`fkref.kinematics.fk_numpy`); ``"plain"``
        the plain formulation, the oracle (`fkref.kinematics.fk`).

        ``links``: only these links, in this order (the compiled path walks only the
        joints on their paths from the root). ``out``: a float64 C-contiguous array of
        the result's shape, ``batch_shape + (n_links, 4, 4)``, written in place and
        returned as ``poses.array``: callers that call FK in a loop reuse its memory
        instead of paying for fresh pages each call.

        Values must be finite; FK of a model of finite numbers may still overflow to
        inf or NaN (`fkref.kinematics.finite.check_finite` says where).
        """
        path = _METHODS.get(method) if isinstance(method, str) else None
        if path is None:
            raise ConfigurationError(f"{self.source}: method {method!r}, expected 'compiled', 'numpy' or 'plain'")
        if path == "compiled" and not compiled.AVAILABLE:  # pragma: no cover - numba is a dependency
            path = "numpy"
        # A model of finite numbers can still overflow (huge origins, mimic multipliers):
        # that shows as inf or NaN in the poses, which `fkref.kinematics.finite.check_finite` names
        # by joint; NumPy's warnings would only name a line of fkref.
        with np.errstate(over="ignore", invalid="ignore"):
            values, batch_shape = self.joint_values({} if q is None else q, batch_size)
            B = 1 if not batch_shape else batch_shape[0]
            T_world_root = None
            if self.floating_base:
                R, p = joint_motion(FREE_BASE, values[self.floating_base])
                T_world_root = make_transform(R, p)
            index = None if links is None else self._link_indices(links)
            names = self.link_names if index is None else tuple(self.link_names[i] for i in index)
            flat_out = None if out is None else self._check_out(out, batch_shape + (len(names), 4, 4))
            if path == "compiled":
                T = self._compiled_fk.forward_kinematics(values, T_world_root, B, flat_out, index)
            else:
                if path == "plain":
                    T = forward_kinematics(self._tree, values, T_world_root, B)
                else:
                    T = self._numpy_fk.forward_kinematics(values, T_world_root, B)
                if index is not None:
                    T = T[:, list(index)]
                if flat_out is not None:
                    flat_out[...] = T
                    T = flat_out
        return LinkPoses(out if out is not None else T.reshape(batch_shape + T.shape[1:]), names, self.frame)

    def _link_indices(self, links: Sequence[str]) -> tuple[int, ...]:
        if isinstance(links, str):
            raise ConfigurationError(f"{self.source}: links must be a sequence of link names, not the string {links!r}")
        try:
            return tuple(self.link_index[name] for name in links)
        except KeyError as exc:
            name = exc.args[0]
            raise UnknownNameError(f"{self.source}: no link {name!r} ({format_choices(name, self.link_names)})") from None

    def _check_out(self, out: np.ndarray, shape: tuple[int, ...]) -> np.ndarray:
        """``out`` as ``(B, n, 4, 4)``, a view of the caller's memory, or a clear error."""
        if not isinstance(out, np.ndarray) or out.dtype != np.float64 or out.shape != shape:
            got = f"{out.dtype} array of shape {out.shape}" if isinstance(out, np.ndarray) else type(out).__name__
            raise ConfigurationError(f"{self.source}: out must be a float64 array of shape {shape}, got {got}")
        if not out.flags.c_contiguous or not out.flags.writeable:
            raise ConfigurationError(f"{self.source}: out must be C-contiguous and writeable")
        return out.reshape((-1,) + shape[-3:])

    maximal_coordinates = fk  # every link's pose: the maximal coordinates of a configuration

    def com_positions(self, q: Configuration | None = None) -> dict[str, np.ndarray]:
        """World position ``(..., 3)`` [m] of each link's centre of mass (links with ``<inertial>``)."""
        poses = self.fk(q)
        return {
            link.name: poses.point_to_world(link.name, np.array(link.inertial_origin.xyz))
            for link in self.links
            if link.inertial_origin is not None
        }

    def jacobian(
        self,
        q: Configuration | None,
        link: str,
        frame: str = "world_aligned",
        point: ArrayLike | None = None,
        batch_size: int | None = None,
    ) -> np.ndarray:
        """Geometric Jacobian of ``link``: ``(6, nv)``, or ``(B, 6, nv)`` for a batch.

        Rows ``[linear; angular]``, columns in ``velocity_names`` order; "world" is
        ``self.frame``. ``frame``: ``"world_aligned"`` (velocity of the link's origin, or
        of ``point``, and angular velocity, in world axes), ``"local"`` (the same in the
        link's axes) or ``"world"`` (the spatial twist at the world origin, which
        ``point`` does not change). ``point``: ``(3,)`` in the link's frame. Mimic joints
        add to their master's column times the multiplier. ``batch_size`` as in `fk`.
        See `fkref.kinematics.jacobian`.
        """
        return _jacobian.jacobian(self, q, link, frame, point, batch_size)

    def jacobians(
        self,
        q: Configuration | None,
        frame: str = "world_aligned",
        links: tuple[str, ...] | None = None,
        batch_size: int | None = None,
    ) -> dict[str, np.ndarray]:
        """`jacobian` of every link (or of ``links``) at its origin from one FK pass:
        ``{link: (6, nv)}`` or ``(B, 6, nv)`` for a batch (`fkref.kinematics.jacobian.link_jacobians`)."""
        return _jacobian.link_jacobians(self, q, frame, links, batch_size)

    def center_of_mass(self, q: Configuration | None = None, batch_size: int | None = None) -> np.ndarray:
        """World position ``(3,)`` or ``(B, 3)`` [m] of the robot's centre of mass:
        each link's ``<inertial>`` origin weighted by its mass. Zero total mass raises
        `ConfigurationError`."""
        return _mass.center_of_mass(self, q, batch_size)

    def center_of_mass_jacobian(self, q: Configuration | None = None, batch_size: int | None = None) -> np.ndarray:
        """``(3, nv)`` or ``(B, 3, nv)``: the centre of mass's velocity in world axes
        per velocity coordinate (``velocity_names`` order)."""
        return _mass.center_of_mass_jacobian(self, q, batch_size)

    def center_of_mass_and_jacobian(
        self, q: Configuration | None = None, batch_size: int | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """`center_of_mass` and `center_of_mass_jacobian` from one pass (`fkref.kinematics.mass`)."""
        return _mass.center_of_mass_and_jacobian(self, q, batch_size)

    @cached_property
    def _jacobian_plan(self) -> _jacobian.JacobianPlan:
        return _jacobian.JacobianPlan(self)

    @cached_property
    def _folded_mass(self) -> _mass.FoldedMass:
        return _mass.fold_fixed_links(self)

    @cached_property
    def _compiled_fk(self) -> CompiledFK:
        return CompiledFK(self._tree)

    @cached_property
    def _numpy_fk(self) -> NumpyFK:
        return NumpyFK(self._tree)

    def generalized_coordinates(self, poses: Mapping[str, ArrayLike]) -> dict[str, np.ndarray]:
        """Recover the configuration from every link's pose (see `fkref.kinematics.constraints`)."""
        from fkref.kinematics.constraints import generalized_from_maximal

        return generalized_from_maximal(self, poses)

    def constraint_residuals(self, poses: Mapping[str, ArrayLike]) -> dict[str, JointResidual]:
        """How far each joint's constraint is violated by a set of link poses."""
        from fkref.kinematics.constraints import constraint_residuals

        return constraint_residuals(self, poses)

