"""Compiled per-pixel loops of the raster renderer (numba, `cache=True`: compiled once per
machine into __pycache__, then loaded in a fraction of a second).

Each kernel does, pixel by pixel, exactly the element-wise IEEE arithmetic that the numpy
formulation it replaces did on whole arrays, in the same order and the same precision (float32
where that was float32), with no fastmath (no reassociation, no fused multiply-add) and
numpy's error model (a division by zero gives inf or nan, as in numpy, not an exception): the
frames are the same bytes as the numpy code's, on every machine. `tests/sim/test_textured.py`
checks the texture sampler against `Atlas.sample`, the numpy reference.

The helpers a kernel calls per pixel or per triangle are inlined into it (`inline="always"`,
numba's own IR inlining, which leaves the arithmetic as it is): called, each one passed its
arrays as structs on every pixel, and the textured shading took 6.0 ms a frame; inlined, 2.8.
"""

from __future__ import annotations

import sys

import numpy as np
from numba import njit

F0 = np.float32(0.0)
F1 = np.float32(1.0)
HALF = np.float32(0.5)
F255 = np.float32(255.0)
BYTE = np.uint32(0xFF)
# where R, G and B sit in an atlas texel's uint32 (its bytes R, G, B, 255 in memory)
CHANNEL_SHIFT = (np.uint32(0), np.uint32(8), np.uint32(16)) if sys.byteorder == "little" else (
    np.uint32(24), np.uint32(16), np.uint32(8))


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _level(footprint: float, last: int) -> int:
    """frexp's exponent - 2, clamped to [0, last]: the level where a texel covers about
    `footprint` level-0 texels (Atlas.sample's rule; counted by doubling, which is exact and
    faster than numba's frexp). A nan footprint gets level 0, as frexp's exponent 0 gives."""
    level = 0
    threshold = 4.0
    while footprint >= threshold and level < last:
        level += 1
        threshold *= 2.0
    return level


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _bilinear_rows(base: int, w: int, h: int, c0f: float, r0f: float
                   ) -> tuple[int, int, int, int]:
    """(top row + c0, top row + c1, low row + c0, low row + c1): the four texels around a
    bilinear sample whose top-left cell is (floor column c0f, floor row r0f), wrapped (both
    samplers share it; only the weights' precision differs)."""
    c0 = np.int64(np.int32(c0f))
    r0 = np.int64(np.int32(r0f))
    if c0 < 0:
        c0 += w
    if r0 < 0:
        r0 += h
    c1 = 0 if c0 + 1 >= w else c0 + 1
    r1 = 0 if r0 + 1 >= h else r0 + 1
    top = base + r0 * w
    low = base + r1 * w
    return top + c0, top + c1, low + c0, low + c1


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _channel(word: np.uint32, k: int) -> np.float32:
    """Channel k (0 R, 1 G, 2 B) of an atlas texel's uint32, as float32."""
    return np.float32((word >> CHANNEL_SHIFT[k]) & BYTE)


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _nearest_texel(texels: np.ndarray, base: int, w: int, fu: float, fv: float,
                   limit_u: float, limit_v: float, out: np.ndarray) -> None:
    """out[0:3] = the texel at (fu, fv), clamped below the limits (the footprint >= 1 path)."""
    col = np.int64(np.int32(fu if fu < limit_u else limit_u))
    line = np.int64(np.int32(fv if fv < limit_v else limit_v))
    word = texels[base + line * w + col]
    for k in range(3):
        out[k] = _channel(word, k)


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def sample_texel(texels: np.ndarray, depth: int, offsets: np.ndarray, widths: np.ndarray,
                 heights: np.ndarray, widths_f: np.ndarray, heights_f: np.ndarray,
                 last_level: np.ndarray, texture: int, u: np.float32, v: np.float32,
                 footprint: np.float32, out: np.ndarray) -> None:
    """One pixel of `Atlas.sample` (float32 u, v, footprint) into out[0:3]; texels (m,)
    uint32, `Atlas.texels` (one load a texel for its three channels, where a byte each took
    a tenth more of the textured shading's time)."""
    row = texture * depth + _level(footprint, last_level[texture])
    w = np.int64(widths[row])
    h = np.int64(heights[row])
    wf = widths_f[row]
    hf = heights_f[row]
    fu = (u - np.floor(u)) * wf
    fv = (np.ceil(v) - v) * hf
    base = np.int64(offsets[row])
    if footprint < F1:
        fu = fu - HALF
        fv = fv - HALF
        c0f = np.floor(fu)
        r0f = np.floor(fv)
        a = fu - c0f
        b = fv - r0f
        i00, i01, i10, i11 = _bilinear_rows(base, w, h, c0f, r0f)
        w00, w01, w10, w11 = texels[i00], texels[i01], texels[i10], texels[i11]
        for k in range(3):
            t00, t01 = _channel(w00, k), _channel(w01, k)
            t10, t11 = _channel(w10, k), _channel(w11, k)
            upper = t00 + (t01 - t00) * a
            lower = t10 + (t11 - t10) * a
            out[k] = upper + (lower - upper) * b
        return
    _nearest_texel(texels, base, w, fu, fv, wf - F1, hf - F1, out)


@njit(cache=True, nogil=True, error_model="numpy")
def mark_textured_faces(winner: np.ndarray, texture: np.ndarray, shown: np.ndarray) -> None:
    """shown[f] = True for every face f with a texture that wins a pixel."""
    for p in range(winner.shape[0]):
        f = winner[p]
        if texture[f] != 0:
            shown[f] = True


