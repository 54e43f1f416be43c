"""Library files to the asset directory: converted models, their index, the textures catalogue,
and every model that could not be used with its reason (stage `assets`)."""

from __future__ import annotations

import functools
import io
import re
import tempfile
import zipfile
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
from PIL import Image

from pipeline.assets.catalogue import (
    Catalogue,
    CatalogueError,
    centimetres,
    is_true,
    licence_id,
    model_rotation,
    parse_catalogue,
    placement_of,
    slug,
    tags_of,
)
from pipeline.assets.convert import (
    ConversionError,
    TargetBox,
    TriangleBudget,
    convert,
    glb_bytes,
)
from pipeline.assets.convert import read_obj as _read_obj
from pipeline.assets.sources import LibraryFile
from pipeline.assets.views import check_views, hollow_detail, with_twins
from pipeline.paths import PROMPTS_DIR
from schemas.asset import AssetRecord, TextureRecord
from schemas.rejection import Rejection

PLUGIN_CATALOGUE = "PluginFurnitureCatalog.properties"
JAR_FURNITURE = "com/eteks/sweethome3d/io/DefaultFurnitureCatalog.properties"
JAR_TEXTURES = "com/eteks/sweethome3d/io/DefaultTexturesCatalog.properties"
JAR_LIBRARY = "SweetHome3D-default"


@dataclass(frozen=True)
class ModelJob:
    """Everything one worker needs to convert one model (picklable)."""

    asset_id: str
    library: str
    archive: Path
    entry: dict[str, str]
    licence: str
    licence_text: str
    source_sha256: str


@dataclass
class Plan:
    jobs: list[ModelJob] = field(default_factory=list)
    textures: list[tuple[TextureRecord, Path, str]] = field(default_factory=list)  # + member
    rejected: list[Rejection] = field(default_factory=list)


def reject(item_id: str, reason: str, detail: str) -> Rejection:
    return Rejection(stage="assets", item_id=item_id, reason=reason, detail=detail)


def plan_sweethome3d(files: list[LibraryFile]) -> Plan:
    """The models and textures of Sweet Home 3D library files, in file then catalogue order."""
    plan = Plan()
    seen: set[str] = set()
    for lib in files:
        if lib.kind not in ("sh3f", "jar"):
            continue
        member = JAR_FURNITURE if lib.kind == "jar" else PLUGIN_CATALOGUE
        try:
            catalogue = _read_catalogue(lib.path, member)
        except CatalogueError as exc:
            plan.rejected.append(reject(lib.path.name, "unreadable", str(exc)))
            continue
        library = JAR_LIBRARY if lib.kind == "jar" else lib.path.stem
        _plan_models(plan, catalogue, library, lib, seen)
        if lib.kind == "jar":
            _plan_textures(plan, lib)
    return plan


def _read_catalogue(archive: Path, member: str) -> Catalogue:
    try:
        with zipfile.ZipFile(archive) as zf, zf.open(member) as fp:
            return parse_catalogue(fp, f"{archive.name}:{member}")
    except (zipfile.BadZipFile, KeyError, OSError) as exc:
        raise CatalogueError(f"{archive}: no readable {member} ({exc})") from None


def _plan_models(plan: Plan, catalogue: Catalogue, library: str, lib: LibraryFile,
                 seen: set[str]) -> None:
    text = catalogue.header.get("license", "").strip()
    ident = licence_id(text)
    for entry in catalogue.entries:
        asset_id = f"{slug(library)}.{slug(entry['id'].split('#')[-1])}"
        if asset_id in seen:
            plan.rejected.append(reject(asset_id, "duplicate", f"{entry['id']} in {lib.path.name}"
                                        " has the id of an earlier model"))
            continue
        seen.add(asset_id)
        if ident is None:
            plan.rejected.append(reject(asset_id, "not_free_licence",
                                        f"{lib.path.name}: licence {text!r}"))
            continue
        plan.jobs.append(ModelJob(asset_id, library, lib.path, entry, ident, text,
                                  lib.source_sha256))


