"""What kinpy gets wrong and fkref does not adapt, stated in ``findings.toml`` beside this
module, then its SDFormat parser's load failures (shared with pytorch-kinematics, in
fkref/engines/urdf_parser_py_sdf.findings.toml): `FINDINGS`, and its `MJCF_FINDINGS` and
`SDF_FINDINGS` groups."""

from __future__ import annotations

from pathlib import Path

from fkref.engines.urdf_parser_py_sdf import load_findings_with_sdf

__all__ = ["FINDINGS", "MJCF_FINDINGS", "SDF_FINDINGS"]

FINDINGS = load_findings_with_sdf(Path(__file__).with_name("findings.toml"), "kinpy")
MJCF_FINDINGS = FINDINGS.group("MJCF")
SDF_FINDINGS = FINDINGS.group("SDF")
