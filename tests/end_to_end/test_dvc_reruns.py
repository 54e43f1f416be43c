"""What a code change reruns, as `dvc status` tells it: each stage's deps are its import
closure (tests/end_to_end/test_dvc_deps.py), so a change to the renderer's kernels reruns only
the stages that draw frames, and a change to the top-down plan only those that draw plans.
Real DVC, on a copy of the tree whose lock records every stage as built (placeholder outputs:
only the deps matter)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from tests.support.dvc_repo import dvc, isolated_env, make_repo, run

# The stages that render frames of a house (the episodes' steps, the agents' observations).
DRAW_FRAMES = {"episodes", "eval"}


def _outputs(stage: dict) -> list[str]:
    paths = [*stage.get("outs", []), *stage.get("metrics", []), *stage.get("plots", [])]
    return [p if isinstance(p, str) else next(iter(p)) for p in paths]


def _placeholders(repo: Path) -> None:
    """Every declared output, as a small file (a name with a suffix) or a folder of one."""
    for stage in yaml.safe_load((repo / "dvc.yaml").read_text())["stages"].values():
        for rel in _outputs(stage):
            path = repo / rel
            if path.suffix:
                path.parent.mkdir(parents=True, exist_ok=True)
                path.write_text("placeholder\n")
            else:
                path.mkdir(parents=True, exist_ok=True)
                (path / "placeholder").write_text("placeholder\n")


def _changed(repo: Path, env: dict[str, str]) -> set[str]:
    return set(json.loads(dvc(["status", "--json"], repo, env) or "{}"))


@pytest.fixture(scope="module")
def built(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, str]]:
    tmp = tmp_path_factory.mktemp("reruns")
    env = isolated_env(tmp)
    repo = make_repo(tmp / "repo", {}, env)
    dvc(["init", "-q", "-f"], repo, env)
    _placeholders(repo)
    dvc(["commit", "-f", "-q"], repo, env)  # the lock: every stage built from this tree
    assert _changed(repo, env) == set()
    return repo, env


def _touch(repo: Path, env: dict[str, str], rel: str) -> set[str]:
    """The stages `dvc status` reports after a comment is added to `rel` (then undone)."""
    path = repo / rel
    original = path.read_text()
    path.write_text(original + "# a change\n")
    try:
        return _changed(repo, env)
    finally:
        path.write_text(original)


@pytest.mark.slow
@pytest.mark.parametrize("kernel", ["pipeline/sim/kernels.py", "pipeline/sim/raster/render.py",
                                    "pipeline/sim/raster/scene.py",
                                    "pipeline/sim/shading.py"])
def test_a_renderer_change_reruns_only_the_stages_that_draw_frames(built, kernel):
    repo, env = built
    assert _touch(repo, env, kernel) == DRAW_FRAMES


@pytest.mark.slow
def test_a_change_to_the_plan_picture_reruns_the_stages_that_draw_plans(built):
    repo, env = built
    assert _touch(repo, env, "pipeline/pictures/house.py") == {"layout", "grid", "episodes",
                                                               "publish"}
    assert _touch(repo, env, "pipeline/pictures/house_files.py") == {"layout"}
    run(["git", "status", "--short"], repo, env)  # the tree is as it was
    assert _changed(repo, env) == set()
