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
    "assets": {"library": "procedural"},  # no model libraries to fetch
    "describe": {"n_houses": 8},
    "layout": {"n_pictures": 1, "split": {"test_scene_types": 2, "valid_houses": 2}},
    "sim": {"width": 48, "height": 48, "shading": "flat"},  # textured needs library textures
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
        base[key] = _merge(base.get(key, {}), value) if isinstance(value, dict) else value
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
    stages = yaml.safe_load((repo / "dvc.yaml").read_text())["stages"].values()
    declared = {next(iter(m)) if isinstance(m, dict) else m
                for stage in stages for m in stage.get("metrics", [])}
    assert set(files) == declared and len(declared) >= 9  # every stage's metrics
    for name, entry in files.items():
        assert "error" not in entry, (name, entry)
        leaves = _leaves(entry["data"])
        assert leaves, name
        assert all(isinstance(v, int | float) for v in leaves), name


def _leaves(data: object) -> list:
    if isinstance(data, dict):
        return [leaf for value in data.values() for leaf in _leaves(value)]
    return [data]


def _tree(root: Path) -> dict[str, bytes]:
    return {p.relative_to(root).as_posix(): p.read_bytes()
            for p in sorted((root / "artifacts").rglob("*")) if p.is_file()}


def _edit(clone: Path, overlay: dict) -> None:
    params = _merge(yaml.safe_load((clone / "params.yaml").read_text()), overlay)
    (clone / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))


@pytest.mark.parametrize(("overlay", "message"), [
    ({"layout": {"min_side_m": 3.5, "max_side_m": 3.0}},
     "layout.min_side_m: must not exceed layout.max_side_m"),
    ({"execution": {"workers": -1}}, "execution.workers: must be between 0 and 256"),
    ({"describe": {"n_houses": True}}, "describe.n_houses: input should be a valid integer"),
    ({"extras": {"note": 1}}, "extras: unknown key"),
])
def test_bad_params_stop_repro_before_any_output_goes(built, overlay, message) -> None:
    repo, _, env = built
    clone = _clone(repo, f"bad-{message.split(':')[0]}", env)
    _dvc(["pull", "-q"], clone, env)
    before = _tree(clone)
    assert "up to date" in _dvc(["repro"], clone, env)  # pulled: nothing to rebuild
    _edit(clone, overlay)
    done = subprocess.run([str(BIN / "dvc"), "repro"], cwd=clone, env=env,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode != 0
    errors = [line for line in done.stderr.splitlines() if line.startswith("check: ")]
    assert len(errors) == 1 and message in errors[0], done.stderr
    assert "Traceback" not in done.stderr
    assert _tree(clone) == before  # every output and metric still there, byte for byte


def test_a_stage_that_crashes_keeps_its_previous_outputs(built) -> None:
    """DVC removes a stage's outputs before its command runs unless they persist: a describe
    whose LLM server is down fails after that point and must leave the last good files."""
    repo, _, env = built
    clone = _clone(repo, "crash", env)
    _dvc(["pull", "-q"], clone, env)
    before = _tree(clone)
    # more houses than scene types: describe must ask the (absent) server for the rest
    _edit(clone, {"describe": {"n_houses": 90, "llm": {
        "backend": "openai", "base_url": "http://127.0.0.1:9/v1", "max_retries": 0}}})
    done = subprocess.run([str(BIN / "dvc"), "repro"], cwd=clone, env=env,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode != 0, done.stdout
    assert "describe: the openai backend is unusable: cannot connect" in done.stderr, done.stderr
    assert _tree(clone) == before
    _run(["git", "checkout", "params.yaml"], clone, env)
    # check passed on the edited params, so only it is stale; its receipt has the same bytes,
    # so a repro reruns it alone and the lock again describes the files in place
    assert set(json.loads(_dvc(["status", "--json"], clone, env))) == {"check"}
    again = _dvc(["repro"], clone, env)
    assert "Running stage 'describe'" not in again, again
    assert "up to date" in _dvc(["status"], clone, env)
    assert _tree(clone) == before
