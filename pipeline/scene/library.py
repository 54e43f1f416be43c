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

from pipeline.parquet import RecordFileError
from pipeline.scene.assets import AssetLibraryError, load_index, load_model
from schemas.asset import AssetRecord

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
    _passages: dict[str, Passage | None] = field(default_factory=dict, repr=False)
    # what other modules derive from the whole library once per process (opening candidates)
    derived: dict[str, object] = field(default_factory=dict, repr=False)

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

    def passage(self, asset_id: str) -> Passage | None:
        """A door frame's clear passage (frame_passage), computed once per process."""
        if asset_id not in self._passages:
            self._passages[asset_id] = frame_passage(self.load(asset_id))
        return self._passages[asset_id]

    def model(self, asset_id: str) -> AssetRecord:
        try:
            return self._by_id[asset_id]
        except KeyError:
            raise KeyError(f"asset {asset_id!r} is not in the asset index") from None


def read_index(root: Path) -> list[AssetRecord]:
    """The asset index (schemas/asset.py); a file that is not one is one line naming it."""
    try:
        return load_index(root)
    except RecordFileError:
        raise  # names the file already
    except (AssetLibraryError, ValueError) as exc:
        raise RecordFileError(f"{root / INDEX_FILE}: {exc}") from None


def _loader(root: Path) -> Callable[[str], trimesh.Trimesh]:
    return functools.partial(load_model, root)  # cached per process there


MAX_TINT_GAIN = 3.0  # per channel: a near-black model is not lifted to any colour


def _tint_gain(mean: np.ndarray, rgb: tuple[float, float, float]) -> np.ndarray:
    return np.clip(np.asarray(rgb, dtype=np.float64) / np.maximum(mean, 1e-3), 0.0,
                   MAX_TINT_GAIN)


def _tint_offset(mean: np.ndarray, rgb: tuple[float, float, float]) -> np.ndarray:
    """What a capped gain leaves short of `rgb`, added to every texel: a near-black model
    named "oak" is drawn oak-coloured, not black (its detail scaled by the capped gain)."""
    return np.maximum(np.asarray(rgb, dtype=np.float64) - mean * _tint_gain(mean, rgb), 0.0)


def tinted_pixels(rgba: np.ndarray, gain: np.ndarray, offset: np.ndarray) -> np.ndarray:
    """(h, w, 4) uint8: each colour channel k of `rgba` (h, w, 4) uint8 as
    round(clip(value * gain[k] + offset[k], 0, 255)), alpha kept. By a table of the 256 values
    per channel: the same sums as `tinted_pixels_reference` (the whole image in float64)
    at a fraction of the time."""
    levels = np.arange(256, dtype=np.float64)[:, None]
    table = np.clip(levels * gain + offset, 0, 255).round().astype(np.uint8)  # (256, 3)
    out = np.empty_like(rgba)
    for k in range(3):
        out[..., k] = table[:, k][rgba[..., k]]
    out[..., 3] = rgba[..., 3]
    return out


def tinted_pixels_reference(rgba: np.ndarray, gain: np.ndarray,
                            offset: np.ndarray) -> np.ndarray:
    pixels = rgba.astype(np.float64)
    pixels[..., :3] = np.clip(pixels[..., :3] * gain + offset, 0, 255)
    return pixels.round().astype(np.uint8)


def tinted(mesh: trimesh.Trimesh, rgb: tuple[float, float, float]) -> trimesh.Trimesh:
    """The model with its texture scaled per channel so that its area-weighted mean colour is
    `rgb` (the object's material or colour, which its name states), its texture's detail kept;
    where the gain is capped (a near-black model), the rest is added as an offset.
    Meshes without a texture image are returned as they are."""
    visual = mesh.visual
    image = getattr(getattr(visual, "material", None), "image", None)
    uv = getattr(visual, "uv", None)
    if visual.kind != "texture" or image is None or uv is None or len(uv) != len(mesh.vertices):
        return mesh
    pixels = np.asarray(image.convert("RGBA"))
    h, w = pixels.shape[:2]
    centre = np.asarray(uv, dtype=np.float64)[mesh.faces].mean(axis=1) % 1.0
    px = np.clip((centre[:, 0] * w).astype(int), 0, w - 1)
    py = np.clip(((1.0 - centre[:, 1]) * h).astype(int), 0, h - 1)
    weights = mesh.area_faces / max(float(mesh.area_faces.sum()), 1e-12)
    mean = (pixels[py, px, :3].astype(np.float64) * weights[:, None]).sum(axis=0) / 255.0
    pixels = tinted_pixels(pixels, _tint_gain(mean, rgb), _tint_offset(mean, rgb) * 255.0)
    from PIL import Image

    out = mesh.copy()
    # a white colour factor: trimesh's default (grey 102) would darken every texel to 0.4
    material = trimesh.visual.material.SimpleMaterial(
        image=Image.fromarray(pixels, "RGBA"),
        diffuse=(255, 255, 255, 255))
    out.visual = trimesh.visual.TextureVisuals(uv=np.asarray(uv), material=material)
    return out


