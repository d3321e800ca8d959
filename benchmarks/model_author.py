"""How well fkref serves a model author, beside the tools such an author would pick
(issue 25): planted defects in one real robot, and sound real models.

    python -m benchmarks.model_author --out docs/model-author-benchmark.md

The set is of our own making and is built by this script, in a temporary folder, every
run: nothing of it is kept twice.

- **Planted defects.** example-robot-data's Panda (``fkref.corpus.get("panda")``), copied
  into a package tree that mirrors the installed one (its ``package.xml``, its ``meshes``
  folder linked), then one defect planted per copy by an edit of the text that changes
  that one element (`DEFECTS`). Each defect says which element is wrong and what the
  right answer is. Twenty defects are planted; `THE_15` are the fifteen the headline
  counts (one per class the issue names), the other five are variants of those classes
  (a relative mesh path, a duplicate joint, an orphan link, lower above upper, a loop).
- **Sound real models.** Ten robots as published (`SOUND`): four of example-robot-data
  and the three named by the issue from pybullet_data, found through fkref's corpus
  registry and ``pybullet_data.getDataPath()``, checked in place.

Each tool runs on each file as a model author would run it from a shell, and its outcome
is classified (`classify`):

- ``named``: the tool says the model is wrong and names the planted element (a lint
  warning or error, a refusal whose message names it) with a finding the sound base
  copy does not get;
- ``refused``: the tool fails the file (non-zero exit, an error) without naming the
  element;
- ``engine`` (fkref only): the defect shows only as an engine disagreeing or failing,
  blamed on that engine, not on the model;
- ``missed``: the tool passes the file, or reports nothing new about it.

For a sound model the question is only whether the tool passes it (exit status 0).
fkref runs as ``fkref check MODEL --json OUT --poses N`` (the JSON read by
`fkref_outcome`, tolerant of fields lint gains); the peers run from their own virtual
environment (``--peers-venv``, never fkref's), each through a small adapter in `PEERS`
that turns its report into a list of findings. A peer that is not installed is listed
with its install line (`INSTALL`). The run is deterministic: fkref's seed is fixed, and
every list is sorted or in the order of the tables here.

The peers, in virtual environments of their own (never fkref's), as measured here::

    python3 -m venv /tmp/peers-venv
    /tmp/peers-venv/bin/pip install simcheck==0.2.0 isaaclab-robot-doctor==0.1.0 urdf-validator==1.6.0 \
        mjcf-doctor==0.2.1 urdf-parser-py==0.0.4 yourdfpy==0.0.60 pybullet==3.2.7 cmeel-urdfdom==6.0.0
    python3 -m venv /tmp/peers-venv-usd   # usd-exchange's pxr and usd-core's cannot share one
    /tmp/peers-venv-usd/bin/pip install 'urdf-usd-bridge[convert]==0.1.1'
    apt-get install ignition-tools libsdformat-dev   # sdformat 12's `ign sdf -k` (`gz sdf -k` today)

(simcheck brings mujoco 4.2.0, the version fkref checks.) A tool that runs past
``--timeout`` or prints more than `MAX_OUTPUT` is stopped and counted as failing the
file: urdf_validate never ends on a loop, and check_urdf and ``ign sdf -k`` print without
end on it.
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path

__all__ = ["DEFECTS", "SOUND", "THE_15", "Case", "Defect", "Outcome", "build_cases", "classify", "main"]

BASE = "panda"  # the corpus robot the defects are planted into
# Where the peers live: a virtual environment of their own, never fkref's.
PEERS_VENV = Path(os.environ.get("FKREF_PEERS_VENV", "/tmp/peers-venv"))


# --------------------------------------------------------------------------- the defects

def _block(text: str, tag: str, name: str) -> tuple[int, int]:
    """The span of the one ``<tag name="name" ...>...</tag>`` element of ``text``."""
    spans = [m.span() for m in re.finditer(rf'<{tag}\s+name="{re.escape(name)}"[^>]*?(?:/>|>.*?</{tag}>)',
                                           text, re.S)]
    if len(spans) != 1:
        raise AssertionError(f"{tag} {name!r}: {len(spans)} elements in the base model, expected 1")
    return spans[0]


def _edit(tag: str, name: str, pattern: str, replacement: str) -> Callable[[str], str]:
    """An edit of the element ``<tag name=...>``: ``pattern`` replaced once inside it."""
    def plant(text: str) -> str:
        start, end = _block(text, tag, name)
        inside, n = re.subn(pattern, replacement, text[start:end], count=1, flags=re.S)
        if n != 1:
            raise AssertionError(f"{tag} {name!r}: {pattern!r} not found")
        return text[:start] + inside + text[end:]
    return plant


def _append(xml: str) -> Callable[[str], str]:
    """New elements before ``</robot>``."""
    def plant(text: str) -> str:
        head, sep, tail = text.rpartition("</robot>")
        if not sep:
            raise AssertionError("no </robot> in the base model")
        return head + xml + "\n" + sep + tail
    return plant


def _prepend(xml: str) -> Callable[[str], str]:
    """New elements right after the ``<robot ...>`` tag."""
    def plant(text: str) -> str:
        match = re.search(r"<robot\b[^>]*>", text)
        if match is None:
            raise AssertionError("no <robot> in the base model")
        return text[:match.end()] + "\n" + xml + text[match.end():]
    return plant


def _copy(tag: str, name: str) -> Callable[[str], str]:
    """A second, identical copy of the element ``<tag name=...>``, right after it."""
    def plant(text: str) -> str:
        start, end = _block(text, tag, name)
        return text[:end] + "\n    " + text[start:end] + text[end:]
    return plant


def _chain(*edits: Callable[[str], str]) -> Callable[[str], str]:
    def plant(text: str) -> str:
        for edit in edits:
            text = edit(text)
        return text
    return plant


@dataclasses.dataclass(frozen=True)
class Defect:
    """One planted defect.

    Attributes:
        id: the file's stem, and the table's row.
        what: the defect in a few words.
        element: how the element is named (``joint 'panda_joint2'``).
        names: the strings a tool's finding must contain to name the element (any one).
        answer: the right answer: what a model author should be told.
        plant: the edit of the base model's text that plants it.
    """

    id: str
    what: str
    element: str
    names: tuple[str, ...]
    answer: str
    plant: Callable[[str], str]


_MESH = "package://example-robot-data/robots/panda_description/meshes/collision"

DEFECTS: tuple[Defect, ...] = (
    Defect("axis_not_unit", "non-unit axis (0 0 2)", "joint 'panda_joint2'", ("panda_joint2",),
           "the axis of panda_joint2 has length 2, not 1: engines that do not normalize it turn twice as far",
           _edit("joint", "panda_joint2", r'<axis xyz="0 0 1"/>', '<axis xyz="0 0 2"/>')),
    Defect("axis_noisy", "near-axis-aligned axis with a 6e-17 component", "joint 'panda_joint3'", ("panda_joint3",),
           "the axis of panda_joint3 is z with exporter noise (6e-17 along x): write 0 0 1",
           _edit("joint", "panda_joint3", r'<axis xyz="0 0 1"/>', '<axis xyz="6e-17 0 1"/>')),
    Defect("axis_zero", "zero axis (0 0 0)", "joint 'panda_joint4'", ("panda_joint4",),
           "panda_joint4 has a zero axis: its motion is undefined, the file is unusable",
           _edit("joint", "panda_joint4", r'<axis xyz="0 0 1"/>', '<axis xyz="0 0 0"/>')),
    Defect("mass_zero_with_inertia", "mass 0 with a non-zero inertia", "link 'panda_link3'", ("panda_link3",),
           "panda_link3 has mass 0 but a non-zero inertia: no rigid body (Drake weighs it 1 kg)",
           _edit("link", "panda_link3", r'<mass value="[^"]*"/>', '<mass value="0"/>')),
    Defect("mass_negative", "negative mass", "link 'panda_link4'", ("panda_link4",),
           "panda_link4's mass is negative (-3.59 kg)",
           _edit("link", "panda_link4", r'<mass value="([^"]*)"/>', r'<mass value="-\1"/>')),
    Defect("inertia_not_positive_definite", "inertia with a negative principal moment", "link 'panda_link5'",
           ("panda_link5",), "panda_link5's inertia is not positive definite (ixx = -0.0355)",
           _edit("link", "panda_link5", r'ixx="([^"]*)"', r'ixx="-\1"')),
    Defect("inertia_triangle", "inertia breaking the triangle inequality (A + B < C)", "link 'panda_link6'",
           ("panda_link6",), "panda_link6's principal moments 0.001, 0.001, 0.01 break A + B >= C: no rigid body",
           _edit("link", "panda_link6", r'<inertia [^>]*/>',
                 '<inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.01"/>')),
    Defect("inertia_below_mjminval", "inertia of a moving link below MuJoCo's mjMINVAL (1e-15)",
           "link 'panda_leftfinger'", ("panda_leftfinger",),
           "panda_leftfinger moves (panda_finger_joint1) yet its inertia is 1e-17: MuJoCo refuses the file",
           _edit("link", "panda_leftfinger", r'<inertia [^>]*/>',
                 '<inertia ixx="1e-17" ixy="0" ixz="0" iyy="1e-17" iyz="0" izz="1e-17"/>')),
    Defect("continuous_with_limits", "continuous joint with lower and upper limits", "joint 'panda_joint7'",
           ("panda_joint7",), "panda_joint7 is continuous but has lower/upper limits, which the specification "
           "ignores (some engines clip to them)",
           _edit("joint", "panda_joint7", r'type="revolute"', 'type="continuous"')),
    Defect("revolute_without_limits", "revolute joint without <limit>", "joint 'panda_joint1'", ("panda_joint1",),
           "panda_joint1 is revolute with no <limit>, which the specification requires",
           _edit("joint", "panda_joint1", r'\s*<limit [^>]*/>', "")),
    Defect("range_single_point", "range that is a single point (lower = upper)", "joint 'panda_joint5'",
           ("panda_joint5",), "panda_joint5's range is the one point 0.5: it cannot move",
           _edit("joint", "panda_joint5", r'lower="-2.8973" upper="2.8973"', 'lower="0.5" upper="0.5"')),
    Defect("mesh_missing_package", "missing mesh file (package://)", "link 'panda_link2' (its collision mesh)",
           ("panda_link2", "link2_missing.stl"),
           "panda_link2's collision mesh package://.../link2_missing.stl does not exist",
           _edit("link", "panda_link2", rf'{re.escape(_MESH)}/link2\.stl', f"{_MESH}/link2_missing.stl")),
    Defect("nan_in_origin", "NaN in a joint origin", "joint 'panda_joint6'", ("panda_joint6",),
           "panda_joint6's origin xyz holds nan: FK is undefined",
           _edit("joint", "panda_joint6", r'xyz="0 0 0"', 'xyz="0 nan 0"')),
    Defect("duplicate_link", "a link defined twice", "link 'panda_link8'", ("panda_link8",),
           "the link panda_link8 is defined twice",
           _copy("link", "panda_link8")),
    Defect("xacro_in_urdf", "xacro left in a .urdf", "the file (xacro:property, ${...} in panda_finger_joint1)",
           ("xacro", "finger_z"),
           "the .urdf still holds xacro (a property, and ${finger_z} in an origin): engines refuse it as written",
           _chain(_edit("joint", "panda_finger_joint1", r'xyz="0 0 0.0584"', 'xyz="0 0 ${finger_z}"'),
                  _prepend('    <xacro:property name="finger_z" value="0.0584"/>'))),
    # The five variants, beyond the fifteen.
    Defect("lower_above_upper", "lower limit above upper", "joint 'panda_joint6'", ("panda_joint6",),
           "panda_joint6's lower limit 3.7525 is above its upper -0.0175: an empty range",
           _edit("joint", "panda_joint6", r'<limit effort="12.0" lower="-0.0175" upper="3.7525"',
                 '<limit effort="12.0" lower="3.7525" upper="-0.0175"')),
    Defect("mesh_missing_relative", "missing mesh file (relative path)", "link 'panda_link3' (its collision mesh)",
           ("panda_link3", "link3_missing.stl"),
           "panda_link3's collision mesh ../meshes/collision/link3_missing.stl does not exist",
           _edit("link", "panda_link3", rf'{re.escape(_MESH)}/link3\.stl', "../meshes/collision/link3_missing.stl")),
    Defect("duplicate_joint", "a joint name used twice", "joint 'panda_hand_tcp_joint'", ("panda_hand_tcp_joint",),
           "two joints are named panda_hand_tcp_joint",
           _append('    <link name="panda_extra_tcp"/>\n'
                   '    <joint name="panda_hand_tcp_joint" type="fixed">\n'
                   '        <origin rpy="0 0 0" xyz="0 0 0.2"/>\n'
                   '        <parent link="panda_hand"/>\n'
                   '        <child link="panda_extra_tcp"/>\n'
                   '    </joint>')),
    Defect("loop", "a joint that closes a loop (a link with two parents)",
           "joint 'panda_loop_joint' (link 'panda_link2' its child)", ("panda_loop_joint", "panda_link2"), "panda_loop_joint makes panda_link7 a second parent of panda_link2: a loop",
           _append('    <joint name="panda_loop_joint" type="fixed">\n'
                   '        <parent link="panda_link7"/>\n'
                   '        <child link="panda_link2"/>\n'
                   '    </joint>')),
    Defect("orphan_link", "a link no joint attaches (a second root)", "link 'panda_orphan'", ("panda_orphan",),
           "panda_orphan is attached by no joint: the model has two roots",
           _append('    <link name="panda_orphan"/>')),
)
THE_15 = tuple(d.id for d in DEFECTS[:15])


@dataclasses.dataclass(frozen=True)
class Sound:
    """One sound real model: its name and how its file is found."""

    name: str
    where: str  # "corpus" (fkref's registry) or "pybullet_data" (a path under it)
    path: str = ""


SOUND: tuple[Sound, ...] = (
    Sound("panda", "corpus"),
    Sound("a1", "corpus"),
    Sound("kinova", "corpus"),
    Sound("ur5_robot", "corpus"),
    Sound("solo12", "corpus"),
    Sound("xarm7", "corpus"),
    Sound("tiago_no_hand", "corpus"),
    Sound("kuka_iiwa", "pybullet_data", "kuka_iiwa/model.urdf"),
    Sound("franka_panda", "pybullet_data", "franka_panda/panda.urdf"),
    Sound("r2d2", "pybullet_data", "r2d2.urdf"),
)


# --------------------------------------------------------------------------- the set

@dataclasses.dataclass(frozen=True)
class Case:
    """One file of the set: a planted defect (``defect``) or a sound model (None);
    ``env``: what the file's ``package://`` needs (``ROS_PACKAGE_PATH``);
    ``package``: (name, folder) of the package its ``package://`` URIs name, if any."""

    name: str
    path: Path
    defect: Defect | None
    env: dict[str, str]
    package: tuple[str, Path] | None = None