@njit(cache=True, nogil=True, error_model="numpy")
def face_coefficients(faces: np.ndarray, uv: np.ndarray, normals: np.ndarray,
                      offsets: np.ndarray, density: np.ndarray, eye: np.ndarray, r: np.ndarray,
                      fx: float, fy: float, pixel_angle: float, coef: np.ndarray) -> None:
    """coef[f] for the faces f: (A_u, A_v, the u and v rays' ndc coefficients (3 each), the
    plane's distance from the eye, footprint scale), in float64 summed in index order as
    Rasterizer._face_coefficients' numpy reference does, stored as float32."""
    for i in range(faces.shape[0]):
        f = faces[i]
        for row in range(2):
            m0, m1, m2, m3 = uv[f, row, 0], uv[f, row, 1], uv[f, row, 2], uv[f, row, 3]
            coef[f, row] = m0 * eye[0] + m1 * eye[1] + m2 * eye[2] + m3
            q0 = m0 * r[0, 0] + m1 * r[0, 1] + m2 * r[0, 2]
            q1 = m0 * r[1, 0] + m1 * r[1, 1] + m2 * r[1, 2]
            q2 = m0 * r[2, 0] + m1 * r[2, 1] + m2 * r[2, 2]
            coef[f, 2 + 3 * row] = q0 / fx
            coef[f, 3 + 3 * row] = q1 / fy
            coef[f, 4 + 3 * row] = -q2
        coef[f, 8] = (normals[f, 0] * eye[0] + normals[f, 1] * eye[1] + normals[f, 2] * eye[2]
                      - offsets[f])
        coef[f, 9] = density[f] * pixel_angle


@njit(cache=True, nogil=True, error_model="numpy")
def shade_faces(winner: np.ndarray, depth: np.ndarray, background: int, texture: np.ndarray,
                coef: np.ndarray, lit: np.ndarray, ndc_x: np.ndarray, ndc_y: np.ndarray,
                e_len: np.ndarray, height_x: np.float32, height_y: np.float32,
                height_z: np.float32, eye_z: np.float32, depth_scale: np.float32,
                min_cos: np.float32, floor_light: np.float32, light_rise: np.float32,
                light_top: np.float32, texels: np.ndarray, levels: int, offsets: np.ndarray,
                widths: np.ndarray, heights: np.ndarray, widths_f: np.ndarray,
                heights_f: np.ndarray, last_level: np.ndarray, out: np.ndarray) -> None:
    """out[p] (uint8 rgb) of every pixel whose winner is a face (not `background`): its
    texel (or white for a face without texture) times the sky light at its height times the
    face's light, as `Rasterizer._shade` defines them."""
    texel = np.empty(3, dtype=np.float32)
    for p in range(winner.shape[0]):
        f = winner[p]
        if f == background:
            continue
        inv_w = np.float32(depth[p])
        w = depth_scale / (inv_w if inv_w > F1 else F1)
        x = ndc_x[p]
        y = ndc_y[p]
        height = w * (height_x * x + height_y * y - height_z) + eye_z
        rise = F0 if height < F0 else height
        rise = light_top if rise > light_top else rise
        sky = floor_light + rise * light_rise
        t = texture[f]
        if t == 0:
            white = F255 * sky
            for k in range(3):
                c = lit[f, k] * white
                out[p, k] = np.uint8(c if c < F255 else F255)
            continue
        u = coef[f, 0] + w * (coef[f, 2] * x + coef[f, 3] * y + coef[f, 4])
        v = coef[f, 1] + w * (coef[f, 5] * x + coef[f, 6] * y + coef[f, 7])
        dist = w * e_len[p]
        slant = coef[f, 8] / dist
        footprint = dist * coef[f, 9] / (slant if slant > min_cos else min_cos)
        sample_texel(texels, levels, offsets, widths, heights, widths_f, heights_f,
                     last_level, t, u, v, footprint, texel)
        for k in range(3):
            c = lit[f, k] * (texel[k] * sky)
            out[p, k] = np.uint8(c if c < F255 else F255)


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _fixed(value: float, depth_scale: float, limit: float) -> np.int64:
    """raster._fixed of one value: 1/w (or its step) in fixed point, bounded by +-limit."""
    scaled = value * depth_scale
    if scaled < -limit:
        scaled = -limit
    elif scaled > limit:
        scaled = limit
    return np.int64(np.rint(scaled))


