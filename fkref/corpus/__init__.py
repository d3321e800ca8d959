"""fkref's robot corpus: a registry of models (see `fkref.corpus.registry`)."""

from fkref.corpus.registry import (
    EDGE_CASES_DIR,
    FLOATING_BASE_SUFFIX,
    FLOATING_BASE_VARIANTS,
    Case,
    RobotModel,
    get,
    registry,
    select,
)

__all__ = ["EDGE_CASES_DIR", "FLOATING_BASE_SUFFIX", "FLOATING_BASE_VARIANTS", "Case", "RobotModel", "get",
           "registry", "select"]