def _erd_package(path: Path) -> tuple[str, Path]:
    """example-robot-data's package folder above ``path``."""
    for parent in path.parents:
        if (parent / "package.xml").is_file() and parent.name == "example-robot-data":
            return parent.name, parent
    raise SystemExit(f"{path}: not inside example-robot-data's package folder")


def build_cases(folder: Path, defects: Sequence[Defect] = DEFECTS,
                sound: Sequence[Sound] = SOUND) -> tuple[Case, list[Case]]:
    """The base copy and every case, the defects written under ``folder``: a package tree
    like the installed one (``share/example-robot-data/robots/panda_description/urdf/``,
    its other folders, ``meshes`` and ``srdf``, links to the installed ones)."""
    from fkref import corpus

    original = Path(corpus.get(BASE).path)
    name, package = _erd_package(original)
    share = folder / "share"
    mirror = share / name
    description = original.parent.parent.relative_to(package)  # robots/panda_description
    urdf_dir = mirror / description / original.parent.name
    urdf_dir.mkdir(parents=True)
    shutil.copy(package / "package.xml", mirror / "package.xml")
    for entry in sorted((package / description).iterdir()):  # meshes, srdf, ...: linked
        if entry.name != original.parent.name:
            (mirror / description / entry.name).symlink_to(entry, target_is_directory=entry.is_dir())
    text = original.read_text()
    env = {"ROS_PACKAGE_PATH": str(share)}
    base_path = urdf_dir / "base.urdf"
    base_path.write_text(text)
    base = Case("base", base_path, None, env, (name, mirror))
    cases = []
    for defect in defects:
        planted = defect.plant(text)
        assert planted != text, defect.id
        path = urdf_dir / f"{defect.id}.urdf"
        path.write_text(planted)
        cases.append(Case(defect.id, path, defect, env, (name, mirror)))
    for model in sound:
        cases.append(_sound_case(model))
    return base, cases


