"""Every rebuild provable: a clean clone's `dvc repro` reproduces every hash of the committed
dvc.lock (publish's included), and `dvc push` then `dvc pull` into another clone restores every
output and metric, so `dvc status` is clean there and `dvc metrics` reads numbers.

The pipeline runs on a tiny params overlay (a handful of houses, small frames) to keep it short.
"""

from __future__ import annotations

import hashlib
import json
import subprocess
from pathlib import Path

import pytest
import yaml

from pipeline.config import REPO_ROOT
from pipeline.profile import deep_merge
from tests.support.dvc_repo import BIN, assert_up_to_date, clone, dvc, isolated_env, make_repo, run

pytestmark = pytest.mark.slow

TINY = {
    "assets": {"library": "procedural"},  # no model libraries to fetch
    "describe": {"n_houses": 8},
    "layout": {"n_pictures": 1, "split": {"test_scene_types": 2, "valid_houses": 2}},
    "sim": {"width": 48, "height": 48, "shading": "flat"},  # textured needs library textures
    "grid": {"n_pictures": 1},
    "episodes": {"per_train_house": 1, "per_eval_house": 1, "n_pictures": 1},
    "eval": {"max_steps": 40},
}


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
    env = isolated_env(tmp)
    repo, remote = tmp / "origin", tmp / "remote"
    make_repo(repo, TINY, env)
    dvc(["repro", "-q"], repo, env)
    dvc(["remote", "add", "-d", "store", str(remote)], repo, env)
    dvc(["push", "-q", "--run-cache"], repo, env)
    run(["git", "add", "-A"], repo, env)
    run(["git", "commit", "-q", "-m", "tiny build"], repo, env)
    return repo, remote, env


def test_a_clean_clone_rebuilds_every_hash_of_the_lock(built) -> None:
    repo, _, env = built
    committed = yaml.safe_load((repo / "dvc.lock").read_text())
    work = clone(repo, "rebuild", env, "artifacts")
    dvc(["repro", "-q", "--force"], work, env)
    rebuilt = yaml.safe_load((work / "dvc.lock").read_text())
    assert "publish" in committed["stages"]
    assert _outs(rebuilt) == _outs(committed)
    assert rebuilt == committed  # deps and params too: nothing undeclared went in
    manifest = json.loads((work / "artifacts/publish/manifest.json").read_text())
    assert manifest["code_version"].startswith("code-sha256:")


def test_push_then_pull_restores_everything(built) -> None:
    repo, _, env = built
    work = clone(repo, "pulled", env, "artifacts")
    dvc(["pull", "-q"], work, env)
    assert_up_to_date(work, env)
    for path in _outs(yaml.safe_load((repo / "dvc.lock").read_text())):
        assert (work / path).exists(), path
    shown = json.loads(dvc(["metrics", "show", "--json"], work, env))
    files = next(iter(shown.values()))["data"]
    stages = yaml.safe_load((repo / "dvc.yaml").read_text())["stages"].values()
    declared = {next(iter(m)) if isinstance(m, dict) else m
                for stage in stages for m in stage.get("metrics", [])}
    assert set(files) == declared and len(declared) == 4  # the headline files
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


def _edit(work: Path, overlay: dict) -> None:
    params = deep_merge(yaml.safe_load((work / "params.yaml").read_text()), overlay)
    (work / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))


