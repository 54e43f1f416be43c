"""Library models as the layout, the simulator, the pictures and the GLB use them: the asset
index (artifacts/assets/index.parquet, schemas/asset.py), the model meshes scaled into an
object's box, and the flat places on a model where small objects stand.

A model is drawn scaled per side to exactly the object's box (x in [-w/2, w/2], y in [0, h],
z in [-d/2, d/2], front +z): the box the grid and the placement use is the model's bounding box,
so a library model never changes what is reachable. Matching (pipeline/layout/matching.py) keeps
the per-side scales within `layout.match.max_stretch` of each other.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import trimesh

from pipeline.assets.library import AssetLibraryError, load_index, load_model
from pipeline.config import REPO_ROOT
from schemas.asset import AssetRecord

DEFAULT_ASSETS_DIR = REPO_ROOT / "artifacts" / "assets"
INDEX_FILE = "index.parquet"
SURFACE_GRID = 24  # vertical rays per side when finding where things stand on a model
UP_NORMAL_Y = 0.8  # a face this close to horizontal holds things
LEVEL_TOL = 0.03  # of the model's height: hits this close are one level
MIN_SURFACE_SHARE = 0.04  # of the footprint: smaller flat places hold nothing


@dataclass(frozen=True)
class UnitSurface:
    """A flat place on a model normalised to the unit box (x, z in [-0.5, 0.5], y in [0, 1]);
    `clearance` is free height above it (inf: nothing above)."""

    x0: float
    x1: float
    z0: float
    z1: float
    y: float
    clearance: float


@dataclass
class ModelLibrary:
    models: list[AssetRecord]
    load: Callable[[str], trimesh.Trimesh]  # asset_id -> the model at its own size
    _by_id: dict[str, AssetRecord] = field(default_factory=dict, repr=False)
    _surfaces: dict[str, tuple[UnitSurface, ...]] = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        self._by_id = {m.asset_id: m for m in self.models}

    def surfaces(self, asset_id: str, axes: str | None = None) -> tuple[UnitSurface, ...]:
        """Where things stand on a model (turned by `axes`), in the unit box (computed once
        per process)."""
        key = f"{asset_id}/{axes or AXES}"
        if key not in self._surfaces:
            unit = fitted_mesh(turned(self.load(asset_id), axes), (1.0, 1.0, 1.0))
            self._surfaces[key] = tuple(unit_surfaces(unit))
        return self._surfaces[key]

    def model(self, asset_id: str) -> AssetRecord:
        try:
            return self._by_id[asset_id]
        except KeyError:
            raise KeyError(f"asset {asset_id!r} is not in the asset index") from None


def read_index(root: Path) -> list[AssetRecord]:
    """The asset index (schemas/asset.py); a file that is not one is one line naming it."""
    try:
        return load_index(root)
    except (AssetLibraryError, ValueError) as exc:
        raise ValueError(f"{root / INDEX_FILE}: {exc}") from None


def _loader(root: Path) -> Callable[[str], trimesh.Trimesh]:
    return functools.partial(load_model, root)  # cached per process there


MAX_TINT_GAIN = 3.0  # per channel: a near-black model is not lifted to any colour


def tinted(mesh: trimesh.Trimesh, rgb: tuple[float, float, float]) -> trimesh.Trimesh:
    """The model with its texture scaled per channel so that its area-weighted mean colour is
    `rgb` (the object's material or colour, which its name states), its texture's detail kept.
    Meshes without a texture image are returned as they are."""
    visual = mesh.visual
    image = getattr(getattr(visual, "material", None), "image", None)
    uv = getattr(visual, "uv", None)
    if visual.kind != "texture" or image is None or uv is None or len(uv) != len(mesh.vertices):
        return mesh
    pixels = np.asarray(image.convert("RGBA"), dtype=np.float64)
    h, w = pixels.shape[:2]
    centre = np.asarray(uv, dtype=np.float64)[mesh.faces].mean(axis=1) % 1.0
    px = np.clip((centre[:, 0] * w).astype(int), 0, w - 1)
    py = np.clip(((1.0 - centre[:, 1]) * h).astype(int), 0, h - 1)
    weights = mesh.area_faces / max(float(mesh.area_faces.sum()), 1e-12)
    mean = (pixels[py, px, :3] * weights[:, None]).sum(axis=0) / 255.0
    gain = np.clip(np.asarray(rgb, dtype=np.float64) / np.maximum(mean, 1e-3), 0.0,
                   MAX_TINT_GAIN)
    pixels[..., :3] = np.clip(pixels[..., :3] * gain, 0, 255)
    from PIL import Image

    out = mesh.copy()
    out.visual = trimesh.visual.TextureVisuals(
        uv=np.asarray(uv), image=Image.fromarray(pixels.round().astype(np.uint8), "RGBA"))
    return out


def opening_mesh(mesh: trimesh.Trimesh, width: float, height: float, depth: float,
                 bottom_centre: tuple[float, float, float],
                 along: tuple[float, float]) -> trimesh.Trimesh:
    """A door or window model scaled into its opening: `width` along the wall (direction
    `along`, x and z), `height` up, `depth` (the wall's thickness) across it, its bottom centre
    at `bottom_centre`."""
    out = fitted_mesh(mesh, (width, height, depth))
    yaw = math.atan2(-along[1], along[0])  # the model's +x along the wall
    pose = trimesh.transformations.rotation_matrix(yaw, [0.0, 1.0, 0.0])
    pose[:3, 3] = bottom_centre
    return out.apply_transform(pose)


@functools.lru_cache(maxsize=4)
def open_library(root: Path = DEFAULT_ASSETS_DIR) -> ModelLibrary | None:
    """The library under `root`, or None when it has no index (no assets stage run)."""
    root = Path(root)
    if not (root / INDEX_FILE).is_file():
        return None
    return ModelLibrary(read_index(root), _loader(root))


# ----- meshes in an object's box -----------------------------------------------------------

AXES = "xyz"  # a model as its library has it


def axes_matrix(axes: str) -> np.ndarray:
    """The rotation that puts the model's axes `axes[i]` along the object's axis i (an odd
    permutation turns the new x round, so the matrix is a rotation, never a mirror)."""
    if sorted(axes) != ["x", "y", "z"]:
        raise ValueError(f"asset axes {axes!r}: not a permutation of 'xyz'")
    rot = np.zeros((3, 3))
    for i, a in enumerate(axes):
        rot[i, "xyz".index(a)] = 1.0
    if np.linalg.det(rot) < 0:
        rot[0] *= -1.0
    return rot


def turned_dims(dims: tuple[float, float, float], axes: str) -> tuple[float, float, float]:
    return tuple(dims["xyz".index(a)] for a in axes)  # type: ignore[return-value]


def turned(mesh: trimesh.Trimesh, axes: str | None) -> trimesh.Trimesh:
    """The model with its axes put along the object's (see `axes_matrix`); as it is for None
    or "xyz"."""
    if axes is None or axes == AXES:
        return mesh
    pose = np.eye(4)
    pose[:3, :3] = axes_matrix(axes)
    return mesh.copy().apply_transform(pose)



def fitted_mesh(mesh: trimesh.Trimesh, size: tuple[float, float, float]) -> trimesh.Trimesh:
    """A copy of the model scaled per side to exactly `size` (w, h, d), bottom centre at the
    origin; textures and colours as loaded."""
    out = mesh.copy()
    lo, hi = out.bounds
    extent = np.maximum(hi - lo, 1e-9)
    out.apply_translation([-(lo[0] + hi[0]) / 2, -lo[1], -(lo[2] + hi[2]) / 2])
    out.apply_transform(np.diag([*(np.asarray(size, float) / extent), 1.0]))
    return out


def _vertical_hits(tri: np.ndarray, px: np.ndarray, pz: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(point index, height, triangle index) of every triangle above each (x, z) point."""
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    d1 = np.stack([b[:, 0] - a[:, 0], b[:, 2] - a[:, 2]], 1)
    d2 = np.stack([c[:, 0] - a[:, 0], c[:, 2] - a[:, 2]], 1)
    det = d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]
    ok = np.abs(det) > 1e-12
    a, b, c, d1, d2, det = a[ok], b[ok], c[ok], d1[ok], d2[ok], det[ok]
    idx = np.flatnonzero(ok)
    out_p, out_y, out_t = [], [], []
    for start in range(0, len(px), 32):
        qx = px[start:start + 32, None] - a[None, :, 0]
        qz = pz[start:start + 32, None] - a[None, :, 2]
        u = (qx * d2[None, :, 1] - qz * d2[None, :, 0]) / det
        v = (d1[None, :, 0] * qz - d1[None, :, 1] * qx) / det
        inside = (u >= 0) & (v >= 0) & (u + v <= 1)
        pi, ti = np.nonzero(inside)
        y = (a[ti, 1] + u[pi, ti] * (b[ti, 1] - a[ti, 1]) + v[pi, ti] * (c[ti, 1] - a[ti, 1]))
        out_p.append(pi + start)
        out_y.append(y)
        out_t.append(idx[ti])
    return np.concatenate(out_p), np.concatenate(out_y), np.concatenate(out_t)


def _largest_rectangle(mask: np.ndarray) -> tuple[int, int, int, int] | None:
    """(row0, row1, col0, col1), inclusive, of the largest all-true rectangle."""
    rows, cols = mask.shape
    heights = np.zeros(cols, int)
    best, best_area = None, 0
    for r in range(rows):
        heights = np.where(mask[r], heights + 1, 0)
        stack: list[int] = []
        for cidx in range(cols + 1):
            h = heights[cidx] if cidx < cols else 0
            while stack and heights[stack[-1]] >= h:
                top = stack.pop()
                left = stack[-1] + 1 if stack else 0
                area = heights[top] * (cidx - left)
                if area > best_area:
                    best_area = area
                    best = (r - heights[top] + 1, r, left, cidx - 1)
            stack.append(cidx)
    return best


def unit_surfaces(mesh: trimesh.Trimesh, grid: int = SURFACE_GRID) -> list[UnitSurface]:
    """Flat, upward-facing places of a mesh already fitted to the unit box, found with vertical
    rays: per height level, the largest rectangle of rays that stand on it, with the free
    height above."""
    tri = np.asarray(mesh.triangles, float)
    if len(tri) == 0:
        return []
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    norm = np.linalg.norm(normals, axis=1)
    up = normals[:, 1] > UP_NORMAL_Y * np.maximum(norm, 1e-12)  # outward normals, as loaded
    centres = (np.arange(grid) + 0.5) / grid - 0.5
    gx, gz = np.meshgrid(centres, centres, indexing="ij")
    px, pz = gx.ravel(), gz.ravel()
    pi, y, ti = _vertical_hits(tri, px, pz)
    order = np.lexsort((y, pi))
    pi, y, ti = pi[order], y[order], ti[order]
    # per ray: each upward hit stands things at y, free up to the next hit above
    levels: list[tuple[int, float, float]] = []  # (ray, y, clearance)
    for k in range(len(pi)):
        if not up[ti[k]]:
            continue
        nxt = k + 1
        while nxt < len(pi) and pi[nxt] == pi[k] and y[nxt] - y[k] < 1e-4:
            nxt += 1
        above = y[nxt] - y[k] if nxt < len(pi) and pi[nxt] == pi[k] else math.inf
        if above > LEVEL_TOL:
            levels.append((int(pi[k]), float(y[k]), float(above)))
    out: list[UnitSurface] = []
    if not levels:
        return out
    heights = np.array([lv[1] for lv in levels])
    for level_y in _level_centres(heights):
        mask = np.zeros((grid, grid), bool)
        top = np.full((grid, grid), -np.inf)
        free = np.full((grid, grid), np.inf)
        for ray, hy, clear in levels:
            if abs(hy - level_y) <= LEVEL_TOL:
                i, j = divmod(ray, grid)
                mask[i, j] = True
                top[i, j] = max(top[i, j], hy)
                free[i, j] = min(free[i, j], clear)
        rect = _largest_rectangle(mask)
        if rect is None:
            continue
        r0, r1, c0, c1 = rect
        if min(r1 - r0, c1 - c0) < 1 or (r1 - r0 + 1) * (c1 - c0 + 1) < MIN_SURFACE_SHARE * grid**2:
            continue
        ys = top[r0:r1 + 1, c0:c1 + 1]
        surface_y = float(ys.max())
        clearance = float((free[r0:r1 + 1, c0:c1 + 1] - (surface_y - ys)).min())
        out.append(UnitSurface(float(centres[r0]), float(centres[r1]), float(centres[c0]),
                               float(centres[c1]), surface_y, clearance))
    return out


def _level_centres(heights: np.ndarray) -> list[float]:
    """Heights grouped into levels LEVEL_TOL apart; the mean of each."""
    values = np.sort(heights)
    groups: list[list[float]] = [[float(values[0])]]
    for v in values[1:]:
        if v - groups[-1][-1] <= LEVEL_TOL:
            groups[-1].append(float(v))
        else:
            groups.append([float(v)])
    return [float(np.mean(g)) for g in groups]
