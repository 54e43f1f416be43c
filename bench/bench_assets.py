"""The `assets` stage on the real libraries of params.yaml (the Debian packages, fetched into
the cache first if need be, so the fetch is not timed): wall time, CPU time of the whole process
tree, peak memory and models per second, on all cores and on 1 worker, with the outputs compared
byte for byte. The stage runs in every fresh `make repro`, so its cost is paid once per build.

    .venv/bin/python -m bench.bench_assets

Writes bench/results/assets.json.
"""

from __future__ import annotations

import json
import tempfile
from pathlib import Path

from bench.common import machine_info, run_measured, stage_command, tree_digests, write_params
from pipeline.assets.sources import library_files
from pipeline.config import REPO_ROOT, load_params

RESULTS = Path(__file__).parent / "results" / "assets.json"


def run(workers: int, root: Path) -> dict:
    params = load_params()
    params = params.model_copy(update={"execution": params.execution.model_copy(
        update={"workers": workers})})
    path = write_params(root / "params.yaml", params)
    m = run_measured(stage_command("assets", path, root / "artifacts"))
    metrics = json.loads((root / "artifacts" / "assets" / "metrics.json").read_text())
    models = metrics["models"] + metrics["rejected"]
    return {"workers": workers, "wall_s": round(m.wall_s, 1), "cpu_s": round(m.cpu_s, 1),
            "cores_used": round(m.cpu_s / m.wall_s, 2), "peak_tree_mb": round(m.peak_tree_mb),
            "models": models, "models_per_cpu_s": round(models / m.cpu_s, 2),
            "projected_wall_s_on_2_idle_cores": round(m.cpu_s / 2, 1)}


def main() -> int:
    settings = load_params().assets
    library_files(settings.sources, REPO_ROOT / settings.cache_dir)  # fetched, not timed
    with tempfile.TemporaryDirectory(prefix="divscene-bench-assets-") as tmp:
        work = Path(tmp)
        rows = [run(0, work / "all"), run(1, work / "one")]
        same = (tree_digests(work / "all" / "artifacts" / "assets")
                == tree_digests(work / "one" / "artifacts" / "assets"))
    result = {"machine": machine_info(), "runs": rows, "outputs_identical": same}
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(result, indent=2, sort_keys=True) + "\n")
    print(json.dumps(result, indent=2, sort_keys=True))
    return 0 if same else 1


if __name__ == "__main__":
    raise SystemExit(main())
