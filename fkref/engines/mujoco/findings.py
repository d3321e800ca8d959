"""What MuJoCo gets wrong and fkref does not adapt, stated in ``findings.toml`` beside this
module: `FINDINGS`."""

from __future__ import annotations

from pathlib import Path

from fkref.engines.findings import load_findings

__all__ = ["FINDINGS"]

FINDINGS = load_findings(Path(__file__).with_name("findings.toml"), "mujoco")
