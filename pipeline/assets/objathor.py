"""objathor's annotated Objaverse assets (the format Holodeck uses), for users who have them.

Layout of one version's folder (objathor's `DatasetSaveConfig`, e.g. ~/.objathor-assets/2023_09_23):
`annotations.json.gz` (a gzipped JSON object: uid -> annotation with `category`, `description`,
`onFloor` / `onWall` / `onCeiling` / `onObject`, `thor_metadata.assetMetadata`, and where the
dataset carries it `license_info` with `license` and the creator) and `assets/<uid>/<uid>.pkl.gz`
(a gzipped pickle of the AI2-THOR runtime asset: `vertices` [{x, y, z}], `triangles` (flat
indices), `uvs` [{x, y}], `albedoTexturePath` (a file beside the pickle)).

AI2-THOR is Unity: left-handed, y up, z forward, front faces clockwise as seen in that frame
(which makes the right-hand rule's normals point outward in the raw numbers). Mirroring x gives
our right-handed frame with the same up and forward; a mirror turns every normal inward, so the
triangles are reversed too. An objathor asset's front, which its conversion aligned with
Unity's forward, is then +z.
"""

from __future__ import annotations

import gzip
import io
import json
import pickle
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import trimesh
from PIL import Image
from trimesh.visual import TextureVisuals
from trimesh.visual.material import SimpleMaterial

from pipeline.assets.catalogue import licence_id, placement_of, slug
from pipeline.assets.convert import (
    ConversionError,
    TargetBox,
    TriangleBudget,
    convert,
    glb_bytes,
)
from pipeline.assets.sources import LibraryFile, SourceError
from pipeline.io import sha256_file
from schemas.asset import AssetRecord, Placement
from schemas.rejection import Rejection

LIBRARY = "objathor"
# Objaverse's (Sketchfab's) licence codes; the NC and ND ones are not free for a dataset.
_SKETCHFAB = {"cc0": "cc0-1.0", "by": "cc-by-4.0", "by-sa": "cc-by-sa-4.0"}


@dataclass(frozen=True)
class ObjathorJob:
    asset_id: str
    uid: str
    folder: Path  # the version's folder
    annotation: dict
    licence: str
    licence_text: str
    creator: str


@dataclass
class ObjathorPlan:
    jobs: list[ObjathorJob] = field(default_factory=list)
    rejected: list[Rejection] = field(default_factory=list)


def _reject(item_id: str, reason: str, detail: str) -> Rejection:
    return Rejection(stage="assets", item_id=item_id, reason=reason, detail=detail)


def plan_objathor(files: list[LibraryFile], max_assets: dict[Path, int] | None = None
                  ) -> ObjathorPlan:
    """The assets of every objathor folder, uids in sorted order (the first `max_assets[folder]`
    of them when that is set and not 0)."""
    plan = ObjathorPlan()
    for lib in files:
        if lib.kind != "objathor":
            continue
        annotations = _annotations(lib.path)
        uids = sorted(annotations)
        limit = (max_assets or {}).get(lib.path, 0)
        for uid in uids[:limit] if limit else uids:
            asset_id = f"{LIBRARY}.{slug(uid)}"
            annotation = annotations[uid]
            text, creator = _licence_of(annotation)
            ident = _licence_ident(text)
            if ident is None:
                plan.rejected.append(_reject(asset_id, "not_free_licence",
                                             f"objathor {uid}: licence {text or 'not given'!r}"))
                continue
            plan.jobs.append(ObjathorJob(asset_id, uid, lib.path, annotation, ident, text,
                                         creator))
    return plan


def _annotations(folder: Path) -> dict[str, dict]:
    path = folder / "annotations.json.gz"
    try:
        with gzip.open(path, "rt", encoding="utf-8") as fh:
            data = json.load(fh)
    except (OSError, ValueError) as exc:
        raise SourceError(f"{path}: not a readable objathor annotations file: {exc}") from None
    if not isinstance(data, dict):
        raise SourceError(f"{path}: expected an object of uid -> annotation")
    return {str(k): v for k, v in data.items() if isinstance(v, dict)}


def _licence_of(annotation: dict) -> tuple[str, str]:
    info = annotation.get("license_info")
    if isinstance(info, dict):
        creator = str(info.get("creator_display_name") or info.get("creator_username") or "")
        return str(info.get("license") or ""), creator
    return str(annotation.get("license") or ""), str(annotation.get("creator") or "")


