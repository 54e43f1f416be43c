"""Zero false claims on a real pipeline build: describe to postprocess on a few houses, then the
independent checker (tests/truth/checker.py, which shares no code with the writer) recomputes
every claim of every sample from the grids, episodes and steps."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from pipeline.config import DEFAULT_PARAMS, load_params
from pipeline.paths import Artifacts
from stages import describe, episodes, grid, instruct, layout, postprocess
from tests.truth.checker import check


@pytest.mark.slow
def test_a_real_build_has_no_false_claim(tmp_path: Path) -> None:
    raw = yaml.safe_load(DEFAULT_PARAMS.read_text())
    raw["execution"]["workers"] = 1
    raw["describe"]["n_houses"] = 6
    raw["layout"]["split"] = {"test_scene_types": 1, "valid_houses": 1}
    raw["layout"]["n_pictures"] = raw["grid"]["n_pictures"] = raw["episodes"]["n_pictures"] = 0
    params_path = tmp_path / "params.yaml"
    params_path.write_text(yaml.safe_dump(raw, sort_keys=False))
    params = load_params(params_path)
    artifacts = Artifacts(tmp_path / "artifacts")
    for stage in (describe, layout, grid, episodes, instruct, postprocess):
        stage.run(params, artifacts)
    report = check(artifacts.root, params_path)
    assert report.false_total == 0, "\n".join(report.lines())
    assert report.count("postprocess", "post_moveahead_rule").claims > 0
    assert report.count("episodes", "done_target_pixels").claims > 10
    assert report.count("instruct", "zero_difference").claims > 0
    assert report.claims_total > 5000
