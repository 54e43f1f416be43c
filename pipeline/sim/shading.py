"""Per-pixel shading for the raster renderer's textured frames (`sim.shading: textured`).

After the z-buffer has picked each pixel's triangle, every pixel's colour is computed from its
own point on that triangle:
- the point is where the pixel's ray meets the triangle's plane, so texture coordinates, an
  affine function of the point on the plane, are perspective-correct per pixel;
- textures are sampled nearest-texel from a mip pyramid, the level chosen per pixel from the
  pixel's footprint on the surface (its distance and slant), so far and grazing floors do not
  shimmer;
- light is Lambert per face: ambient plus one sun-like directional light, both coloured;
- where no triangle is hit, the ray sees the outside: a ground plane at floor level below the
  horizon (hazing into the horizon colour with distance) and a sky gradient above.

Only +, -, *, /, sqrt and floor on IEEE doubles or floats, element by element, so frames are
the same bytes on every machine (no BLAS, no transcendental functions whose last bit may vary).
"""

from __future__ import annotations

import functools
import hashlib
from dataclasses import dataclass

import numpy as np

from pipeline.scene.textures import Outside
from pipeline.sim.kernels import count_colours
from pipeline.sim.scene_kernels import mip_texels, uv_maps_into

# Slant beyond which the mip level stops growing: grazing floors blur a little, not to grey.
MIN_COS = 0.35
# The sky gradient runs from the horizon to this elevation (sine), then stays the zenith colour.
SKY_SPAN = 0.5


# Light from the windows and the open sky reaches low surfaces less: at floor level this
# share of it, rising linearly to all of it at SKY_LIGHT_HEIGHT_M.
FLOOR_SKY_LIGHT = 0.8
SKY_LIGHT_HEIGHT_M = 1.6


@dataclass(frozen=True)
class SunLight:
    """Towards the sun (pybullet frame), and the ambient and sun colours (linear multipliers)."""

    direction: tuple[float, float, float]
    ambient: tuple[float, float, float]
    sun: tuple[float, float, float]

    def unit_direction(self) -> np.ndarray:
        d = np.asarray(self.direction, dtype=np.float64)
        return d / np.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])

    def of_normals(self, normals: np.ndarray) -> np.ndarray:
        """(n, 3) light per face from unit normals."""
        d = self.unit_direction()
        cos = normals[:, 0] * d[0] + normals[:, 1] * d[1] + normals[:, 2] * d[2]
        lit = np.maximum(cos, 0.0)[:, None] * np.asarray(self.sun)[None, :]
        return np.asarray(self.ambient)[None, :] + lit


@dataclass(frozen=True)
class Pyramid:
    texels: np.ndarray  # (m, 3) uint8, all levels, rows top first
    offsets: np.ndarray  # (levels,) int64 first texel of each level
    widths: np.ndarray  # (levels,) int64
    heights: np.ndarray  # (levels,) int64

    @functools.cached_property
    def rgba(self) -> np.ndarray:
        """(m,) uint32: the texels' bytes R, G, B, 255 (Atlas's layout)."""
        rgba = np.concatenate([self.texels, np.full((len(self.texels), 1), 255, np.uint8)],
                              axis=1)
        return np.ascontiguousarray(rgba).view(np.uint32).reshape(-1)


