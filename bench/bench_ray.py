"""The same sample on the local backend and on a 2-node Ray cluster, side by side.

The cluster is started as a user starts one (tests/support/ray_cluster.py: `ray start --head`
holding no CPUs, two worker nodes of one CPU each that see none of the driver's files, joined
through `execution.ray_address`); the local backend runs a pool of as many workers (2). Each of
layout, grid and episodes runs in its own process (`python -m stages.<name>`, as dvc runs it), local
then Ray, on the sample's houses; the Ray run's extra wall time over the local one, divided by
the houses, is the overhead per house (joining, shipping the code and the asset library once,
and each task's round trip). The outputs are compared byte for byte.

    .venv/bin/python -m bench.bench_ray [--houses 8]

Uses the repository's built asset library (artifacts/assets) when there is one, else none
(`assets.library: procedural`). Writes bench/results/ray.json.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import tempfile
from pathlib import Path

from bench.common import run_measured, stage_command, tree_digests, write_params
from pipeline.config import REPO_ROOT, Params
from pipeline.paths import Artifacts
from tests.support.ray_cluster import Cluster
from tests.support.tiny import make_params

STAGES = ("layout", "grid", "episodes")
WORKERS = 2
RESULTS = REPO_ROOT / "bench" / "results" / "ray.json"


def _params(houses: int, library: bool, execution: dict) -> Params:
    overlay = {"describe": {"n_houses": houses, "spare_fraction": 0.0},
               "layout": {"n_pictures": 0}, "grid": {"n_pictures": 0},
               "episodes": {"n_pictures": 0}, "execution": execution}
    if not library:
        overlay["assets"] = {"library": "procedural"}
    return make_params(**overlay)


def _prepare(root: Path, params: Params, library: Path | None) -> None:
    """describe, and the asset library (linked) under root."""
    params_path = write_params(root.parent / "params-prepare.yaml", params)
    run_measured(stage_command("describe", params_path, root))
    if library is not None:
        (root / "assets").parent.mkdir(parents=True, exist_ok=True)
        (root / "assets").symlink_to(library.resolve(), target_is_directory=True)
    else:
        run_measured(stage_command("assets", params_path, root))


def run(houses: int, library: Path | None = None) -> dict:
    """The side by side on `houses` houses drawn from `library` (default: the repository's
    built one, if any)."""
    if library is None and (Artifacts().assets / "index.parquet").is_file():
        library = Artifacts().assets
    work = Path(tempfile.mkdtemp(prefix="bench-ray-"))
    hidden = [work, REPO_ROOT / "artifacts", REPO_ROOT / ".cache"]
    cluster = Cluster(hidden=hidden + ([library.resolve()] if library else []))
    roots = {"local": work / "local" / "artifacts", "ray": work / "ray" / "artifacts"}
    try:
        cluster.start_head()
        for _ in range(WORKERS):
            cluster.add_worker(cpus=1)
        executions = {"local": {"workers": WORKERS, "backend": "local"},
                      "ray": {"workers": WORKERS, "backend": "ray",
                              "ray_address": cluster.address}}
        for name, root in roots.items():
            _prepare(root, _params(houses, library is not None, executions[name]), library)
        rows = []
        for stage in STAGES:
            row: dict = {"stage": stage, "houses": houses}
            for name, root in roots.items():
                params_path = write_params(root.parent / f"params-{stage}.yaml",
                                           _params(houses, library is not None,
                                                   executions[name]))
                env = {"RAY_AUTH_TOKEN": cluster.env["RAY_AUTH_TOKEN"],
                       "DIVSCENE_NO_PROGRESS": "1"}
                measured = run_measured(stage_command(stage, params_path, root), env=env)
                row[f"{name}_wall_s"] = round(measured.wall_s, 2)
            row["overhead_s"] = round(row["ray_wall_s"] - row["local_wall_s"], 2)
            row["overhead_per_house_s"] = round(row["overhead_s"] / houses, 3)
            rows.append(row)
        same = (tree_digests(roots["local"], exclude=("assets", "descriptions"))
                == tree_digests(roots["ray"], exclude=("assets", "descriptions")))
    finally:
        cluster.stop()
        shutil.rmtree(work, ignore_errors=True)
    return {"houses": houses, "workers": WORKERS, "library": library is not None,
            "load_average_1min_after": round(os.getloadavg()[0], 2),
            "isolation": cluster.isolation, "same_bytes": same, "stages": rows}


def table(result: dict) -> str:
    lines = [f"{result['houses']} houses, {result['workers']} local workers vs 2 Ray worker "
             f"nodes of 1 CPU (worker isolation: {result['isolation']}; outputs byte-identical: "
             f"{result['same_bytes']})", "",
             "| stage | local wall s | Ray wall s | overhead s | per house s |",
             "|---|---|---|---|---|"]
    for row in result["stages"]:
        lines.append(f"| {row['stage']} | {row['local_wall_s']} | {row['ray_wall_s']} | "
                     f"{row['overhead_s']} | {row['overhead_per_house_s']} |")
    return "\n".join(lines)


def main() -> int:
    parser = argparse.ArgumentParser(prog="bench.bench_ray")
    parser.add_argument("--houses", type=int, default=8)
    args = parser.parse_args()
    os.environ.setdefault("DIVSCENE_NO_PROGRESS", "1")
    result = run(args.houses)
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(result, indent=2) + "\n")
    print(table(result))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