@njit(cache=True, nogil=True, error_model="numpy")
def depth_planes(index: np.ndarray, normals: np.ndarray, offsets: np.ndarray,
                 rotation: np.ndarray, shift: np.ndarray, fx: float, fy: float, width: int,
                 height: int, depth_scale: float, limit: float, index_bits: int,
                 step: np.ndarray, plane_b: np.ndarray, plane_c: np.ndarray) -> None:
    """FrameCamera.inverse_depth_planes of the faces `index` (1/w = a x + b y + c on the
    screen), with a as draw_triangles' per-column key step (_fixed(a) << index_bits): the same
    sums in the same order as the numpy reference."""
    for i in range(index.shape[0]):
        t = index[i]
        n0, n1, n2 = normals[t, 0], normals[t, 1], normals[t, 2]
        e0 = n0 * rotation[0, 0] + n1 * rotation[0, 1] + n2 * rotation[0, 2]
        e1 = n0 * rotation[1, 0] + n1 * rotation[1, 1] + n2 * rotation[1, 2]
        e2 = n0 * rotation[2, 0] + n1 * rotation[2, 1] + n2 * rotation[2, 2]
        d = offsets[t] + (e0 * shift[0] + e1 * shift[1] + e2 * shift[2])
        a = 2.0 * e0 / (fx * width * d)
        plane_b[i] = 2.0 * e1 / (fy * height * d)
        plane_c[i] = -(e0 / fx + e1 / fy + e2) / d
        step[i] = _fixed(a, depth_scale, limit) << index_bits


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _triangle_edges(sx: np.ndarray, sy: np.ndarray, t: int
                    ) -> tuple[float, float, float, float, float, float, float, float, float]:
    """Triangle t's edges as draw_triangles scans them: (long slope, long q, low slope, low q,
    high slope, high q, lowest y, the split row floor(middle y), highest y); an edge's crossing
    of row y is slope * y + q."""
    # the stable sort of the three corners by y (raster._order3's network)
    o0, o1, o2 = 0, 1, 2
    if sy[t, o1] < sy[t, o0]:
        o0, o1 = o1, o0
    if sy[t, o2] < sy[t, o1]:
        o1, o2 = o2, o1
    if sy[t, o1] < sy[t, o0]:
        o0, o1 = o1, o0
    lo_x, mid_x, hi_x = sx[t, o0], sx[t, o1], sx[t, o2]
    lo_y, mid_y, hi_y = sy[t, o0], sy[t, o1], sy[t, o2]
    long_slope = (hi_x - lo_x) / (hi_y - lo_y)
    long_q = lo_x - long_slope * lo_y
    if mid_y > lo_y:
        low_slope = (mid_x - lo_x) / (mid_y - lo_y)
        low_q = lo_x - low_slope * lo_y
    else:
        low_slope, low_q = 0.0, mid_x
    if hi_y > mid_y:
        high_slope = (hi_x - mid_x) / (hi_y - mid_y)
        high_q = mid_x - high_slope * mid_y
    else:
        high_slope, high_q = 0.0, mid_x
    return (long_slope, long_q, low_slope, low_q, high_slope, high_q, lo_y, np.floor(mid_y),
            hi_y)


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _part_rows(part: int, lo_y: float, split: float, hi_y: float, low_slope: float,
               low_q: float, high_slope: float, high_q: float, row_lo: int, row_hi: int
               ) -> tuple[np.int64, np.int64, float, float]:
    """(first row, last row, short edge's slope, its q) of part 0 (lower) or 1 (upper) of a
    triangle, its rows clamped to row_lo..row_hi."""
    if part == 0:
        first_f, last_f, p2, q2 = np.ceil(lo_y), split, low_slope, low_q
    else:
        first_f, last_f, p2, q2 = split + 1.0, np.floor(hi_y), high_slope, high_q
    first = np.int64(first_f if first_f > row_lo else row_lo)
    last = np.int64(last_f if last_f < row_hi else row_hi)
    return first, last, p2, q2


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _row_span(y: float, long_slope: float, long_q: float, p2: float, q2: float, col_lo: int,
              col_hi: int) -> tuple[np.int64, np.int64]:
    """(first, last) covered column of row y between the long edge and a short one, clamped
    to col_lo..col_hi (last < first: none)."""
    b1 = long_slope * y + long_q
    b2 = p2 * y + q2
    lo_f = np.ceil(b1 if b1 < b2 else b2)
    hi_f = np.floor(b1 if b1 > b2 else b2)
    span_lo = np.int64(lo_f if lo_f > col_lo else col_lo)
    span_hi = np.int64(hi_f if hi_f < col_hi else col_hi)
    return span_lo, span_hi


@njit(cache=True, nogil=True, error_model="numpy")
def draw_triangles(sx: np.ndarray, sy: np.ndarray, step: np.ndarray, plane_b: np.ndarray,
                   plane_c: np.ndarray, index: np.ndarray, width: int, height: int,
                   row_lo: int, row_hi: int, col_lo: int, col_hi: int,
                   far_key: np.int64, depth_scale: float, limit: float, index_bits: int,
                   zbuf: np.ndarray) -> None:
    """Scan-convert the triangles (screen corners sx, sy (m, 3)) into the z-buffer: every
    fragment's key, (fixed(b y + c) << index_bits | index) + step x, where it beats the
    buffer's; keys below `far_key` dropped. Only the screen rows row_lo..row_hi and columns
    col_lo..col_hi (inclusive; the whole screen is 0..height - 1, 0..width - 1) are drawn: a
    fragment's key does not depend on where its span starts, so inside them the buffer ends
    as a whole frame's does. Each triangle is split at its middle vertex into
    a lower and an upper part; each part's rows lie between the long edge and one short edge,
    so a row's covered samples are the integers between the two edges' crossings of it (both
    ends included). Every edge's crossing is slope * y + (x - slope * y) of its lower end, so
    an edge that two triangles share gives both the same bits and leaves no crack between
    them; a horizontal short edge is crossed only on its own row, where it ends at the middle
    vertex. Keys wrap around int64 on the way (exact modulo 2**64; the keys themselves fit),
    and the same pixel of two faces on one plane gets the same depth bits."""
    for t in range(sx.shape[0]):
        (long_slope, long_q, low_slope, low_q, high_slope, high_q, lo_y, split,
         hi_y) = _triangle_edges(sx, sy, t)
        tri_step = step[t]
        b, c, tri = plane_b[t], plane_c[t], np.int64(index[t])
        for part in range(2):
            first, last, p2, q2 = _part_rows(part, lo_y, split, hi_y, low_slope, low_q,
                                             high_slope, high_q, row_lo, row_hi)
            for row in range(first, last + 1):
                y = np.float64(row)
                span_lo, span_hi = _row_span(y, long_slope, long_q, p2, q2, col_lo, col_hi)
                if span_hi < span_lo:
                    continue
                row_key = (_fixed(b * y + c, depth_scale, limit) << index_bits) | tri
                base = (height - 1 - row) * width
                for col in range(span_lo, span_hi + 1):
                    key = row_key + tri_step * col
                    if key >= far_key and key > zbuf[base + col]:
                        zbuf[base + col] = key