def _licence_ident(text: str) -> str | None:
    code = text.strip().lower()
    if code in _SKETCHFAB:
        return _SKETCHFAB[code]
    return licence_id(text) if code else None


class _PlainUnpickler(pickle.Unpickler):
    """Plain data only (dicts, lists, numbers, strings): a pickle that names any class or
    function is refused instead of run."""

    def find_class(self, module: str, name: str):  # noqa: ANN201 - pickle's interface
        raise pickle.UnpicklingError(f"refusing to load {module}.{name}")


def load_asset(folder: Path, uid: str) -> tuple[trimesh.Trimesh, Path]:
    path = folder / "assets" / uid / f"{uid}.pkl.gz"
    try:
        with gzip.open(path, "rb") as fh:
            data = _PlainUnpickler(io.BytesIO(fh.read())).load()
        vertices = np.array([[-v["x"], v["y"], v["z"]] for v in data["vertices"]], dtype=float)
        faces = np.asarray(data["triangles"], dtype=np.int64).reshape(-1, 3)[:, ::-1]
        uvs = np.array([[t["x"], t["y"]] for t in data["uvs"]], dtype=float)
    except (OSError, EOFError, KeyError, TypeError, ValueError, pickle.UnpicklingError) as exc:
        raise ConversionError("unreadable", f"{path}: {type(exc).__name__}: {exc}") from None
    if len(uvs) != len(vertices) or (len(faces) and faces.max() >= len(vertices)):
        raise ConversionError("unreadable", f"{path}: uvs or triangles do not match vertices")
    image = None
    albedo = data.get("albedoTexturePath")
    if albedo:
        image_path = path.parent / Path(str(albedo)).name
        try:
            with Image.open(image_path) as img:
                image = img.convert("RGB")
        except OSError:
            raise ConversionError("unreadable", f"{image_path}: no readable albedo") from None
    material = SimpleMaterial(image=image)
    mesh = trimesh.Trimesh(vertices, faces, visual=TextureVisuals(uv=uvs, material=material),
                           process=False)
    return mesh, path


def _placement(annotation: dict, size: np.ndarray) -> Placement:
    def flag(key: str) -> bool:
        return bool(annotation.get(key, False))

    if flag("onCeiling"):
        return "ceiling"
    if flag("onWall") and not flag("onFloor"):
        return "wall"
    if flag("onObject") and not flag("onFloor"):
        return "surface"
    if flag("onFloor"):
        return "floor"
    return placement_of(size[0], size[2], size[1], 0.0, False)


def convert_objathor(job: ObjathorJob, budget: TriangleBudget, texture_px: int,
                     models_dir: Path) -> AssetRecord | Rejection:
    """One objathor asset to a GLB, kept at its own size (objathor's are in metres)."""
    try:
        mesh, path = load_asset(job.folder, job.uid)
        size = mesh.extents if len(mesh.faces) else np.zeros(3)
        source_triangles = len(mesh.faces)
        box = TargetBox(width_m=float(size[0]), height_m=float(size[1]), depth_m=float(size[2]))
        out, n_textures = convert([mesh], box, budget.of(box), texture_px)
    except ConversionError as exc:
        return _reject(job.asset_id, exc.reason, f"objathor {job.uid}: {exc}")
    (models_dir / f"{job.asset_id}.glb").write_bytes(glb_bytes(out))
    annotation = job.annotation
    category = str(annotation.get("category") or "")
    tags = [t for t in dict.fromkeys([category, str(annotation.get("synset") or "")]) if t]
    width, height, depth = (round(float(v), 4) for v in out.extents)
    return AssetRecord(
        asset_id=job.asset_id, library=LIBRARY, source_id=job.uid,
        name=category or job.uid, category=category, tags=tags,
        width_m=width, depth_m=depth, height_m=height, elevation_m=0.0, door_or_window=False,
        placement=_placement(annotation, size), licence=job.licence,
        licence_text=job.licence_text, creator=job.creator, source_sha256=sha256_file(path),
        source_triangles=source_triangles, triangles=len(out.faces), textures=n_textures,
        model_path=f"models/{job.asset_id}.glb")
