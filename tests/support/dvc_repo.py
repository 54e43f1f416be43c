"""What the tests that drive real git and DVC repositories share
(tests/end_to_end/test_provable.py, tests/end_to_end/test_dvc_remote.py): an environment with
none of the caller's DVC or git configuration, commands that fail with their output, clones, and
the check that a clone is up to date."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import yaml

from pipeline.config import REPO_ROOT
from pipeline.profile import deep_merge

BIN = Path(sys.executable).parent


def isolated_env(tmp: Path) -> dict[str, str]:
    """The venv first on PATH, but nothing else of the caller's DVC or git configuration."""
    return {**os.environ, "PATH": f"{BIN}:{os.environ['PATH']}", "DIVSCENE_NO_PROGRESS": "1",
            "DVC_NO_ANALYTICS": "1", "DVC_GLOBAL_CONFIG_DIR": str(tmp / "dvc-global"),
            "DVC_SYSTEM_CONFIG_DIR": str(tmp / "dvc-system"),
            "DVC_SITE_CACHE_DIR": str(tmp / "dvc-site"),
            "GIT_AUTHOR_NAME": "test", "GIT_AUTHOR_EMAIL": "test@example.com",
            "GIT_COMMITTER_NAME": "test", "GIT_COMMITTER_EMAIL": "test@example.com",
            "GIT_CONFIG_NOSYSTEM": "1", "GIT_CONFIG_GLOBAL": str(tmp / "gitconfig")}


def run(args: list[str], cwd: Path, env: dict[str, str], timeout: float = 900) -> str:
    """The command's stdout; a failure shows the command and the end of its output."""
    done = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True,
                          timeout=timeout)
    assert done.returncode == 0, f"{' '.join(args)}:\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    return done.stdout


def dvc(args: list[str], cwd: Path, env: dict[str, str]) -> str:
    return run([str(BIN / "dvc"), *args], cwd, env)


def clone(repo: Path, name: str, env: dict[str, str], outputs: str) -> Path:
    """A git clone of `repo` beside it, which has no `outputs` (DVC's, not git's) yet."""
    path = repo.parent / name
    run(["git", "clone", "-q", str(repo), str(path)], repo.parent, env)
    assert not (path / outputs).exists()
    return path


def assert_up_to_date(repo: Path, env: dict[str, str]) -> None:
    status = dvc(["status"], repo, env)
    assert "up to date" in status, status


def make_repo(path: Path, overlay: dict, env: dict[str, str]) -> Path:
    """The tree as it is now, with params.yaml overlaid, as a git repository of its own."""
    tracked = run(["git", "ls-files", "-z"], REPO_ROOT, env).split("\0")
    for rel in filter(None, tracked):
        src = REPO_ROOT / rel
        if src.is_file():
            (path / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, path / rel)
    params = deep_merge(yaml.safe_load((path / "params.yaml").read_text()), overlay)
    (path / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))
    (path / "dvc.lock").unlink(missing_ok=True)
    run(["git", "init", "-q", "-b", "main"], path, env)
    return path
