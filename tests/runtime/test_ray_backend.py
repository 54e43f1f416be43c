"""The ray backend: a small pipeline (describe, layout, grid, episodes) on a local Ray instance
writes the same bytes as the local process pool; results come in input order and a task's
error reaches the stage as its own exception type."""

from __future__ import annotations

from functools import partial
from pathlib import Path

import pytest

from pipeline.config import ExecutionParams
from pipeline.execution import map_ordered
from pipeline.paths import Artifacts
from stages import assets, describe, episodes, grid, layout
from tests.runtime.test_execution import Counted
from tests.support.tiny import TINY, make_params

ray = pytest.importorskip("ray", reason="the ray package is not installed")

from pipeline import ray_backend  # noqa: E402

# One Ray at a time on the machine: under `make test` this file and the Ray cluster's share a
# worker (tests/conftest.py).
pytestmark = pytest.mark.xdist_group("ray")
RAY = {"workers": 2, "backend": "ray"}
STAGES = [describe, assets, layout, grid, episodes]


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
def test_small_pipeline_same_bytes_on_ray(local_ray, tiny_run, tmp_path):
    """The session's tiny pipeline (local, one worker) rebuilt on Ray: the same bytes."""
    root = tmp_path / "artifacts"
    params = make_params(TINY, execution=RAY)
    for stage in STAGES:
        stage.run(params, Artifacts(root))
    for stage_dir in ("descriptions", "houses", "grid", "episodes"):
        local, on_ray = outputs(tiny_run.artifacts.root / stage_dir), outputs(root / stage_dir)
        assert sorted(local) == sorted(on_ray), stage_dir
        for name in local:
            assert local[name] == on_ray[name], f"{stage_dir}/{name}"
    assert any(name.startswith("steps/train-00000-of-") for name in outputs(root / "episodes"))
    # The checkpoints of the per-house stages are gone once the outputs are in place.
    assert not list((tmp_path / ".cache" / "checkpoints").glob("*/*"))


@pytest.mark.slow
def test_results_in_input_order_beyond_the_in_flight_bound(local_ray):
    items = list(range(40))  # more than IN_FLIGHT_PER_CPU x 2 CPUs
    got = list(map_ordered(partial(pow, exp=2), items, ExecutionParams(**RAY), "squares"))
    assert got == [i * i for i in items]


@pytest.mark.slow
def test_a_task_error_is_the_original_exception(local_ray):
    with pytest.raises(ValueError, match="invalid literal"):
        list(map_ordered(partial(int, base=10), ["1", "x", "3"], ExecutionParams(**RAY)))


def test_no_items_start_no_tasks():
    assert list(ray_backend.map_ordered_ray(abs, [], ExecutionParams(**RAY))) == []


@pytest.mark.slow
def test_items_are_read_only_as_tasks_are_submitted(local_ray):
    source = Counted(100)
    limit = int(ray.cluster_resources()["CPU"]) * ray_backend.IN_FLIGHT_PER_CPU
    results = map_ordered(partial(pow, exp=2), iter(source), ExecutionParams(**RAY))
    for k, result in enumerate(results, start=1):
        assert result == (k - 1) ** 2
        assert source.taken <= min(100, k + limit), (k, source.taken)


def _defined_in_main(item: int) -> int:
    return item


_defined_in_main.__module__ = "__main__"  # as a stage module's function under `python -m`


def test_work_defined_in_main_is_refused_with_the_fix() -> None:
    with pytest.raises(ray_backend.RayBackendError, match="importable module"):
        ray_backend.require_importable(partial(_defined_in_main))
    ray_backend.require_importable(partial(pow, exp=2))
