"""A model as a git revision holds it, and the files changed since a revision, through
the ``git`` command-line tool: ``fkref diff REV:PATH ...`` and ``fkref check DIR
--changed-since REV``.

- `revision_path` reads an argument as git spells a file of a revision, ``REV:PATH``:
  the first colon outside ``{...}`` ends REV (``HEAD@{1}:arm.urdf``,
  ``main^{/fix: arm}:arm.urdf``); PATH is relative to the repository's top, or to the
  working folder when it starts with ``./`` or ``../``, as git reads it. The rule for
  odd names: an argument that names an existing file (anything but a folder) is that
  file, whatever colons it holds (``a:b.urdf``); so is ``-`` and one with no colon, or
  nothing before it (``:PATH``, git's index, is not read).
- `revision_tree` writes the revision's whole tree into a temporary folder, removed
  afterwards, so that includes and ``$(find pkg)`` resolve inside that revision. Each
  file gets its bytes, except meshes and images (kinematics never reads them) and files
  beyond the reading bound (`fkref.readers.bounds`): those become sparse files of their
  size, which exist as the model's references expect and take no disk. A ``.git``
  marker at the top makes ``$(find pkg)`` search that revision's repository
  (`fkref.readers.xacro.expand.find_package`). `RevisionTree.shown` turns its paths
  back into the user's spelling (``HEAD~1:robots/arm.urdf.xacro``); the bytes are the
  revision's own, so line numbers are the user's.
- `changed_files`: what differs between a revision and the working tree: committed,
  staged and unstaged changes (``git diff REV``) and untracked files that are not
  ignored.

Every failure is one `RevisionError` line naming the argument and the problem. Each
git command is bounded in time (`GIT_SECONDS`); a tree's content in bytes by
`TREE_BOUND_FACTOR` times the file bound.
"""

from __future__ import annotations

import contextlib
import os
import subprocess
import tempfile
import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import IO

from fkref.errors import FkrefError, format_choices
from fkref.readers.bounds import FILE_MB_ENV, max_file_bytes, raise_hint
from fkref.readers.xml import printable_name

__all__ = ["GIT_SECONDS", "TREE_BOUND_FACTOR", "RevisionError", "RevisionPath", "RevisionTree", "ChangedFiles",
           "revision_path", "revision_tree", "changed_files", "repository_top"]

GIT_SECONDS = 120.0  # a git command, or writing a tree; ls-tree and diff of a large repository take seconds
TREE_BOUND_FACTOR = 4  # a tree's files (meshes and images aside) may hold this many times the file bound
# Written as sparse files of their size: what a model names but kinematics never reads.
NO_CONTENT_SUFFIXES = frozenset({
    ".stl", ".dae", ".obj", ".ply", ".glb", ".gltf", ".fbx", ".3ds", ".blend", ".msh", ".step", ".stp", ".iges",
    ".igs", ".usd", ".usda", ".usdc", ".usdz", ".png", ".jpg", ".jpeg", ".tga", ".bmp", ".tif", ".tiff", ".gif",
    ".webp", ".hdr", ".exr", ".ktx", ".ktx2"})
_CHUNK = 1 << 20
_SYMLINK, _SUBMODULE = "120000", "160000"


class RevisionError(FkrefError):
    """A ``REV:PATH`` or ``--changed-since REV`` that git cannot give: not in a
    repository, no such revision, no such file in it, git missing or too slow."""


@dataclass(frozen=True)
class RevisionPath:
    """``REV:PATH`` as the user wrote it (``text``), and its two parts."""

    text: str
    rev: str
    path: str


@dataclass(frozen=True)
class RevisionTree:
    """A revision's tree written under ``root`` (a temporary folder, the repository's
    top); ``path``: the model's path in it, relative to the top (POSIX)."""

    spec: RevisionPath
    root: Path
    path: str
    commit: str  # the tree's object name

    @property
    def file(self) -> Path:
        return self.root / self.path

    def shown(self, text: str) -> str:
        """``text`` with this tree's paths spelt as the user would (``REV:PATH``)."""
        return text.replace(f"{self.root}{os.sep}", f"{self.spec.rev}:").replace(str(self.root), f"{self.spec.rev}:")


@dataclass(frozen=True)
class ChangedFiles:
    """The files that differ between revision ``rev`` (commit ``commit``) and the
    working tree of the repository at ``top``: absolute paths, each as written and as
    its real path (a symbolic link is both)."""

    rev: str
    commit: str
    top: Path
    paths: frozenset[str]

    def touches(self, path: str | os.PathLike[str]) -> bool:
        """Whether ``path`` changed, or a changed file lies under it (a folder), or it lies
        under a changed entry (a submodule)."""
        keys = {os.path.normpath(os.path.abspath(path)), os.path.realpath(path)}
        if keys & self.paths:
            return True
        return any(p.startswith(k + os.sep) or k.startswith(p + os.sep) for p in self.paths for k in keys)


