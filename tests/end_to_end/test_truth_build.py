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
