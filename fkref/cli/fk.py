"""``fkref fk``: link poses (and Jacobians, the centre of mass) from the reference, one pose
or a motion clip."""

from __future__ import annotations

import argparse
import sys
from typing import TYPE_CHECKING, Any

from fkref.cli.options import EXIT_OK, NUMBER, UsageError
from fkref.cli.run import read_model
from fkref.errors import format_choices

if TYPE_CHECKING:
    from fkref.robot import Robot


def _parse_value(robot: Robot, item: str, seen: set[str]) -> tuple[str, Any]:
    """``joint=value`` for `fkref fk`: exactly the joint's number of coordinates."""
    name, sep, text = item.partition("=")
    if not sep:
        raise UsageError(f"fkref fk: {item!r} is not joint=value")
    if name in seen:
        raise UsageError(f"fkref fk: joint {name!r} is given twice")
    seen.add(name)
    parts = text.split(",")
    if not all(NUMBER.fullmatch(p.strip()) for p in parts):
        raise UsageError(f"fkref fk: {item!r}: value is not a number (planar: x,y,theta; floating: x,y,z,qw,qx,qy,qz)")
    values = [float(p) for p in parts]
    coord = {c.name: c for c in robot.coordinates}.get(name)
    if coord is None:
        robot.fk({name: 0.0})  # raises the ConfigurationError listing the joints that exist
    assert coord is not None
    if len(values) != coord.nq:
        raise UsageError(f"fkref fk: {item!r}: a {coord.type.value} joint takes {coord.nq} number(s), "
                         f"got {len(values)}")
    return name, values[0] if coord.nq == 1 else values


def cmd_fk(args: argparse.Namespace) -> int:
    from fkref.kinematics.finite import check_finite
    from fkref.readers.xacro.expand import split_xacro_args
    from fkref.spatial import matrix_to_quat_wxyz

    xacro_args, args.values = split_xacro_args(args.values)
    robot = read_model(args, [f"{k}:={v}" for k, v in xacro_args.items()])[0].load()
    if args.floating_base:
        robot = robot.with_floating_base()
    if args.trajectory is not None or args.out is not None:
        return _fk_trajectory(robot, args)
    seen: set[str] = set()
    q = dict(_parse_value(robot, item, seen) for item in args.values)
    poses = robot.fk(q)
    check_finite(robot, poses)
    # A massless model: exit 2 before any output.
    com, com_jacobian = robot.center_of_mass_and_jacobian(q) if args.com else (None, None)
    links = args.link or list(robot.named_links)
    from fkref.readers.formats import get_format

    print(f"# {robot.source} ({get_format(robot.format).title}): link poses in the {poses.frame!r} frame: "
          "x y z [m], qw qx qy qz")
    for link in links:
        T = poses[link]
        x, y, z = T[:3, 3]
        w, a, b, c = matrix_to_quat_wxyz(T[:3, :3])
        print(f"{link:<32} {x: .9f} {y: .9f} {z: .9f}   {w: .9f} {a: .9f} {b: .9f} {c: .9f}")
        if args.matrix:
            import numpy as np

            with np.printoptions(precision=12, suppress=True):
                print(T)
    if com is not None:
        import numpy as np

        c = com
        print(f"# centre of mass ({robot.mass:.9g} kg) in the {poses.frame!r} frame: x y z [m]")
        print(f"{'com':<32} {c[0]: .9f} {c[1]: .9f} {c[2]: .9f}")
        print("# centre of mass Jacobian: rows vx vy vz [m/s], one column per velocity coordinate")
        width = max([len(n) for n in robot.velocity_names] + [8])
        for name, column in zip(robot.velocity_names, np.asarray(com_jacobian).T):
            print(f"{name:<{width}} " + " ".join(f"{v: .9f}" for v in column))
    for link in args.jacobian or []:
        J = robot.jacobian(q, link, frame=args.frame)
        print(f"# Jacobian of {link!r}, frame {args.frame!r}: rows vx vy vz [m/s] wx wy wz [rad/s], "
              "one column per velocity coordinate")
        width = max([len(n) for n in robot.velocity_names] + [8])
        for name, column in zip(robot.velocity_names, J.T):
            print(f"{name:<{width}} " + " ".join(f"{v: .9f}" for v in column))
    return EXIT_OK


def _fk_trajectory(robot: Robot, args: argparse.Namespace) -> int:
    """``fk --trajectory CLIP [--out FILE]``: every link's pose at every pose of the clip."""
    from fkref.readers.trajectory import read_trajectory, write_link_poses

    if args.trajectory is None:
        raise UsageError("fkref fk: --out writes a trajectory's link poses: give --trajectory CLIP")
    if args.values or args.com or args.jacobian or args.matrix:
        raise UsageError("fkref fk: --trajectory takes its poses from the clip: no joint=value, --com, --jacobian "
                         "or --matrix with it")
    if args.out is not None and not args.out.parent.is_dir():
        raise UsageError(f"fkref fk: --out {args.out}: no such folder {str(args.out.parent)!r}")
    if args.out is not None and args.out.suffix.lower() not in (".csv", ".npz"):
        raise UsageError(f"fkref fk: --out {args.out}: write .csv or .npz")
    if args.out is not None:
        from fkref.reports.write import is_input

        what = is_input(args.out, {"the model": args.urdf, "the clip": args.trajectory})
        if what is not None:
            raise UsageError(f"fkref fk: --out {args.out}: it is {what}, an input of this command")
    links = args.link or list(robot.named_links)
    unknown = [link for link in links if link not in robot.link_names]
    if unknown:
        raise UsageError(f"fkref fk: --link {unknown[0]!r}: no such link ({format_choices(unknown[0], robot.link_names)})")
    trajectory = read_trajectory(args.trajectory, robot)
    try:
        frame = write_link_poses(robot, trajectory, links, args.out, sys.stdout)
    except BrokenPipeError:
        if args.out is None:  # the reader of standard output stopped (| head): the shell's SIGPIPE status
            raise
        raise UsageError(f"fkref fk: --out {args.out}: broken pipe") from None
    except OSError as exc:
        raise UsageError(f"fkref fk: --out {args.out}: {exc.strerror or exc}") from None
    where = args.out if args.out is not None else "standard output"
    print(f"fkref: {trajectory.n_poses} poses x {len(links)} links, in the {frame!r} frame, to {where}",
          file=sys.stderr)
    return EXIT_OK