def _sound_case(model: Sound) -> Case:
    if model.where == "corpus":
        from fkref import corpus

        path = Path(corpus.get(model.name).path)
        name, package = _erd_package(path)
        return Case(model.name, path, None, {"ROS_PACKAGE_PATH": str(package.parent)}, (name, package))
    import pybullet_data

    return Case(model.name, Path(pybullet_data.getDataPath()) / model.path, None, {})


# --------------------------------------------------------------------------- the tools

@dataclasses.dataclass(frozen=True)
class Finding:
    """One thing a tool said about a file: a warning or an error (its notes and infos are
    left out), ``code`` its check or rule (``"line"`` for a tool that prints only text)."""

    code: str
    text: str
    error: bool = False  # an error (else a warning): the note prefers it


@dataclasses.dataclass(frozen=True)
class Outcome:
    """What one tool did with one file.

    Attributes:
        exit: its exit status (None: it timed out).
        refused: whether it fails the file: a non-zero exit, a load error.
        findings: its warnings and errors.
        engines: fkref only: every engine result that is not agreement, as
            ``"ENGINE QUANTITY STATUS"`` (an engine blamed).
        note: a short line for the details: the first finding, or why it failed.
    """

    exit: int | None
    refused: bool
    findings: tuple[Finding, ...] = ()
    engines: tuple[str, ...] = ()
    note: str = ""


@dataclasses.dataclass(frozen=True)
class Context:
    """Where the tools are and what they are run with."""

    work: Path  # a scratch folder of this run
    peers: Path  # the peers' virtual environment
    usd_peers: Path  # urdf-usd-bridge's own (usd-exchange and usd-core cannot share one)
    poses: int
    engines: str | None
    timeout: float


# What one run of a tool may print before it is stopped: sdformat's `ign sdf -k` on a
# loop prints the same warnings without end (gigabytes a minute), which held in memory
# would end this run. And the address space a peer may take (fkref bounds its own).
MAX_OUTPUT = 16 * 2**20
MAX_PEER_MEMORY = 8 * 2**30


def _limit_memory() -> None:
    import resource

    resource.setrlimit(resource.RLIMIT_AS, (MAX_PEER_MEMORY, MAX_PEER_MEMORY))


class Stopped(Exception):
    """A tool stopped by this benchmark: it ran past ``--timeout`` or printed more than
    `MAX_OUTPUT`; its outcome says why."""


def _run(argv: Sequence[str], case: Case, ctx: Context, cwd: Path | None = None,
         peer: bool = True) -> tuple[int, str, str]:
    """``argv`` run on ``case``'s environment, its output in files (read up to
    `MAX_OUTPUT` each): (exit status, stdout, stderr). `Stopped` when it runs past the
    time-out or prints more than `MAX_OUTPUT`: its process group is killed. A ``peer``
    gets at most `MAX_PEER_MEMORY` of address space."""
    env = {**os.environ, **case.env, "PYTHONHASHSEED": "0", "NO_COLOR": "1"}
    with tempfile.TemporaryFile(dir=ctx.work) as out, tempfile.TemporaryFile(dir=ctx.work) as err:
        process = subprocess.Popen(list(argv), stdout=out, stderr=err, stdin=subprocess.DEVNULL, env=env,
                                   cwd=cwd or ctx.work, start_new_session=True,
                                   preexec_fn=_limit_memory if peer else None)
        deadline = time.monotonic() + ctx.timeout
        while True:
            try:
                exit = process.wait(timeout=0.2)
                break
            except subprocess.TimeoutExpired:
                printed = os.fstat(out.fileno()).st_size + os.fstat(err.fileno()).st_size
                if time.monotonic() > deadline or printed > MAX_OUTPUT:
                    with contextlib.suppress(ProcessLookupError):
                        os.killpg(process.pid, signal.SIGKILL)
                    process.wait()
                    raise Stopped(f"stopped after {ctx.timeout:g} s" if printed <= MAX_OUTPUT else
                                  f"stopped: printed more than {MAX_OUTPUT >> 20} MiB") from None
        texts = []
        for file in (out, err):
            file.seek(0)
            texts.append(file.read(MAX_OUTPUT).decode(errors="replace"))
    return exit, texts[0], texts[1]


_ANSI = re.compile(r"\x1b\[[0-9;]*m")


_ERROR = re.compile(r"^(?:[\w.]*(?:Error|Exception)\b|Error\b|ERROR\b|\S*b3Error)")


def _lines(text: str, keep: Callable[[str], bool] = lambda line: True) -> tuple[Finding, ...]:
    """Each non-blank line of ``text`` that ``keep`` accepts, as a finding (an error when
    it starts like one: ``Error:``, ``ValueError: ...``)."""
    return tuple(Finding("line", line.strip(), bool(_ERROR.match(line.strip())))
                 for line in _ANSI.sub("", text).splitlines() if line.strip() and keep(line.strip()))


