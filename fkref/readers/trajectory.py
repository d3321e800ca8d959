"""Motions: keyframes and capture clips, read as one batch of configurations, and every
link's pose along them written out (``fkref fk MODEL --trajectory clip.csv``; ``fkref
check --trajectory`` compares the engines on them too).

A clip is a CSV file (a header of coordinate names, one pose per row; ``#`` lines are
comments) or an ``.npz`` archive (one array per name, a row per pose). A one-coordinate
joint's column is its name; a joint of several coordinates has one column each,
``NAME:x NAME:y NAME:theta`` (planar), ``NAME:x ... NAME:qz`` (floating),
``NAME:qw ... NAME:qz`` (ball), as `JointKind.position_names` names them (in an
``.npz`` the joint's name may also hold all of them, an array ``(T, nq)``). A joint the
clip leaves out keeps its default value; an optional ``time`` column is carried to the
output. Every problem is one line naming the file, the row or column, and what is wrong.

Link poses are written as CSV (``pose,[time,]link,x,y,z,qw,qx,qy,qz``: one row per pose
and link, in the frame `Robot.fk` reports) or ``.npz`` (``links``, ``frame`` that
frame's name, ``T_frame_link`` of shape ``(T, L, 4, 4)``, ``time`` when given); the FK
runs in blocks, so a long clip's CSV streams.
"""

from __future__ import annotations

import csv
import io
import math
import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import IO

import numpy as np

from fkref.errors import FkrefError, format_choices
from fkref.model.config import normalize
from fkref.readers.bounds import read_bounded
from fkref.readers.numbers import NUMBER
from fkref.robot import Robot

__all__ = ["Trajectory", "TrajectoryError", "read_trajectory", "write_link_poses", "TIME_COLUMN"]

TIME_COLUMN = "time"
BLOCK = 4096  # poses per FK call when writing: memory stays bounded on long clips


class TrajectoryError(FkrefError):
    """A clip that cannot be read as configurations of the robot: one line, naming the file."""


@dataclass(frozen=True)
class Trajectory:
    """A clip as one batch: ``q`` maps every independent joint to ``(T,)`` (one
    coordinate) or ``(T, nq)`` values, the left-out ones at their default."""

    q: dict[str, np.ndarray]
    n_poses: int
    time: np.ndarray | None  # (T,), when the clip has a time column


def _columns(robot: Robot) -> dict[str, tuple[str, int]]:
    """Column name -> (joint, index in its coordinates)."""
    columns: dict[str, tuple[str, int]] = {}
    for coord in robot.coordinates:
        for i, name in enumerate(coord.kind.position_names(coord.name)):
            columns[name] = (coord.name, i)
    return columns


def _read(path: Path) -> bytes:
    try:
        return read_bounded(path, str(path), "clip", error=TrajectoryError)
    except OSError as exc:
        raise TrajectoryError(f"{path}: cannot read: {exc.strerror or exc}") from None


def _read_csv(path: Path) -> dict[str, np.ndarray]:
    try:
        text = _read(path).decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise TrajectoryError(f"{path}: cannot read: {exc}") from None
    if "\0" in text:  # csv would read it as part of a cell
        line = text.count("\n", 0, text.index("\0")) + 1
        raise TrajectoryError(f"{path}: line {line}: a NUL byte (a CSV clip is text)")
    rows = [(n, row) for n, row in enumerate(csv.reader(io.StringIO(text)), start=1)
            if row and not row[0].lstrip().startswith("#") and any(cell.strip() for cell in row)]
    if not rows:
        raise TrajectoryError(f"{path}: no header: a CSV clip starts with a row of joint names")
    (_, header), body = rows[0], rows[1:]
    names = [cell.strip() for cell in header]
    repeated = sorted({n for n in names if names.count(n) > 1})
    if repeated:
        raise TrajectoryError(f"{path}: column {repeated[0]!r} appears more than once in the header")
    values = np.empty((len(body), len(names)))
    for i, (line, row) in enumerate(body):
        if len(row) != len(names):
            raise TrajectoryError(f"{path}: line {line}: {len(row)} values, the header has {len(names)} columns")
        for j, cell in enumerate(row):
            # The grammar of every number fkref reads (the command line's, the readers'):
            # Python's float() would also take "1_0" as 10, " nan" and "infinity".
            if not NUMBER.fullmatch(cell.strip()):
                infinite = cell.strip().lower().lstrip("+-") in ("nan", "inf", "infinity")
                raise TrajectoryError(f"{path}: line {line}, column {names[j]!r}: {cell.strip()!r} is not "
                                      + ("finite" if infinite else "a number"))
            value = float(cell)
            if not math.isfinite(value):
                raise TrajectoryError(f"{path}: line {line}, column {names[j]!r}: {cell.strip()!r} is not finite")
            values[i, j] = value
    return {name: values[:, j] for j, name in enumerate(names)}


