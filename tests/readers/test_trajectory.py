"""Motions: ``fkref fk --trajectory`` (CSV and .npz clips in, every link's pose per
pose out) and ``fkref check --trajectory`` (the engines compared on the clip too)."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest

import fkref
from fkref.corpus.registry import EDGE_CASES_DIR
from fkref.model.joints import JOINT_KINDS
from fkref.readers.trajectory import BLOCK, read_trajectory
from fkref.spatial import quat_wxyz_to_matrix
from tests.conftest import run_cli
from tests.tolerances import CONSISTENCY

MODELS = EDGE_CASES_DIR
PLANAR = MODELS / "planar_tilted.urdf"  # plane_joint (planar: 3 coordinates), arm_joint (revolute)


def test_every_joint_type_names_its_configuration_coordinates() -> None:
    for kind in JOINT_KINDS.values():
        names = kind.position_names("j")
        assert len(names) == kind.nq and len(set(names)) == kind.nq
    assert JOINT_KINDS[fkref.JointType.FLOATING].position_names("base") == (
        "base:x", "base:y", "base:z", "base:qw", "base:qx", "base:qy", "base:qz")


def _clip(rows: list[list[float]], header: list[str], path: Path) -> Path:
    path.write_text(",".join(header) + "\n" + "".join(",".join(repr(float(v)) for v in r) + "\n" for r in rows))
    return path


def _rows(out: str) -> list[dict[str, str]]:
    return list(csv.DictReader(io.StringIO(out)))


def test_csv_clip_gives_each_links_pose_at_each_row(tmp_path: Path, capsys) -> None:
    robot = fkref.load_urdf(PLANAR).with_floating_base()
    rng = np.random.default_rng(1)
    base = rng.normal(size=(3, 7))
    base[:, 3:] /= np.linalg.norm(base[:, 3:], axis=1, keepdims=True)
    header = ["time", *JOINT_KINDS[fkref.JointType.FLOATING].position_names("root_joint"), "plane_joint:theta",
              "plane_joint:x", "plane_joint:y"]  # any column order; arm_joint left out: its default
    rows = [[0.1 * i, *base[i], 0.3 * i, -0.2, 0.5] for i in range(3)]
    clip = _clip(rows, header, tmp_path / "clip.csv")
    code, out, err = run_cli(capsys, "fk", str(PLANAR), "--floating-base", "--trajectory", str(clip))
    assert code == 0, err
    got = _rows(out)
    assert [r["pose"] for r in got] == [str(i) for i in range(3) for _ in robot.named_links]
    assert [r["link"] for r in got[:len(robot.named_links)]] == list(robot.named_links)
    for i, row in enumerate(rows):
        expected = robot.fk({"root_joint": row[1:8], "plane_joint": [row[9], row[10], row[8]]})
        for r in got[i * len(robot.named_links):(i + 1) * len(robot.named_links)]:
            assert float(r["time"]) == row[0]
            T = expected[r["link"]]
            p = np.array([float(r[k]) for k in "xyz"])
            R = quat_wxyz_to_matrix(np.array([float(r[k]) for k in ("qw", "qx", "qy", "qz")]))
            assert np.allclose(p, T[:3, 3], atol=CONSISTENCY) and np.allclose(R, T[:3, :3], atol=CONSISTENCY)


def test_npz_in_and_out_the_same_poses_as_csv(tmp_path: Path, capsys) -> None:
    robot = fkref.load_urdf(PLANAR)
    q_plane = np.array([[0.1, 0.2, 0.3], [-0.4, 0.5, 1.2]])
    q_arm = np.array([0.7, -0.3])
    np.savez(tmp_path / "joint_arrays.npz", plane_joint=q_plane, arm_joint=q_arm)
    # Any: mypy matches a ** dict against np.savez's keyword allow_pickle (a bool) too
    columns: dict[str, Any] = {"plane_joint:x": q_plane[:, 0], "plane_joint:y": q_plane[:, 1],
                               "plane_joint:theta": q_plane[:, 2], "arm_joint": q_arm}
    np.savez(tmp_path / "columns.npz", **columns)
    expected = robot.fk({"plane_joint": q_plane, "arm_joint": q_arm})
    for clip in ("joint_arrays.npz", "columns.npz"):
        out = tmp_path / f"{clip}.poses.npz"
        code, _, err = run_cli(capsys, "fk", str(PLANAR), "--trajectory", str(tmp_path / clip), "--out", str(out))
        assert code == 0, err
        with np.load(out) as poses:
            assert list(poses["links"]) == list(robot.named_links) and str(poses["frame"]) == expected.frame
            T = poses["T_frame_link"]
            assert T.shape == (2, len(robot.named_links), 4, 4)
            for k, link in enumerate(robot.named_links):
                assert np.allclose(T[:, k], expected[link], atol=CONSISTENCY)


def test_a_long_clip_is_written_in_blocks(tmp_path: Path, capsys) -> None:
    n = BLOCK + 7
    angles = np.linspace(-3, 3, n)
    clip = _clip([[a] for a in angles], ["arm_joint"], tmp_path / "long.csv")
    out = tmp_path / "poses.csv"
    code, _, err = run_cli(capsys, "fk", str(PLANAR), "--trajectory", str(clip), "--link", "arm", "--out", str(out))
    assert code == 0 and f"{n} poses x 1 links" in err
    rows = _rows(out.read_text())
    assert len(rows) == n and rows[-1]["pose"] == str(n - 1)
    last = fkref.load_urdf(PLANAR).fk({"arm_joint": angles[-1]})["arm"]
    assert np.allclose([float(rows[-1][k]) for k in "xyz"], last[:3, 3], atol=CONSISTENCY)


@pytest.mark.parametrize(("text", "problem"), [
    ("", "no header"),
    ("arm_joint\n", "no poses"),
    ("arm_joint,wrist\n0,1\n", "column 'wrist' is not a coordinate of 'planar_tilted' (existing: 'plane_joint:x'"),
    ("plane_joint:x,plane_joint:y\n0,1\n", "joint 'plane_joint' (planar) lacks the column(s) plane_joint:theta"),
    ("arm_joint\n0\nhalf\n", "line 3, column 'arm_joint': 'half' is not a number"),
    ("arm_joint\nnan\n", "line 2, column 'arm_joint': 'nan' is not finite"),
    ("arm_joint,arm_joint\n0,1\n", "column 'arm_joint' appears more than once"),
    ("arm_joint,plane_joint:x\n0\n", "line 2: 1 values, the header has 2 columns"),
    ("plane_joint\n0\n", "column 'plane_joint' is not a coordinate"),
    # A number means what it means on the command line: Python's float() takes these too.
    ("arm_joint\n1_0\n", "line 2, column 'arm_joint': '1_0' is not a number"),
    ("arm_joint\n0x1\n", "'0x1' is not a number"),
    ("arm_joint\n1e\n", "'1e' is not a number"),
    ("arm_joint\n\u0661\n", "is not a number"),  # an Arabic-Indic digit one
    ("arm_joint\n-Infinity\n", "'-Infinity' is not finite"),
    ("arm_joint\n0\n1\0\n", "line 3: a NUL byte"),
])
def test_a_bad_clip_is_one_line_naming_the_file(tmp_path: Path, capsys, text: str, problem: str) -> None:
    clip = tmp_path / "clip.csv"
    clip.write_text(text)
    for command in ("fk", "check"):
        code, out, err = run_cli(capsys, command, str(PLANAR), "--trajectory", str(clip),
                                 *(["--engines", "pinocchio"] if command == "check" else []))
        assert code == 2 and out == ""
        assert err.strip() == err.strip().splitlines()[0] and err.startswith(f"{clip}: ") and problem in err, err


def _npz_bytes(**arrays: Any) -> bytes:
    buffer = io.BytesIO()
    np.savez(buffer, **arrays)
    return buffer.getvalue()


@pytest.mark.parametrize(("data", "problem"), [
    (_npz_bytes(arm_joint=np.zeros(4))[:200], "cannot read as .npz (truncated or damaged?)"),
    (_npz_bytes(arm_joint=np.zeros(4))[:-30], "cannot read as .npz (truncated or damaged?)"),
    (b"\x93NUMPY\x01\x00" + b" " * 100, "not an .npz file (a zip of named arrays, as numpy.savez writes): it is a "
                                          "single .npy array"),
    (b"arm_joint\n0\n", "not an .npz file"),
    (b"", "not an .npz file"),
    (_npz_bytes(arm_joint=np.array(0.5)), "array 'arm_joint': of shape (), expected one value"),
    (_npz_bytes(arm_joint=np.zeros((2, 2, 2))), "array 'arm_joint': of shape (2, 2, 2)"),
    (_npz_bytes(arm_joint=np.array(["a", "b"])), "array 'arm_joint': <U1 values, expected real numbers"),
], ids=["cut_early", "cut_late", "npy", "csv", "empty", "0d", "3d", "strings"])
def test_a_bad_npz_clip_is_one_line_naming_the_file(tmp_path: Path, capsys, data: bytes, problem: str) -> None:
    clip = tmp_path / "clip.npz"
    clip.write_bytes(data)
    code, out, err = run_cli(capsys, "fk", str(PLANAR), "--trajectory", str(clip))
    assert code == 2 and out == ""
    assert err.strip() == err.strip().splitlines()[0] and err.startswith(f"{clip}: ") and problem in err, err


def test_a_clip_larger_than_the_file_bound_is_refused(tmp_path: Path, capsys) -> None:
    clip = tmp_path / "clip.csv"
    clip.write_text("arm_joint\n" + "0.5\n" * 300_000)  # 1.2 MB
    code, _, err = run_cli(capsys, "fk", str(PLANAR), "--trajectory", str(clip), "--max-file-mb", "1")
    assert code == 2 and "larger than 1 MiB, the bound on a clip (raise it with --max-file-mb" in err
    code, _, _ = run_cli(capsys, "fk", str(PLANAR), "--trajectory", str(clip), "--max-file-mb", "2",
                         "--out", str(tmp_path / "poses.npz"))
    assert code == 0


def test_npz_arrays_of_different_lengths_are_refused(tmp_path: Path) -> None:
    np.savez(tmp_path / "c.npz", arm_joint=np.zeros(3), time=np.zeros(2))
    with pytest.raises(fkref.FkrefError, match="arrays of different lengths: arm_joint 3, time 2"):
        read_trajectory(tmp_path / "c.npz", fkref.load_urdf(PLANAR))


@pytest.mark.parametrize("order", ["whole first", "coordinate first"])
@pytest.mark.parametrize("coordinate", ["plane_joint:x", "plane_joint:theta"])
def test_an_npz_joint_given_twice_is_refused_like_a_repeated_csv_column(tmp_path: Path, order: str,
                                                                          coordinate: str) -> None:
    # A whole-joint (T, nq) array and one of its coordinates' arrays: which one holds?
    arrays: dict[str, Any] = {"plane_joint": np.zeros((2, 3)), coordinate: np.ones(2), "arm_joint": np.zeros(2)}
    if order == "coordinate first":
        arrays = {coordinate: arrays.pop(coordinate), **arrays}
    np.savez(tmp_path / "c.npz", **arrays)
    with pytest.raises(fkref.FkrefError, match=rf"c.npz: joint 'plane_joint' is given twice: as a whole and as "
                                               rf"the coordinate '{coordinate}'"):
        read_trajectory(tmp_path / "c.npz", fkref.load_urdf(PLANAR))


def test_fk_options_that_need_one_pose_are_refused_with_a_clip(tmp_path: Path, capsys) -> None:
    clip = _clip([[0.0]], ["arm_joint"], tmp_path / "c.csv")
    for extra in (["arm_joint=0.1"], ["--com"], ["--jacobian", "arm"]):
        code, _, err = run_cli(capsys, "fk", str(PLANAR), *extra, "--trajectory", str(clip))
        assert code == 2 and "--trajectory takes its poses from the clip" in err
    code, _, err = run_cli(capsys, "fk", str(PLANAR), "--out", str(tmp_path / "p.csv"))
    assert code == 2 and "give --trajectory" in err


def test_check_compares_the_engines_on_the_clip_as_well(tmp_path: Path, capsys) -> None:
    pytest.importorskip("mujoco")
    clip = _clip([[0.1, 0.2, 0.3, 0.4], [0.0, 0.0, 2.0, -1.0], [1.0, -1.0, 0.5, 0.0]],
                 ["plane_joint:x", "plane_joint:y", "plane_joint:theta", "arm_joint"], tmp_path / "walk.csv")
    report = tmp_path / "r.json"
    code, out, err = run_cli(capsys, "check", str(PLANAR), "--engines", "mujoco", "--poses", "4",
                             "--trajectory", str(clip), "--json", str(report), "--quantities", "fk")
    assert code == 0, out + err
    assert f"4 random + 5 edge-case poses + 3 from {clip} per engine" in out
    (result,) = json.loads(report.read_text())["results"]
    assert result["poses"] == 4 + 5 + 3
    code, _, err = run_cli(capsys, "check", str(PLANAR), str(PLANAR), "--trajectory", str(clip))
    assert code == 2 and "give one model with it" in err


def test_a_clip_whose_fk_overflows_is_bad_input_and_leaves_no_file(tmp_path: Path, capsys) -> None:
    clip = _clip([[0.0, 0.0, 0.0], [1.7e308, 1.7e308, 0.7]], ["plane_joint:x", "plane_joint:y", "plane_joint:theta"],
                 tmp_path / "huge.csv")
    for name in ("poses.csv", "poses.npz"):
        code, out, err = run_cli(capsys, "fk", str(PLANAR), "--trajectory", str(clip), "--out", str(tmp_path / name))
        assert code == 2 and "FK overflows float64" in err and out == ""
    assert sorted(p.name for p in tmp_path.iterdir()) == ["huge.csv"]  # no half-written file, no .partial