def revision_path(text: str) -> RevisionPath | None:
    """``text`` as ``REV:PATH``, or None when it is a file of the working tree (the
    module docstring's rule)."""
    if text == "-" or "\0" in text or (os.path.exists(text) and not os.path.isdir(text)):
        return None
    depth = 0
    for i, char in enumerate(text):
        if char == "{":
            depth += 1
        elif char == "}" and depth:
            depth -= 1
        elif char == ":" and not depth:
            return RevisionPath(text, text[:i], text[i + 1:]) if i else None
    return None


def _git(args: Sequence[str], cwd: str | os.PathLike[str], what: str) -> subprocess.CompletedProcess[bytes]:
    """``git args`` in ``cwd``, its output as bytes; never takes the index's lock (other
    processes may be committing)."""
    env = {**os.environ, "GIT_OPTIONAL_LOCKS": "0", "GIT_TERMINAL_PROMPT": "0"}
    try:
        return subprocess.run(["git", *args], cwd=cwd, env=env, capture_output=True, timeout=GIT_SECONDS,
                              check=False)
    except FileNotFoundError:
        raise RevisionError(f"{what}: git is not installed (fkref reads revisions with the git command)") from None
    except subprocess.TimeoutExpired:
        raise RevisionError(f"{what}: git {args[0]} took more than {GIT_SECONDS:g} s") from None
    except OSError as exc:
        raise RevisionError(f"{what}: cannot run git: {exc.strerror or exc}") from None


def _first_line(data: bytes) -> str:
    lines = data.decode("utf-8", errors="replace").strip().splitlines()
    return lines[0].removeprefix("fatal: ").strip() if lines else ""


def repository_top(where: str | os.PathLike[str], what: str) -> Path:
    """The top folder of the git repository that holds ``where`` (a folder or a file);
    ``what`` names the argument in the error."""
    folder = where if os.path.isdir(where) else (os.path.dirname(os.path.abspath(where)) or ".")
    if not os.path.isdir(folder):
        raise RevisionError(f"{what}: {printable_name(folder)}: no such folder")
    result = _git(["rev-parse", "--show-toplevel"], folder, what)
    if result.returncode:
        why = _first_line(result.stderr)
        raise RevisionError(f"{what}: {printable_name(os.path.abspath(folder))} is not in a git repository"
                            + (f" (git: {why})" if why and "not a git repository" not in why else ""))
    return Path(os.fsdecode(result.stdout.rstrip(b"\n")))


def _resolve(top: Path, rev: str, kind: str, what: str) -> str:
    """The object name of revision ``rev`` peeled to ``kind`` ("tree", "commit")."""
    if rev.startswith("-"):  # never an option of git's
        raise RevisionError(f"{what}: {rev!r} is not a revision (it starts with '-')")
    result = _git(["rev-parse", "--verify", "--quiet", f"{rev}^{{{kind}}}"], top, what)
    if result.returncode:
        raise RevisionError(f"{what}: {rev!r} is not a revision of the repository {printable_name(str(top))}")
    return result.stdout.decode("ascii", errors="replace").strip()


def _entries(top: Path, tree: str, what: str) -> dict[str, tuple[str, str, int]]:
    """Every file of ``tree``: path -> (mode, object name, size [bytes])."""
    result = _git(["ls-tree", "-r", "-z", "-l", "--full-tree", tree], top, what)
    if result.returncode:
        raise RevisionError(f"{what}: git ls-tree: {_first_line(result.stderr)}")
    out: dict[str, tuple[str, str, int]] = {}
    for record in result.stdout.split(b"\0"):
        if not record:
            continue
        meta, _, raw_path = record.partition(b"\t")
        mode, kind, oid, size = meta.decode("ascii").split()
        if kind != "blob":
            continue  # a submodule's commit: not in this repository's tree (git archive leaves it out too)
        out[os.fsdecode(raw_path)] = (mode, oid, int(size))
    return out


def _in_tree(top: Path, spec: RevisionPath, what: str) -> str:
    """PATH relative to the repository's top (POSIX), as git reads it."""
    path = spec.path.replace("\\", "/") if os.sep == "\\" else spec.path
    if path.startswith(("./", "../")) or path in (".", ".."):
        prefix = _git(["rev-parse", "--show-prefix"], os.getcwd(), what).stdout.decode("utf-8", errors="replace")
        path = prefix.strip() + path
    normal = os.path.normpath(path).replace(os.sep, "/") if path else ""
    if not normal or normal == "." or normal.startswith("../") or normal == ".." or os.path.isabs(normal):
        raise RevisionError(f"{what}: {spec.path!r} names no file inside the repository {printable_name(str(top))}")
    return normal