def _read_npz(path: Path) -> dict[str, np.ndarray]:
    import zipfile

    data = _read(path)
    if not data.startswith(b"PK\x03\x04"):
        kind = "a single .npy array" if data.startswith(b"\x93NUMPY") else "no zip archive"
        raise TrajectoryError(f"{path}: not an .npz file (a zip of named arrays, as numpy.savez writes): it is {kind}")
    try:
        with np.load(io.BytesIO(data), allow_pickle=False) as archive:
            arrays = {name: archive[name] for name in archive.files}
    except (OSError, ValueError, EOFError, KeyError, zipfile.BadZipFile, zipfile.LargeZipFile) as exc:
        raise TrajectoryError(f"{path}: cannot read as .npz (truncated or damaged?): "
                              f"{' '.join(str(exc).split())[:200] or type(exc).__name__}") from None
    for name, array in arrays.items():
        if array.ndim not in (1, 2):
            raise TrajectoryError(f"{path}: array {name!r}: of shape {array.shape}, expected one value (or one row "
                                  "of a joint's coordinates) per pose")
        if array.dtype.kind not in "iuf":
            raise TrajectoryError(f"{path}: array {name!r}: {array.dtype} values, expected real numbers")
        if not np.all(np.isfinite(array)):
            raise TrajectoryError(f"{path}: array {name!r}: values are not finite")
    return {name: np.asarray(array, dtype=np.float64) for name, array in arrays.items()}


def read_trajectory(path: str | Path, robot: Robot) -> Trajectory:
    """Read a clip (``.npz`` by suffix, else CSV) as configurations of ``robot``."""
    path = Path(path)
    raw = _read_npz(path) if path.suffix.lower() == ".npz" else _read_csv(path)
    time = raw.pop(TIME_COLUMN, None)
    if not raw:
        raise TrajectoryError(f"{path}: no joint columns")
    columns = _columns(robot)
    by_joint = {c.name: c for c in robot.coordinates}
    lengths = {name: len(v) for name, v in raw.items()}
    if time is not None:
        lengths[TIME_COLUMN] = len(time)
    if len(set(lengths.values())) > 1:
        raise TrajectoryError(f"{path}: arrays of different lengths: "
                              + ", ".join(f"{k} {n}" for k, n in sorted(lengths.items())))
    n = next(iter(lengths.values()))
    if n == 0:
        raise TrajectoryError(f"{path}: no poses (the header only)")
    parts: dict[str, dict[int, np.ndarray]] = {}
    for name, array in raw.items():
        coord = by_joint.get(name)
        if coord is not None and coord.nq > 1 and array.ndim == 2:  # .npz: a joint's (T, nq) at once
            if array.shape[1] != coord.nq:
                raise TrajectoryError(f"{path}: {name!r}: {array.shape[1]} values per pose, a {coord.type.value} "
                                      f"joint takes {coord.nq} ({', '.join(coord.kind.position_names(name))})")
            given = parts.setdefault(name, {})
            if given:  # a per-coordinate array came first
                raise TrajectoryError(f"{path}: joint {name!r} is given twice: as a whole and as the coordinate "
                                      f"{coord.kind.position_names(name)[min(given)]!r}")
            given.update({i: array[:, i] for i in range(coord.nq)})
            continue
        if array.ndim != 1:
            raise TrajectoryError(f"{path}: {name!r}: an array of shape {array.shape}, expected one value per pose")
        if name not in columns:
            raise TrajectoryError(f"{path}: column {name!r} is not a coordinate of {robot.name!r} "
                                  f"({format_choices(name, columns)}; fixed and mimic joints take no value)")
        joint, i = columns[name]
        given = parts.setdefault(joint, {})
        if i in given:  # the joint's whole (T, nq) array came first (a CSV header is checked when read)
            raise TrajectoryError(f"{path}: joint {joint!r} is given twice: as a whole and as the coordinate {name!r}")
        given[i] = array
    q: dict[str, np.ndarray] = {}
    for joint, given in parts.items():
        coord = by_joint[joint]
        missing = [coord.kind.position_names(joint)[i] for i in range(coord.nq) if i not in given]
        if missing:
            raise TrajectoryError(f"{path}: joint {joint!r} ({coord.type.value}) lacks the column(s) "
                                  f"{', '.join(missing)}")
        q[joint] = given[0] if coord.nq == 1 else np.stack([given[i] for i in range(coord.nq)], axis=1)
    try:
        full, _ = normalize(robot.coordinates, q, robot.name, batch_size=n)
    except FkrefError as exc:
        raise TrajectoryError(f"{path}: {exc}") from None
    shaped = {c.name: (full[c.name][:, 0] if c.nq == 1 else full[c.name]).copy() for c in robot.coordinates}
    return Trajectory(shaped, n, time)


