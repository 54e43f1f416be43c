"""Stage `assets`: free 3D model libraries to artifacts/assets/.

Fetches `assets.sources` once into `assets.cache_dir` (Debian packages, sha256 pinned), converts
every model (pipeline/assets/convert.py) and writes models/<asset_id>.glb, index.parquet
(AssetRecord), textures/ (<texture_id>.png and textures.parquet: TextureRecord), rejected.parquet
(Rejection: unreadable, not_free_licence, degenerate, duplicate, seen_from_behind: models the
renderer would draw hollow, pipeline/assets/views.py; looked_wrong: models on
prompts/assets/looked_wrong.yaml, left out after looking at them; Infinigen's timeout, over_budget,
generator_failed, too_slow, nondeterministic, source_unavailable), infinigen_sheet.png (a
contact sheet of up to 60 Infinigen models, drawn from the front), sources.json (each source's
checksum, for the publish manifest) and metrics.json. With `assets.library: procedural` it
writes them empty (and no textures.parquet): layout then draws today's procedural shapes and
the renderer flat floors and walls.
"""

from __future__ import annotations

from functools import partial
from pathlib import Path

from pipeline.assets.build import (
    Plan,
    convert_job,
    converted,
    left_out,
    looked_wrong,
    plan_sweethome3d,
    summary,
    write_texture,
)
from pipeline.assets.catalogue import CatalogueError
from pipeline.assets.factories import (
    InfinigenError,
    InfinigenPlan,
    budget_of,
    convert_infinigen,
    infinigen_jobs,
    infinigen_sheet,
)
from pipeline.assets.objathor import convert_objathor, plan_objathor
from pipeline.assets.sources import LibraryFile, SourceError, library_files
from pipeline.config import Params
from pipeline.execution import map_ordered
from pipeline.io import atomic_dir, write_json
from pipeline.parquet import write_records
from pipeline.paths import METRICS_FILE, REJECTED_FILE, Artifacts
from pipeline.progress import write_metrics
from pipeline.scene.assets import INDEX, SOURCES
from schemas.asset import AssetRecord, TextureRecord
from schemas.rejection import Rejection
from stages.common import StageError, run_stage


def run(params: Params, artifacts: Artifacts) -> dict:
    settings = params.assets
    out = artifacts.stage_dir("assets")
    files: list[LibraryFile] = []
    limits = {Path(s.path).expanduser(): s.max_assets
              for s in settings.sources if s.kind == "objathor" and s.path}
    try:
        if settings.library == "sources":
            files = library_files(settings.sources, Path(settings.cache_dir).expanduser())
        objathor = plan_objathor(files, limits)
        infinigen = (infinigen_jobs(settings, params.execution) if settings.library == "sources"
                     else InfinigenPlan())
        wrong = looked_wrong()
    except (SourceError, InfinigenError, CatalogueError) as exc:
        raise StageError(str(exc)) from None
    plan = plan_sweethome3d(files)
    records: list[AssetRecord] = []
    rejected: list[Rejection] = (list(plan.rejected) + list(objathor.rejected)
                                 + list(infinigen.rejected))
    textures: list[TextureRecord] = []
    with atomic_dir(out / "models") as models_tmp, atomic_dir(out / "textures") as tex_tmp:
        for fn, jobs in ((convert_job, plan.jobs), (convert_objathor, objathor.jobs),
                         (convert_infinigen, infinigen.jobs)):
            # the worker returns each model's bytes; only this process writes models/
            work = partial(converted, fn, budget=budget_of(settings),
                           texture_px=settings.texture_px)
            sources = sorted({str(getattr(j, "archive", None) or getattr(j, "folder", None)
                                  or j.raw_dir) for j in jobs})
            for result, glb in map_ordered(work, jobs, params.execution, "assets",
                                           files=sources):
                result = left_out(result, wrong)
                if glb is not None and isinstance(result, AssetRecord):
                    (models_tmp / f"{result.asset_id}.glb").write_bytes(glb)
                (records if isinstance(result, AssetRecord) else rejected).append(result)
        textures = _write_textures(plan, tex_tmp, settings.catalogue_texture_px, rejected)
        if textures:  # none (procedural): no catalogue, so the renderer draws flat colours
            write_records(tex_tmp / "textures.parquet", TextureRecord, textures)
    write_records(out / INDEX, AssetRecord, records)
    write_records(out / REJECTED_FILE, Rejection, rejected)
    write_json(out / SOURCES, _sources(files) + infinigen.sources)
    infinigen_sheet(records, out)
    metrics = {"procedural": settings.library == "procedural",
               **summary(records, rejected, textures), "infinigen": infinigen.metrics}
    return write_metrics(out / METRICS_FILE, metrics)


def _write_textures(plan: Plan, out_dir: Path, texture_px: int,
                    rejected: list[Rejection]) -> list[TextureRecord]:
    kept = []
    for record, archive, member in plan.textures:
        problem = write_texture(record, archive, member, out_dir, texture_px)
        if problem is None:
            kept.append(record)
        else:
            rejected.append(problem)
    return kept


def _sources(files: list[LibraryFile]) -> list[dict]:
    """One row per source the models came from: what it is and its checksum."""
    rows: dict[str, dict] = {}
    for lib in files:
        row = rows.setdefault(lib.origin, {"source": lib.origin, "kind": lib.kind,
                                           "sha256": lib.source_sha256, "files": []})
        row["files"].append(lib.path.name)
    return list(rows.values())


def main(argv: list[str] | None = None) -> int:
    return run_stage("assets", run, argv)


if __name__ == "__main__":
    raise SystemExit(main())
