"""A failed stage puts back the outputs dvc.lock describes, from a real DVC cache
(`stages/common.py` `restore_outputs`): DVC deleted them before the command, or the run
replaced them, and neither may be left in place."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from stages.common import locked_outs, restore_outputs, snapshot
from tests.support.dvc_repo import dvc, isolated_env, run

MAKE = """import pathlib
out = pathlib.Path("out")
(out / "dir" / "sub").mkdir(parents=True, exist_ok=True)
(out / "one.txt").write_text("one")
(out / "dir" / "a.txt").write_text("a")
(out / "dir" / "sub" / "b.txt").write_text("b")
"""
DVC_YAML = """stages:
  make:
    cmd: python make.py
    deps: [make.py]
    outs: [out/one.txt, out/dir]
"""


@pytest.fixture()
def repo(tmp_path: Path) -> Path:
    env = isolated_env(tmp_path)
    path = tmp_path / "repo"
    path.mkdir()
    run(["git", "init", "-q"], path, env)
    dvc(["init", "-q"], path, env)
    dvc(["config", "cache.type", "hardlink,symlink"], path, env)
    (path / "make.py").write_text(MAKE)
    (path / "dvc.yaml").write_text(DVC_YAML)
    dvc(["repro", "-q"], path, env)
    return path


def _files(root: Path) -> dict[str, str]:
    return {p.relative_to(root).as_posix(): p.read_text()
            for p in sorted((root / "out").rglob("*")) if p.is_file() and p.name != ".gitignore"}


def test_deleted_outputs_come_back_from_the_cache(repo: Path) -> None:
    expected = _files(repo)
    assert len(expected) == 3
    outs = locked_outs("make", repo)
    assert sorted(o["path"] for o in outs) == ["out/dir", "out/one.txt"]
    # what `dvc repro` does before the command: the outputs go
    (repo / "out/one.txt").unlink()
    for p in sorted((repo / "out/dir").rglob("*"), reverse=True):
        p.rmdir() if p.is_dir() else p.unlink()
    (repo / "out/dir").rmdir()
    before = snapshot(outs, repo)
    assert before == {"out/one.txt": None, "out/dir": None}
    (repo / "out/dir").mkdir()  # the failed run wrote part of a directory
    (repo / "out/dir/half.txt").write_text("half")
    assert restore_outputs("make", before, repo) == []
    assert _files(repo) == expected
    linked = repo / "out/dir/sub/b.txt"
    assert linked.stat().st_nlink == 2  # linked from the cache as cache.type says, no copy
    assert not list(repo.rglob("*.tmp"))


def test_outputs_the_run_left_alone_are_not_touched(repo: Path) -> None:
    outs = locked_outs("make", repo)
    before = snapshot(outs, repo)
    inode = (repo / "out/one.txt").stat().st_ino
    os.replace(repo / "out/dir", repo / "out/moved")  # replaced during the run: goes back
    (repo / "out/dir").mkdir()
    assert restore_outputs("make", before, repo) == []
    assert (repo / "out/one.txt").stat().st_ino == inode
    assert (repo / "out/dir/a.txt").read_text() == "a"


def test_an_object_missing_from_the_cache_is_named(repo: Path) -> None:
    outs = locked_outs("make", repo)
    before = snapshot(outs, repo)
    (repo / "out/one.txt").unlink()
    obj = next(o for o in outs if o["path"] == "out/one.txt")["md5"]
    (repo / ".dvc/cache/files/md5" / obj[:2] / obj[2:]).unlink()
    problems = restore_outputs("make", before, repo)
    assert len(problems) == 1 and problems[0].startswith("out/one.txt: not restored from the "
                                                         "DVC cache"), problems
    assert "dvc checkout out/one.txt" in problems[0]


def test_outputs_never_built_here_are_left_alone_quietly(repo: Path) -> None:
    """A clone that never built nor pulled: nothing was there before, nothing to put back."""
    outs = locked_outs("make", repo)
    for out in outs:
        obj = out["md5"]
        (repo / ".dvc/cache/files/md5" / obj[:2] / obj[2:]).unlink()
    (repo / "out/one.txt").unlink()
    for p in sorted((repo / "out/dir").rglob("*"), reverse=True):
        p.rmdir() if p.is_dir() else p.unlink()
    (repo / "out/dir").rmdir()
    assert restore_outputs("make", snapshot(outs, repo), repo) == []
    assert not (repo / "out/one.txt").exists()