def write_link_poses(robot: Robot, trajectory: Trajectory, links: Sequence[str], out: str | Path | None,
                     stdout: IO[str]) -> str:
    """Every link of ``links`` at every pose of ``trajectory``: to ``out`` (``.npz`` by
    suffix, else CSV), or CSV to ``stdout`` when None. Returns the poses' frame."""
    from fkref.kinematics.finite import check_finite
    from fkref.spatial import matrix_to_quat_wxyz

    n, L = trajectory.n_poses, len(links)
    frame = robot.fk({k: v[:1] for k, v in trajectory.q.items()}, batch_size=1).frame
    to_npz = out is not None and Path(out).suffix.lower() == ".npz"
    T_all = np.empty((n, L, 4, 4)) if to_npz else None
    # A file is written beside its name, then renamed: an error half way leaves no half file.
    partial = None if out is None else Path(out).with_name(Path(out).name + ".partial")
    handle: IO[str] = (stdout if partial is None else io.StringIO() if to_npz
                       else open(partial, "w", newline=""))
    try:
        writer = csv.writer(handle, lineterminator="\n")
        if not to_npz:
            writer.writerow(["pose", *([TIME_COLUMN] if trajectory.time is not None else []), "link",
                             "x", "y", "z", "qw", "qx", "qy", "qz"])
        for start in range(0, n, BLOCK):
            stop = min(n, start + BLOCK)
            poses = robot.fk({k: v[start:stop] for k, v in trajectory.q.items()}, batch_size=stop - start)
            check_finite(robot, poses)
            T = np.stack([poses[link] for link in links], axis=1)  # (b, L, 4, 4)
            if T_all is not None:
                T_all[start:stop] = T
                continue
            quats = matrix_to_quat_wxyz(T[..., :3, :3])
            for b in range(stop - start):
                when = [repr(float(trajectory.time[start + b]))] if trajectory.time is not None else []
                for k, link in enumerate(links):
                    x, y, z = T[b, k, :3, 3]
                    writer.writerow([start + b, *when, link, *(f"{v:.12g}" for v in (x, y, z, *quats[b, k]))])
    except BaseException:
        if partial is not None and not to_npz:
            handle.close()
            partial.unlink(missing_ok=True)
        raise
    if partial is not None and not to_npz:
        handle.close()
        os.replace(partial, out)  # type: ignore[arg-type]
    if T_all is not None and partial is not None:
        arrays: dict[str, np.ndarray] = {"links": np.array(list(links)), "frame": np.array(frame),
                                         "T_frame_link": T_all}
        if trajectory.time is not None:
            arrays[TIME_COLUMN] = trajectory.time
        with open(partial, "wb") as f:
            np.savez(f, **arrays)  # type: ignore[arg-type]
        os.replace(partial, out)  # type: ignore[arg-type]
    return frame
