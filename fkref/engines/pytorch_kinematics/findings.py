"""What pytorch-kinematics gets wrong and fkref does not adapt, stated in ``findings.toml``
beside this module, then its SDFormat parser's load failures (shared with kinpy, in
fkref/engines/urdf_parser_py_sdf.findings.toml): `FINDINGS`, its `MJCF_FINDINGS` and
`SDF_FINDINGS` groups, and `MJCF_JOINT_TYPE_KEYERROR`."""

from __future__ import annotations

from pathlib import Path

from fkref.engines.urdf_parser_py_sdf import load_findings_with_sdf

__all__ = ["FINDINGS", "MJCF_FINDINGS", "MJCF_JOINT_TYPE_KEYERROR", "SDF_FINDINGS"]

FINDINGS = load_findings_with_sdf(Path(__file__).with_name("findings.toml"), "pytorch-kinematics")
MJCF_FINDINGS = FINDINGS.group("MJCF")
SDF_FINDINGS = FINDINGS.group("SDF")
# Outside the corpus: tests/engines/test_pytorch_kinematics.py reproduces it.
MJCF_JOINT_TYPE_KEYERROR = FINDINGS["MJCF_JOINT_TYPE_KEYERROR"]
