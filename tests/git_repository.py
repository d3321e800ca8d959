"""A small git repository in a test's folder, for the tests of revisions
(`fkref.readers.revision`, ``fkref diff REV:PATH``, ``fkref check --changed-since``)."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

# Each test's commits are its own: no user configuration, no hooks, no signing.
_ENV = {"GIT_CONFIG_GLOBAL": os.devnull, "GIT_CONFIG_NOSYSTEM": "1", "GIT_AUTHOR_DATE": "2024-01-01T00:00:00",
        "GIT_COMMITTER_DATE": "2024-01-01T00:00:00"}


class Repository:
    """``git init`` in ``top``; `write` files, `commit` them, run `git`."""

    def __init__(self, top: Path) -> None:
        self.top = top
        top.mkdir(parents=True, exist_ok=True)
        self.git("init", "-q", "-b", "main")

    def git(self, *args: str) -> str:
        done = subprocess.run(["git", *args], cwd=self.top, env={**os.environ, **_ENV}, capture_output=True,
                              text=True, check=True)
        return done.stdout

    def write(self, files: dict[str, str | bytes]) -> None:
        for name, text in files.items():
            path = self.top / name
            path.parent.mkdir(parents=True, exist_ok=True)
            if isinstance(text, bytes):
                path.write_bytes(text)
            else:
                path.write_text(text)

    def commit(self, message: str, files: dict[str, str | bytes] | None = None) -> str:
        """Write ``files``, commit everything; the new commit's name."""
        self.write(files or {})
        self.git("add", "-A")
        self.git("-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "--allow-empty", "-m", message)
        return self.git("rev-parse", "HEAD").strip()