WRAP_MARGIN = 2.0 ** 62  # a span's last key within this of zero cannot have wrapped


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _whole_span_passes(row_key: np.int64, step: np.int64, span_lo: np.int64,
                       span_hi: np.int64, far_key: np.int64, floor_key: np.int64) -> bool:
    """Whether every fragment key row_key + step * col (int64, wrapping) of the columns
    span_lo..span_hi is >= far_key and > floor_key, known from the two ends: when the span's
    keys do not wrap (the exact last key, k_lo + step (span_hi - span_lo), is within 2**62 of
    zero, checked in float64 whose error is far below the margin), the wrapped keys are the
    exact ones, a linear and so monotone run, and the least is at an end. False also when it
    cannot be told so (the caller then tests each fragment)."""
    k_lo = row_key + step * span_lo
    k_hi = row_key + step * span_hi
    if not (k_lo >= far_key and k_lo > floor_key and k_hi >= far_key and k_hi > floor_key):
        return False
    last = np.float64(k_lo) + np.float64(step) * np.float64(span_hi - span_lo)
    return -WRAP_MARGIN < last < WRAP_MARGIN


@njit(cache=True, nogil=True, error_model="numpy")
def cover_triangles(sx: np.ndarray, sy: np.ndarray, step: np.ndarray, plane_b: np.ndarray,
                    plane_c: np.ndarray, index: np.ndarray, width: int, height: int,
                    far_key: np.int64, floor_key: np.int64, depth_scale: float, limit: float,
                    index_bits: int, covered: np.ndarray) -> tuple[int, int, int, int, int]:
    """The pixels draw_triangles would win on the whole screen of a z-buffer filled with
    `floor_key` (a fragment of key >= far_key and > floor_key, the same keys by the same
    arithmetic and spans; the order of the fragments decides nothing then), with no z-buffer:
    (pixels, first output row, end row, first column, end column), (0, 0, 0, 0, 0) when
    none. `covered` (height * width uint8) is all zero and is left so: only the pixels'
    rectangle is cleared after the count."""
    count = 0
    r0, r1, c0, c1 = height, -1, width, -1
    for t in range(sx.shape[0]):
        (long_slope, long_q, low_slope, low_q, high_slope, high_q, lo_y, split,
         hi_y) = _triangle_edges(sx, sy, t)
        tri_step = step[t]
        b, c, tri = plane_b[t], plane_c[t], np.int64(index[t])
        for part in range(2):
            first, last, p2, q2 = _part_rows(part, lo_y, split, hi_y, low_slope, low_q,
                                             high_slope, high_q, 0, height - 1)
            for row in range(first, last + 1):
                y = np.float64(row)
                span_lo, span_hi = _row_span(y, long_slope, long_q, p2, q2, 0, width - 1)
                if span_hi < span_lo:
                    continue
                row_key = (_fixed(b * y + c, depth_scale, limit) << index_bits) | tri
                out_row = height - 1 - row
                base = out_row * width
                lo_set, hi_set = np.int64(-1), np.int64(-1)
                if _whole_span_passes(row_key, tri_step, span_lo, span_hi, far_key,
                                      floor_key):
                    for col in range(span_lo, span_hi + 1):
                        count += 1 - covered[base + col]
                        covered[base + col] = 1
                    lo_set, hi_set = span_lo, span_hi
                else:
                    for col in range(span_lo, span_hi + 1):
                        key = row_key + tri_step * col
                        if key >= far_key and key > floor_key:
                            if covered[base + col] == 0:
                                covered[base + col] = 1
                                count += 1
                            if lo_set < 0:
                                lo_set = col
                            hi_set = col
                if lo_set >= 0:
                    r0 = out_row if out_row < r0 else r0
                    r1 = out_row if out_row > r1 else r1
                    c0 = lo_set if lo_set < c0 else c0
                    c1 = hi_set if hi_set > c1 else c1
    if count == 0:
        return 0, 0, 0, 0, 0
    for row in range(r0, r1 + 1):
        covered[row * width + c0: row * width + c1 + 1] = 0
    return count, r0, r1 + 1, c0, c1 + 1


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _emit(a: np.ndarray, b: np.ndarray, c: np.ndarray, source: int, half_w: float,
          half_h: float, width: int, height: int, min_area: float, sx: np.ndarray,
          sy: np.ndarray, index: np.ndarray, n: int) -> tuple[int, bool]:
    """Project a clip-space triangle to the screen and keep it (at row n) unless it is
    degenerate or covers no sample: (rows used, whether a corner lies beyond far)."""
    for k, v in enumerate((a, b, c)):
        inv_w = 1.0 / v[3]
        sx[n, k] = (v[0] * inv_w + 1.0) * half_w
        sy[n, k] = (v[1] * inv_w + 1.0) * half_h
    x0, x1, x2 = sx[n, 0], sx[n, 1], sx[n, 2]
    y0, y1, y2 = sy[n, 0], sy[n, 1], sy[n, 2]
    area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
    if not abs(area) > min_area:  # a nan area is dropped too
        return n, False
    lo_y = min(min(y0, y1), y2)
    hi_y = max(max(y0, y1), y2)
    lo_x = min(min(x0, x1), x2)
    hi_x = max(max(x0, x1), x2)
    if not (np.ceil(lo_y) <= min(hi_y, height - 1) and np.ceil(lo_x) <= min(hi_x, width - 1)):
        return n, False
    index[n] = source
    beyond = a[2] > a[3] or b[2] > b[3] or c[2] > c[3]
    return n + 1, beyond