# ----- doors and windows in their openings ------------------------------------------------

# A door frame's faces stand this far proud of the wall's faces and into the passage: clear of
# the wall for the depth test, and under the grid's touch tolerance (pipeline/grid.py,
# TOUCH_TOLERANCE_M: 1 mm), so the passage the grid lets the agent through is the one drawn.
FRAME_PROUD_M = 0.0005
# A window model stands this far inside its hole on each side, so its outer faces do not
# z-fight with the hole's reveal.
WINDOW_INSET_M = 0.001
# Shares of a frame's height at which its clear width is measured (the narrowest counts).
PASSAGE_HEIGHTS = (0.05, 0.3, 0.6, 0.85)


@dataclass(frozen=True)
class Passage:
    """The clear opening through a door frame seen from its front, in the model's own frame
    (x from its centre, y from its bottom): nothing of the model is in x0 < x < x1, y < top."""

    x0: float
    x1: float
    top: float

    @property
    def width(self) -> float:
        return self.x1 - self.x0


def _cuts(tri: np.ndarray, axis: int, at: float) -> np.ndarray:
    """(k, 2) intervals, along the other axis, where the line `coordinate[axis] = at` crosses
    the 2-D triangles `tri` (n, 3, 2): what a ray along z through that line hits."""
    other = 1 - axis
    a, b = tri, np.roll(tri, -1, axis=1)  # the three edges of each triangle
    da, db = a[..., axis] - at, b[..., axis] - at
    crosses = (da * db <= 0) & (da != db)
    t = np.where(crosses, da / np.where(da != db, da - db, 1.0), 0.0)
    x = a[..., other] + t * (b[..., other] - a[..., other])
    flat = (da == 0) & (db == 0)  # an edge lying on the line
    lo = np.where(crosses, x, np.inf)
    hi = np.where(crosses, x, -np.inf)
    lo = np.minimum(lo, np.where(flat, np.minimum(a[..., other], b[..., other]), np.inf))
    hi = np.maximum(hi, np.where(flat, np.maximum(a[..., other], b[..., other]), -np.inf))
    lo, hi = lo.min(axis=1), hi.max(axis=1)
    keep = lo <= hi
    return np.stack([lo[keep], hi[keep]], axis=1)


def _free_run(cuts: np.ndarray, centre: float) -> tuple[float, float] | None:
    """The gap between the cuts around `centre`, or None when a cut covers it or one side is
    open."""
    if len(cuts) == 0 or np.any((cuts[:, 0] <= centre) & (cuts[:, 1] >= centre)):
        return None
    left, right = cuts[cuts[:, 1] < centre, 1], cuts[cuts[:, 0] > centre, 0]
    if not len(left) or not len(right):
        return None
    return float(left.max()), float(right.min())


def frame_passage(mesh: trimesh.Trimesh) -> Passage | None:
    """The clear passage of a door frame model (at its own size, bottom centre at the origin,
    front +z): the narrowest gap between its posts at PASSAGE_HEIGHTS, up to the lowest
    point of its lintel over that gap. None when the model is no frame (a leaf or a bar across
    the middle, no post on a side, nothing over the gap)."""
    tri = np.asarray(mesh.triangles)[:, :, :2]  # seen along z
    lo, hi = mesh.bounds
    centre, height = (lo[0] + hi[0]) / 2, hi[1] - lo[1]
    x0, x1 = -np.inf, np.inf
    for share in PASSAGE_HEIGHTS:
        run = _free_run(_cuts(tri, 1, lo[1] + share * height), centre)
        if run is None:
            return None
        x0, x1 = max(x0, run[0]), min(x1, run[1])
    if x1 <= x0:
        return None
    top = np.inf
    for x in np.linspace(x0, x1, 7)[1:-1]:
        cuts = _cuts(tri, 0, float(x))
        above = cuts[cuts[:, 1] > lo[1] + max(PASSAGE_HEIGHTS) * height]
        if np.any(cuts[:, 0] < lo[1] + max(PASSAGE_HEIGHTS) * height) or not len(above):
            return None
        top = min(top, float(above[:, 0].min()))
    return Passage(x0=float(x0), x1=float(x1), top=float(top - lo[1]))


