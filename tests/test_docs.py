"""The README's generated tables match the code that holds their facts."""

from __future__ import annotations

from fkref import docs


def test_readme_tables_are_current():
    assert docs.main(["--check"]) == 0, "run python -m fkref.docs"


def test_a_stale_table_is_caught(tmp_path):
    readme = tmp_path / "README.md"
    readme.write_text("x\n<!-- generated: lint -->\n| stale |\n<!-- end generated -->\n")
    assert docs.main(["--check", "--readme", str(readme)]) == 1
    assert docs.main(["--readme", str(readme)]) == 0
    assert docs.main(["--check", "--readme", str(readme)]) == 0
    assert "`lower_above_upper`" in readme.read_text()