@njit(cache=True, nogil=True, error_model="numpy")
def facing_triangles(chunk_start: np.ndarray, chunk_size: np.ndarray, chunks: np.ndarray,
                     normals: np.ndarray, offsets: np.ndarray, eye: np.ndarray,
                     out: np.ndarray) -> int:
    """The triangles of the chunks `chunks` (in order) whose plane faces the eye, normal . eye
    > offset (summed in index order, as raster.dot sums), written to out; returns how many."""
    n = 0
    ex, ey, ez = eye[0], eye[1], eye[2]
    for k in chunks:
        first = chunk_start[k]
        for t in range(first, first + chunk_size[k]):
            if normals[t, 0] * ex + normals[t, 1] * ey + normals[t, 2] * ez > offsets[t]:
                out[n] = t
                n += 1
    return n


@njit(cache=True, nogil=True, error_model="numpy")
def visible_facing(chunk_start: np.ndarray, chunk_size: np.ndarray, chunks: np.ndarray,
                   centre: np.ndarray, radius: np.ndarray, planes: np.ndarray,
                   normals: np.ndarray, offsets: np.ndarray, eye: np.ndarray,
                   out: np.ndarray) -> int:
    """`facing_triangles` of those of the chunks `chunks` whose bounding sphere reaches into
    every one of the (6, 4) unit `planes` (centre . plane normal + offset >= -radius, summed in
    index order as raster.dot sums), in one pass; returns how many triangles."""
    kept = np.empty(chunks.shape[0], dtype=np.int64)
    m = 0
    for i in range(chunks.shape[0]):
        k = chunks[i]
        inside = True
        for j in range(planes.shape[0]):
            d = (centre[k, 0] * planes[j, 0] + centre[k, 1] * planes[j, 1]
                 + centre[k, 2] * planes[j, 2]) + planes[j, 3]
            if not d >= -radius[k]:
                inside = False
                break
        if inside:
            kept[m] = k
            m += 1
    return facing_triangles(chunk_start, chunk_size, kept[:m], normals, offsets, eye, out)


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _to_clip(corners: np.ndarray, s: int, mvp: np.ndarray, tri: np.ndarray) -> None:
    """tri (3, 4) = the clip coordinates of triangle s's corners (each coordinate's products
    summed in index order, no fused multiply-add)."""
    for v in range(3):
        x, y, z = corners[s, v, 0], corners[s, v, 1], corners[s, v, 2]
        for j in range(4):
            tri[v, j] = x * mvp[j, 0] + y * mvp[j, 1] + z * mvp[j, 2] + mvp[j, 3]


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _category_of(tri: np.ndarray) -> int:
    """0: outside the view (all three corners outside one of the six frustum planes) or
    behind the near plane; 1, 2, 3: corners in front of it (of one triangle's (3, 4) clip
    coordinates)."""
    w0, w1, w2 = tri[0, 3], tri[1, 3], tri[2, 3]
    for axis in range(3):
        v0, v1, v2 = tri[0, axis], tri[1, axis], tri[2, axis]
        if (v0 < -w0 and v1 < -w1 and v2 < -w2) or (v0 > w0 and v1 > w1 and v2 > w2):
            return 0
    n_in = 0
    for k in range(3):
        n_in += tri[k, 3] > 0 and tri[k, 2] + tri[k, 3] > 0
    return n_in


