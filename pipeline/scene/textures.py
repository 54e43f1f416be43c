"""Textures for the renderer and the house meshes: the texture catalogue, floor and wall finishes,
and mip pyramids.

The catalogue is the `assets` stage's extract of Sweet Home 3D's DefaultTexturesCatalog: a
directory (artifacts/assets/textures/) of `<texture_id>.png` files beside `textures.parquet`
(schemas/asset.py TextureRecord: texture_id, name, category, width_m and height_m of a tile).
prompts/render/textures.yaml maps each floor material and wall finish to one texture and how
it is laid (tile size, contrast). A finish's image is the texture recoloured so that its mean
is the surface's stated colour, so what the house JSON says of a floor's colour holds in the
frames.

Every computation here is integer or IEEE-exact float arithmetic (no transcendental functions),
so the same inputs give the same bytes on any machine.
"""

from __future__ import annotations

import functools
import logging
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import yaml
from PIL import Image

from pipeline.paths import PROMPTS_DIR

log = logging.getLogger(__name__)

FINISHES_FILE = PROMPTS_DIR / "render" / "textures.yaml"
INDEX_FILE = "textures.parquet"
RGB = tuple[float, float, float]
HUE_SHARE = 0.35  # of a texture's hue variation kept when it is recoloured


class TextureError(ValueError):
    """A texture catalogue or finish that cannot be used; the message names the file or key."""


@dataclass(frozen=True)
class CatalogueTexture:
    texture_id: str
    name: str
    category: str
    width_m: float
    height_m: float
    image: np.ndarray  # (h, w, 3) uint8, row 0 at the top


@dataclass(frozen=True, eq=False)  # hashed by identity: one per directory and process
class TextureCatalogue:
    directory: str
    textures: dict[str, CatalogueTexture]

    def get(self, texture_id: str) -> CatalogueTexture:
        texture = self.textures.get(texture_id)
        if texture is None:
            raise TextureError(f"{self.directory}: no texture {texture_id!r} in {INDEX_FILE}")
        return texture


@functools.lru_cache(maxsize=4)
def load_catalogue(directory: str) -> TextureCatalogue:
    """The catalogue in `directory`, the assets stage's output (cached per process)."""
    root = Path(directory)
    index = root / INDEX_FILE
    if not index.is_file():
        raise TextureError(f"{root}: no {INDEX_FILE} (the assets stage writes it)")
    rows = pq.read_table(index).to_pylist()
    textures = {}
    for k, row in enumerate(rows):
        try:
            tid = str(row["texture_id"])
            width, height = float(row["width_m"]), float(row["height_m"])
            path = root / f"{tid}.png"
        except (KeyError, TypeError, ValueError) as exc:
            raise TextureError(f"{index}: row {k}: {exc}") from None
        if not (width > 0 and height > 0):
            raise TextureError(f"{index}: row {k} ({tid}): tile size must be positive")
        try:
            with Image.open(path) as img:
                image = np.asarray(img.convert("RGB"), dtype=np.uint8)
        except OSError as exc:
            raise TextureError(f"{path}: cannot read texture {tid!r}: {exc}") from None
        textures[tid] = CatalogueTexture(tid, str(row.get("name", tid)),
                                         str(row.get("category", "")), width, height, image)
    return TextureCatalogue(str(root), textures)


def catalogue_or_none(directory: str | None) -> TextureCatalogue | None:
    """The catalogue when `directory` holds one; None (logged once) when it does not exist, so
    a build without the assets stage draws floors and walls in their flat colours."""
    if not directory:
        return None
    if not (Path(directory) / INDEX_FILE).is_file():
        _warn_missing(str(directory))
        return None
    return load_catalogue(str(directory))


@functools.cache
def _warn_missing(directory: str) -> None:
    log.warning("sim.textures_dir: %s holds no %s; floors and walls are drawn untextured",
                directory, INDEX_FILE)


# ----- finishes -------------------------------------------------------------------------------


@dataclass(frozen=True)
class Finish:
    texture: str
    tile_m: tuple[float, float] | None = None  # None: the catalogue's tile size
    contrast: float = 1.0


@dataclass(frozen=True)
class Outside:
    ground: Finish
    ground_rgb: RGB
    ground_haze_m: float
    sky_horizon_rgb: RGB
    sky_zenith_rgb: RGB


@dataclass(frozen=True)
class Finishes:
    floors: dict[str, Finish]
    default_floor: Finish
    walls: dict[str, Finish]
    default_wall: Finish
    outside: Outside

    def floor(self, material: str) -> Finish:
        return self.floors.get(material.strip().lower(), self.default_floor)

    def wall(self, material: str) -> Finish:
        """By the longest listed suffix of the material ("cream painted plaster")."""
        words = material.strip().lower().split()
        for k in range(len(words)):
            finish = self.walls.get(" ".join(words[k:]))
            if finish is not None:
                return finish
        return self.default_wall


