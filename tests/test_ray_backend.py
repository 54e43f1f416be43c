"""The ray backend: a small pipeline (describe, layout, grid, episodes) on a local Ray instance
writes the same bytes as the local process pool; results come in input order and a task's
error reaches the stage as its own exception type."""

from __future__ import annotations

from functools import partial
from pathlib import Path

import pytest

from pipeline.config import ExecutionParams, Params, parse_params
from pipeline.execution import map_ordered
from pipeline.paths import Artifacts
from stages import describe, episodes, grid, layout

ray = pytest.importorskip("ray", reason="the ray package is not installed")

from pipeline import ray_backend  # noqa: E402

RAY = {"workers": 2, "backend": "ray"}
STAGES = [describe, layout, grid, episodes]


def small_params(root: Path, execution: dict) -> Params:
    return parse_params({
        "seed": 11,
        "execution": execution,
        "describe": {"n_houses": 4, "llm": {"cache_dir": str(root / "llm")}},
        "layout": {"n_pictures": 1, "split": {"test_scene_types": 1, "valid_houses": 1}},
        "grid": {"n_pictures": 1},
        "sim": {"width": 96, "height": 96},
        "episodes": {"per_train_house": 1, "per_eval_house": 1, "n_pictures": 1},
    })


def outputs(root: Path) -> dict[str, bytes]:
    return {str(p.relative_to(root)): p.read_bytes()
            for p in sorted(root.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def local_ray():
    try:
        ray_backend.ensure_ray(ExecutionParams(**RAY))
    except Exception as exc:  # the sandbox may forbid what Ray's processes need
        pytest.skip(f"a local Ray instance cannot start here: {exc}")
    yield
    ray_backend.shutdown()


@pytest.mark.slow
def test_small_pipeline_same_bytes_on_ray(local_ray, tmp_path):
    roots = {}
    for name, execution in (("local", {"workers": 2}), ("ray", RAY)):
        root = tmp_path / name / "artifacts"
        params = small_params(tmp_path / name, execution)
        for stage in STAGES:
            stage.run(params, Artifacts(root))
        roots[name] = root
    local, on_ray = outputs(roots["local"]), outputs(roots["ray"])
    assert sorted(local) == sorted(on_ray)
    assert any(name.startswith("episodes/steps/part-") for name in local)
    for name in local:
        assert local[name] == on_ray[name], name
    # The checkpoints of the per-house stages are gone once the outputs are in place.
    for name in roots:
        assert not list((tmp_path / name / ".cache" / "checkpoints").glob("*/*")), name


def test_results_in_input_order_beyond_the_in_flight_bound(local_ray):
    items = list(range(40))  # more than IN_FLIGHT_PER_CPU x 2 CPUs
    got = list(map_ordered(partial(pow, exp=2), items, ExecutionParams(**RAY), "squares"))
    assert got == [i * i for i in items]


def test_a_task_error_is_the_original_exception(local_ray):
    with pytest.raises(ValueError, match="invalid literal"):
        list(map_ordered(partial(int, base=10), ["1", "x", "3"], ExecutionParams(**RAY)))


def test_no_items_start_no_tasks():
    assert list(ray_backend.map_ordered_ray(abs, [], ExecutionParams(**RAY))) == []
