"""fkref's robot corpus: a registry of models (see `robots.registry`)."""

from .registry import EDGE_CASES_DIR, FLOATING_BASE_VARIANTS, RobotModel, get, registry, select

__all__ = ["EDGE_CASES_DIR", "FLOATING_BASE_VARIANTS", "RobotModel", "get", "registry", "select"]