@njit(cache=True, nogil=True, error_model="numpy")
def clip_and_project(corners: np.ndarray, source: np.ndarray, mvp: np.ndarray, width: int,
                     height: int, min_area: float, sx: np.ndarray, sy: np.ndarray,
                     index: np.ndarray) -> tuple[int, bool]:
    """The triangles corners[source] (world points, (n, 3, 3)) taken to clip space by `mvp`
    (each coordinate's products summed in index order, no fused multiply-add) that reach
    into the view, cut at the near plane
    (z + w >= 0) as TinyRenderer cuts them (the part in front, fanned into one or two
    triangles, each keeping its source index) and projected to the screen; those with area
    that cover a sample are written to sx, sy (2m, 3) and index (2m,). Returns (how many,
    whether any corner of them lies beyond the far plane). The element-wise arithmetic and
    the order of raster's numpy formulation (whole triangles, then the cut ones with one
    corner in front, then the first and then the second halves of those with two;
    `clip_and_project_reference` in pipeline/reference/raster.py).

    One pass over the triangles: each is transformed, tested and, whole in front of the
    near plane (nearly all), kept or dropped at once; the few the near plane cuts are
    listed and transformed again (the same arithmetic, the same values) for the later
    stages, so no clip-space copy of all the triangles is written and read back."""
    half_w = width / 2.0
    half_h = height / 2.0
    m = source.shape[0]
    tri = np.empty((3, 4))
    a = np.empty(4)
    b = np.empty(4)
    c = np.empty(4)
    ab = np.empty(4)
    ac = np.empty(4)
    cut = np.empty(m, dtype=np.int64)  # the cut triangles' positions, in order
    cut_kind = np.empty(m, dtype=np.int64)
    n_cut = 0
    n = 0
    far = False
    for t in range(m):
        _to_clip(corners, source[t], mvp, tri)
        category = _category_of(tri)
        if category == 3:
            for k in range(4):
                a[k], b[k], c[k] = tri[0, k], tri[1, k], tri[2, k]
            n, beyond = _emit(a, b, c, source[t], half_w, half_h, width, height, min_area,
                              sx, sy, index, n)
            far = far or beyond
        elif category != 0:
            cut[n_cut] = t
            cut_kind[n_cut] = category
            n_cut += 1
    for stage in range(1, 4):  # one in front, two in front (first half), (second half)
        wanted = 1 if stage == 1 else 2
        for q in range(n_cut):
            if cut_kind[q] != wanted:
                continue
            t = cut[q]
            _to_clip(corners, source[t], mvp, tri)
            d0 = tri[0, 2] + tri[0, 3]
            d1 = tri[1, 2] + tri[1, 3]
            d2 = tri[2, 2] + tri[2, 3]
            in0 = tri[0, 3] > 0 and d0 > 0
            in1 = tri[1, 3] > 0 and d1 > 0
            # the odd corner (the lone one in front, or the lone one behind) first
            if wanted == 1:
                i = 0 if in0 else (1 if in1 else 2)
            else:
                i = 0 if not in0 else (1 if not in1 else 2)
            j, k3 = (i + 1) % 3, (i + 2) % 3
            dist = (d0, d1, d2)
            for k in range(4):  # where the edges i-j and i-k3 cross the near plane
                ab[k] = (tri[i, k] * dist[j] - tri[j, k] * dist[i]) / (dist[j] - dist[i])
                ac[k] = (tri[i, k] * dist[k3] - tri[k3, k] * dist[i]) / (dist[k3] - dist[i])
            if stage == 1:  # a in front: one smaller triangle a, ab, ac
                for k in range(4):
                    a[k] = tri[i, k]
                n, beyond = _emit(a, ab, ac, source[t], half_w, half_h, width, height,
                                  min_area, sx, sy, index, n)
            else:  # a behind: the quad ab, b, c, ac as two triangles
                for k in range(4):
                    b[k], c[k] = tri[j, k], tri[k3, k]
                if stage == 2:
                    n, beyond = _emit(ab, b, c, source[t], half_w, half_h, width, height,
                                      min_area, sx, sy, index, n)
                else:
                    n, beyond = _emit(ab, c, ac, source[t], half_w, half_h, width, height,
                                      min_area, sx, sy, index, n)
            far = far or beyond
    return n, far


@njit(cache=True, nogil=True, error_model="numpy")
def cover_chunks(chunk_start: np.ndarray, chunk_size: np.ndarray, chunks: np.ndarray,
                 centre: np.ndarray, radius: np.ndarray, planes: np.ndarray,
                 normals: np.ndarray, offsets: np.ndarray, eye: np.ndarray,
                 corners: np.ndarray, mvp: np.ndarray, rotation: np.ndarray,
                 shift: np.ndarray, fx: float, fy: float, width: int, height: int,
                 min_area: float, depth_scale: float, limit: float, index_bits: int,
                 far_key: np.int64, floor_key: np.int64, facing: np.ndarray,
                 covered: np.ndarray) -> tuple[int, int, int, int, int]:
    """`cover_triangles` of the chunks' triangles as Rasterizer draws them on the whole
    screen (visible_facing, clip_and_project, depth_planes; `far_key` applies only when a
    kept corner lies beyond far, as there), in one call: a silhouette's pixels and
    rectangle."""
    m = visible_facing(chunk_start, chunk_size, chunks, centre, radius, planes, normals,
                       offsets, eye, facing)
    if m == 0:
        return 0, 0, 0, 0, 0
    sx = np.empty((2 * m, 3))
    sy = np.empty((2 * m, 3))
    kept = np.empty(2 * m, dtype=np.int64)
    n, beyond_far = clip_and_project(corners, facing[:m], mvp, width, height, min_area, sx,
                                     sy, kept)
    if n == 0:
        return 0, 0, 0, 0, 0
    step = np.empty(n, dtype=np.int64)
    plane_b = np.empty(n)
    plane_c = np.empty(n)
    idx = kept[:n]
    depth_planes(idx, normals, offsets, rotation, shift, fx, fy, width, height, depth_scale,
                 limit, index_bits, step, plane_b, plane_c)
    key = far_key if beyond_far else np.int64(-9223372036854775808)
    return cover_triangles(sx[:n], sy[:n], step, plane_b, plane_c, idx, width, height, key,
                           floor_key, depth_scale, limit, index_bits, covered)


BOX_NEAR_MARGIN = 1e-6  # a box corner's w and z + w must exceed this for a bound
BOX_MARGIN_PX = 2.0  # the bound's rectangle reaches this far past the corners' projections


