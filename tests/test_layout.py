"""The package's layout holds: imports go only downward through the layers, no import
cycle (counting imports inside functions; imports under ``TYPE_CHECKING`` are free), and
no module uses another's private names. Read from the source with `ast`: nothing is
imported, so a violation is named with its file and line.
"""

from __future__ import annotations

import ast
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "fkref"

# Lowest first: a module may import its own layer and those below it. The dispatch of
# the readers sits above the format readers (`READER_DISPATCH`), which never import it.
LAYERS: tuple[tuple[str, ...], ...] = (
    ("fkref.errors", "fkref.spatial", "fkref.version"),
    ("fkref.model",),
    ("fkref.kinematics",),
    ("fkref.robot",),
    ("fkref.readers",),
    ("fkref.corpus", "fkref.testing.strategies"),
    ("fkref.engines",),
    ("fkref.harness",),
    ("fkref.reports",),
    ("fkref.diff", "fkref.check", "fkref.project", "fkref.snapshot"),
    ("fkref.cli",),
    ("fkref", "fkref.__main__", "fkref.testing", "fkref.docs"),
)
READER_DISPATCH = ("fkref.readers.formats", "fkref.readers.source", "fkref.readers.folder", "fkref.readers.includes",
                   "fkref.readers.trajectory")
# Regenerates committed corpus files through MuJoCo's own converter: a tool, run by hand.
LAYER_EXCEPTIONS = {("fkref.corpus.mjcf_conversion", "fkref.engines.mujoco.urdf")}


@dataclass(frozen=True)
class Import:
    module: str  # the importing module
    target: str  # the imported module
    names: tuple[str, ...]  # the names taken from it ("from target import names")
    line: int


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


@cache
def modules() -> dict[str, Path]:
    return {_module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def _type_checking_lines(tree: ast.Module) -> set[int]:
    lines: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and isinstance(node.test, (ast.Name, ast.Attribute)):
            name = node.test.id if isinstance(node.test, ast.Name) else node.test.attr
            if name == "TYPE_CHECKING":
                lines.update(range(node.lineno, (node.body[-1].end_lineno or node.lineno) + 1))
    return lines


@cache
def imports() -> tuple[Import, ...]:
    found = []
    known = modules()
    for name, path in known.items():
        tree = ast.parse(path.read_text(), str(path))
        free = _type_checking_lines(tree)
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        for node in ast.walk(tree):
            if not isinstance(node, (ast.Import, ast.ImportFrom)) or node.lineno in free:
                continue
            if isinstance(node, ast.Import):
                found += [Import(name, a.name, (), node.lineno) for a in node.names if a.name in known]
                continue
            assert isinstance(node, ast.ImportFrom)
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target not in known:
                continue
            plain = []
            for alias in node.names:
                sub = f"{target}.{alias.name}"
                if sub in known:
                    found.append(Import(name, sub, (), node.lineno))
                else:
                    plain.append(alias.name)
            if plain:
                found.append(Import(name, target, tuple(plain), node.lineno))
    return tuple(found)


def _where(imp: Import) -> str:
    return f"{modules()[imp.module].relative_to(PACKAGE.parent)}:{imp.line}"


def _layer(module: str) -> int:
    best, depth = -1, -1
    for i, layer in enumerate(LAYERS):
        for prefix in layer:
            if (module == prefix or module.startswith(prefix + ".")) and len(prefix) > depth:
                best, depth = i, len(prefix)
    assert best >= 0, f"{module} is in no layer of tests/test_layout.py"
    return best


@pytest.mark.parametrize("module", sorted(modules()))
def test_every_module_has_a_layer(module):
    _layer(module)


def test_imports_go_only_downward():
    upward = [f"{_where(i)}: {i.module} imports {i.target}" for i in imports()
              if (i.module, i.target) not in LAYER_EXCEPTIONS and _layer(i.target) > _layer(i.module)]
    assert not upward, "imports up through the layers:\n" + "\n".join(upward)


def test_format_readers_never_import_the_dispatch_above_them():
    wrong = [f"{_where(i)}: {i.module} imports {i.target}" for i in imports()
             if i.module.startswith("fkref.readers.") and i.module not in READER_DISPATCH
             and i.target in READER_DISPATCH]
    assert not wrong, "\n".join(wrong)


def test_no_import_cycle():
    graph: dict[str, set[str]] = {m: set() for m in modules()}
    for i in imports():
        if i.target != i.module and not i.module.startswith(i.target + "."):  # a package's own __init__ is free
            graph[i.module].add(i.target)
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    cycles: list[list[str]] = []

    def visit(v: str) -> None:  # Tarjan's strongly connected components
        index[v] = low[v] = len(index)
        stack.append(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                cycles.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    assert not cycles, "import cycles:\n" + "\n".join(" <-> ".join(c) for c in cycles)


def test_no_module_uses_another_modules_private_names():
    private = [f"{_where(i)}: {i.module} takes {name} from {i.target}" for i in imports() for name in i.names
               if name.startswith("_") and not name.startswith("__") and i.target != i.module]
    assert not private, "\n".join(private)


def test_no_module_reaches_into_another_through_an_attribute():
    """``from fkref.kinematics import compiled`` then ``compiled._poses``: the same thing."""
    found = []
    for name, path in modules().items():
        tree = ast.parse(path.read_text(), str(path))
        aliases = {}
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("fkref"):
                for a in node.names:
                    if f"{node.module}.{a.name}" in modules():
                        aliases[a.asname or a.name] = f"{node.module}.{a.name}"
            elif isinstance(node, ast.Import):
                for a in node.names:
                    if a.asname and a.name in modules():
                        aliases[a.asname] = a.name
        for node in ast.walk(tree):
            if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in aliases
                    and node.attr.startswith("_") and not node.attr.startswith("__")
                    and aliases[node.value.id] != name):
                found.append(f"{path.relative_to(PACKAGE.parent)}:{node.lineno}: {aliases[node.value.id]}.{node.attr}")
    assert not found, "\n".join(found)


# What the repository's root holds; anything else is a file committed by mistake (a
# test's scratch file, a downloaded wheel).
ROOT_ENTRIES = {".ci", ".gitignore", ".pre-commit-hooks.yaml", "README.md", "benchmarks", "docs", "fkref",
                "pyproject.toml", "reports", "tests"}


def test_the_repository_root_holds_only_what_it_should():
    import subprocess

    root = PACKAGE.parent
    listed = subprocess.run(["git", "ls-files"], cwd=root, capture_output=True, text=True)
    if listed.returncode != 0:
        pytest.skip(f"not a git checkout: {listed.stderr.strip()[:80]}")
    tracked = {line.split("/", 1)[0] for line in listed.stdout.splitlines()}
    assert tracked <= ROOT_ENTRIES, f"unexpected files in the repository's root: {sorted(tracked - ROOT_ENTRIES)}"
