"""Shared test factories and the one tiny pipeline that test files reuse instead of each
building their own upstream (tests/conftest.py makes `tiny_run` a session fixture).

- `make_params(base, **sections)`: params.yaml's defaults with nested overrides merged in.
- `build_tiny_run`: describe -> layout -> grid -> episodes -> instruct -> postprocess on a few
  houses with small frames (`TINY`), into a temporary artifacts root.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest

from pipeline.config import Params, parse_params
from pipeline.paths import Artifacts, pipeline_stages
from pipeline.profile import deep_merge


def make_params(base: dict[str, Any] | None = None, **sections: Any) -> Params:
    """Validated params: the defaults, then `base`, then each keyword section merged in."""
    return parse_params(deep_merge(base or {}, sections))


# The tiny pipeline: a few houses (every split), small frames, one worker.
TINY = {
    "describe": {"n_houses": 6, "spare_fraction": 0.0},
    "assets": {"library": "procedural"},
    "layout": {"n_pictures": 1, "split": {"test_scene_types": 1, "valid_houses": 1}},
    "grid": {"n_pictures": 1},
    "sim": {"width": 128, "height": 128},
    "episodes": {"per_train_house": 2, "per_eval_house": 1, "n_pictures": 1},
    "execution": {"workers": 1},
}
# dvc.yaml's stages from describe to postprocess (check needs no run; eval and publish are
# tested on their own)
_STAGES = pipeline_stages()
TINY_STAGES = _STAGES[_STAGES.index("describe"):_STAGES.index("postprocess") + 1]


def procedural_assets(artifacts: Artifacts) -> None:
    """The assets stage's outputs with no library (an empty index), which layout requires."""
    import stages.assets

    stages.assets.run(make_params({"assets": {"library": "procedural"}}), artifacts)


@dataclass(frozen=True)
class TinyRun:
    params: Params
    artifacts: Artifacts
    metrics: dict[str, dict]  # stage -> the metrics its run returned


def build_tiny_run(tmp_path_factory: pytest.TempPathFactory) -> TinyRun:
    """The tiny pipeline's stages run in process into a fresh temporary artifacts root."""
    import importlib

    params = make_params(TINY)
    artifacts = Artifacts(Path(tmp_path_factory.mktemp("tiny")) / "artifacts")
    metrics = {}
    for stage in TINY_STAGES:
        metrics[stage] = importlib.import_module(f"stages.{stage}").run(params, artifacts)
    return TinyRun(params, artifacts, metrics)
