"""The episodes and instruction-data figures beside the paper's, from the stages' metrics.

    python -m bench.paper_table collect ARTIFACTS OUT.json   # one build's figures, kept in git
    python -m bench.paper_table table [--sample OUT.json] [--artifacts artifacts] [--write]

`collect` reads a build's metrics.json files (episodes, postprocess, eval/random) into one small
JSON, so a build that is not kept (the 240-house sample) still feeds docs/results.md. `table` prints
the markdown table for the default build (`--artifacts`) and, with `--sample`, a collected one
beside it; `--write` writes it into docs/results.md between the `paper-table` markers instead.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from schemas.vocab import EVAL_SPLITS, SPLITS

ACTIONS = ("MoveAhead", "RotateLeft", "RotateRight", "Done")
RESULTS_DOC = Path(__file__).resolve().parents[1] / "docs" / "results.md"
START, END = "<!-- paper-table:start -->", "<!-- paper-table:end -->"
# The agents' table, from the same eval metrics, so its numbers are the paper table's.
AGENTS_START, AGENTS_END = "<!-- agents-table:start -->", "<!-- agents-table:end -->"
AGENTS = ("oracle", "random")
# The paper (section 3 and its appendix table of action shares) and the DivScene release's code
# (sample_data/generate_trajectories.py: starts 5-12 grid steps, at most 20 actions, the agent
# facing its first step; its released trajectories turn about 1.7 times an episode).
PAPER = {
    "houses": "4,506 / 27 / 81",
    "episodes": "22,962",
    "target_types": "5,707",
    "frames": "about 284,000",
    "actions_per_episode": "about 12",
    "turns_per_episode": "about 1.7",
    "opening_turn_pct": "0 (faces its first step)",
    "start_distance": "5-12",
    "before": "77.94 / 6.89 / 6.87 / 8.30",
    "after": "49.32 / 15.72 / 15.72 / 19.24",
    "moveahead_kept": "1st, 5th, 9th, ...",
    "done_pixels": "",
    "done_cut_pct": "",
    "done_share": "",
    "random_sr": "9.26 / 6.79",
}
ROWS = [
    ("houses", "houses train / validation / test"),
    ("episodes", "episodes"),
    ("target_types", "distinct target types"),
    ("frames", "frames (steps)"),
    ("actions_per_episode", "actions per episode, Done included (mean)"),
    ("turns_per_episode", "turns per episode (mean)"),
    ("opening_turn_pct", "episodes opening with a turn (%)"),
    ("start_distance", "start to goal, grid steps (mean; min-max)"),
    ("before", "MoveAhead / RotateLeft / RotateRight / Done, before post-processing (%)"),
    ("after", "the same, train after post-processing (%)"),
    ("moveahead_kept", "MoveAheads kept in train"),
    ("done_pixels", "target pixels in the Done frame (median; min)"),
    ("done_cut_pct", "Done frames with the target cut by the frame's edge (%)"),
    ("done_share", "share of the target's silhouette the Done frame shows (median; min)"),
    ("random_sr", "random agent SR, validation / test (%; episodes)"),
]


def _read(path: Path) -> dict:
    try:
        return json.loads(path.read_text())
    except FileNotFoundError:
        sys.exit(f"paper_table: {path}: missing (build it first)")


def collect(artifacts: Path) -> dict:
    """The figures of one build, from its metrics.json files."""
    episodes = _read(artifacts / "episodes" / "metrics.json")
    post = _read(artifacts / "postprocess" / "metrics.json")
    random = _read(artifacts / "eval" / "random" / "metrics.json")
    houses = sum(episodes["houses_per_split"].values())
    n = episodes["episodes"] or 1
    train_after = post.get("actions_after_per_split", {}).get("train", post["actions_after"])
    return {
        "houses": houses,
        "houses_per_split": episodes["houses_per_split"],
        "episodes": episodes["episodes"],
        "target_types": episodes["distinct_target_types"],
        "frames": episodes["steps"],
        "actions_per_episode": episodes["actions_per_episode"]["mean"],
        "turns_per_episode": episodes["turns_per_episode"]["mean"],
        "opening_turn_pct": round(100 * episodes["episodes_opening_with_a_turn"] / n, 2),
        "start_distance": episodes["start_distance_steps"],
        "before": {a: episodes["action_distribution"][a]["share_pct"] for a in ACTIONS},
        "after": {a: train_after.get(a, {}).get("share_pct", 0.0) for a in ACTIONS},
        "moveahead_keep": post["moveahead_keep"],
        "done_pixels": episodes["done_target_pixels"],
        "done_cut_pct": round(100 * episodes["done_target_cut_at_edge"] / n, 2),
        "done_share": episodes.get("done_target_silhouette_share"),
        "random_sr": {s: (random["splits"][s]["sr"], random["splits"][s]["episodes"])
                      for s in EVAL_SPLITS if s in random["splits"]},
    }


def _cells(f: dict) -> dict[str, str]:
    sr = f["random_sr"]
    keep = f["moveahead_keep"]
    rate = round(1 / keep) if keep else 0
    split = f["houses_per_split"]
    return {
        "houses": " / ".join(f"{split.get(s, 0):,}" for s in SPLITS),
        "episodes": f"{f['episodes']:,}",
        "target_types": f"{f['target_types']:,}",
        "frames": f"{f['frames']:,}",
        "actions_per_episode": f"{f['actions_per_episode']:.2f}",
        "turns_per_episode": f"{f['turns_per_episode']:.2f}",
        "opening_turn_pct": f"{f['opening_turn_pct']:g}",
        "start_distance": (f"{f['start_distance']['mean']:.2f}; "
                           f"{f['start_distance']['min']:g}-{f['start_distance']['max']:g}"),
        "before": " / ".join(f"{f['before'][a]:.2f}" for a in ACTIONS),
        "after": " / ".join(f"{f['after'][a]:.2f}" for a in ACTIONS),
        "moveahead_kept": f"k % {rate} == 1 (keep {keep:g})",
        "done_pixels": f"{f['done_pixels']['median']:,.0f}; {f['done_pixels']['min']:,.0f}",
        "done_cut_pct": f"{f['done_cut_pct']:g}",
        # builds before the share was measured have none
        "done_share": (f"{f['done_share']['median']:.2f}; {f['done_share']['min']:.2f}"
                       if f.get("done_share") else ""),
        "random_sr": " / ".join(f"{sr[s][0]:g}" for s in EVAL_SPLITS if s in sr)
                     + " (" + " / ".join(str(sr[s][1]) for s in EVAL_SPLITS if s in sr)
                     + ")",
    }


def table(default: dict, sample: dict | None) -> str:
    columns = [("paper", PAPER), (f"ours, default ({default['houses']} houses)",
                                  _cells(default))]
    if sample is not None:
        label = sample.get("label", f"{sample['houses']} houses")  # a kept build: says when
        title = sample.get("title", "full-scale-shaped sample")  # "full scale" for a full build
        columns.append((f"ours, {title} ({label})", _cells(sample)))
    lines = ["| | " + " | ".join(name for name, _ in columns) + " |",
             "|---" * (len(columns) + 1) + "|"]
    for key, label in ROWS:
        lines.append(f"| {label} | " + " | ".join(c[key] for _, c in columns) + " |")
    return "\n".join(lines)


def agents_table(artifacts: Path) -> str:
    """SR / SPL / SEL (%) of each agent the eval stage ran, per split, the paper's Random row
    beside ours (prompts/paper.yaml)."""
    from pipeline.paper import random_agent

    paper = random_agent()
    lines = ["| agent | " + " | ".join(f"{s} (paper) | {s} (ours, default)" for s in EVAL_SPLITS)
             + " |", "|---" * (1 + 2 * len(EVAL_SPLITS)) + "|"]
    for agent in AGENTS:
        path = artifacts / "eval" / agent / "metrics.json"
        if not path.exists():
            continue
        splits = _read(path)["splits"]
        cells = []
        for split in EVAL_SPLITS:
            mine = splits.get(split)
            theirs = paper.get(split) if agent == "random" else None
            cells.append(" / ".join(f"{theirs[k]:g}" for k in ("sr", "spl", "sel"))
                         if theirs else "")
            cells.append(" / ".join(f"{mine[k]:g}" for k in ("sr", "spl", "sel"))
                         + f" ({mine['episodes']} episodes)" if mine else "")
        lines.append(f"| {agent} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def write_doc(text: str, doc: Path = RESULTS_DOC, start: str = START, end: str = END) -> None:
    content = doc.read_text()
    if start not in content or end not in content:
        sys.exit(f"paper_table: {doc}: no {start} ... {end} markers")
    head, rest = content.split(start, 1)
    _, tail = rest.split(end, 1)
    doc.write_text(f"{head}{start}\n{text}\n{end}{tail}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="bench.paper_table")
    sub = parser.add_subparsers(dest="command", required=True)
    c = sub.add_parser("collect")
    c.add_argument("artifacts", type=Path)
    c.add_argument("out", type=Path)
    t = sub.add_parser("table")
    t.add_argument("--artifacts", type=Path, default=Path("artifacts"))
    t.add_argument("--sample", type=Path)
    t.add_argument("--write", action="store_true")
    args = parser.parse_args(argv)
    if args.command == "collect":
        args.out.write_text(json.dumps(collect(args.artifacts), indent=1, sort_keys=True) + "\n")
        return 0
    sample = json.loads(args.sample.read_text()) if args.sample else None
    text = table(collect(args.artifacts), sample)
    agents = agents_table(args.artifacts)
    if args.write:
        write_doc(text)
        write_doc(agents, start=AGENTS_START, end=AGENTS_END)
    else:
        print(f"{text}\n\n{agents}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
