"""bench/paper_table.py: a build's metrics into docs/results.md's table beside the paper."""

from __future__ import annotations

import json
import re
from pathlib import Path

from bench.paper_table import (
    AGENTS_END,
    AGENTS_START,
    END,
    START,
    agents_table,
    collect,
    table,
    write_doc,
)


def _metrics(root: Path) -> None:
    share = {"MoveAhead": 75.0, "RotateLeft": 8.0, "RotateRight": 8.0, "Done": 9.0}
    episodes = {
        "houses_per_split": {"train": 3, "validation": 1}, "episodes": 10,
        "distinct_target_types": 9, "steps": 115,
        "actions_per_episode": {"mean": 11.5}, "turns_per_episode": {"mean": 1.6},
        "episodes_opening_with_a_turn": 0,
        "start_distance_steps": {"mean": 8.5, "min": 5, "max": 12},
        "action_distribution": {a: {"share_pct": v} for a, v in share.items()},
        "done_target_pixels": {"median": 6191.0, "min": 120.0}, "done_target_cut_at_edge": 3,
        "done_target_silhouette_share": {"median": 0.97, "min": 0.61},
    }
    post = {"moveahead_keep": 0.25, "actions_after": {},
            "actions_after_per_split": {"train": {"MoveAhead": {"share_pct": 49.0},
                                                  "Done": {"share_pct": 20.0}}}}
    random = {"splits": {"validation": {"sr": 12.5, "spl": 12.0, "sel": 11.5, "episodes": 8},
                         "test": {"sr": 6.25, "spl": 6.0, "sel": 5.5, "episodes": 16}}}
    for path, data in (("episodes", episodes), ("postprocess", post),
                       ("eval/random", random)):
        (root / path).mkdir(parents=True)
        (root / path / "metrics.json").write_text(json.dumps(data))


def test_collect_and_table(tmp_path: Path) -> None:
    _metrics(tmp_path)
    figures = collect(tmp_path)
    assert figures["houses"] == 4 and figures["done_cut_pct"] == 30.0
    text = table(figures, figures)
    assert "| turns per episode (mean) | about 1.7 | 1.60 | 1.60 |" in text
    assert "49.00 / 0.00 / 0.00 / 20.00" in text
    assert "k % 4 == 1 (keep 0.25)" in text
    assert "| houses train / validation / test | 4,506 / 27 / 81 | 3 / 1 / 0 | 3 / 1 / 0 |" in text
    assert "12.5 / 6.25 (8 / 16)" in text
    assert "Done frame shows (median; min) |  | 0.97; 0.61 | 0.97; 0.61 |" in text
    del figures["done_share"]  # a build from before the share was measured
    assert "Done frame shows (median; min) |  | 0.97; 0.61 |  |" in table(collect(tmp_path),
                                                                        figures)
    doc = tmp_path / "results.md"
    doc.write_text(f"before\n{START}\nold\n{END}\nafter\n")
    write_doc(text, doc)
    assert doc.read_text() == f"before\n{START}\n{text}\n{END}\nafter\n"


def test_the_agents_table_says_what_the_paper_table_says(tmp_path: Path) -> None:
    """The random agent's SR appears in both tables of docs/results.md; both come from one metrics
    file."""
    _metrics(tmp_path)
    agents = agents_table(tmp_path)
    assert "| random | 9.26 / 8.19 / 9.26 | 12.5 / " in agents
    assert "| 6.79 / 5.77 / 6.79 | 6.25 / " in agents
    papers = table(collect(tmp_path), None)
    assert "12.5 / 6.25 (8 / 16)" in papers


def test_the_results_tables_agree_on_the_random_agent() -> None:
    from pipeline.config import REPO_ROOT

    results = (REPO_ROOT / "docs" / "results.md").read_text()
    paper_rows = results.split(START)[1].split(END)[0]
    sr = re.search(r"random agent SR, validation / test \(%; episodes\) \| [^|]+ \| "
                   r"([\d.]+) / ([\d.]+) \(", paper_rows)
    agents = results.split(AGENTS_START)[1].split(AGENTS_END)[0]
    row = next(line for line in agents.splitlines() if line.startswith("| random |"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert sr and cells[2].split(" / ")[0] == sr[1] and cells[4].split(" / ")[0] == sr[2], (
        sr and sr.groups(), cells)