def _finish(data: object, where: str) -> Finish:
    if not isinstance(data, dict) or "texture" not in data:
        raise TextureError(f"{where}: needs a mapping with a texture")
    tile = data.get("tile_m")
    if tile is not None:
        if (not isinstance(tile, list) or len(tile) != 2
                or not all(isinstance(v, int | float) and v > 0 for v in tile)):
            raise TextureError(f"{where}.tile_m: two positive numbers, got {tile!r}")
        tile = (float(tile[0]), float(tile[1]))
    contrast = data.get("contrast", 1.0)
    if not isinstance(contrast, int | float) or not 0.0 <= contrast <= 1.0:
        raise TextureError(f"{where}.contrast: a number in [0, 1], got {contrast!r}")
    return Finish(str(data["texture"]), tile, float(contrast))


def _rgb(data: object, where: str) -> RGB:
    if (not isinstance(data, list) or len(data) != 3
            or not all(isinstance(v, int | float) and 0 <= v <= 1 for v in data)):
        raise TextureError(f"{where}: three numbers in [0, 1], got {data!r}")
    return (float(data[0]), float(data[1]), float(data[2]))


@functools.lru_cache(maxsize=4)
def load_finishes(path: Path = FINISHES_FILE) -> Finishes:
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
        out = data["outside"]
        return Finishes(
            floors={str(k).lower(): _finish(v, f"{path}: floors.{k}")
                    for k, v in data["floors"].items()},
            default_floor=_finish(data["default_floor"], f"{path}: default_floor"),
            walls={str(k).lower(): _finish(v, f"{path}: walls.{k}")
                   for k, v in data["walls"].items()},
            default_wall=_finish(data["default_wall"], f"{path}: default_wall"),
            outside=Outside(
                ground=_finish(out["ground"], f"{path}: outside.ground"),
                ground_rgb=_rgb(out["ground"].get("rgb"), f"{path}: outside.ground.rgb"),
                ground_haze_m=float(out["ground_haze_m"]),
                sky_horizon_rgb=_rgb(out["sky_horizon_rgb"], f"{path}: outside.sky_horizon_rgb"),
                sky_zenith_rgb=_rgb(out["sky_zenith_rgb"], f"{path}: outside.sky_zenith_rgb"),
            ),
        )
    except (OSError, yaml.YAMLError) as exc:
        raise TextureError(f"{path}: cannot read the finishes: {exc}") from None
    except (KeyError, TypeError, AttributeError) as exc:
        raise TextureError(f"{path}: missing or malformed key {exc}") from None


def tile_size(finish: Finish, catalogue: TextureCatalogue) -> tuple[float, float]:
    if finish.tile_m is not None:
        return finish.tile_m
    texture = catalogue.get(finish.texture)
    return texture.width_m, texture.height_m


@functools.lru_cache(maxsize=256)
def finish_image(catalogue: TextureCatalogue, finish: Finish, rgb: RGB) -> Image.Image:
    """The finish's texture recoloured: its mean becomes `rgb`, its detail around the mean is
    scaled by the finish's contrast (cached: rooms share finishes)."""
    image = catalogue.get(finish.texture).image.astype(np.float64)
    mean = image.reshape(-1, 3).mean(axis=0)
    target = np.asarray(rgb, dtype=np.float64) * 255.0
    # brightness detail as a share of the mean brightness, so a dark wood stays grainy; of
    # the hue detail only a little, else a photo's hues clash with the stated colour
    luma = np.maximum(mean.mean(), 8.0)
    bright = (image.mean(axis=2, keepdims=True) - mean.mean()) / luma
    hue = (image - image.mean(axis=2, keepdims=True)) - (mean - mean.mean())
    out = target * (1.0 + finish.contrast * bright) + (finish.contrast * HUE_SHARE) * hue
    return Image.fromarray(np.clip(np.rint(out), 0, 255).astype(np.uint8), "RGB")


# ----- mip pyramids ---------------------------------------------------------------------------


def mip_levels(image: np.ndarray) -> list[np.ndarray]:
    """Level 0 is the image; each next level halves both sides (rounding up), each texel the
    rounded mean of a 2x2 block, wrapping around at odd sides (the textures tile)."""
    levels = [np.ascontiguousarray(image[..., :3], dtype=np.uint8)]
    while levels[-1].shape[0] > 1 or levels[-1].shape[1] > 1:
        prev = levels[-1].astype(np.uint16)
        h, w = prev.shape[:2]
        rows = np.arange(0, h, 2)
        cols = np.arange(0, w, 2)
        r1, c1 = (rows + 1) % h, (cols + 1) % w
        total = (prev[rows][:, cols] + prev[rows][:, c1] + prev[r1][:, cols] + prev[r1][:, c1])
        levels.append(((total + 2) // 4).astype(np.uint8))
    return levels