def _first(findings: Iterable[Finding], default: str = "") -> str:
    """The first error's text, else the first warning's."""
    found = sorted(findings, key=lambda f: not f.error)
    return found[0].text[:160] if found else default


def _outcome(exit: int | None, findings: Iterable[Finding], refused: bool | None = None,
             engines: Iterable[str] = (), note: str | None = None) -> Outcome:
    found = tuple(findings)
    refused = (exit != 0) if refused is None else refused
    return Outcome(exit, refused, found, tuple(engines), note if note is not None else _first(found))


def _json_after(text: str, opener: str = "[") -> object | None:
    """The JSON document that starts the first line of ``text`` beginning with ``opener``."""
    lines = text.splitlines()
    for i, line in enumerate(lines):
        if line.startswith(opener):
            try:
                return json.loads("\n".join(lines[i:]))
            except ValueError:
                return None
    return None


def _package_copy(case: Case, ctx: Context) -> Path:
    """For a tool that resolves no ``package://`` (MuJoCo): a copy of the file in the
    scratch folder whose mesh file names are absolute paths, nothing else changed."""
    text = case.path.read_text()

    def absolute(match: re.Match[str]) -> str:
        name = match.group(2)
        if case.package is not None and name.startswith(f"package://{case.package[0]}/"):
            name = str(case.package[1] / name[len(f"package://{case.package[0]}/"):])
        elif not re.match(r"^[a-z]+://", name) and not os.path.isabs(name):
            name = str(case.path.parent / name)
        return f"{match.group(1)}{name}{match.group(3)}"

    folder = ctx.work / "resolved"
    folder.mkdir(exist_ok=True)
    copy = folder / f"{case.name}.urdf"
    copy.write_text(re.sub(r'(<mesh\s+filename=")([^"]*)(")', absolute, text))
    return copy


def _srdf(case: Case) -> Path | None:
    """The MoveIt SRDF of an example-robot-data model (``<description>/srdf/<stem>.srdf``;
    for the planted defects, the base's), which simcheck takes for its contact pairs."""
    if case.package is None:
        return None
    stem = BASE if case.defect is not None or case.name == "base" else case.path.stem
    srdf = case.path.parent.parent / "srdf" / f"{stem}.srdf"
    return srdf if srdf.is_file() else None


def run_fkref(case: Case, ctx: Context) -> Outcome:
    """``fkref check MODEL --json OUT``, read by `fkref_outcome`."""
    out = ctx.work / "fkref" / f"{case.name}.json"
    out.parent.mkdir(exist_ok=True)
    out.unlink(missing_ok=True)
    argv = [sys.executable, "-m", "fkref", "check", str(case.path), "--json", str(out), "--poses", str(ctx.poses),
            "--seed", "0", "--no-server", "--no-config"]
    if ctx.engines:
        argv += ["--engines", ctx.engines]
    exit, _, stderr = _run(argv, case, ctx, peer=False)
    return fkref_outcome(exit, json.loads(out.read_text()) if out.is_file() else None, stderr)


def fkref_outcome(exit: int | None, report: object, stderr: str) -> Outcome:
    """What ``fkref check`` did, from its exit status, its JSON report (None when it
    wrote none) and its standard error. Each lint warning is a finding with its code, its
    text every other field of the warning (message, and whatever lint gains: file, line,
    element), so a new field neither breaks the reading nor is lost; each engine result
    that is neither agreement nor unsupported is an engine blamed, with the rule or match
    that explains it."""
    findings: list[Finding] = []
    engines: list[str] = []
    if not isinstance(report, dict):
        report = None
    if report is not None:
        for warnings in (report.get("warnings") or {}).values():
            for warning in warnings or ():
                if isinstance(warning, dict):
                    extra = [f"{k}={v if isinstance(v, str) else json.dumps(v, sort_keys=True)}"
                             for k, v in sorted(warning.items()) if k not in ("code", "message") and v is not None]
                    text = " ".join([str(warning.get("message", "")), *extra]).strip()
                    error = str(warning.get("severity", warning.get("level", ""))).lower() == "error"
                    findings.append(Finding(str(warning.get("code", "lint")), text, error))
        for result in report.get("results") or ():
            if result.get("status") not in ("agree", "unsupported"):
                finding = result.get("finding") or {}
                how = finding.get("rule") or finding.get("match") or "unexplained"
                engines.append(f"{result.get('engine')} {result.get('quantity')} {result.get('status')} ({how})")
    progress = re.compile(r"^fkref: (\d+/\d+ results|wrote |engine server)")
    errors = [line for line in stderr.splitlines() if line.strip() and not progress.match(line)]
    if exit not in (0, 1) or report is None:
        findings += [Finding("error", line, True) for line in errors]
    note = _first(findings) or (engines[0] if engines else "")
    return _outcome(exit, findings, refused=exit not in (0, 1) or report is None,
                    engines=sorted(set(engines)), note=note)


def run_simcheck(case: Case, ctx: Context) -> Outcome:
    out = ctx.work / "simcheck" / f"{case.name}.json"
    out.parent.mkdir(exist_ok=True)
    out.unlink(missing_ok=True)
    argv = [str(ctx.peers / "bin" / "simcheck"), "check", str(case.path), "--json", str(out), "--no-config",
            "--no-cache", "--color", "never"]
    if case.package is not None:
        argv += ["--package-path", f"{case.package[0]}={case.package[1]}"]
    srdf = _srdf(case)
    if srdf is not None:
        argv += ["--srdf", str(srdf)]
    exit, stdout, stderr = _run(argv, case, ctx)
    report = json.loads(out.read_text()) if out.is_file() else None
    if not isinstance(report, dict):
        return _outcome(exit, _lines(stderr + stdout))
    findings = [Finding(str(f.get("check") or r.get("id")), f"{f.get('target', '')} {f.get('message', '')}".strip(),
                        f.get("severity") == "error")
                for r in report.get("results") or () for f in r.get("findings") or ()
                if f.get("severity") in ("error", "warning")]
    return _outcome(exit, findings)


def run_isaaclab_robot_doctor(case: Case, ctx: Context) -> Outcome:
    exit, stdout, stderr = _run([str(ctx.peers / "bin" / "isaaclab-robot-doctor"), "check", "--json",
                                 str(case.path)], case, ctx)
    report = _json_after(stdout, "{")
    if not isinstance(report, dict):
        return _outcome(exit, _lines(stderr + stdout, lambda line: not line.startswith("File ")), refused=True)
    findings = [Finding(str(f.get("id")), f"{f.get('subject', '')} {f.get('message', '')}".strip(),
                        f.get("severity") == "ERROR")
                for f in report.get("findings") or () if f.get("severity") in ("ERROR", "WARN")]
    return _outcome(exit, findings)


def run_urdf_validator(case: Case, ctx: Context) -> Outcome:
    folder = ctx.work / "urdf_validate" / case.name
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    exit, stdout, stderr = _run([str(ctx.peers / "bin" / "urdf_validate"), str(case.path), "--output-dir",
                                 str(folder)], case, ctx)
    reports = sorted(folder.glob("*.json"))
    if not reports:
        return _outcome(exit, _lines(stderr + stdout, lambda line: "Unknown attribute" not in line), refused=True)
    report = json.loads(reports[0].read_text())
    schema = report.get("schema") or {}

    def said(key: str, where: dict[str, object], error: bool) -> list[Finding]:
        items = where.get(key) or []
        assert isinstance(items, list)
        return [Finding(key, t if isinstance(t, str) else json.dumps(t, sort_keys=True), error) for t in items]

    findings = [*said("critical_issues", schema, True), *said("warnings", schema, False),
                *said("critical_issues", report, True), *said("warnings", report, False)]
    refused = exit != 0 or report.get("overall_status") not in ("PASS", "WARN")
    return _outcome(exit, findings, refused=refused,
                    note=_first(findings) or f"overall {report.get('overall_status')}")


