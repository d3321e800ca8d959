"""What reading a model may cost (`fkref.readers.bounds`): files larger than the bound,
and xacro expressions that would take minutes or gigabytes, are one line and exit 2,
with the option that raises the bound."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from fkref.readers import bounds
from tests.conftest import run_cli

ZERO = "/dev/zero"  # endless: reading it whole never ends (until memory does)
pytestmark = pytest.mark.skipif(not os.path.exists(ZERO), reason="no /dev/zero here")
XACRO = 'xmlns:xacro="http://www.ros.org/wiki/xacro"'


def _one_line(code: int, out: str, err: str) -> str:
    assert code == 2 and out == "", (code, out, err)
    assert err.strip() and "\n" not in err.strip() and "Traceback" not in err, err
    return err


@pytest.mark.parametrize("command", ["fk", "check"])
def test_an_endless_model_file_is_refused_at_the_bound(capsys, command):
    err = _one_line(*run_cli(capsys, command, ZERO, *(["--engines", "pinocchio"] if command == "check" else [])))
    assert err.startswith(f"{ZERO}: larger than 64 MiB, the bound on a model file (raise it with --max-file-mb")


@pytest.mark.parametrize("model, text", [
    ("scene.xml", f'<mujoco model="m"><include file="{ZERO}"/><worldbody/></mujoco>'),
    # SDFormat includes regular files only (its resolver): a large one.
    ("model.sdf", '<sdf version="1.9"><model name="m"><link name="a"/><include><uri>big.sdf</uri></include>'
                  '</model></sdf>'),
])
def test_an_endless_or_huge_included_file_is_refused_naming_the_include(capsys, tmp_path, model, text):
    path = tmp_path / model
    path.write_text(text)
    (tmp_path / "big.sdf").write_bytes(b" " * (2 << 20))
    err = _one_line(*run_cli(capsys, "fk", str(path), "--max-file-mb", "1"))
    assert err.startswith(str(path)) and "larger than 1 MiB, the bound on a file a model includes" in err, err
    assert "include" in err


def test_a_file_at_the_bound_is_read_and_one_byte_more_is_not(tmp_path, monkeypatch):
    path = tmp_path / "f.urdf"
    path.write_bytes(b" " * (1 << 20))
    monkeypatch.setenv(bounds.FILE_MB_ENV, "1")
    assert len(bounds.read_bounded(path, "f")) == 1 << 20
    path.write_bytes(b" " * ((1 << 20) + 1))
    with pytest.raises(bounds.FkrefError, match="larger than 1 MiB"):
        bounds.read_bounded(path, "f")


@pytest.mark.parametrize("text", ["0", "-1", "nan", "inf", "lots"])
def test_a_bad_bound_in_the_environment_is_one_line(monkeypatch, text):
    monkeypatch.setenv(bounds.FILE_MB_ENV, text)
    with pytest.raises(bounds.FkrefError, match=bounds.FILE_MB_ENV):
        bounds.max_file_bytes()


@pytest.mark.slow(reason="a xacro expression held to 2 s of CPU time")
def test_a_xacro_expression_that_takes_forever_stops_at_the_cpu_bound(capsys, tmp_path):
    path = tmp_path / "robot.urdf.xacro"
    path.write_text(f'<robot name="r" {XACRO}><xacro:property name="n" value="${{9**9**9}}"/>'
                    '<link name="${n}"/></robot>')
    err = _one_line(*run_cli(capsys, "fk", str(path), "--max-xacro-seconds", "2"))
    assert err.startswith(f"{path}: xacro: the expansion took more than 2 s of CPU time")
    assert "--max-xacro-seconds" in err


@pytest.mark.parametrize("expression", ["'a' * 10**9", "len(list(range(10**9)))"])
def test_a_xacro_expression_that_takes_gigabytes_stops_at_the_memory_bound(capsys, tmp_path, expression):
    path = tmp_path / "robot.urdf.xacro"
    path.write_text(f'<robot name="r" {XACRO}><link name="${{{expression}}}"/></robot>')
    err = _one_line(*run_cli(capsys, "fk", str(path), "--max-xacro-mb", "256"))
    assert err.startswith(f"{path}: xacro: the expansion needs more than 256 MiB of memory"), err


def test_a_bounded_xacro_expansion_gives_what_xacro_gives(capsys, tmp_path):
    # The child that expands it returns xacro's output, and its errors, as before.
    path = tmp_path / "robot.urdf.xacro"
    path.write_text(f'<robot name="r" {XACRO}><xacro:property name="l" value="0.5"/><link name="a"/><link name="b"/>'
                    '<joint name="j" type="fixed"><parent link="a"/><child link="b"/>'
                    '<origin xyz="${l * 2} 0 0"/></joint></robot>')
    code, out, _ = run_cli(capsys, "fk", str(path))
    assert code == 0 and "1.000000000" in out
    path.write_text(f'<robot name="r" {XACRO}><link name="${{undefined_name}}"/></robot>')
    err = _one_line(*run_cli(capsys, "fk", str(path)))
    assert "undefined_name" in err and str(Path(path).name) in err
