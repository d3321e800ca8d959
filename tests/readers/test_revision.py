"""A file as a git revision holds it, and the files changed since one
(`fkref.readers.revision`): built on small repositories made here, checked against what
git itself says (``git show``, ``git status``)."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from fkref.readers.revision import RevisionError, changed_files, revision_path, revision_tree
from tests.git_repository import Repository

MODEL = '<robot name="r"><link name="a"/></robot>\n'


@pytest.fixture
def repo(tmp_path: Path) -> Repository:
    repo = Repository(tmp_path / "repo")
    repo.commit("one", {"robots/arm.urdf": MODEL, "robots/meshes/base.stl": b"solid " + bytes(range(256)) * 8,
                        "robots/package.xml": "<package><name>arm</name></package>", "README": "text"})
    return repo


# -- the spelling ----------------------------------------------------------------------
@pytest.mark.parametrize("text, rev, path", [
    ("HEAD~1:robots/arm.urdf", "HEAD~1", "robots/arm.urdf"),
    ("main^{/fix: arm}:arm.urdf", "main^{/fix: arm}", "arm.urdf"),  # a colon inside braces is REV's
    ("HEAD@{1}:./arm.urdf", "HEAD@{1}", "./arm.urdf"),
    ("v1.0:a:b.urdf", "v1.0", "a:b.urdf"),  # the first colon ends REV
])
def test_rev_path_splits_at_the_first_colon_outside_braces(tmp_path, monkeypatch, text, rev, path):
    monkeypatch.chdir(tmp_path)
    spec = revision_path(text)
    assert spec is not None and (spec.rev, spec.path, spec.text) == (rev, path, text)


@pytest.mark.parametrize("text", ["-", "arm.urdf", ":arm.urdf", "C:\\robots\\arm.urdf"])
def test_a_file_of_the_working_tree_wins(tmp_path, monkeypatch, text):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "C:\\robots\\arm.urdf").write_text(MODEL)  # an odd name that exists: the file
    assert revision_path(text) is None


def test_an_existing_folder_of_that_name_does_not_win(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "HEAD:robots").mkdir()
    assert revision_path("HEAD:robots") is not None


# -- a revision's tree -----------------------------------------------------------------
def test_the_tree_holds_the_revisions_bytes_and_is_removed_afterwards(repo, monkeypatch):
    monkeypatch.chdir(repo.top)
    first = repo.git("show", "HEAD:robots/arm.urdf")
    repo.commit("two", {"robots/arm.urdf": MODEL.replace('"a"', '"b"'), "robots/new.urdf": MODEL})
    spec = revision_path("HEAD~1:robots/arm.urdf")
    assert spec is not None
    with revision_tree(spec) as tree:
        root = tree.root
        assert tree.file.read_text() == first != (repo.top / "robots/arm.urdf").read_text()
        assert (root / "README").read_text() == "text" and not (root / "robots/new.urdf").exists()
        assert (root / ".git").is_dir()  # the repository's top, for $(find pkg)
        mesh = root / "robots/meshes/base.stl"  # exists with its size, its bytes never read
        assert mesh.stat().st_size == (repo.top / "robots/meshes/base.stl").stat().st_size
        assert set(mesh.read_bytes()) == {0}
        assert tree.shown(f"{tree.file}: <joint> ...") == "HEAD~1:robots/arm.urdf: <joint> ..."
    assert not root.exists()


def test_a_path_from_the_working_folder_as_git_reads_it(repo, monkeypatch):
    monkeypatch.chdir(repo.top / "robots")
    for text in ("HEAD:./arm.urdf", "HEAD:robots/arm.urdf", "HEAD:../robots/arm.urdf"):
        spec = revision_path(text)
        assert spec is not None
        with revision_tree(spec) as tree:
            assert tree.path == "robots/arm.urdf" and tree.file.read_text() == MODEL


def test_a_file_beyond_the_bound_is_its_size_and_a_tree_beyond_the_budget_is_refused(repo, monkeypatch):
    monkeypatch.chdir(repo.top)
    repo.commit("big", {"robots/big.urdf": "<robot>" + " " * 4000 + "</robot>"})
    monkeypatch.setenv("FKREF_MAX_FILE_MB", str(3000 / (1 << 20)))  # 3000 bytes: big.urdf is beyond it
    spec = revision_path("HEAD:robots/arm.urdf")
    assert spec is not None
    with revision_tree(spec) as tree:
        big = tree.root / "robots/big.urdf"
        assert big.stat().st_size == (repo.top / "robots/big.urdf").stat().st_size and set(big.read_bytes()) == {0}
    monkeypatch.setenv("FKREF_MAX_FILE_MB", str(500 / (1 << 20)))  # 4 x 500 bytes: less than the tree's text
    repo.commit("more", {f"robots/part{i}.xacro": "<robot>" + " " * 400 + "</robot>" for i in range(6)})
    with pytest.raises(RevisionError, match=r"HEAD:robots/arm.urdf: .* more than 4 times the file bound .*"
                                            r"--max-file-mb"), revision_tree(spec):
        pass


@pytest.mark.parametrize("text, message", [
    ("HEAD~3:robots/arm.urdf", "'HEAD~3' is not a revision of the repository"),
    ("-x:robots/arm.urdf", "it starts with '-'"),
    ("HEAD:robots/arn.urdf", "revision HEAD has no file robots/arn.urdf (closest: 'robots/arm.urdf')"),
    ("HEAD:robots", "robots is a folder in revision HEAD, not a model file"),
    ("HEAD:../outside.urdf", "names no file inside the repository"),
])
def test_what_git_cannot_give_is_one_line_naming_the_argument(repo, monkeypatch, text, message):
    monkeypatch.chdir(repo.top)
    spec = revision_path(text)
    assert spec is not None
    with pytest.raises(RevisionError) as caught, revision_tree(spec):
        pass
    assert str(caught.value).startswith(f"{text}: ") and message in str(caught.value)
    assert "\n" not in str(caught.value)


def test_outside_a_repository_is_one_line(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    spec = revision_path("HEAD:arm.urdf")
    assert spec is not None
    with pytest.raises(RevisionError, match=r"^HEAD:arm.urdf: .* is not in a git repository$"), revision_tree(spec):
        pass


# -- what changed since a revision -----------------------------------------------------
def test_changed_files_are_committed_staged_unstaged_and_untracked_but_not_ignored(repo):
    files = {name: MODEL for name in ("committed.urdf", "staged.urdf", "unstaged.urdf", "same.urdf", "gone.urdf")}
    base = repo.commit("base", {**files, ".gitignore": "*.ignored\n"})
    repo.commit("later", {"committed.urdf": MODEL.replace('"a"', '"c"')})
    repo.write({"staged.urdf": MODEL.replace('"a"', '"s"'), "unstaged.urdf": MODEL.replace('"a"', '"u"'),
                "untracked.urdf": MODEL, "scratch.ignored": MODEL})
    repo.git("add", "staged.urdf")
    os.remove(repo.top / "gone.urdf")
    changed = changed_files(repo.top / "robots", base[:10])
    assert changed.commit == base and changed.top == repo.top.resolve()
    status = {line[3:] for line in repo.git("status", "--porcelain", "--untracked-files=all").splitlines()}
    assert status == {"staged.urdf", "unstaged.urdf", "untracked.urdf", "gone.urdf"}  # and committed.urdf since base
    for name in ("committed.urdf", "staged.urdf", "unstaged.urdf", "untracked.urdf", "gone.urdf"):
        assert changed.touches(repo.top / name), name
    for name in ("same.urdf", "scratch.ignored", "robots/arm.urdf"):
        assert not changed.touches(repo.top / name), name
    assert changed.touches(repo.top)  # a folder that holds a changed file
    assert not changed.touches(repo.top / "robots")


def test_changed_files_of_a_revision_that_does_not_exist_is_one_line(repo):
    with pytest.raises(RevisionError, match=r"^--changed-since nope: 'nope' is not a revision of the repository"):
        changed_files(repo.top, "nope")