def run_mjcf_doctor(case: Case, ctx: Context) -> Outcome:
    exit, stdout, stderr = _run([str(ctx.peers / "bin" / "mjcf-doctor"), "check", "--json",
                                 str(_package_copy(case, ctx))], case, ctx)
    reports = _json_after(stdout, "[")
    if not isinstance(reports, list) or not reports:
        return _outcome(exit, _lines(stderr + stdout), refused=True)
    findings: list[Finding] = []
    for report in reports:
        if report.get("load_error"):
            findings.append(Finding("load_error", str(report["load_error"]), True))
        findings += [Finding(str(f.get("code")), f"{f.get('subject', '')} {f.get('message', '')}".strip(),
                             f.get("level") == "ERROR")
                     for f in report.get("findings") or () if f.get("level") in ("ERROR", "WARN")]
    return _outcome(exit, findings)


def run_urdf_usd_bridge(case: Case, ctx: Context) -> Outcome:
    folder = ctx.work / "urdf_usd_bridge" / case.name
    shutil.rmtree(folder, ignore_errors=True)
    out = folder.with_suffix(".json")
    out.unlink(missing_ok=True)
    argv = [str(ctx.usd_peers / "bin" / "urdf-usd-bridge"), "convert", str(case.path), str(folder), "--json",
            "-o", str(out)]
    if case.package is not None:
        argv += ["--package", f"{case.package[0]}={case.package[1]}"]
    exit, stdout, stderr = _run(argv, case, ctx)
    # The converter's own warnings and errors, then the bridge's records.
    findings = list(_lines(stderr + stdout, lambda line: line.startswith(("Warning:", "Error:"))
                           or bool(_ERROR.match(line))))
    report = json.loads(out.read_text()) if out.is_file() else None
    if isinstance(report, dict):
        for record in report.get("records") or ():
            if record.get("severity") in ("warning", "error"):
                subject = str(record.get("prim") or "").rstrip("/").rpartition("/")[2]
                findings.append(Finding(str(record.get("rule")), f"{subject} {record.get('reason', '')}".strip(),
                                        record.get("severity") == "error"))
    return _outcome(exit, findings, refused=exit != 0 or report is None)


def run_check_urdf(case: Case, ctx: Context) -> Outcome:
    exit, _, stderr = _run([str(ctx.peers / "bin" / "check_urdf"), str(case.path)], case, ctx)
    return _outcome(exit, _lines(stderr, lambda line: not line.startswith("at line ")))


def run_gz_sdf(case: Case, ctx: Context) -> Outcome:
    exit, stdout, stderr = _run(["ign", "sdf", "-k", str(case.path)], case, ctx)
    noise = ("Library error: libignition-tools-backward", "Valid.")
    return _outcome(exit, _lines(stdout + "\n" + stderr, lambda line: not line.startswith(noise)))


# Peers called through their Python API: one run of the peers' interpreter each, which
# prints its findings as one JSON line after a marker (the engines print on their own).
_SNIPPET = r'''
import json, sys
tool, path = sys.argv[1], sys.argv[2]
found, refused = [], False
try:
    if tool == "mujoco":
        import mujoco
        mujoco.MjModel.from_xml_path(path)
    elif tool == "urdf_parser_py":
        from urdf_parser_py.urdf import URDF
        URDF.from_xml_file(path)
    elif tool == "yourdfpy":
        import yourdfpy
        urdf = yourdfpy.URDF.load(path, build_scene_graph=False, load_meshes=False)
        if not urdf.validate():
            refused = True
            found += [["validate", type(e).__name__ + ": " + str(e)] for e in urdf._errors]
        if not urdf.validate_filenames():
            refused = True
            found.append(["validate_filenames", "a mesh file does not resolve"])
    elif tool == "pybullet":
        import pybullet
        pybullet.connect(pybullet.DIRECT)
        pybullet.loadURDF(path, useFixedBase=True)
except BaseException as error:
    refused = True
    found.append(["error", type(error).__name__ + ": " + str(error)])
print("\n@@peer@@" + json.dumps({"refused": refused, "found": found}), flush=True)
'''


def _api(tool: str, model: Callable[[Case, Context], Path] = lambda case, ctx: case.path,
         keep: Callable[[str], bool] = lambda line: False) -> Callable[[Case, Context], Outcome]:
    """A peer called through its Python API; ``keep``: which lines it prints count as
    warnings (pybullet's and urdf_parser_py's)."""
    def run(case: Case, ctx: Context) -> Outcome:
        exit, stdout, stderr = _run([str(ctx.peers / "bin" / "python"), "-c", _SNIPPET, tool,
                                     str(model(case, ctx))], case, ctx)
        printed, _, result = stdout.rpartition("\n@@peer@@")
        try:
            said = json.loads(result)
        except ValueError:  # it crashed
            how = f"signal {-exit}" if exit < 0 else f"exit {exit}"
            with contextlib.suppress(ValueError):
                how = f"{signal.Signals(-exit).name}" if exit < 0 else how
            return _outcome(exit, [Finding("crash", f"crashed ({how})", True), *_chunks(stdout + stderr, keep)],
                            refused=True)
        findings = [Finding(code, text, True) for code, text in said["found"]]
        findings += _chunks(printed + "\n" + stderr, keep)
        return _outcome(0 if not said["refused"] else (exit or 1), findings, refused=said["refused"])
    return run


def _chunks(text: str, keep: Callable[[str], bool]) -> list[Finding]:
    """What an engine printed, one finding per message: pybullet's b3Warning/b3Error
    blocks (a location line, then the message), or else one per line."""
    text = _ANSI.sub("", text)
    if "b3Warning[" in text or "b3Error[" in text:
        parts = re.split(r"(b3Warning|b3Error)\[[^\]]*\]:\s*", text)
        return [Finding(parts[i], " ".join(parts[i + 1].split()), parts[i] == "b3Error")
                for i in range(1, len(parts) - 1, 2) if parts[i + 1].strip()]
    return [Finding("line", line.strip()) for line in text.splitlines() if line.strip() and keep(line.strip())]


@dataclasses.dataclass(frozen=True)
class Tool:
    """One tool: ``run`` one file; ``needs``: the executable it runs (relative to the
    peers' venv, or an absolute path, or a command name); ``dist``: its distribution,
    for its version; ``how``: how it is run, for the tables."""

    name: str
    run: Callable[[Case, Context], Outcome]
    needs: str
    dist: str
    how: str
    usd: bool = False  # lives in urdf-usd-bridge's own venv


