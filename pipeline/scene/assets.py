"""Reading the asset library that stage `assets` wrote (artifacts/assets/): the index, the
models as trimesh meshes, the textures, and the licence and credit lines the dataset card needs.

Models follow schemas/asset.py: metres, +y up, front +z, origin at the bottom centre, one mesh
with TextureVisuals (uv + an atlas image; flat colours are texels of the atlas).
"""

from __future__ import annotations

import functools
import json
from collections import defaultdict
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import trimesh
from PIL import Image
from trimesh.visual.material import PBRMaterial

from pipeline.parquet import read_records
from schemas.asset import AssetRecord, TextureRecord

INDEX = "index.parquet"
TEXTURES = "textures/textures.parquet"  # inside the textures folder, beside the PNGs
SOURCES = "sources.json"


class AssetLibraryError(ValueError):
    """The asset directory or a model in it cannot be read; the message names which."""


def load_index(assets_dir: Path | str) -> list[AssetRecord]:
    """Every usable model, in the stage's order (library files, then catalogue order)."""
    path = Path(assets_dir) / INDEX
    if not path.exists():
        raise AssetLibraryError(f"{path}: no asset index (run the `assets` stage)")
    return _index(str(path.resolve()), path.stat().st_mtime_ns)


@functools.lru_cache(maxsize=4)
def _index(path: str, _mtime: int) -> list[AssetRecord]:
    return read_records(path, AssetRecord)


def load_textures(assets_dir: Path | str) -> list[TextureRecord]:
    path = Path(assets_dir) / TEXTURES
    if not path.exists():
        raise AssetLibraryError(f"{path}: no textures catalogue (run the `assets` stage)")
    return read_records(path, TextureRecord)


def load_model(assets_dir: Path | str, asset_id: str) -> trimesh.Trimesh:
    """The model as one textured mesh. Cached per process: treat it as read-only (copy it
    before transforming it)."""
    return _model(_model_path(str(assets_dir), asset_id))


@functools.lru_cache(maxsize=8192)
def _model_path(assets_dir: str, asset_id: str) -> str:  # resolve() stats every component
    return str((Path(assets_dir) / "models" / f"{asset_id}.glb").resolve())


@functools.lru_cache(maxsize=2048)
def _model(path: str) -> trimesh.Trimesh:
    if not Path(path).exists():
        raise AssetLibraryError(f"{path}: no such model")
    try:
        mesh = trimesh.load(path, file_type="glb", force="mesh", process=False)
    except Exception as exc:  # trimesh raises many kinds on a bad file
        raise AssetLibraryError(f"{path}: unreadable model: {exc}") from None
    if not isinstance(mesh, trimesh.Trimesh):
        raise AssetLibraryError(f"{path}: not a triangle mesh")
    material = getattr(mesh.visual, "material", None)
    if isinstance(material, PBRMaterial):  # glTF's; a SimpleMaterial has `.image` directly
        mesh.visual.material = material.to_simple()
    return mesh


def load_texture_image(assets_dir: Path | str, texture_id: str) -> Image.Image:
    return _texture(str((Path(assets_dir) / "textures" / f"{texture_id}.png").resolve()))


@functools.lru_cache(maxsize=256)
def _texture(path: str) -> Image.Image:
    if not Path(path).exists():
        raise AssetLibraryError(f"{path}: no such texture")
    with Image.open(path) as image:
        return image.convert("RGB")


@dataclass(frozen=True)
class LibraryCredit:
    """One library as the dataset card lists it."""

    library: str
    licence: str
    licence_text: str
    models_used: int
    creators: list[str]  # of the models used, sorted


def credits(records: Iterable[AssetRecord], used: Iterable[str] | None = None
            ) -> list[LibraryCredit]:
    """Each library with its licence and the creators of the models in `used` (asset ids;
    None: all). CC-BY requires attributing the creators of every model that appears."""
    wanted = None if used is None else set(used)
    per_library: dict[str, list[AssetRecord]] = defaultdict(list)
    for record in records:
        if wanted is None or record.asset_id in wanted:
            per_library[record.library].append(record)
    out = []
    for library in sorted(per_library):
        rows = per_library[library]
        out.append(LibraryCredit(
            library=library, licence=rows[0].licence, licence_text=rows[0].licence_text,
            models_used=len(rows), creators=sorted({r.creator for r in rows if r.creator})))
    return out


def credits_markdown(credit_list: list[LibraryCredit]) -> str:
    """The card's section: one line per library, its licence, and its creators credited."""
    if not credit_list:
        return "No library 3D models appear in this dataset (procedural shapes only).\n"
    lines = ["| library | licence | models used | creators |", "|---|---|---|---|"]
    for c in credit_list:
        lines.append(f"| {c.library} | {c.licence} ({c.licence_text}) | {c.models_used} | "
                     f"{', '.join(c.creators) or '-'} |")
    return "\n".join(lines) + "\n"


def card_credits(assets_dir: Path | str, used: Iterable[str], textures_used: bool) -> str:
    """The dataset card's model and texture credits: each library that a published house draws
    from, its licence and its creators (of the models used), and the texture catalogue's when
    the frames are textured. Empty when there is no asset library."""
    root = Path(assets_dir)
    if not (root / INDEX).exists():
        return credits_markdown([])
    text = credits_markdown(credits(load_index(root), used))
    if textures_used and (root / TEXTURES).exists():
        textures = load_textures(root)
        for library in sorted({t.library for t in textures}):
            rows = [t for t in textures if t.library == library]
            creators = ", ".join(sorted({t.creator for t in rows if t.creator})) or "-"
            text += (f"\nFloor, wall and ground textures: {library}, {rows[0].licence} "
                     f"({rows[0].licence_text}), by {creators}.\n")
    return text


def source_checksums(assets_dir: Path | str) -> list[dict]:
    """What the models came from, with sha256 (for the publish manifest)."""
    path = Path(assets_dir) / SOURCES
    if not path.exists():
        return []
    return json.loads(path.read_text())