def _plan_textures(plan: Plan, lib: LibraryFile) -> None:
    try:
        catalogue = _read_catalogue(lib.path, JAR_TEXTURES)
    except CatalogueError as exc:
        plan.rejected.append(reject(lib.path.name, "unreadable", str(exc)))
        return
    text = catalogue.header.get("license", "").strip()
    ident = licence_id(text)
    for entry in catalogue.entries:
        # Sweet Home 3D's own id without its creator prefix ("eTeks#woodenFloor" -> "woodenFloor"):
        # what prompts/render/textures.yaml names
        texture_id = re.sub(r"[^A-Za-z0-9_-]+", "_", entry["id"].split("#")[-1])
        if ident is None:
            plan.rejected.append(reject(texture_id, "not_free_licence", f"licence {text!r}"))
            continue
        try:
            record = TextureRecord(
                texture_id=texture_id, library=JAR_LIBRARY, source_id=entry["id"],
                name=entry.get("name", ""), category=entry.get("category", ""),
                width_m=centimetres(entry, "width"), height_m=centimetres(entry, "height"),
                licence=ident, licence_text=text, creator=entry.get("creator", ""),
                source_sha256=lib.source_sha256, image_path=f"textures/{texture_id}.png")
        except CatalogueError as exc:
            plan.rejected.append(reject(texture_id, "unreadable", str(exc)))
            continue
        plan.textures.append((record, lib.path, entry.get("image", "").lstrip("/")))


@functools.lru_cache(maxsize=16)
def _open_zip(path: Path) -> zipfile.ZipFile:
    """One open archive per process: each worker reads many models of the same few files."""
    return zipfile.ZipFile(path)


def convert_job(job: ModelJob, budget: TriangleBudget, texture_px: int,
                models_dir: Path) -> AssetRecord | Rejection:
    """Convert one model and write its GLB; what cannot be used comes back as a Rejection."""
    entry = job.entry
    try:
        width, depth, height = (centimetres(entry, k) for k in ("width", "depth", "height"))
        if min(width, depth, height) <= 0:
            raise ConversionError("degenerate", f"size {width} x {depth} x {height} m")
        elevation = centimetres(entry, "elevation", 0.0)
        rotation = model_rotation(entry)
        if not entry.get("model"):
            raise ConversionError("unreadable", "no model")
        meshes, read = _read_obj(_open_zip(job.archive), entry["model"],
                                 drop_glass=is_true(entry, "doorOrWindow"))
        box = TargetBox(width, height, depth, rotation)
        mesh, n_textures = convert(meshes, box, budget.of(box), texture_px)
    except CatalogueError as exc:
        return reject(job.asset_id, "unreadable", f"{job.archive.name} {entry['id']}: {exc}")
    except ConversionError as exc:
        return reject(job.asset_id, exc.reason, f"{job.archive.name} {entry['id']}: {exc}")
    door_or_window = is_true(entry, "doorOrWindow")
    # the converted model's own size: the catalogue's, give or take what decimation moved
    width, height, depth = (round(float(v), 4) for v in mesh.extents)
    placement = placement_of(width, depth, height, elevation, door_or_window,
                             entry.get("category", ""))
    twins = 0
    if not door_or_window:  # doors and windows are drawn as structure, never a target
        mesh, twins = with_twins(mesh, placement)
        views = check_views(mesh.vertices, mesh.faces, placement)
        if not views.ok:
            return reject(job.asset_id, "seen_from_behind",
                          hollow_detail(views, f"{job.archive.name} {entry['id']}"))
    path = f"models/{job.asset_id}.glb"
    (models_dir / f"{job.asset_id}.glb").write_bytes(glb_bytes(mesh))
    return AssetRecord(
        asset_id=job.asset_id, library=job.library, source_id=entry["id"],
        name=entry.get("name", ""), category=entry.get("category", ""), tags=tags_of(entry),
        width_m=width, depth_m=depth, height_m=height, elevation_m=elevation,
        door_or_window=door_or_window, placement=placement,
        licence=job.licence, licence_text=job.licence_text, creator=entry.get("creator", ""),
        source_sha256=job.source_sha256, source_triangles=sum(len(m.faces) for m in meshes),
        triangles=len(mesh.faces), textures=n_textures, model_path=path,
        concave_faces=read.concave_faces, glass_triangles=read.glass_triangles,
        two_sided_faces=twins)