@njit(cache=True, nogil=True, error_model="numpy")
def box_samples(lo: np.ndarray, hi: np.ndarray, mvp: np.ndarray, width: int,
                height: int) -> int:
    """An upper bound of the samples (output pixels) any triangle inside the box [lo, hi]
    (world points, pybullet frame) can cover on the (width, height) screen: the samples of
    the rectangle around its eight corners' projections, widened by BOX_MARGIN_PX and clipped
    to the screen; -1 (no bound) when a corner is not in front of the near plane (z + w and
    w above BOX_NEAR_MARGIN). With every corner in front, no triangle of the box is cut at
    the near plane, and each projects inside the corners' hull (a perspective map keeps a
    convex set with w > 0 convex), so its samples, those of draw_triangles' spans, lie in
    the rectangle (the margin covers rounding). The clip coordinates are summed as
    clip_and_project sums them."""
    x_lo, x_hi, y_lo, y_hi = np.inf, -np.inf, np.inf, -np.inf
    for k in range(8):
        x = lo[0] if k & 1 == 0 else hi[0]
        y = lo[1] if k & 2 == 0 else hi[1]
        z = lo[2] if k & 4 == 0 else hi[2]
        cx = x * mvp[0, 0] + y * mvp[0, 1] + z * mvp[0, 2] + mvp[0, 3]
        cy = x * mvp[1, 0] + y * mvp[1, 1] + z * mvp[1, 2] + mvp[1, 3]
        cz = x * mvp[2, 0] + y * mvp[2, 1] + z * mvp[2, 2] + mvp[2, 3]
        cw = x * mvp[3, 0] + y * mvp[3, 1] + z * mvp[3, 2] + mvp[3, 3]
        if not (cw > BOX_NEAR_MARGIN and cz + cw > BOX_NEAR_MARGIN):
            return -1
        sx = (cx / cw + 1.0) * (width / 2.0)
        sy = (cy / cw + 1.0) * (height / 2.0)
        x_lo = min(x_lo, sx)
        x_hi = max(x_hi, sx)
        y_lo = min(y_lo, sy)
        y_hi = max(y_hi, sy)
    c0 = max(np.floor(x_lo - BOX_MARGIN_PX), 0.0)
    c1 = min(np.ceil(x_hi + BOX_MARGIN_PX), width - 1.0)
    r0 = max(np.floor(y_lo - BOX_MARGIN_PX), 0.0)
    r1 = min(np.ceil(y_hi + BOX_MARGIN_PX), height - 1.0)
    if c1 < c0 or r1 < r0:
        return 0
    return np.int64(c1 - c0 + 1.0) * np.int64(r1 - r0 + 1.0)


@njit(cache=True, nogil=True, error_model="numpy")
def camera_products(view: np.ndarray, projection: np.ndarray, mvp: np.ndarray,
                    eye: np.ndarray, frustum: np.ndarray) -> None:
    """A frame's mvp = projection view, its eye = -(rotation^T shift) (raster.frame.dot's
    products, summed in index order) and its (6, 4) frustum planes (mvp's row 3 plus and
    minus rows 0, 1, 2, each divided by the length of its first three, the squares summed
    in index order as numpy's norm sums them): `camera_products_reference`
    (pipeline/reference/raster.py) is the numpy."""
    for i in range(4):
        for j in range(4):
            acc = projection[i, 0] * view[0, j]
            for k in range(1, 4):
                acc = acc + projection[i, k] * view[k, j]
            mvp[i, j] = acc
    for i in range(3):
        acc = view[0, i] * view[0, 3]
        for k in range(1, 3):
            acc = acc + view[k, i] * view[k, 3]
        eye[i] = -acc
    for axis in range(3):
        for sign in range(2):
            row = 2 * axis + sign
            for j in range(4):
                if sign == 0:
                    frustum[row, j] = mvp[3, j] + mvp[axis, j]
                else:
                    frustum[row, j] = mvp[3, j] - mvp[axis, j]
            length = np.sqrt(frustum[row, 0] * frustum[row, 0]
                             + frustum[row, 1] * frustum[row, 1]
                             + frustum[row, 2] * frustum[row, 2])
            for j in range(4):
                frustum[row, j] = frustum[row, j] / length


@njit(cache=True, nogil=True, error_model="numpy")
def scissor_planes(mvp: np.ndarray, ndc: np.ndarray, planes: np.ndarray) -> None:
    """The (6, 4) unit planes of the frustum of the ndc rectangle (x_lo, x_hi, y_lo, y_hi):
    mvp's rows 0 and 1 against row 3 times each bound, then near and far as
    `camera_products`, each divided by the length of its first three (the squares summed in
    index order, as numpy's norm sums them): `frustum_planes_reference`
    (pipeline/reference/raster.py) is the numpy."""
    for j in range(4):
        planes[0, j] = mvp[0, j] - ndc[0] * mvp[3, j]
        planes[1, j] = ndc[1] * mvp[3, j] - mvp[0, j]
        planes[2, j] = mvp[1, j] - ndc[2] * mvp[3, j]
        planes[3, j] = ndc[3] * mvp[3, j] - mvp[1, j]
        planes[4, j] = mvp[3, j] + mvp[2, j]
        planes[5, j] = mvp[3, j] - mvp[2, j]
    for row in range(6):
        length = np.sqrt(planes[row, 0] * planes[row, 0] + planes[row, 1] * planes[row, 1]
                         + planes[row, 2] * planes[row, 2])
        for j in range(4):
            planes[row, j] = planes[row, j] / length


@njit(cache=True, nogil=True, error_model="numpy")
def split_keys(zbuf: np.ndarray, index_bits: int, body: np.ndarray, winner: np.ndarray,
               depth: np.ndarray, mask: np.ndarray) -> None:
    """A resolved z-buffer's keys, in one pass: winner = key & index mask, depth = key >>
    index_bits (when `depth` has the pixels' length, else left), mask = body[winner] (the
    same)."""
    index_mask = (np.int64(1) << index_bits) - 1
    with_depth = depth.shape[0] == zbuf.shape[0]
    with_mask = mask.shape[0] == zbuf.shape[0]
    for p in range(zbuf.shape[0]):
        key = zbuf[p]
        f = key & index_mask
        winner[p] = f
        if with_depth:
            depth[p] = key >> index_bits
        if with_mask:
            mask[p] = body[f]