TOOLS: tuple[Tool, ...] = (
    Tool("fkref", run_fkref, "", "fkref", "`fkref check MODEL --json OUT --poses N --seed 0`"),
    Tool("simcheck", run_simcheck, "bin/simcheck", "simcheck",
         "`simcheck check MODEL --json OUT --package-path PKG=DIR [--srdf SRDF]`"),
    Tool("isaaclab-robot-doctor", run_isaaclab_robot_doctor, "bin/isaaclab-robot-doctor", "isaaclab-robot-doctor",
         "`isaaclab-robot-doctor check --json MODEL`"),
    Tool("urdf-validator", run_urdf_validator, "bin/urdf_validate", "urdf-validator",
         "`urdf_validate MODEL --output-dir DIR`"),
    Tool("mjcf-doctor", run_mjcf_doctor, "bin/mjcf-doctor", "mjcf-doctor",
         "`mjcf-doctor check --json MODEL` (mesh paths made absolute: MuJoCo resolves no package://)"),
    Tool("urdf-usd-bridge", run_urdf_usd_bridge, "bin/urdf-usd-bridge", "urdf-usd-bridge",
         "`urdf-usd-bridge convert MODEL DIR --package PKG=DIR --json`", usd=True),
    Tool("check_urdf", run_check_urdf, "bin/check_urdf", "cmeel-urdfdom", "urdfdom's `check_urdf MODEL`"),
    Tool("gz sdf -k", run_gz_sdf, "ign", "sdformat", "sdformat 12's `ign sdf -k MODEL` (Debian's ignition-tools)"),
    Tool("mujoco compile", _api("mujoco", _package_copy), "bin/python", "mujoco",
         "`mujoco.MjModel.from_xml_path(MODEL)` (mesh paths made absolute)"),
    Tool("urdf_parser_py", _api("urdf_parser_py", keep=lambda line: True), "bin/python", "urdf-parser-py",
         "`urdf_parser_py.urdf.URDF.from_xml_file(MODEL)`, its printed warnings"),
    Tool("yourdfpy validate", _api("yourdfpy", keep=lambda line: True), "bin/python", "yourdfpy",
         "`yourdfpy.URDF.load(MODEL).validate()` and `validate_filenames()`"),
    Tool("pybullet loadURDF", _api("pybullet", keep=lambda line: False), "bin/python", "pybullet",
         "`pybullet.loadURDF(MODEL)`, its b3Warning / b3Error messages"),
)


# --------------------------------------------------------------------------- classifying

NAMED, ENGINE, REFUSED, MISSED = "named", "engine", "refused", "missed"
_NUMBER = re.compile(r"(?<![A-Za-z_\d.])[-+]?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")


def _key(finding: Finding) -> tuple[str, str]:
    """A finding, its numbers left out: the same message about the same element with
    another figure (an overlap of 41.4 mm, then 41.6 mm) is not a new finding."""
    return finding.code, _NUMBER.sub("#", " ".join(finding.text.split()))


def _names(defect: Defect, text: str) -> bool:
    return any(re.search(rf"(?<![A-Za-z0-9_]){re.escape(name)}(?![A-Za-z0-9_])", text, re.I)
               for name in defect.names)


def new_findings(outcome: Outcome, base: Outcome) -> list[Finding]:
    """The findings of ``outcome`` the sound base copy does not get."""
    seen = {_key(f) for f in base.findings}
    return [f for f in outcome.findings if _key(f) not in seen]


def classify(defect: Defect, outcome: Outcome, base: Outcome) -> str:
    """``named``: a new finding names the planted element; ``engine``: an engine result
    the base does not have (fkref's disagreements, failed loads: blamed on the engine);
    ``refused``: the tool fails the file, and does not fail the base, or says something
    new; ``missed``: nothing new."""
    new = new_findings(outcome, base)
    if any(_names(defect, f.text) for f in new):
        return NAMED
    if set(outcome.engines) - set(base.engines):
        return ENGINE
    if outcome.refused and (not base.refused or new):
        return REFUSED
    return MISSED


def naming_finding(defect: Defect, outcome: Outcome, base: Outcome) -> Finding | None:
    return next((f for f in new_findings(outcome, base) if _names(defect, f.text)), None)


# --------------------------------------------------------------------------- running

def _venv(tool: Tool, ctx: Context) -> Path:
    return ctx.usd_peers if tool.usd else ctx.peers


_VERSIONS = r'''
import importlib.metadata as m, json, sys
out = {}
for name in sys.argv[1:]:
    try:
        out[name] = m.version(name)
    except m.PackageNotFoundError:
        pass
print(json.dumps(out))
'''


def versions(tools: Sequence[Tool], ctx: Context) -> dict[str, str | None]:
    """Each tool's version, None where it is not installed."""
    from fkref import __version__

    found: dict[str, str | None] = {}
    for venv in sorted({_venv(t, ctx) for t in tools if t.needs.startswith("bin/")}):
        dists = [t.dist for t in tools if t.needs.startswith("bin/") and _venv(t, ctx) == venv]
        python = venv / "bin" / "python"
        said = {}
        if python.exists():
            done = subprocess.run([str(python), "-c", _VERSIONS, *dists], capture_output=True, text=True, check=False)
            said = json.loads(done.stdout or "{}")
        for tool in tools:
            if tool.needs.startswith("bin/") and _venv(tool, ctx) == venv:
                found[tool.name] = said.get(tool.dist) if (venv / tool.needs).exists() else None
    for tool in tools:
        if tool.name == "fkref":
            found[tool.name] = __version__
        elif not tool.needs.startswith("bin/"):
            found[tool.name] = None
            if shutil.which(tool.needs):
                done = subprocess.run(["dpkg-query", "-W", "-f", "${Version}", "libsdformat-dev"],
                                      capture_output=True, text=True, check=False)
                found[tool.name] = done.stdout.strip() or "installed"
    return found


# Peers the issue names that this machine cannot run, with the reason; each found
# missing at run time is listed with its install line instead.
INSTALL = {
    "fkref": "pip install -e . (this repository)",
    "simcheck": "pip install simcheck==0.2.0",
    "isaaclab-robot-doctor": "pip install isaaclab-robot-doctor==0.1.0",
    "urdf-validator": "pip install urdf-validator==1.6.0",
    "mjcf-doctor": "pip install mjcf-doctor==0.2.1",
    "urdf-usd-bridge": "pip install 'urdf-usd-bridge[convert]==0.1.1' in a venv of its own (usd-exchange "
                       "brings its own pxr, which usd-core's conflicts with)",
    "check_urdf": "pip install cmeel-urdfdom==6.0.0",
    "gz sdf -k": "apt-get install ignition-tools libsdformat-dev (sdformat 12's `ign sdf`; `gz sdf` is its "
                 "newer name)",
    "mujoco compile": "pip install mujoco==4.2.0",
    "urdf_parser_py": "pip install urdf-parser-py==0.0.4",
    "yourdfpy validate": "pip install yourdfpy==0.0.60",
    "pybullet loadURDF": "pip install pybullet==3.2.7",
}


def _commit() -> str:
    """The commit fkref runs from, and whether its files differ from it."""
    root = Path(__file__).resolve().parent.parent
    done = subprocess.run(["git", "-C", str(root), "rev-parse", "--short=12", "HEAD"], capture_output=True,
                          text=True, check=False)
    if done.returncode != 0:
        return "an unknown commit"
    dirty = subprocess.run(["git", "-C", str(root), "status", "--porcelain", "--", "fkref"], capture_output=True,
                           text=True, check=False).stdout.strip()
    return f"commit {done.stdout.strip()}" + (" with changes to fkref/ not committed" if dirty else "")