def write_texture(record: TextureRecord, archive: Path, member: str, out_dir: Path,
                  texture_px: int) -> Rejection | None:
    try:
        data = _open_zip(archive).read(member)
        image = Image.open(io.BytesIO(data))
        image = image.convert("RGBA" if image.mode in ("RGBA", "LA", "P") else "RGB")
    except (KeyError, OSError, ValueError) as exc:
        return reject(record.texture_id, "unreadable", f"{archive.name}:{member}: {exc}")
    if max(image.size) > texture_px:
        scale = texture_px / max(image.size)
        size = (max(1, round(image.size[0] * scale)), max(1, round(image.size[1] * scale)))
        image = image.resize(size, Image.Resampling.LANCZOS)
    image.save(out_dir / f"{record.texture_id}.png", format="PNG", optimize=False)
    return None


def summary(records: list[AssetRecord], rejected: list[Rejection],
            textures: list[TextureRecord]) -> dict:
    triangles = [r.triangles for r in records]
    return {
        "models": len(records),
        "models_per_library": dict(sorted(Counter(r.library for r in records).items())),
        "doors_and_windows": sum(r.door_or_window for r in records),
        "placement": dict(sorted(Counter(r.placement for r in records).items())),
        "rejected": len(rejected),
        "rejected_by_reason": dict(sorted(Counter(r.reason for r in rejected).items())),
        "triangles_total": sum(triangles),
        "triangles_mean": round(sum(triangles) / len(triangles), 1) if triangles else 0.0,
        "triangles_max": max(triangles, default=0),
        "source_triangles_total": sum(r.source_triangles for r in records),
        "textured_models": sum(r.textures > 0 for r in records),
        "concave_faces": sum(r.concave_faces for r in records),
        "models_with_concave_faces": sum(r.concave_faces > 0 for r in records),
        "doors_and_windows_with_concave_faces": sum(r.concave_faces > 0 and r.door_or_window
                                                    for r in records),
        "glass_triangles_left_out": sum(r.glass_triangles for r in records),
        "two_sided_faces": sum(r.two_sided_faces for r in records),
        "models_with_two_sided_faces": sum(r.two_sided_faces > 0 for r in records),
        "textures": len(textures),
    }


LOOKED_WRONG_FILE = PROMPTS_DIR / "assets" / "looked_wrong.yaml"


def looked_wrong(path: Path = LOOKED_WRONG_FILE) -> dict[str, str]:
    """asset_id -> why: models left out after looking at them (prompts/assets/looked_wrong.yaml)."""
    try:
        data = yaml.safe_load(path.read_text()) or {}
    except (OSError, yaml.YAMLError) as exc:
        raise CatalogueError(f"{path}: unreadable ({exc})") from None
    models = data.get("models") if isinstance(data, dict) else None
    if not isinstance(models, dict) or not all(
            isinstance(k, str) and isinstance(v, str) for k, v in models.items()):
        raise CatalogueError(f"{path}: `models` must map asset ids to notes")
    return dict(models)


def left_out(result: AssetRecord | Rejection, wrong: dict[str, str]) -> AssetRecord | Rejection:
    """The record, or a `looked_wrong` rejection when its model is on the list."""
    if isinstance(result, AssetRecord) and result.asset_id in wrong:
        return reject(result.asset_id, "looked_wrong", f"{result.source_id}: "
                      f"{wrong[result.asset_id]} ({LOOKED_WRONG_FILE.name})")
    return result


def converted(convert: Callable[..., AssetRecord | Rejection], job: ModelJob | Any,
              **kwargs: Any) -> tuple[AssetRecord | Rejection, bytes | None]:
    """`convert(job, models_dir=..., **kwargs)` in a scratch folder of the worker's, returning
    the GLB's bytes with the record: the stage writes them, so a worker on another machine
    (a Ray cluster's) writes nothing of the outputs."""
    with tempfile.TemporaryDirectory(prefix="divscene-asset-") as tmp:
        result = convert(job, models_dir=Path(tmp), **kwargs)
        glb = Path(tmp) / f"{job.asset_id}.glb"
        return result, (glb.read_bytes() if glb.is_file() else None)
