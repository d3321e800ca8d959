"""What PyBullet gets wrong and fkref does not adapt, stated in ``findings.toml`` beside
this module: `FINDINGS` (the engine's, URDF first, and those found outside the corpus),
`MJCF_SDF_FINDINGS` (MJCF and SDFormat) and `LINK_FRAME_FLOAT32`, found outside the corpus."""

from __future__ import annotations

from pathlib import Path

from fkref.engines.findings import load_findings

__all__ = ["FINDINGS", "LINK_FRAME_FLOAT32", "MJCF_SDF_FINDINGS"]

FINDINGS = load_findings(Path(__file__).with_name("findings.toml"), "pybullet")
MJCF_SDF_FINDINGS = FINDINGS.group("MJCF_SDF_FINDINGS")
LINK_FRAME_FLOAT32 = FINDINGS["LINK_FRAME_FLOAT32"]
