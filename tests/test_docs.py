"""The generated tables of README.md and docs/*.md match the code that holds their facts."""

from __future__ import annotations

from pathlib import Path

import pytest

from fkref import docs

TABLES = "".join(f"<!-- generated: {name} -->\n| stale |\n<!-- end generated -->\n" for name in docs.TABLES)


def _repo(tmp_path: Path, readme: str, **pages: str) -> Path:
    """A repository of a README.md and docs/NAME.md pages."""
    (tmp_path / "README.md").write_text(readme)
    (tmp_path / "docs").mkdir()
    for name, text in pages.items():
        (tmp_path / "docs" / f"{name}.md").write_text(text)
    return tmp_path


def test_the_tables_are_current():
    assert docs.main(["--check"]) == 0, "run python -m fkref.docs"


def test_the_documents_are_the_readme_and_every_docs_page():
    names = [p.relative_to(docs.ROOT).as_posix() for p in docs.documents()]
    assert names[0] == "README.md"
    assert {"docs/engines.md", "docs/cli.md"} <= set(names[1:])
    assert all(n.startswith("docs/") and n.endswith(".md") for n in names[1:])


def test_every_table_is_in_some_file():
    held = {name for path in docs.documents() for name in docs.blocks(path.read_text(encoding="utf-8"))}
    assert held == set(docs.TABLES)


def test_stale_tables_are_caught_and_written_in_every_file(tmp_path, capsys):
    lint = "x\n<!-- generated: lint -->\n| stale |\n<!-- end generated -->\n"
    others = "".join(f"<!-- generated: {n} -->\n| stale |\n<!-- end generated -->\n" for n in docs.TABLES if n != "lint")
    root = _repo(tmp_path, "# readme\n", cli=lint, engines=others)
    assert docs.main(["--check", "--root", str(root)]) == 1
    err = capsys.readouterr().err
    assert "cli.md: generated tables are stale" in err and "engines.md: generated tables are stale" in err
    assert "README.md" not in err  # no block: nothing to write
    assert docs.main(["--root", str(root)]) == 0
    assert docs.main(["--check", "--root", str(root)]) == 0
    assert "`lower_above_upper`" in (root / "docs" / "cli.md").read_text()
    assert "| stale |" not in (root / "docs" / "engines.md").read_text()
    assert (root / "README.md").read_text() == "# readme\n"


def test_a_table_in_the_readme_is_written_too(tmp_path):
    root = _repo(tmp_path, TABLES)
    assert docs.main(["--root", str(root)]) == 0
    assert "`lower_above_upper`" in (root / "README.md").read_text()


def test_an_unknown_block_names_its_file(tmp_path):
    root = _repo(tmp_path, TABLES, api="<!-- generated: nonsense -->\nx\n<!-- end generated -->\n")
    with pytest.raises(SystemExit, match=r"docs/api\.md: unknown generated block 'nonsense' \(known: engines"):
        docs.main(["--check", "--root", str(root)])


def test_a_table_in_no_file_is_an_error(tmp_path):
    without_lint = TABLES.replace("<!-- generated: lint -->", "<!-- lint was here -->")
    root = _repo(tmp_path, "# readme\n", engines=without_lint)
    with pytest.raises(SystemExit, match=r"generated table 'lint' in no file \(README\.md, docs/engines\.md\)"):
        docs.main(["--check", "--root", str(root)])
    with pytest.raises(SystemExit, match="generated table 'lint' in no file"):
        docs.main(["--root", str(root)])  # and nothing is written
    assert "| stale |" in (root / "docs" / "engines.md").read_text()