def _fkref_engines(ctx: Context) -> str:
    """The engines fkref ran, with their versions, as its first report lists them."""
    for report in sorted((ctx.work / "fkref").glob("*.json")):
        engines = json.loads(report.read_text()).get("engines") or {}
        ran = [f"{name} {e['version']}" for name, e in sorted(engines.items()) if isinstance(e, dict) and
               e.get("version")]
        if ran:
            return ("`--engines " + ctx.engines + "`: " if ctx.engines else "every installed engine: ") + ", ".join(ran)
    return f"`--engines {ctx.engines}`" if ctx.engines else "every installed engine"


@dataclasses.dataclass
class Results:
    tools: list[Tool]
    versions: dict[str, str | None]
    base: Case
    cases: list[Case]
    outcomes: dict[tuple[str, str], Outcome]  # (tool, case) -> what it did; case "base" included
    options: dict[str, str]

    def verdict(self, tool: str, case: Case) -> str:
        assert case.defect is not None
        return classify(case.defect, self.outcomes[tool, case.name], self.outcomes[tool, self.base.name])


def run(tools: Sequence[Tool], ctx: Context, case_names: Sequence[str] | None = None,
        progress: Callable[[str], None] = lambda line: print(line, file=sys.stderr, flush=True)) -> Results:
    base, cases = build_cases(ctx.work / "set")
    if case_names:
        unknown = sorted(set(case_names) - {c.name for c in cases})
        if unknown:
            raise SystemExit(f"unknown case(s) {', '.join(unknown)}: choose from {', '.join(c.name for c in cases)}")
        cases = [c for c in cases if c.name in case_names]
    found = versions(tools, ctx)
    runnable = [t for t in tools if found.get(t.name)]
    outcomes: dict[tuple[str, str], Outcome] = {}
    todo = [base, *cases] if any(c.defect for c in cases) else cases
    for i, case in enumerate(todo, 1):
        for tool in runnable:
            try:
                outcome = tool.run(case, ctx)
            except Stopped as stopped:
                outcome = Outcome(None, True, (), (), str(stopped))
            outcomes[tool.name, case.name] = outcome
            progress(f"[{i}/{len(todo)}] {case.name} {tool.name}: exit {outcome.exit}, {len(outcome.findings)} "
                     f"finding(s){', engines ' + str(len(outcome.engines)) if outcome.engines else ''}")
    options = {"poses": str(ctx.poses), "engines": _fkref_engines(ctx), "commit": _commit()}
    return Results(list(tools), found, base, cases, outcomes, options)


# --------------------------------------------------------------------------- the tables

_CELL = {NAMED: "**named**", ENGINE: "engine", REFUSED: "refused", MISSED: "–"}


def _escape(text: str) -> str:
    return text.replace("|", "\\|").replace("<", "&lt;").replace(">", "&gt;").replace("\n", " ")


def _plain(text: str, replace: dict[str, str]) -> str:
    """``text`` without this machine's folders (the scratch folder, the venvs)."""
    for old, new in sorted(replace.items(), key=lambda item: -len(item[0])):
        text = text.replace(old, new)
    return text


@dataclasses.dataclass(frozen=True)
class Tally:
    """One tool's row: its outcomes on the defects by class (all, and the 15), and the
    sound models it passes (of how many)."""

    all: dict[str, int]
    the_15: dict[str, int]
    passed: int
    sound: int


def tally(results: Results, tool: Tool) -> Tally:
    """How ``tool``'s outcomes on the defects classify, and the sound models it passes."""
    base = results.outcomes.get((tool.name, results.base.name))
    counts = {k: 0 for k in (NAMED, ENGINE, REFUSED, MISSED)}
    counts_15 = dict(counts)
    for case in results.cases:
        if case.defect is None or base is None:
            continue
        verdict = classify(case.defect, results.outcomes[tool.name, case.name], base)
        counts[verdict] += 1
        if case.defect.id in THE_15:
            counts_15[verdict] += 1
    sound = [c for c in results.cases if c.defect is None]
    passed = sum(1 for c in sound if results.outcomes[tool.name, c.name].exit == 0)
    return Tally(counts, counts_15, passed, len(sound))


