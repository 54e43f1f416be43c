"""Stage `layout`: one house per accepted description (floor plan, doors, windows, walls,
furniture), split into train / validation / test.

Writes artifacts/houses/houses.parquet (HouseRow), rejected.parquet (Rejection: unplaceable
objects and rejected houses), pictures/ (PNG + GLB of the first `layout.n_pictures` houses) and
metrics.json. See pipeline/layout/house.py.
"""

from __future__ import annotations

import sys
from functools import partial
from pathlib import Path

from pipeline.checkpoint import Checkpoint
from pipeline.config import LayoutParams, Params
from pipeline.execution import reusing_workers
from pipeline.headline import write_stage_headline
from pipeline.io import atomic_dir
from pipeline.layout.body import Body
from pipeline.layout.house import house_id_for
from pipeline.layout.planner.metrics import PlannerShares
from pipeline.layout.planner.plan import PlannerStopped
from pipeline.layout.splits import assign_splits
from pipeline.layout.stats import LayoutStats
from pipeline.layout_run import check_unique_ids, layout_metrics, with_splits
from pipeline.layout_task import build_one, matcher
from pipeline.parquet import RecordFileError, RecordWriter, iter_records, write_records
from pipeline.paths import METRICS_FILE, REJECTED_FILE, Artifacts
from pipeline.pictures.house_files import write_pictures
from pipeline.progress import track, write_metrics
from pipeline.scene.catalogue import CatalogueError, load_catalogue
from pipeline.scene.library import INDEX_FILE as LIBRARY_INDEX
from schemas.description import Description
from schemas.house import HouseRow
from schemas.rejection import Rejection
from stages.common import StageError, run_stage

ROWS_PER_GROUP = 64  # house_json is large


def _read_descriptions(path: Path) -> list[Description]:
    """The accepted descriptions, their ids checked (pipeline/layout_run.py)."""
    try:
        descriptions = list(iter_records(path, Description))
    except RecordFileError as exc:
        raise StageError(str(exc)) from None
    check_unique_ids(descriptions, path)
    return descriptions


def run(params: Params, artifacts: Artifacts) -> dict:
    descriptions = _read_descriptions(artifacts.accepted_file)
    _require_library_index(artifacts.assets)
    try:
        load_catalogue()
    except CatalogueError as exc:
        raise StageError(f"object catalogue: {exc}") from None
    out = artifacts.stage_dir("houses")
    unsplit = out / "houses.unsplit.parquet"
    items = [(house_id_for(i), d) for i, d in enumerate(descriptions)]
    assets_dir = str(artifacts.assets)
    library = matcher(params.layout, assets_dir)  # once here: a bad index fails before work
    fn = partial(build_one, params=params.layout, run_seed=params.seed,
                 body=Body.from_params(params),
                 assets_dir=assets_dir)
    checkpoint = Checkpoint.for_stage("layout", params, artifacts)
    rejections: list[Rejection] = []
    keys: list[tuple[str, str]] = []
    # The first n_houses descriptions, then spares in their order for houses that failed.
    wanted = min(params.describe.n_houses, len(items))
    pending, spares = items[:wanted], items[wanted:]
    n_spares_used = 0
    with RecordWriter(unsplit, HouseRow, rows_per_group=ROWS_PER_GROUP) as writer:
        with reusing_workers():  # the spares' pass on the first pass's warm workers
            while pending:
                try:
                    for row, rejected in checkpoint.map(fn, pending, _house_id, params.execution,
                                                        "layout", files=[assets_dir]):
                        if row is not None:
                            writer.write(row)
                            keys.append((row.house_id, row.scene_type))
                        rejections.extend(rejected)
                except PlannerStopped as exc:
                    raise StageError(str(exc)) from None
                missing = wanted - len(keys)
                pending, spares = spares[:missing], spares[missing:]
                n_spares_used += len(pending)
    splits = assign_splits(keys, params.layout.split, params.seed)
    shares = PlannerShares()
    stats = LayoutStats()
    _write_split(unsplit, artifacts.houses_file, splits, stats, shares)
    unsplit.unlink()
    for rejection in rejections:
        stats.add_rejection(rejection, splits.get(rejection.house_id or ""))
    write_records(out / REJECTED_FILE, Rejection, rejections)
    _write_pictures(artifacts.houses_file, out / "pictures", params.layout, assets_dir)
    metrics = layout_metrics(stats, library, shares, params.layout, {
        "descriptions": len(descriptions), "houses_wanted": wanted, "houses": len(keys),
        "spare_descriptions_used": n_spares_used, "spare_descriptions_left": len(spares)})
    requests = metrics["split_requests"]
    if requests["capped"]:
        print(f"layout: {len(keys)} houses: each evaluation split capped at "
              f"{requests['eval_cap']} houses (a quarter), fewer than layout.split asks",
              file=sys.stderr)
    metrics = write_metrics(out / METRICS_FILE, metrics)
    write_stage_headline("layout", out, metrics)
    checkpoint.finish()
    return metrics


def _require_library_index(assets: Path) -> None:
    """The assets stage's index, even an empty one (assets.library: procedural): without it
    every object would silently keep its procedural shape."""
    if not (assets / LIBRARY_INDEX).is_file():
        raise StageError(f"{assets / LIBRARY_INDEX}: missing; run the assets stage first "
                         "(`dvc repro assets`; `assets.library: procedural` for no library)")


def _house_id(item: tuple[str, Description]) -> str:
    return item[0]


def _write_split(src: Path, dst: Path, splits: dict[str, str], stats: LayoutStats,
                 shares: PlannerShares) -> None:
    """Copy the houses with their splits filled in (pipeline/layout_run.py with_splits)."""
    with RecordWriter(dst, HouseRow, rows_per_group=ROWS_PER_GROUP) as writer:
        rows = track(iter_records(src, HouseRow), "splits", total=len(splits))
        for row in with_splits(rows, splits, stats, shares):
            writer.write(row)


def _write_pictures(houses: Path, out_dir: Path, params: LayoutParams, assets_dir: str) -> None:
    with atomic_dir(out_dir) as tmp:  # a killed run leaves the old pictures, not a mix
        if params.n_pictures == 0:
            return
        for i, row in enumerate(iter_records(houses, HouseRow)):
            if i >= params.n_pictures:
                break
            write_pictures(row.house(), tmp, assets_dir)


def main(argv: list[str] | None = None) -> int:
    return run_stage("layout", run, argv)


if __name__ == "__main__":
    raise SystemExit(main())
