"""Nothing lost, nothing leaked: metrics as numbers, params rules as a whole, one-line errors."""

from __future__ import annotations

import json

from pipeline.progress import numeric_metrics, write_metrics


def test_metrics_files_hold_numbers_only(tmp_path) -> None:
    data = {"agent": "random", "sr": 5.0, "done": True, "paper_random": {"test": {"sr": 6.79}},
            "splits": {"test": {"sr": 1, "note": "x", "paper": 3}, "empty": {"name": "y"}},
            "missing": None}
    assert numeric_metrics(data) == {"sr": 5.0, "done": 1, "splits": {"test": {"sr": 1}}}
    written = write_metrics(tmp_path / "m.json", data)
    assert json.loads((tmp_path / "m.json").read_text()) == written == numeric_metrics(data)
