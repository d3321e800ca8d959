"""What Drake gets wrong and fkref does not adapt, stated in ``findings.toml`` beside this
module: `FINDINGS` (the engine's, URDF first), and `MJCF_SDF_FINDINGS` (MJCF and SDFormat)."""

from __future__ import annotations

from pathlib import Path

from fkref.engines.findings import load_findings

__all__ = ["FINDINGS", "MJCF_SDF_FINDINGS"]

FINDINGS = load_findings(Path(__file__).with_name("findings.toml"), "drake")
MJCF_SDF_FINDINGS = FINDINGS.group("MJCF_SDF_FINDINGS")