@njit(cache=True, nogil=True, error_model="numpy")
def count_colours(rgb: np.ndarray, seen: np.ndarray) -> tuple[int, int]:
    """(distinct colours, pure-white pixels) of (p, 3) uint8 pixels; `seen` (2**18,) uint64,
    one bit per 24-bit colour (2 MB, where a bool per colour took 16 MB), all zero, and left
    so. Runs of one colour along a row (nearest texels repeat) are looked up once, and only
    the words of the colours found are cleared after."""
    distinct = 0
    white = 0
    found = np.empty(rgb.shape[0], dtype=np.int64)
    previous = -1
    for p in range(rgb.shape[0]):
        key = (np.int64(rgb[p, 0]) << 16) | (np.int64(rgb[p, 1]) << 8) | np.int64(rgb[p, 2])
        if key == 0xFFFFFF:
            white += 1
        if key == previous:
            continue
        previous = key
        word = key >> 6
        bit = np.uint64(1) << np.uint64(key & 63)
        if not seen[word] & bit:
            seen[word] |= bit
            found[distinct] = word
            distinct += 1
    for k in range(distinct):
        seen[found[k]] = 0
    return distinct, white


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _sample_texel64(texels: np.ndarray, depth: int, offsets: np.ndarray, widths: np.ndarray,
                    heights: np.ndarray, widths_f: np.ndarray, heights_f: np.ndarray,
                    last_level: np.ndarray, texture: int, u: float, v: float,
                    footprint: float, out: np.ndarray) -> None:
    """`Atlas.sample` of one pixel with float64 u, v, footprint (numpy promotes the float32
    level sizes to float64 then; a bilinear texel is rounded to float32 as it is stored)."""
    row = texture * depth + _level(footprint, last_level[texture])
    w = np.int64(widths[row])
    h = np.int64(heights[row])
    wf = np.float64(widths_f[row])
    hf = np.float64(heights_f[row])
    fu = (u - np.floor(u)) * wf
    fv = (np.ceil(v) - v) * hf
    base = np.int64(offsets[row])
    if footprint < 1.0:
        fu = fu - 0.5
        fv = fv - 0.5
        c0f = np.floor(fu)
        r0f = np.floor(fv)
        a = fu - c0f
        b = fv - r0f
        i00, i01, i10, i11 = _bilinear_rows(base, w, h, c0f, r0f)
        w00, w01, w10, w11 = texels[i00], texels[i01], texels[i10], texels[i11]
        for k in range(3):
            t00, t01 = _channel(w00, k), _channel(w01, k)
            t10, t11 = _channel(w10, k), _channel(w11, k)
            upper = np.float64(t00) + np.float64(t01 - t00) * a
            lower = np.float64(t10) + np.float64(t11 - t10) * a
            out[k] = np.float32(upper + (lower - upper) * b)
        return
    _nearest_texel(texels, base, w, fu, fv, np.float64(widths_f[row] - F1),
                   np.float64(heights_f[row] - F1), out)


@njit(cache=True, nogil=True, error_model="numpy")
def shade_outside(winner: np.ndarray, background: int, ndc_x: np.ndarray, ndc_y: np.ndarray,
                  e_len: np.ndarray, rotation: np.ndarray, fx: np.float32, fy: np.float32,
                  eye: np.ndarray, horizon: np.ndarray, zenith: np.ndarray,
                  ground_rgb: np.ndarray, ground_light: np.ndarray, haze_m: float,
                  ground_texture: int, tile_u: float, tile_v: float, density: float,
                  pixel_angle: float, sky_span: np.float32, min_cos: np.float32,
                  texels: np.ndarray, levels: int, offsets: np.ndarray, widths: np.ndarray,
                  heights: np.ndarray, widths_f: np.ndarray, heights_f: np.ndarray,
                  last_level: np.ndarray, out: np.ndarray) -> None:
    """out[p] (uint8 rgb) of every pixel whose ray hits nothing: `shading.outside_colours`
    of its ray (float32, `Rasterizer._rays`), pixel by pixel in the same precisions."""
    texel = np.empty(3, dtype=np.float32)
    colour = np.empty(3)
    for p in range(winner.shape[0]):
        if winner[p] != background:
            continue
        ex = ndc_x[p] / fx
        ey = ndc_y[p] / fy
        dx = rotation[0, 0] * ex + rotation[1, 0] * ey - rotation[2, 0]
        dy = rotation[0, 1] * ex + rotation[1, 1] * ey - rotation[2, 1]
        dz = rotation[0, 2] * ex + rotation[1, 2] * ey - rotation[2, 2]
        d_len = e_len[p]
        up = dz / d_len
        if up >= F0:
            s = up / sky_span
            s = s if s < F1 else F1
            for k in range(3):
                colour[k] = horizon[k] + (zenith[k] - horizon[k]) * np.float64(s)
        else:
            t = -eye[2] / np.float64(dz)
            x = eye[0] + t * np.float64(dx)
            y = eye[1] + t * np.float64(dy)
            dist = t * np.float64(d_len)
            if ground_texture >= 0:
                slant = -up
                slant = slant if slant > min_cos else min_cos
                footprint = dist * pixel_angle / np.float64(slant) * density
                _sample_texel64(texels, levels, offsets, widths, heights, widths_f,
                                heights_f, last_level, ground_texture, x / tile_u, y / tile_v,
                                footprint, texel)
                for k in range(3):
                    colour[k] = np.float64(texel[k]) * ground_light[k]
            else:
                for k in range(3):
                    colour[k] = ground_rgb[k] * ground_light[k]
            haze = dist / (dist + haze_m)
            for k in range(3):
                colour[k] = colour[k] * (1.0 - haze) + horizon[k] * haze
        for k in range(3):
            c = np.float32(colour[k])
            out[p, k] = np.uint8(c if c < F255 else F255)