@functools.lru_cache(maxsize=256)  # library models have one atlas each
def _pyramid(digest: str, shape: tuple[int, int], data: bytes) -> Pyramid:
    """The mip pyramid, its levels computed by one compiled pass (scene_kernels.mip_texels;
    pipeline/reference/shading.py's `pyramid_reference` is the numpy, from `mip_levels`)."""
    image = np.frombuffer(data, dtype=np.uint8).reshape(*shape, 3)
    heights, widths = [shape[0]], [shape[1]]
    while heights[-1] > 1 or widths[-1] > 1:  # halved, rounding up, as mip_levels does
        heights.append((heights[-1] + 1) // 2)
        widths.append((widths[-1] + 1) // 2)
    w, h = np.array(widths, dtype=np.int64), np.array(heights, dtype=np.int64)
    sizes = w * h
    texels = np.empty((int(sizes.sum()), 3), dtype=np.uint8)
    mip_texels(image, texels, w, h)
    return Pyramid(texels=texels, offsets=np.cumsum(sizes) - sizes, widths=w, heights=h)


def pyramid_of(image: np.ndarray) -> Pyramid:
    """The mip pyramid of an (h, w, 3) uint8 image, cached per process by content."""
    image = np.ascontiguousarray(image[..., :3], dtype=np.uint8)
    data = image.tobytes()
    return _pyramid(hashlib.sha1(data).hexdigest(), image.shape[:2], data)


@dataclass(frozen=True)
class Atlas:
    """Several pyramids in one texel array (RGBA packed in uint32 for one gather per pixel);
    level tables flattened per (texture, level), padded with each one's last level."""

    texels: np.ndarray  # (m,) uint32, the bytes of R, G, B, 255
    depth: int  # levels per texture in the tables
    offsets: np.ndarray  # (k * depth,) int64
    widths: np.ndarray  # (k * depth,) int64
    heights: np.ndarray  # (k * depth,) int64
    widths_f: np.ndarray  # (k * depth,) float32
    heights_f: np.ndarray  # (k * depth,) float32
    last_level: np.ndarray  # (k,) int32

    @classmethod
    def of(cls, pyramids: list[Pyramid]) -> Atlas:
        if not pyramids:
            pyramids = [pyramid_of(np.zeros((1, 1, 3), dtype=np.uint8))]
        depth = max(len(p.offsets) for p in pyramids)
        base, offsets, widths, heights = 0, [], [], []
        for p in pyramids:
            pad = depth - len(p.offsets)
            offsets.append(np.r_[p.offsets, np.repeat(p.offsets[-1:], pad)] + base)
            widths.append(np.r_[p.widths, np.repeat(p.widths[-1:], pad)])
            heights.append(np.r_[p.heights, np.repeat(p.heights[-1:], pad)])
            base += len(p.texels)
        w, h = np.concatenate(widths), np.concatenate(heights)
        return cls(np.concatenate([p.rgba for p in pyramids]), depth,
                   np.concatenate(offsets).astype(np.int32), w.astype(np.int32), h,
                   w.astype(np.float32), h.astype(np.float32),
                   np.array([len(p.offsets) - 1 for p in pyramids], dtype=np.int32))

    def sample(self, texture: np.ndarray, u: np.ndarray, v: np.ndarray,
               footprint: np.ndarray) -> np.ndarray:
        """(p, 3) float32 colours of textures `texture` at (u, v) in tiles (v up): from the
        level where one texel covers about `footprint` level-0 texels, the nearest texel, or
        where a texel covers more than a pixel (footprint < 1), bilinear between four."""
        level = np.frexp(footprint)[1] - 2  # footprint in [2^k, 2^(k+1)): level k - 1
        level = np.minimum(np.maximum(level, 0), self.last_level[texture])
        row = texture * np.int32(self.depth) + level
        w, h = self.widths[row], self.heights[row]
        wf, hf = self.widths_f[row], self.heights_f[row]
        # the fraction of a tile, as texels; row 0 of an image is its top (v = 1)
        fu = (u - np.floor(u)) * wf
        fv = (np.ceil(v) - v) * hf
        col = np.minimum(fu, wf - 1).astype(np.int32)  # a float32 product may round up to w
        line = np.minimum(fv, hf - 1).astype(np.int32)
        base = self.offsets[row]
        out = self._unpack(self.texels[base + line * w + col])
        near = np.flatnonzero(footprint < 1.0)
        if len(near):
            out[near] = self._bilinear(base[near], w[near], h[near], fu[near], fv[near])
        return out

    @staticmethod
    def _unpack(texels: np.ndarray) -> np.ndarray:
        return texels.view(np.uint8).reshape(-1, 4)[:, :3].astype(np.float32)

    def _bilinear(self, base: np.ndarray, w: np.ndarray, h: np.ndarray, fu: np.ndarray,
                  fv: np.ndarray) -> np.ndarray:
        """Between the four texel centres around (fu, fv) (in texels), wrapping at the sides."""
        fu, fv = fu - np.float32(0.5), fv - np.float32(0.5)
        c0, r0 = np.floor(fu), np.floor(fv)
        a, b = (fu - c0)[:, None], (fv - r0)[:, None]
        c0, r0 = c0.astype(np.int32), r0.astype(np.int32)
        c0, r0 = np.where(c0 < 0, c0 + w, c0), np.where(r0 < 0, r0 + h, r0)
        c1, r1 = np.where(c0 + 1 >= w, 0, c0 + 1), np.where(r0 + 1 >= h, 0, r0 + 1)
        top = base + r0 * w
        low = base + r1 * w
        t00, t01 = self._unpack(self.texels[top + c0]), self._unpack(self.texels[top + c1])
        t10, t11 = self._unpack(self.texels[low + c0]), self._unpack(self.texels[low + c1])
        upper = t00 + (t01 - t00) * a
        lower = t10 + (t11 - t10) * a
        return upper + (lower - upper) * b


def uv_maps(corners: np.ndarray, uv: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per triangle, the affine map from a point on its plane to its texture coordinates:
    (maps (n, 2, 4): uv = maps[:, :, :3] . p + maps[:, :, 3]; valid (n,) bool). Solved from the
    corners with the normal as third axis (the adjugate, not LAPACK, for the same bits
    everywhere). Compiled (scene_kernels.uv_maps_into); `uv_maps_reference` is the numpy."""
    n = len(corners)
    maps = np.empty((n, 2, 4), dtype=np.float64)
    valid = np.empty(n, dtype=np.bool_)
    uv_maps_into(np.ascontiguousarray(corners, dtype=np.float64),
                 np.ascontiguousarray(uv, dtype=np.float64), maps, valid)
    return maps, valid


@dataclass(frozen=True)
class OutsideLook:
    """The outside as the renderer draws it (from prompts/render/textures.yaml)."""

    ground_texture: int  # atlas index, -1: the flat ground colour
    ground_tile: tuple[float, float]
    ground_density: float  # level-0 texels per metre
    ground_rgb: np.ndarray  # (3,) 0-255, lit (used when there is no texture)
    ground_light: np.ndarray  # (3,)
    haze_m: float
    horizon: np.ndarray  # (3,) 0-255
    zenith: np.ndarray  # (3,) 0-255

    @classmethod
    def of(cls, outside: Outside, light: SunLight, texture: int,
           tile: tuple[float, float], density: float) -> OutsideLook:
        ground_light = light.of_normals(np.array([[0.0, 0.0, 1.0]]))[0]
        return cls(texture, tile, density, np.asarray(outside.ground_rgb) * 255.0, ground_light,
                   outside.ground_haze_m, np.asarray(outside.sky_horizon_rgb) * 255.0,
                   np.asarray(outside.sky_zenith_rgb) * 255.0)


def outside_colours(look: OutsideLook, atlas: Atlas, eye: np.ndarray, d: np.ndarray,
                    d_len: np.ndarray, pixel_angle: float) -> np.ndarray:
    """(p, 3) colours of rays (p, 3) that hit nothing: ground below the horizon, sky above.
    The numpy reference of `kernels.shade_outside`, which the renderer runs (tested equal)."""
    out = np.empty((len(d), 3), dtype=np.float64)
    up = d[:, 2] / d_len
    sky = up >= 0.0
    s = np.minimum(up[sky] / SKY_SPAN, 1.0)[:, None]
    out[sky] = look.horizon + (look.zenith - look.horizon) * s
    down = np.flatnonzero(~sky)
    if len(down):
        dd = d[down]
        t = -eye[2] / dd[:, 2]
        x, y = eye[0] + t * dd[:, 0], eye[1] + t * dd[:, 1]
        dist = t * d_len[down]
        if look.ground_texture >= 0:
            foot = dist * pixel_angle / np.maximum(-up[down], MIN_COS) * look.ground_density
            texture = np.full(len(down), look.ground_texture, dtype=np.int32)
            base = atlas.sample(texture, x / look.ground_tile[0], y / look.ground_tile[1], foot)
            ground = base * look.ground_light
        else:
            ground = np.broadcast_to(look.ground_rgb * look.ground_light, (len(down), 3))
        haze = (dist / (dist + look.haze_m))[:, None]
        out[down] = ground * (1.0 - haze) + look.horizon * haze
    return out


def colour_stats(rgb: np.ndarray) -> tuple[int, float]:
    """(distinct colours, share of pure-white pixels) of an (H, W, 3) uint8 frame."""
    flat = np.ascontiguousarray(rgb, dtype=np.uint8).reshape(-1, 3)
    if not len(flat):
        return 0, 0.0
    distinct, white = count_colours(flat, _seen_colours())
    return distinct, white / len(flat)


@functools.cache
def _seen_colours() -> np.ndarray:
    """One bit per 24-bit colour (2 MB, once per process), all zero between calls."""
    return np.zeros(1 << 18, dtype=np.uint64)