@pytest.mark.parametrize(("overlay", "message"), [
    ({"layout": {"min_side_m": 3.5, "max_side_m": 3.0}},
     "layout.min_side_m: must not exceed layout.max_side_m"),
    ({"execution": {"workers": -1}}, "execution.workers: must be between 0 and 256"),
    ({"describe": {"n_houses": True}}, "describe.n_houses: input should be a valid integer"),
    ({"extras": {"note": 1}}, "extras: unknown key"),
])
def test_bad_params_stop_repro_before_any_output_goes(built, overlay, message) -> None:
    repo, _, env = built
    work = clone(repo, f"bad-{message.split(':')[0]}", env, "artifacts")
    dvc(["pull", "-q"], work, env)
    before = _tree(work)
    assert "up to date" in dvc(["repro"], work, env)  # pulled: nothing to rebuild
    _edit(work, overlay)
    done = subprocess.run([str(BIN / "dvc"), "repro"], cwd=work, env=env,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode != 0
    errors = [line for line in done.stderr.splitlines() if line.startswith("check: ")]
    assert len(errors) == 1 and message in errors[0], done.stderr
    assert "Traceback" not in done.stderr
    assert _tree(work) == before  # every output and metric still there, byte for byte


def test_a_stage_that_crashes_keeps_its_previous_outputs(built) -> None:
    """DVC removes a stage's outputs before its command runs (none persists): a describe whose
    LLM server is down fails after that point and must put the last good files back (from the
    DVC cache, stages/common.py)."""
    repo, _, env = built
    work = clone(repo, "crash", env, "artifacts")
    dvc(["pull", "-q"], work, env)
    before = _tree(work)
    # more houses than scene types: describe must ask the (absent) server for the rest
    _edit(work, {"describe": {"n_houses": 90, "llm": {
        "backend": "openai", "base_url": "http://127.0.0.1:9/v1", "max_retries": 0}}})
    done = subprocess.run([str(BIN / "dvc"), "repro"], cwd=work, env=env,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode != 0, done.stdout
    assert "describe: the openai backend is unusable: cannot connect" in done.stderr, done.stderr
    assert _tree(work) == before
    run(["git", "checkout", "params.yaml"], work, env)
    # check passed on the edited params, so only it is stale; its receipt has the same bytes,
    # so a repro reruns it alone and the lock again describes the files in place
    assert set(json.loads(dvc(["status", "--json"], work, env))) == {"check"}
    again = dvc(["repro"], work, env)
    assert "Running stage 'describe'" not in again, again
    assert_up_to_date(work, env)
    assert _tree(work) == before


def test_going_back_to_built_params_restores_from_the_run_cache(built) -> None:
    """No output persists, so DVC keeps a run-cache: params already built (here the pulled
    build's, its run-cache pulled with it) come back by checkout, with no stage command run."""
    repo, _, env = built
    work = clone(repo, "run-cache", env, "artifacts")
    dvc(["pull", "-q", "--run-cache"], work, env)
    before = _tree(work)
    _edit(work, {"postprocess": {"moveahead_keep": 0.5}})
    changed = dvc(["repro"], work, env)
    assert "Running stage 'postprocess'" in changed, changed
    assert _tree(work) != before
    run(["git", "checkout", "params.yaml"], work, env)
    back = dvc(["repro"], work, env)
    assert "Running stage" not in back, back  # no stage command ran
    for stage in ("check", "postprocess", "publish"):
        assert f"Stage '{stage}' is cached - skipping run, checking out outputs" in back, back
    assert_up_to_date(work, env)
    assert _tree(work) == before
    assert yaml.safe_load((work / "dvc.lock").read_text()) == yaml.safe_load(
        (repo / "dvc.lock").read_text())


def test_outputs_are_links_to_the_one_cached_copy(built) -> None:
    """cache.type hardlink: an output and its cache object are one file, read-only."""
    repo, _, env = built
    work = clone(repo, "links", env, "artifacts")
    dvc(["pull", "-q"], work, env)
    files = [p for p in (work / "artifacts").rglob("*") if p.is_file()]
    assert files
    for path in files:
        st = path.stat()
        assert st.st_nlink >= 2, path  # the workspace file is the cache object
        assert not st.st_mode & 0o222, path  # read-only: DVC's protection of linked files


def test_published_steps_are_one_cache_object_with_the_episodes_files(built) -> None:
    """`dvc repro` ran `python -m stages.publish`: its steps files are the episodes stage's
    (same names, same bytes), and DVC stores each once: the episodes output, the published
    file and the cache object are one inode."""
    repo, _, _ = built
    steps = repo / "artifacts" / "episodes" / "steps"
    published = repo / "artifacts" / "publish" / "data" / "steps"
    names = sorted(p.name for p in steps.glob("*.parquet"))
    assert names and names == sorted(p.name for p in published.glob("*.parquet"))
    for name in names:
        digest = hashlib.md5((steps / name).read_bytes()).hexdigest()
        cached = repo / ".dvc" / "cache" / "files" / "md5" / digest[:2] / digest[2:]
        inodes = {p.stat().st_ino for p in (steps / name, published / name, cached)}
        assert len(inodes) == 1, name
