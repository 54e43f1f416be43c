"""The DVC wiring: a fresh clone reproduces a stage, a second repro does nothing, and a param
change reruns exactly the stages that declare it."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from pipeline.config import REPO_ROOT, Params

DVC = Path(sys.executable).with_name("dvc")


def _run(cmd: list[str], cwd: Path) -> subprocess.CompletedProcess:
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}:{os.environ['PATH']}",
           "DIVSCENE_NO_PROGRESS": "1"}
    return subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=300)


@pytest.fixture(scope="module")
def clone(tmp_path_factory: pytest.TempPathFactory) -> Path:
    if not (REPO_ROOT / ".git").exists():
        pytest.skip("needs the git checkout")
    target = tmp_path_factory.mktemp("clone") / "repo"
    result = _run(["git", "clone", "-q", str(REPO_ROOT), str(target)], REPO_ROOT)
    assert result.returncode == 0, result.stderr
    # Work on what is in the tree now (the clone has only what is committed).
    for rel in _run(["git", "ls-files"], REPO_ROOT).stdout.split():
        src = REPO_ROOT / rel
        if src.is_file():
            (target / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, target / rel)
    return target


def _stale_stages(repo: Path) -> set[str]:
    result = _run([str(DVC), "status", "--json"], repo)
    assert result.returncode == 0, result.stderr
    import json

    return set(json.loads(result.stdout or "{}"))


def _edit_params(repo: Path, section: str, key: str, value: object) -> None:
    path = repo / "params.yaml"
    data = yaml.safe_load(path.read_text())
    data[section][key] = value
    path.write_text(yaml.safe_dump(data, sort_keys=False))


def test_every_stage_declares_params_that_exist() -> None:
    stages = yaml.safe_load((REPO_ROOT / "dvc.yaml").read_text())["stages"]
    fields = Params.model_fields
    for name, stage in stages.items():
        for key in stage.get("params", []):
            if isinstance(key, dict):  # a whole params file (the check stage)
                assert key == {"params.yaml": None}, f"{name}: {key}"
                continue
            head, *rest = str(key).split(".")
            assert head in fields, f"{name}: unknown params key {key}"
            assert head != "execution", f"{name}: execution.* must not invalidate outputs"
            if rest:
                section = fields[head].annotation
                assert rest[0] in section.model_fields, f"{name}: unknown params key {key}"


@pytest.mark.slow
def test_repro_then_param_change_reruns_what_declares_it(clone: Path) -> None:
    result = _run([str(DVC), "repro", "describe"], clone)  # check first
    assert result.returncode == 0, result.stdout + result.stderr
    assert (clone / "artifacts/descriptions/accepted.parquet").exists()
    assert "describe" not in _stale_stages(clone)

    again = _run([str(DVC), "repro", "describe"], clone)  # check first
    assert "didn't change, skipping" in again.stdout

    _edit_params(clone, "describe", "rouge_threshold", 0.7)
    stale = _stale_stages(clone)
    assert "describe" in stale

    _run(["git", "checkout", "params.yaml"], clone)
    shutil.copy2(REPO_ROOT / "params.yaml", clone / "params.yaml")
    assert "describe" not in _stale_stages(clone)
    _edit_params(clone, "layout", "wall_height_m", 3.0)
    assert "describe" not in _stale_stages(clone)
    shutil.copy2(REPO_ROOT / "params.yaml", clone / "params.yaml")


@pytest.mark.slow
def test_bad_params_stop_the_stage_with_one_line(clone: Path) -> None:
    _edit_params(clone, "describe", "rouge_threshold", 1.7)
    result = _run([sys.executable, "-m", "stages.describe"], clone)
    shutil.copy2(REPO_ROOT / "params.yaml", clone / "params.yaml")
    assert result.returncode == 2
    assert result.stderr.strip() == (
        "describe: describe.rouge_threshold: must be between 0 and 1, got 1.7")
