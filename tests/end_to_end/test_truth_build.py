"""Zero false claims on a real pipeline build: the session's tiny pipeline (describe to
postprocess on a few houses, tests/support/tiny.py), then the independent checker
(tests/truth/checker.py, which shares no code with the writer) recomputes every claim of every
sample from the grids, episodes and steps."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from pipeline.parquet import count_rows
from tests.truth.checker import check


@pytest.mark.slow
def test_a_real_build_has_no_false_claim(tiny_run, tmp_path: Path) -> None:
    params_path = tmp_path / "params.yaml"  # the checker reads params as a user's file
    params_path.write_text(yaml.safe_dump(tiny_run.params.model_dump(mode="json"),
                                          sort_keys=False))
    report = check(tiny_run.artifacts.root, params_path)
    assert report.false_total == 0, "\n".join(report.lines())
    assert report.count("postprocess", "post_moveahead_rule").claims > 0
    episodes = count_rows(tiny_run.artifacts.episodes / "episodes.parquet")
    assert report.count("episodes", "done_target_pixels").claims == episodes > 0  # each Done
    assert report.count("instruct", "zero_difference").claims > 0
    assert report.claims_total > 2000


@pytest.mark.slow
def test_a_real_build_has_unambiguous_targets_seen_whole(tiny_run, tmp_path: Path) -> None:
    """tests/truth/targets.py (no code shared with the episodes writer or the raster renderer,
    its frames drawn again with TinyRenderer): every episode recording its target's class as the
    checker finds it from the house JSON (rule "alike"),
    every start in the target's room and out of range of every object of its class, every Done
    frame showing the target on at least
    episodes.min_target_pixels and most of its silhouette."""
    import json

    from tests.truth import targets

    params_path = tmp_path / "params.yaml"
    params_path.write_text(yaml.safe_dump(tiny_run.params.model_dump(mode="json"),
                                          sort_keys=False))
    out = tmp_path / "targets.json"
    assert targets.main([str(tiny_run.artifacts.root), "--params", str(params_path),
                         "--out", str(out)]) == 0
    report = json.loads(out.read_text())
    assert report["episodes"] > 0
    assert report["ambiguous_targets"] == report["episodes_without_rule"] == 0
    assert report["starts_outside_target_room"] == 0
    assert report["starts_in_range_of_class"] == 0  # episodes.start_beyond_class_range
    assert report["done_pixels_min"] >= tiny_run.params.episodes.min_target_pixels
    # TinyRenderer's pixels differ from the raster's by a few at edges: a little slack
    assert report["tiny_share_min"] >= tiny_run.params.episodes.min_target_share - 0.05