def _write_blobs(top: Path, root: Path, entries: dict[str, tuple[str, str, int]], what: str) -> None:
    """Every entry under ``root``: its bytes (through ``git cat-file --batch``, one object
    at a time, in chunks), a symbolic link, or a sparse file of its size."""
    per_file, budget = max_file_bytes(), TREE_BOUND_FACTOR * max_file_bytes()
    deadline = time.monotonic() + GIT_SECONDS
    env = {**os.environ, "GIT_OPTIONAL_LOCKS": "0"}
    with subprocess.Popen(["git", "cat-file", "--batch"], cwd=top, env=env, stdin=subprocess.PIPE,
                          stdout=subprocess.PIPE, stderr=subprocess.DEVNULL) as git:
        assert git.stdin is not None and git.stdout is not None
        try:
            for path, (mode, oid, size) in entries.items():
                if time.monotonic() > deadline:
                    raise RevisionError(f"{what}: writing the revision's files took more than {GIT_SECONDS:g} s")
                target = root / path
                if any(part in ("..", "") for part in path.split("/")) or not target.resolve().is_relative_to(root):
                    continue  # a path git itself would refuse to check out
                target.parent.mkdir(parents=True, exist_ok=True)
                sparse = mode != _SYMLINK and (size > per_file or Path(path).suffix.lower() in NO_CONTENT_SUFFIXES)
                if sparse:
                    with open(target, "wb") as f:
                        f.truncate(size)
                    continue
                budget -= size
                if budget < 0:
                    raise RevisionError(f"{what}: the revision's files (meshes and images aside) hold more than "
                                        f"{TREE_BOUND_FACTOR} times the file bound {raise_hint(FILE_MB_ENV)}")
                git.stdin.write(oid.encode("ascii") + b"\n")
                git.stdin.flush()
                header = git.stdout.readline().split()
                if len(header) != 3 or header[1] != b"blob":
                    raise RevisionError(f"{what}: git cat-file cannot read {path}")
                if mode == _SYMLINK:
                    link = _read_exactly(git.stdout, int(header[2]), None)
                    with contextlib.suppress(OSError):
                        os.symlink(os.fsdecode(link), target)
                else:
                    with open(target, "wb") as f:
                        _read_exactly(git.stdout, int(header[2]), f)
                    if mode == "100755":
                        os.chmod(target, 0o755)
                git.stdout.read(1)  # the newline after each object
        finally:
            git.stdin.close()
            git.kill()


def _read_exactly(stream: IO[bytes], size: int, sink: IO[bytes] | None) -> bytes:
    """``size`` bytes of ``stream``, copied to ``sink`` in chunks (then b"") or returned."""
    kept = []
    while size > 0:
        chunk = stream.read(min(size, _CHUNK))
        if not chunk:
            raise RevisionError("git cat-file stopped before the end of an object")
        size -= len(chunk)
        if sink is None:
            kept.append(chunk)
        else:
            sink.write(chunk)
    return b"".join(kept)


@contextlib.contextmanager
def revision_tree(spec: RevisionPath, where: str | os.PathLike[str] | None = None) -> Iterator[RevisionTree]:
    """The revision's tree of the repository that holds ``where`` (default: the working
    folder), written into a temporary folder for the duration of the ``with`` block."""
    what = spec.text
    top = repository_top(os.getcwd() if where is None else where, what)
    tree = _resolve(top, spec.rev, "tree", what)
    path = _in_tree(top, spec, what)
    entries = _entries(top, tree, what)
    if path not in entries:
        if any(p.startswith(path + "/") for p in entries):
            raise RevisionError(f"{what}: {path} is a folder in revision {spec.rev}, not a model file")
        suffix = Path(path).suffix
        alike = [p for p in entries if suffix and p.endswith(suffix)] or list(entries)
        raise RevisionError(f"{what}: revision {spec.rev} has no file {path} ({format_choices(path, alike)})")
    with tempfile.TemporaryDirectory(prefix="fkref-revision-") as folder:
        root = Path(os.path.realpath(folder))
        (root / ".git").mkdir()  # the top of the revision's repository, for $(find pkg)
        _write_blobs(top, root, entries, what)
        yield RevisionTree(spec, root, path, tree)


def changed_files(where: str | os.PathLike[str], rev: str, what: str = "--changed-since") -> ChangedFiles:
    """The files of the repository holding ``where`` that differ between ``rev`` and the
    working tree: changes committed since, staged or not, and untracked files that are
    not ignored; ``what`` names the option in errors."""
    what = f"{what} {rev}"
    top = repository_top(where, what)
    commit = _resolve(top, rev, "commit", what)
    tracked = _git(["diff", "--name-only", "--no-renames", "--no-ext-diff", "-z", commit, "--"], top, what)
    if tracked.returncode:
        raise RevisionError(f"{what}: git diff: {_first_line(tracked.stderr)}")
    untracked = _git(["ls-files", "--others", "--exclude-standard", "-z"], top, what)
    if untracked.returncode:
        raise RevisionError(f"{what}: git ls-files: {_first_line(untracked.stderr)}")
    paths: set[str] = set()
    for raw in (tracked.stdout + b"\0" + untracked.stdout).split(b"\0"):
        if raw:
            full = os.path.normpath(os.path.join(top, os.fsdecode(raw)))
            paths |= {full, os.path.realpath(full)}
    return ChangedFiles(rev, commit, top, frozenset(paths))