def _placed(mesh: trimesh.Trimesh, bottom_centre: tuple[float, float, float],
            along: tuple[float, float]) -> trimesh.Trimesh:
    yaw = math.atan2(-along[1], along[0])  # the model's +x along the wall
    pose = trimesh.transformations.rotation_matrix(yaw, [0.0, 1.0, 0.0])
    pose[:3, 3] = bottom_centre
    return mesh.apply_transform(pose)


def opening_mesh(mesh: trimesh.Trimesh, width: float, height: float, depth: float,
                 bottom_centre: tuple[float, float, float],
                 along: tuple[float, float]) -> trimesh.Trimesh:
    """A window model scaled into its hole (WINDOW_INSET_M inside it): `width` along the wall
    (direction `along`, x and z), `height` up, `depth` (the wall's thickness) across it, its
    bottom centre at `bottom_centre`."""
    inset = WINDOW_INSET_M
    out = fitted_mesh(mesh, (width - 2 * inset, height - 2 * inset, depth))
    out.apply_translation([0.0, inset, 0.0])
    return _placed(out, bottom_centre, along)


def door_frame_mesh(mesh: trimesh.Trimesh, passage: Passage, width: float, height: float,
                    depth: float, bottom_centre: tuple[float, float, float],
                    along: tuple[float, float]) -> trimesh.Trimesh:
    """A door frame scaled so that its clear passage is the door's hole (`width` x `height`,
    FRAME_PROUD_M inside it): its posts and lintel lie in the wall around the hole, its faces
    FRAME_PROUD_M proud of the wall's (`depth`: the wall's thickness), so the hole the grid
    walks through stays clear. Bottom centre of the hole at `bottom_centre`."""
    out = mesh.copy()
    lo, hi = out.bounds
    out.apply_translation([-(passage.x0 + passage.x1) / 2, -lo[1], -(lo[2] + hi[2]) / 2])
    scale = [(width - 2 * FRAME_PROUD_M) / passage.width,
             (height - FRAME_PROUD_M) / passage.top,
             (depth + 2 * FRAME_PROUD_M) / max(hi[2] - lo[2], 1e-9)]
    out.apply_transform(np.diag([*scale, 1.0]))
    return _placed(out, bottom_centre, along)


def library_root(owner: str, asset_id: str, assets_dir: str | Path | None) -> Path:
    """The asset library `owner` (an object or a house) is drawn from: `assets_dir`; none
    given is one line naming the model (domain code reads no artifacts root of its own)."""
    if assets_dir is None:
        raise FileNotFoundError(f"{owner}: drawn with library model {asset_id}, but no asset "
                                "library was given (the run's artifacts/assets)")
    return Path(assets_dir)


@functools.lru_cache(maxsize=4)
def open_library(root: Path) -> ModelLibrary | None:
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
    origin; textures and colours as loaded (a texture's image is shared, not copied: treat it
    as read-only)."""
    lo, hi = mesh.bounds
    extent = np.maximum(hi - lo, 1e-9)
    shift = np.array([-(lo[0] + hi[0]) / 2, -lo[1], -(lo[2] + hi[2]) / 2])
    scale = np.asarray(size, float) / extent
    # the sums apply_translation and apply_transform(diag(scale)) compute (their products with
    # 0 and 1 add nothing; + 0.0 gives their +0 for -0), without copying the texture
    vertices = ((np.asarray(mesh.vertices) + shift) + 0.0) * scale + 0.0
    return trimesh.Trimesh(vertices=vertices, faces=np.array(mesh.faces), visual=_visual_of(mesh),
                           metadata=dict(mesh.metadata), process=False)


def _visual_of(mesh: trimesh.Trimesh):
    """A copy of the mesh's visual sharing its texture image (uv and colours copied)."""
    visual = mesh.visual
    if visual.kind == "texture":
        uv = None if visual.uv is None else np.array(visual.uv)
        return trimesh.visual.TextureVisuals(uv=uv, material=visual.material)
    return visual.copy()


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
