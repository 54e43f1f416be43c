"""DVC remotes as the second route to the artifacts: push to a local-directory remote, then in a
fresh clone pull them (no rebuild) from that directory and over HTTP from a local server."""

from __future__ import annotations

import hashlib
import sys
from pathlib import Path

import pytest

from tests.publish.test_download import Faults, serve_directory
from tests.support.dvc_repo import assert_up_to_date, clone, dvc, isolated_env, run

MAKE = """\
from pathlib import Path

out = Path("out")
out.mkdir(exist_ok=True)
(out / "table.bin").write_bytes(bytes(range(256)) * 64)
(out / "notes.txt").write_text("built by the make stage\\n")
with open("ran.log", "a") as log:
    log.write("ran\\n")
"""


def _digest(directory: Path) -> dict[str, str]:
    return {p.relative_to(directory).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(directory.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def pushed(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path, dict[str, str]]:
    """A git+DVC repository whose stage output was built once and pushed to a directory remote."""
    tmp = tmp_path_factory.mktemp("dvc")
    env = isolated_env(tmp)
    repo, remote = tmp / "repo", tmp / "remote"
    repo.mkdir()
    run(["git", "init", "-q", "-b", "main"], repo, env)
    dvc(["init", "-q"], repo, env)
    (repo / "make.py").write_text(MAKE)
    (repo / "dvc.yaml").write_text(
        f"stages:\n  make:\n    cmd: {sys.executable} make.py\n    deps: [make.py]\n"
        "    outs: [out]\n")
    (repo / ".gitignore").write_text("ran.log\n")
    dvc(["repro", "-q"], repo, env)
    dvc(["remote", "add", "-d", "store", str(remote)], repo, env)
    dvc(["push", "-q"], repo, env)
    run(["git", "add", "."], repo, env)
    run(["git", "commit", "-q", "-m", "pipeline with a pushed output"], repo, env)
    assert (remote / "files" / "md5").is_dir()
    return repo, remote, env


def _assert_pulled(repo: Path, pulled: Path, env: dict[str, str]) -> None:
    assert _digest(pulled / "out") == _digest(repo / "out")
    assert not (pulled / "ran.log").exists()  # pulled, not rebuilt
    assert_up_to_date(pulled, env)


@pytest.mark.slow
def test_pull_from_a_directory_remote(pushed: tuple[Path, Path, dict[str, str]]) -> None:
    repo, _, env = pushed
    pulled = clone(repo, "clone-dir", env, "out")
    dvc(["pull", "-q"], pulled, env)
    _assert_pulled(repo, pulled, env)


@pytest.mark.slow
def test_pull_over_http(pushed: tuple[Path, Path, dict[str, str]]) -> None:
    pytest.importorskip("dvc_http", reason="DVC's http remote needs the dvc-http plugin")
    repo, remote, env = pushed
    pulled = clone(repo, "clone-http", env, "out")
    faults = Faults()
    with serve_directory(remote, faults) as url:
        dvc(["remote", "add", "--local", "web", url], pulled, env)
        dvc(["pull", "-q", "-r", "web"], pulled, env)
    _assert_pulled(repo, pulled, env)
    fetched = {path for method, path, _ in faults.log if method == "GET"}
    assert any(p.startswith("files/md5/") for p in fetched), sorted(fetched)
