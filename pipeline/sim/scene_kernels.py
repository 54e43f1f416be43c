"""Compiled per-triangle loops of the raster renderer's per-house setup (numba, `cache=True`).

As in `pipeline/sim/kernels.py`: each kernel does, triangle by triangle, exactly the
element-wise IEEE arithmetic of the numpy function it replaces (kept as its reference and
tested equal in tests/sim/test_raster.py), in the same order, with no fastmath (no reassociation,
no fused multiply-add) and numpy's error model.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, nogil=True, error_model="numpy")
def first_of_plane(normals: np.ndarray, offsets: np.ndarray, scale: float) -> np.ndarray:
    """(n,) int64: for each face, the first face whose plane (normal and offset rounded as
    np.round(x, decimals) does: rint(x * scale) / scale) equals its own (==, so -0.0 is 0.0;
    a plane with a nan is its own). `reference.raster.snap_planes_reference` by a hash table
    instead of a sort."""
    n = normals.shape[0]
    keys = np.empty((n, 4), dtype=np.float64)
    for i in range(n):
        for k in range(3):
            # + 0.0 turns -0.0 into 0.0: equal keys, equal bits for the hash
            keys[i, k] = np.rint(normals[i, k] * scale) / scale + 0.0
        keys[i, 3] = np.rint(offsets[i] * scale) / scale + 0.0
    bits = keys.view(np.uint64)
    size = 1
    while size < 2 * n:
        size *= 2
    mask = np.uint64(size - 1)
    table = np.full(size, -1, dtype=np.int64)
    chosen = np.empty(n, dtype=np.int64)
    for i in range(n):
        k0, k1, k2, k3 = keys[i, 0], keys[i, 1], keys[i, 2], keys[i, 3]
        if k0 != k0 or k1 != k1 or k2 != k2 or k3 != k3:
            chosen[i] = i
            continue
        h = np.uint64(1469598103934665603)
        for k in range(4):
            h = (h ^ bits[i, k]) * np.uint64(1099511628211)
            h ^= h >> np.uint64(29)
        slot = h & mask
        while True:
            j = table[slot]
            if j < 0:
                table[slot] = i
                chosen[i] = i
                break
            if keys[j, 0] == k0 and keys[j, 1] == k1 and keys[j, 2] == k2 and keys[j, 3] == k3:
                chosen[i] = j
                break
            slot = (slot + np.uint64(1)) & mask
    return chosen


@njit(cache=True, nogil=True, error_model="numpy")
def uv_maps_into(corners: np.ndarray, uv: np.ndarray, maps: np.ndarray,
                 valid: np.ndarray) -> None:
    """`shading.uv_maps_reference` triangle by triangle into maps (n, 2, 4) and valid (n,)."""
    for t in range(corners.shape[0]):
        p0x, p0y, p0z = corners[t, 0, 0], corners[t, 0, 1], corners[t, 0, 2]
        ax, ay, az = corners[t, 1, 0] - p0x, corners[t, 1, 1] - p0y, corners[t, 1, 2] - p0z
        bx, by, bz = corners[t, 2, 0] - p0x, corners[t, 2, 1] - p0y, corners[t, 2, 2] - p0z
        cx, cy, cz = ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx
        bc0, bc1, bc2 = by * cz - bz * cy, bz * cx - bx * cz, bx * cy - by * cx
        ca0, ca1, ca2 = cy * az - cz * ay, cz * ax - cx * az, cx * ay - cy * ax
        det = ax * bc0 + ay * bc1 + az * bc2
        ok = abs(det) > 1e-18
        valid[t] = ok
        if not ok:
            for r in range(2):
                for k in range(4):
                    maps[t, r, k] = 0.0
            continue
        for r in range(2):
            u0 = uv[t, 0, r]
            d1 = uv[t, 1, r] - u0
            d2 = uv[t, 2, r] - u0
            l0 = (d1 * bc0 + d2 * ca0) / det
            l1 = (d1 * bc1 + d2 * ca1) / det
            l2 = (d1 * bc2 + d2 * ca2) / det
            maps[t, r, 0] = l0
            maps[t, r, 1] = l1
            maps[t, r, 2] = l2
            maps[t, r, 3] = u0 - (l0 * p0x + l1 * p0y + l2 * p0z)


@njit(cache=True, nogil=True, error_model="numpy")
def gather_faces(vertices: np.ndarray, uv: np.ndarray, faces: np.ndarray, corners: np.ndarray,
                 normals: np.ndarray, offsets: np.ndarray, nonzero: np.ndarray,
                 face_uv: np.ndarray) -> None:
    """Per face of `faces` (n, 3) (rows of `vertices` (m, 3), house frame): its corners in
    pybullet's frame (n, 3, 3), its unit normal as `world.shape_faces` computes it (the cross
    product of the edges from corner 0 over its length, zero for a zero length), its plane's
    offset (normal . corner 0, as `raster.scene_triangles` sums it), whether the unit normal's
    length (np.linalg.norm's sum) is above 0, and, when `face_uv` has rows, its corners' uv."""
    with_uv = face_uv.shape[0] > 0
    for t in range(faces.shape[0]):
        for j in range(3):
            v = faces[t, j]
            corners[t, j, 0] = vertices[v, 0]
            corners[t, j, 1] = vertices[v, 2]  # house (x, y, z) is pybullet (x, z, y)
            corners[t, j, 2] = vertices[v, 1]
            if with_uv:
                face_uv[t, j, 0] = uv[v, 0]
                face_uv[t, j, 1] = uv[v, 1]
        p0x, p0y, p0z = corners[t, 0, 0], corners[t, 0, 1], corners[t, 0, 2]
        ax, ay, az = corners[t, 1, 0] - p0x, corners[t, 1, 1] - p0y, corners[t, 1, 2] - p0z
        bx, by, bz = corners[t, 2, 0] - p0x, corners[t, 2, 1] - p0y, corners[t, 2, 2] - p0z
        nx, ny, nz = ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx
        length = np.sqrt(nx * nx + ny * ny + nz * nz)
        if length > 0:
            nx, ny, nz = nx / length, ny / length, nz / length
        else:
            nx, ny, nz = 0.0, 0.0, 0.0
        normals[t, 0], normals[t, 1], normals[t, 2] = nx, ny, nz
        offsets[t] = nx * p0x + ny * p0y + nz * p0z
        nonzero[t] = np.sqrt(nx * nx + ny * ny + nz * nz) > 0


@njit(cache=True, nogil=True, error_model="numpy")
def texel_face_colours(uv: np.ndarray, image: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(n, 4) uint8: each face's colour from the texels at its corners' uv in `image`
    (h, w, 4) uint8, as trimesh's uv_to_color then vertex_to_face_color give it (the texel
    nearest (u (w - 1), (1 - v) (h - 1)) wrapped; the corners' mean, truncated)."""
    h, w = image.shape[0], image.shape[1]
    rows = np.empty(uv.shape[0], dtype=np.int64)
    cols = np.empty(uv.shape[0], dtype=np.int64)
    for v in range(uv.shape[0]):
        x = (uv[v, 0] * (w - 1)) % w
        y = ((1 - uv[v, 1]) * (h - 1)) % h
        cols[v] = np.int64(np.rint(x)) % w
        rows[v] = np.int64(np.rint(y)) % h
    out = np.empty((faces.shape[0], 4), dtype=np.uint8)
    for f in range(faces.shape[0]):
        a, b, c = faces[f, 0], faces[f, 1], faces[f, 2]
        for k in range(4):
            total = (np.float64(image[rows[a], cols[a], k]) + np.float64(image[rows[b], cols[b], k])
                     + np.float64(image[rows[c], cols[c], k]))
            out[f, k] = np.uint8(total / 3.0)
    return out


@njit(cache=True, nogil=True, error_model="numpy")
def colour_groups(colours: np.ndarray, max_colours: int) -> tuple[np.ndarray, np.ndarray]:
    """(the distinct colours (k, 4) uint8 in order, each face's index among them) of face
    colours (n, 4) uint8, coarsened while more than `max_colours` (a shift of 1 to 7 bits,
    the dropped bits set to their middle): `world.colour_groups_reference`, which sorts the
    rows by their big-endian uint32 and keeps each one's first face, in one compiled pass."""
    n = colours.shape[0]
    c = colours.copy()
    packed = np.empty(n, dtype=np.uint32)
    shift = 0
    while True:
        for i in range(n):
            packed[i] = ((np.uint32(c[i, 0]) << 24) | (np.uint32(c[i, 1]) << 16)
                         | (np.uint32(c[i, 2]) << 8) | np.uint32(c[i, 3]))
        distinct = np.unique(packed)
        if len(distinct) <= max_colours or shift >= 7:
            break
        shift += 1
        low = np.uint8(1 << (shift - 1))
        for i in range(n):
            for k in range(4):
                c[i, k] = np.uint8((c[i, k] >> shift) << shift) | low
    inverse = np.searchsorted(distinct, packed).astype(np.int64)
    first = np.full(len(distinct), -1, dtype=np.int64)
    for i in range(n):
        if first[inverse[i]] < 0:
            first[inverse[i]] = i
    unique = np.empty((len(distinct), 4), dtype=np.uint8)
    for j in range(len(distinct)):
        unique[j] = c[first[j]]
    return unique, inverse


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _maximum(a: float, b: float) -> float:
    """np.maximum of two values: a nan propagates, and of equal values (0.0 and -0.0) b."""
    return a if (a > b or a != a) else b


@njit(cache=True, nogil=True, error_model="numpy")
def flat_colours(rgba: np.ndarray, normals: np.ndarray, light: np.ndarray, ambient: float,
                 diffuse: float, specular: float, out: np.ndarray) -> None:
    """`reference.raster.shade_reference` face by face into out (n, 3) uint8 (`light`: unit, towards
    the light; the specular exponent 2)."""
    l0, l1, l2 = light[0], light[1], light[2]
    for f in range(rgba.shape[0]):
        n0, n1, n2 = normals[f, 0], normals[f, 1], normals[f, 2]
        cos = n0 * l0 + n1 * l1 + n2 * l2
        twice = 2.0 * cos
        r0, r1, r2 = n0 * twice - l0, n1 * twice - l1, n2 * twice - l2
        length = np.sqrt(r0 * r0 + r1 * r1 + r2 * r2)
        up = r2 / length if length > 0 else 0.0
        up = _maximum(up, 0.0)
        lit = diffuse * _maximum(cos, 0.0) + specular * (up * up)
        for k in range(3):
            base = np.floor(rgba[f, k] * 255.0)
            c = np.floor(np.float32(ambient * base + lit * base))
            out[f, k] = np.uint8(c if c < np.float32(255.0) else np.float32(255.0))


@njit(cache=True, nogil=True, error_model="numpy")
def surface_faces(index: np.ndarray, texture: np.ndarray, valid: np.ndarray, maps: np.ndarray,
                  multiplier: np.ndarray, rgba: np.ndarray, sizes: np.ndarray,
                  normals: np.ndarray, sun_dir: np.ndarray, ambient: np.ndarray,
                  sun: np.ndarray, untextured_density: float, lit: np.ndarray,
                  texture_out: np.ndarray, uv: np.ndarray, density: np.ndarray) -> None:
    """`reference.raster.surface_faces_reference` face by face: for the n faces `index` (rows of
    `texture`, the image keys, -1 none, of `multiplier` and of `rgba`; their uv `maps` valid
    or not), into the (n + 1)-row outputs (the last row the
    background's): the light times the multiplier (or the mesh colour of a face drawn
    without its texture) as float32, the atlas index, the uv map (zero without a texture)
    and the level-0 texels per metre."""
    n = index.shape[0]
    d0, d1, d2 = sun_dir[0], sun_dir[1], sun_dir[2]
    for f in range(n):
        g = index[f]
        t = texture[g] + 1
        plain = t == 0 or not valid[f]
        if plain:
            t = 0
        texture_out[f] = np.int32(t)
        cos = normals[f, 0] * d0 + normals[f, 1] * d1 + normals[f, 2] * d2
        bright = _maximum(cos, 0.0)
        for k in range(3):
            rgb = rgba[g, k] if plain else multiplier[g, k]
            lit[f, k] = np.float32(rgb * (ambient[k] + bright * sun[k]))
        if plain:
            for r in range(2):
                for k in range(4):
                    uv[f, r, k] = 0.0
            density[f] = untextured_density
            continue
        for r in range(2):
            for k in range(4):
                uv[f, r, k] = maps[f, r, k]
        m0, m1, m2 = maps[f, 0, 0], maps[f, 0, 1], maps[f, 0, 2]
        du = np.sqrt(m0 * m0 + m1 * m1 + m2 * m2) * sizes[t, 0]
        m0, m1, m2 = maps[f, 1, 0], maps[f, 1, 1], maps[f, 1, 2]
        dv = np.sqrt(m0 * m0 + m1 * m1 + m2 * m2) * sizes[t, 1]
        density[f] = _maximum(du, dv)
    for k in range(3):
        lit[n, k] = np.float32(0.0)
    texture_out[n] = 0
    for r in range(2):
        for k in range(4):
            uv[n, r, k] = 0.0
    density[n] = untextured_density


@njit(cache=True, nogil=True, error_model="numpy")
def mip_texels(image: np.ndarray, texels: np.ndarray, widths: np.ndarray,
               heights: np.ndarray) -> None:
    """The mip pyramid of an (h, w, 3) uint8 image into `texels` (all levels' texels, rows
    top first, level after level; widths and heights have one entry per level, their
    sizes already set by the caller): `pipeline.scene.textures.mip_levels`'s integers, each
    texel the rounded mean (total + 2) // 4 of a 2x2 block, wrapping at odd sides, in one
    buffer (no array per level, no concatenation)."""
    h, w = image.shape[0], image.shape[1]
    for r in range(h):
        for c in range(w):
            for k in range(3):
                texels[r * w + c, k] = image[r, c, k]
    base = 0
    for level in range(1, widths.shape[0]):
        h, w = heights[level - 1], widths[level - 1]
        nh, nw = heights[level], widths[level]
        out = base + h * w
        for i in range(nh):
            r0 = 2 * i
            r1 = (r0 + 1) % h
            for j in range(nw):
                c0 = 2 * j
                c1 = (c0 + 1) % w
                for k in range(3):
                    total = (np.int64(texels[base + r0 * w + c0, k])
                             + np.int64(texels[base + r0 * w + c1, k])
                             + np.int64(texels[base + r1 * w + c0, k])
                             + np.int64(texels[base + r1 * w + c1, k]))
                    texels[out + i * nw + j, k] = np.uint8((total + 2) // 4)
        base = out


@njit(cache=True, nogil=True, error_model="numpy")
def chunk_radii(points: np.ndarray, starts: np.ndarray, centres: np.ndarray,
                radii: np.ndarray) -> None:
    """Each chunk's radius about its centre (chunk k: the points 3 starts[k] up to
    3 starts[k + 1], the last to the end): the largest sqrt(dx dx + dy dy + dz dz) of its
    points, summed left to right, a nan winning as np.maximum's does
    (`reference.raster.chunk_radii_reference`, numpy's reduceat)."""
    k_chunks = starts.shape[0]
    n = points.shape[0]
    for k in range(k_chunks):
        first = 3 * starts[k]
        end = 3 * starts[k + 1] if k + 1 < k_chunks else n
        cx, cy, cz = centres[k, 0], centres[k, 1], centres[k, 2]
        radius = -np.inf
        for i in range(first, end):
            d0 = points[i, 0] - cx
            d1 = points[i, 1] - cy
            d2 = points[i, 2] - cz
            r = np.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
            if not (radius > r or radius != radius):  # np.maximum(radius, r)
                radius = r
        radii[k] = radius
