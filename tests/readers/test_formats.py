"""Formats: how a file's format is told, each reader behind `ModelSource.load`, and one
robot described twice (a URDF and the MJCF MuJoCo converts it to) checked against itself."""

from __future__ import annotations

import numpy as np
import pytest

import fkref
from fkref import corpus
from fkref.kinematics.metrics import position_error, rotation_error
from fkref.readers.formats import FORMATS, detect_format, get_format
from fkref.readers.source import ModelSource, read_source

MJCF = b'<mujoco model="m"><worldbody><body name="b" pos="0 0 1"><joint name="h" axis="0 1 0"/></body></worldbody></mujoco>'
SDF = (b'<sdf version="1.9"><model name="m"><link name="a"/><link name="b"><pose>0 0 1 0 0 0</pose></link>'
       b'<joint name="h" type="revolute"><parent>a</parent><child>b</child><axis><xyz>0 1 0</xyz></axis></joint>'
       b'</model></sdf>')
URDF = (b'<robot name="m"><link name="a"/><link name="b"/><joint name="h" type="continuous"><parent link="a"/>'
        b'<child link="b"/><origin xyz="0 0 1"/><axis xyz="0 1 0"/></joint></robot>')


@pytest.mark.parametrize("text, expected", [
    ("<robot name='r'/>", "urdf"),
    ("<?xml version='1.0'?>\n<!-- a comment <sdf> -->\n<mujoco/>", "mjcf"),
    ("<!DOCTYPE x>\n<sdf version='1.7'/>", "sdf"),
    ("<xacro:robot xmlns:xacro='x'/>", "urdf"),
])
def test_the_root_element_tells_the_format(text, expected):
    assert detect_format(text, "model.whatever") == expected


@pytest.mark.parametrize("path, expected", [("a.sdf", "sdf"), ("a.world", "sdf"), ("a.mjcf", "mjcf"),
                                            ("a.xml", "urdf"), ("a.urdf", "urdf"), (None, "urdf")])
def test_without_a_root_element_the_suffix_tells_it(path, expected):
    assert detect_format("not xml at all", path) == expected


def test_an_unknown_format_lists_the_formats():
    with pytest.raises(fkref.ModelError, match=r"unknown model format 'mjfc' \(closest: 'mjcf'"):
        get_format("mjfc")
    with pytest.raises(fkref.ModelError, match="unknown model format"):
        read_source("whatever.xml", format="obj")


@pytest.mark.parametrize("fmt, data", [("urdf", URDF), ("mjcf", MJCF), ("sdf", SDF)])
def test_each_format_loads_the_same_one_hinge_robot(tmp_path, fmt, data):
    path = tmp_path / "model.txt"  # no telling suffix: the root element decides
    path.write_bytes(data)
    source = read_source(path)
    assert source.format == fmt and source.path == str(path)
    robot = source.load()
    # b is 1 m above a (or the world); the hinge turns it about y
    T = robot.fk({"h": 0.5})["b"]
    np.testing.assert_allclose(T[:3, 3], [0.0, 0.0, 1.0], atol=1e-15)
    np.testing.assert_allclose(T[:3, :3], [[np.cos(0.5), 0, np.sin(0.5)], [0, 1, 0], [-np.sin(0.5), 0, np.cos(0.5)]],
                               atol=1e-15)


def test_a_format_given_overrides_the_root_element():
    source = ModelSource(MJCF, "m.xml", "urdf")
    with pytest.raises(fkref.URDFError, match="the root element must be <robot>"):
        source.load()
    assert set(FORMATS) == {"urdf", "mjcf", "sdf"}


# -- the same robot through two formats -------------------------------------------------
CONVERSIONS = [m for m in corpus.registry() if m.name.startswith("mjcf/")]
# MuJoCo's XML writer keeps 6 significant digits (src/xml/xml_util.cc, xml_numeric_format.h):
# each origin and quaternion it writes is off by up to 5e-7 of itself, which over the
# corpus's chains (at most ~2 m of reach, ~30 joints deep) stays below this bound.
SIX_DIGITS = 1e-5  # [m] and [rad]
FLOAT64 = 1e-12  # what two float64 FKs of the same numbers agree to


@pytest.mark.parametrize("conversion", CONVERSIONS, ids=[m.name for m in CONVERSIONS])
def test_mujocos_conversion_is_the_urdfs_robot_to_six_digits(conversion):
    urdf = corpus.get(conversion.name.removeprefix("mjcf/")).load()
    mjcf = conversion.load()
    q = urdf.random_configuration(rng=0, batch_size=16)
    values, _ = urdf.joint_values(q, 16)  # mimic joints are MuJoCo joints of their own
    q_mjcf = {name: values[name][:, 0] if values[name].shape[1] == 1 else values[name]
              for name in mjcf.joint_names}
    A, B = urdf.fk(q, batch_size=16), mjcf.fk(q_mjcf, batch_size=16)
    assert set(urdf.link_names) <= set(mjcf.named_links) | {"world"}
    worst = 0.0
    for link in urdf.link_names:
        if link == "world":  # a URDF link named world is MuJoCo's world body
            continue
        worst = max(worst, float(position_error(A[link], B[link]).max()), float(rotation_error(A[link], B[link]).max()))
    assert worst < SIX_DIGITS


def test_the_six_digits_show():
    """The bound above is a finding, not noise: somewhere the conversion moves links
    by more than float64 FKs of the same numbers would differ."""
    urdf, mjcf = corpus.get("panda").load(), corpus.get("mjcf/panda").load()
    q = urdf.random_configuration(rng=0, batch_size=8)
    A, B = urdf.fk(q, batch_size=8), mjcf.fk(q, batch_size=8)
    assert max(float(position_error(A[n], B[n]).max()) for n in urdf.link_names) > 100 * FLOAT64
