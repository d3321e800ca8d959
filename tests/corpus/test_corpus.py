"""The corpus: fkref loads every valid model, rejects the invalid ones clearly."""

from __future__ import annotations

import numpy as np
import pytest

from fkref import corpus
from fkref.corpus import generate
from fkref.engines.findings import CORPUS_FINDINGS

# Files of example-robot-data that are not valid URDF, and why: the findings of engine
# "fkref" (checked strictly: a file that starts loading, or fails differently, fails).
EXPECTED_INVALID = {f.robot: f.message for f in CORPUS_FINDINGS}


def test_registry_is_sorted_and_unique():
    names = [m.name for m in corpus.registry()]
    assert names == sorted(names)
    assert len(names) == len(set(names))


def test_registry_covers_example_robot_data():
    erd = [m for m in corpus.registry() if m.source.startswith("example-robot-data")]
    assert len(erd) >= 60, "example-robot-data ships about 70 URDFs"


def test_generated_models_are_current():
    assert generate.main(["--check"]) == 0


@pytest.mark.parametrize("model", corpus.registry(), ids=lambda m: m.name)
def test_model_loads_or_is_a_known_invalid_file(model):
    if model.name in EXPECTED_INVALID:
        assert model.invalid is not None and EXPECTED_INVALID[model.name] in model.invalid
        assert model.invalid.startswith("example-robot-data:robots/"), model.invalid
        return
    assert model.invalid is None, model.invalid
    robot = model.load()
    assert robot.nq == model.dof
    poses = robot.fk(robot.random_configuration(0, 8), batch_size=8)
    assert poses.array.shape == (8, len(robot.link_names), 4, 4)
    assert np.all(np.isfinite(poses.array))


@pytest.mark.parametrize("model", [m for m in corpus.registry() if m.source == "fkref edge cases"], ids=lambda m: m.name)
def test_edge_case_says_what_it_exercises(model):
    assert model.description.startswith("Exercises: ")