def markdown(results: Results, command: str, replace: dict[str, str]) -> str:
    ran = [t for t in results.tools if results.versions.get(t.name)]
    defects = [c for c in results.cases if c.defect is not None]
    sound = [c for c in results.cases if c.defect is None]
    n15 = sum(1 for c in defects if c.defect and c.defect.id in THE_15)
    out = [
        "# fkref for a model author: planted defects and sound models",
        "",
        "Written by the benchmark itself ([benchmarks/model_author.py](../benchmarks/model_author.py)), run as",
        "",
        "```bash",
        command,
        "```",
        "",
        f"fkref ({results.options['commit']}) ran with `--poses {results.options['poses']}` and "
        f"{results.options['engines']}, "
        "seed 0; the peers ran from virtual environments of their own (the setup is in the "
        "script's docstring). "
        f"{len(defects)} planted defects (the {n15} of the issue's count, then the other "
        f"{len(defects) - n15}) in copies of example-robot-data's Panda, and {len(sound)} sound "
        "real models as published.",
        "",
        "A defect is **named** when the tool says, in a finding the sound base copy does not get, "
        "that the model is wrong and names the planted element (a warning, an error, or a refusal "
        "that names it); **engine** (fkref only) when it shows only as an engine disagreeing or "
        "failing, blamed on that engine; **refused** when the tool fails the file without naming "
        "the element; **–** when it passes the file or says nothing new about it. A sound model "
        "passes when the tool's exit status is 0.",
        "",
        "## What each tool found",
        "",
        f"| tool | version | the {n15}: named as the model's | engine only | refused, unnamed | missed | "
        f"all {len(defects)}: named | sound models passed |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for tool in ran:
        row = tally(results, tool)
        c15 = row.the_15
        out.append(f"| {tool.name} | {results.versions[tool.name]} | {c15[NAMED]} | {c15[ENGINE]} | "
                   f"{c15[REFUSED]} | {c15[MISSED]} | {row.all[NAMED]} | {row.passed} of {row.sound} |")
    fk = next((t for t in ran if t.name == "fkref"), None)
    if fk is not None and len(ran) > 1:
        out += ["", "## fkref beside each peer", "",
                "The defects each names and the other does not (named as the model's, by the rule above), "
                "and the sound models each fails that the other passes.", "",
                "| peer | names, fkref does not | fkref names, the peer does not | fails, fkref passes | "
                "fkref fails, the peer passes |", "|---|---|---|---|---|"]
        for tool in ran:
            if tool is fk:
                continue
            def named(who: Tool, case: Case) -> bool:
                return results.verdict(who.name, case) == NAMED

            def passes(who: Tool, case: Case) -> bool:
                return results.outcomes[who.name, case.name].exit == 0

            only_peer = [c.name for c in defects if named(tool, c) and not named(fk, c)]
            only_fk = [c.name for c in defects if named(fk, c) and not named(tool, c)]
            peer_fails = [c.name for c in sound if passes(fk, c) and not passes(tool, c)]
            fk_fails = [c.name for c in sound if passes(tool, c) and not passes(fk, c)]

            def names(items: list[str]) -> str:
                return ", ".join(f"`{n}`" for n in items) or "–"
            out.append(f"| {tool.name} | {names(only_peer)} | {names(only_fk)} | {names(peer_fails)} | "
                       f"{names(fk_fails)} |")
    out += ["", "## Per defect", "",
            "Each cell: the outcome and the tool's exit status.", "",
            "| defect | element | " + " | ".join(t.name for t in ran) + " |",
            "|---|---|" + "---|" * len(ran)]
    for case in defects:
        assert case.defect is not None
        cells = []
        for tool in ran:
            outcome = results.outcomes[tool.name, case.name]
            verdict = results.verdict(tool.name, case)
            cells.append(f"{_CELL[verdict]} ({'stopped' if outcome.exit is None else outcome.exit})")
        mark = "" if case.defect.id in THE_15 else " (variant)"
        out.append(f"| `{case.defect.id}`{mark} | {_escape(case.defect.element)} | " + " | ".join(cells) + " |")
    out += ["", "## Sound models", "",
            "Each cell: the exit status (0 passes).", "",
            "| model | file | " + " | ".join(t.name for t in ran) + " |",
            "|---|---|" + "---|" * len(ran)]
    for case in sound:
        cells = []
        for tool in ran:
            outcome = results.outcomes[tool.name, case.name]
            cells.append("pass" if outcome.exit == 0 else f"**fail** ({outcome.exit})")
        shown = case.path.relative_to(case.package[1].parent) if case.package else \
            str(case.path).rpartition("site-packages/")[2]
        out.append(f"| {case.name} | `{_escape(str(shown))}` | " + " | ".join(cells) + " |")
    out += ["", "### Why a sound model fails", "",
            "Each tool's first warning or error on each sound model it fails.", ""]
    for tool in ran:
        failed = [(c, results.outcomes[tool.name, c.name]) for c in sound if results.outcomes[tool.name, c.name].exit != 0]
        if failed:
            out.append(f"- **{tool.name}**: " + "; ".join(
                f"{c.name}: {_escape(_plain(o.note, replace)[:140]) or 'exit ' + str(o.exit)}" for c, o in failed))
    out += ["", "## The defects and the right answers", "",
            "| defect | in the 15 | what was planted | the right answer |", "|---|---|---|---|"]
    for case in defects:
        assert case.defect is not None
        d = case.defect
        out.append(f"| `{d.id}` | {'yes' if d.id in THE_15 else 'no'} | {_escape(d.what)} | {_escape(d.answer)} |")
    out += ["", "## What each tool said", "",
            "For each defect, each tool's first new finding that names the element (or, failing that, "
            "its first new finding, or fkref's engine results the base does not have), cut at 160 characters.",
            ""]
    for case in defects:
        assert case.defect is not None
        out.append(f"- `{case.defect.id}`")
        here = {**replace, str(case.path): case.path.name}
        for tool in ran:
            outcome = results.outcomes[tool.name, case.name]
            base = results.outcomes[tool.name, results.base.name]
            finding = naming_finding(case.defect, outcome, base)
            new = new_findings(outcome, base)
            engines = sorted(set(outcome.engines) - set(base.engines))
            if finding is not None:
                said = f"[{finding.code}] {finding.text}"
            elif new:
                said = f"[{new[0].code}] {new[0].text}"
            elif engines:
                said = "engines: " + ", ".join(engines)
            elif outcome.exit is None:
                said = outcome.note
            else:
                said = "nothing new" + (" (refuses the base too)" if base.refused and outcome.refused else "")
            out.append(f"  - {tool.name}: {_escape(_plain(said, here)[:160])}")
    out += ["", "## The tools", "", "| tool | how it was run |", "|---|---|"]
    out += [f"| {t.name} | {t.how} |" for t in ran]
    missing = [t for t in results.tools if not results.versions.get(t.name)]
    if missing:
        out += ["", "Not run (not installed here):", ""]
        out += [f"- {t.name}: {INSTALL.get(t.name, 'not installed')}" for t in missing]
    return "\n".join(out) + "\n"


# --------------------------------------------------------------------------- the command

def _slug(tool: Tool) -> str:
    """The name ``--tools`` takes: the tool's first word (``gz``, ``mujoco``, ``pybullet``)."""
    return tool.name.split()[0]


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks.model_author", description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--tools", help="comma-separated tools (default: all): " + ", ".join(_slug(t) for t in TOOLS))
    parser.add_argument("--cases", help="comma-separated defect ids or sound model names (default: all)")
    parser.add_argument("--out", type=Path, metavar="FILE", help="write the Markdown here (it is printed too)")
    parser.add_argument("--json", type=Path, metavar="FILE", help="write every outcome here, as JSON")
    parser.add_argument("--poses", type=int, default=32, help="fkref's random poses per case (default 32)")
    parser.add_argument("--engines", help="fkref's --engines (default: every installed engine)")
    parser.add_argument("--peers-venv", type=Path, default=PEERS_VENV,
                        help=f"the peers' virtual environment (default {PEERS_VENV}; FKREF_PEERS_VENV)")
    parser.add_argument("--usd-venv", type=Path, default=None,
                        help="urdf-usd-bridge's virtual environment (default: PEERS_VENV-usd)")
    parser.add_argument("--timeout", type=float, default=300,
                        help="seconds one tool may take on one file (default 300: urdf_validate never ends on a loop)")
    parser.add_argument("--keep", type=Path, metavar="DIR", help="build the set and run in DIR (kept; it must not "
                                                                 "exist) instead of a temporary folder")
    args = parser.parse_args(argv)
    by_slug = {_slug(t): t for t in TOOLS}
    if args.tools:
        wanted = [w.strip() for w in args.tools.split(",") if w.strip()]
        unknown = [w for w in wanted if w not in by_slug]
        if unknown:
            parser.error(f"unknown tool(s) {', '.join(unknown)}: choose from {', '.join(by_slug)}")
        tools = [t for t in TOOLS if _slug(t) in wanted]
    else:
        tools = list(TOOLS)
    cases = [w.strip() for w in args.cases.split(",") if w.strip()] if args.cases else None
    usd = args.usd_venv or args.peers_venv.with_name(args.peers_venv.name + "-usd")
    with tempfile.TemporaryDirectory(prefix="fkref-model-author-") as scratch:
        work = Path(scratch)
        if args.keep is not None:
            args.keep.mkdir(parents=True)
            work = args.keep.resolve()
        ctx = Context(work, args.peers_venv, usd, args.poses, args.engines, args.timeout)
        results = run(tools, ctx, cases)
        import site

        replace = {str(work): "<set>", str(args.peers_venv): "<peers-venv>", str(usd): "<usd-venv>",
                   str(Path.cwd()) + "/": ""}
        for folder in site.getsitepackages():
            replace[folder] = "<site-packages>"
        command = "nice -n 5 python -m benchmarks.model_author " + " ".join(
            _shell(a) for a in (argv if argv is not None else sys.argv[1:]))
        text = markdown(results, command.strip(), replace)
        if args.json is not None:
            args.json.write_text(json.dumps({f"{tool} {case}": dataclasses.asdict(o)
                                             for (tool, case), o in sorted(results.outcomes.items())},
                                            indent=1, sort_keys=True) + "\n")
    print(text)
    if args.out is not None:
        args.out.write_text(text)
    return 0


def _shell(word: str) -> str:
    import shlex

    return shlex.quote(word)


if __name__ == "__main__":
    raise SystemExit(main())
