"""Every rebuild provable: a clean clone's `dvc repro` reproduces every hash of the committed
dvc.lock (publish's included), and `dvc push` then `dvc pull` into another clone restores every
output and metric, so `dvc status` is clean there and `dvc metrics` reads numbers.

The pipeline runs on a tiny params overlay (a handful of houses, small frames) to keep it short.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from pipeline.config import REPO_ROOT

pytestmark = pytest.mark.slow

BIN = Path(sys.executable).parent
TINY = {
    "describe": {"n_houses": 8},
    "layout": {"n_pictures": 1, "split": {"test_scene_types": 2, "valid_houses": 2}},
    "sim": {"width": 48, "height": 48},
    "grid": {"n_pictures": 1},
    "episodes": {"per_train_house": 1, "per_eval_house": 1, "n_pictures": 1},
    "eval": {"max_steps": 40},
}


def _env(tmp: Path) -> dict[str, str]:
    # the venv first on PATH, but nothing else of the caller's DVC or git configuration
    return {**os.environ, "PATH": f"{BIN}:{os.environ['PATH']}", "DIVSCENE_NO_PROGRESS": "1",
            "DVC_NO_ANALYTICS": "1", "DVC_GLOBAL_CONFIG_DIR": str(tmp / "dvc-global"),
            "DVC_SYSTEM_CONFIG_DIR": str(tmp / "dvc-system"),
            "DVC_SITE_CACHE_DIR": str(tmp / "dvc-site"),
            "GIT_AUTHOR_NAME": "test", "GIT_AUTHOR_EMAIL": "test@example.com",
            "GIT_COMMITTER_NAME": "test", "GIT_COMMITTER_EMAIL": "test@example.com",
            "GIT_CONFIG_NOSYSTEM": "1", "GIT_CONFIG_GLOBAL": str(tmp / "gitconfig")}


def _run(args: list[str], cwd: Path, env: dict[str, str]) -> str:
    done = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, f"{' '.join(args)}:\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    return done.stdout


def _dvc(args: list[str], cwd: Path, env: dict[str, str]) -> str:
    return _run([str(BIN / "dvc"), *args], cwd, env)


def _merge(base: dict, overlay: dict) -> dict:
    for key, value in overlay.items():
        base[key] = _merge(base[key], value) if isinstance(value, dict) else value
    return base


def _outs(lock: dict) -> dict[str, str]:
    """Every output's path -> md5 in a dvc.lock."""
    return {o["path"]: o["md5"] for stage in lock["stages"].values() for o in stage.get("outs", [])}


@pytest.fixture(scope="module")
def built(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path, dict[str, str]]:
    """A git repo holding the tree as it is now (tiny params), built once, its dvc.lock
    committed and its cache pushed to a directory remote."""
    if not (REPO_ROOT / ".git").exists():
        pytest.skip("needs the git checkout")
    tmp = tmp_path_factory.mktemp("provable")
    env = _env(tmp)
    repo, remote = tmp / "origin", tmp / "remote"
    tracked = _run(["git", "ls-files", "-z"], REPO_ROOT, env).split("\0")
    for rel in filter(None, tracked):
        src = REPO_ROOT / rel
        if src.is_file():
            (repo / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, repo / rel)
    params = _merge(yaml.safe_load((repo / "params.yaml").read_text()), TINY)
    (repo / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))
    (repo / "dvc.lock").unlink(missing_ok=True)
    _run(["git", "init", "-q", "-b", "main"], repo, env)
    _dvc(["repro", "-q"], repo, env)
    _dvc(["remote", "add", "-d", "store", str(remote)], repo, env)
    _dvc(["push", "-q"], repo, env)
    _run(["git", "add", "-A"], repo, env)
    _run(["git", "commit", "-q", "-m", "tiny build"], repo, env)
    return repo, remote, env


def _clone(repo: Path, name: str, env: dict[str, str]) -> Path:
    clone = repo.parent / name
    _run(["git", "clone", "-q", str(repo), str(clone)], repo.parent, env)
    assert not (clone / "artifacts").exists()
    return clone


def test_a_clean_clone_rebuilds_every_hash_of_the_lock(built) -> None:
    repo, _, env = built
    committed = yaml.safe_load((repo / "dvc.lock").read_text())
    clone = _clone(repo, "rebuild", env)
    _dvc(["repro", "-q", "--force"], clone, env)
    rebuilt = yaml.safe_load((clone / "dvc.lock").read_text())
    assert "publish" in committed["stages"]
    assert _outs(rebuilt) == _outs(committed)
    assert rebuilt == committed  # deps and params too: nothing undeclared went in
    manifest = json.loads((clone / "artifacts/publish/manifest.json").read_text())
    assert manifest["code_version"].startswith("code-sha256:")


def test_push_then_pull_restores_everything(built) -> None:
    repo, _, env = built
    clone = _clone(repo, "pulled", env)
    _dvc(["pull", "-q"], clone, env)
    status = _dvc(["status"], clone, env)
    assert "up to date" in status, status
    for path in _outs(yaml.safe_load((repo / "dvc.lock").read_text())):
        assert (clone / path).exists(), path
    shown = json.loads(_dvc(["metrics", "show", "--json"], clone, env))
    files = next(iter(shown.values()))["data"]
    assert len(files) == 9, sorted(files)
    for name, entry in files.items():
        assert "error" not in entry, (name, entry)
        leaves = _leaves(entry["data"])
        assert leaves, name
        assert all(isinstance(v, int | float) for v in leaves), name


def _leaves(data: object) -> list:
    if isinstance(data, dict):
        return [leaf for value in data.values() for leaf in _leaves(value)]
    return [data]
