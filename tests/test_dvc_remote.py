"""DVC remotes as the second route to the artifacts: push to a local-directory remote, then in a
fresh clone pull them (no rebuild) from that directory and over HTTP from a local server."""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
from pathlib import Path

import pytest

from tests.test_download import Faults, serve_directory

MAKE = """\
from pathlib import Path

out = Path("out")
out.mkdir(exist_ok=True)
(out / "table.bin").write_bytes(bytes(range(256)) * 64)
(out / "notes.txt").write_text("built by the make stage\\n")
with open("ran.log", "a") as log:
    log.write("ran\\n")
"""


def _env(tmp: Path) -> dict[str, str]:
    env = dict(os.environ)
    env.update({
        "DVC_NO_ANALYTICS": "1",
        "DVC_GLOBAL_CONFIG_DIR": str(tmp / "dvc-global"),
        "DVC_SYSTEM_CONFIG_DIR": str(tmp / "dvc-system"),
        "DVC_SITE_CACHE_DIR": str(tmp / "dvc-site"),
        "GIT_AUTHOR_NAME": "test", "GIT_AUTHOR_EMAIL": "test@example.com",
        "GIT_COMMITTER_NAME": "test", "GIT_COMMITTER_EMAIL": "test@example.com",
        "GIT_CONFIG_NOSYSTEM": "1", "GIT_CONFIG_GLOBAL": str(tmp / "gitconfig"),
    })
    return env


def _run(args: list[str], cwd: Path, env: dict[str, str]) -> str:
    done = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, f"{' '.join(args)}:\n{done.stdout}\n{done.stderr}"
    return done.stdout


def _dvc(args: list[str], cwd: Path, env: dict[str, str]) -> str:
    return _run([sys.executable, "-m", "dvc", *args], cwd, env)


def _digest(directory: Path) -> dict[str, str]:
    return {p.relative_to(directory).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(directory.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def pushed(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path, dict[str, str]]:
    """A git+DVC repository whose stage output was built once and pushed to a directory remote."""
    tmp = tmp_path_factory.mktemp("dvc")
    env = _env(tmp)
    repo, remote = tmp / "repo", tmp / "remote"
    repo.mkdir()
    _run(["git", "init", "-q", "-b", "main"], repo, env)
    _dvc(["init", "-q"], repo, env)
    (repo / "make.py").write_text(MAKE)
    (repo / "dvc.yaml").write_text(
        f"stages:\n  make:\n    cmd: {sys.executable} make.py\n    deps: [make.py]\n"
        "    outs: [out]\n")
    (repo / ".gitignore").write_text("ran.log\n")
    _dvc(["repro", "-q"], repo, env)
    _dvc(["remote", "add", "-d", "store", str(remote)], repo, env)
    _dvc(["push", "-q"], repo, env)
    _run(["git", "add", "."], repo, env)
    _run(["git", "commit", "-q", "-m", "pipeline with a pushed output"], repo, env)
    assert (remote / "files" / "md5").is_dir()
    return repo, remote, env


def _clone(repo: Path, name: str, env: dict[str, str]) -> Path:
    clone = repo.parent / name
    _run(["git", "clone", "-q", str(repo), str(clone)], repo.parent, env)
    assert not (clone / "out").exists()
    return clone


def _assert_pulled(repo: Path, clone: Path, env: dict[str, str]) -> None:
    assert _digest(clone / "out") == _digest(repo / "out")
    assert not (clone / "ran.log").exists()  # pulled, not rebuilt
    status = _dvc(["status"], clone, env)
    assert "up to date" in status, status


@pytest.mark.slow
def test_pull_from_a_directory_remote(pushed: tuple[Path, Path, dict[str, str]]) -> None:
    repo, _, env = pushed
    clone = _clone(repo, "clone-dir", env)
    _dvc(["pull", "-q"], clone, env)
    _assert_pulled(repo, clone, env)


@pytest.mark.slow
def test_pull_over_http(pushed: tuple[Path, Path, dict[str, str]]) -> None:
    pytest.importorskip("dvc_http", reason="DVC's http remote needs the dvc-http plugin")
    repo, remote, env = pushed
    clone = _clone(repo, "clone-http", env)
    faults = Faults()
    with serve_directory(remote, faults) as url:
        _dvc(["remote", "add", "--local", "web", url], clone, env)
        _dvc(["pull", "-q", "-r", "web"], clone, env)
    _assert_pulled(repo, clone, env)
    fetched = {path for method, path, _ in faults.log if method == "GET"}
    assert any(p.startswith("files/md5/") for p in fetched), sorted(fetched)
