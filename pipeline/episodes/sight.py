"""What a viewer sees of a target, from geometry alone: how square to its widest side a cell
sees it (`face_share`), which of its sides (`view_side`), how large its pixels' rectangle is
(`mask_extent`), and which cells are out of range of a set of objects (`cells_beyond_range`,
the start rule)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import shapely

from pipeline.grid import ReachableGrid
from pipeline.sim.camera import Frame
from schemas.house import HouseObject


def face_share(target: HouseObject, from_xz: Sequence[float]) -> float:
    """How much of the target's widest side a viewer at `from_xz` sees, from its box: the
    box's width across the line of sight (size.x across its front times the sight's cosine to
    the front, plus size.z times its cosine to the side) over the box's longer horizontal side
    (what it shows seen square to that side). 1 or more for a view square to the widest side
    (and for any view of a box about as deep as wide, up to sqrt 2 at 45 degrees); a shelf
    0.3 m deep and 1.2 m wide seen from its end shows 0.25. Rounded to 1e-4."""
    dx, dz = target.position.x - float(from_xz[0]), target.position.z - float(from_xz[1])
    norm = math.hypot(dx, dz)
    widest = max(target.size.x, target.size.z)
    if norm == 0.0 or widest <= 0.0:
        return 1.0
    yaw = math.radians(target.yaw_deg)
    along_front = abs(dx * math.sin(yaw) + dz * math.cos(yaw)) / norm
    along_side = abs(dx * math.cos(yaw) - dz * math.sin(yaw)) / norm
    return round((target.size.x * along_front + target.size.z * along_side) / widest, 4)


VIEW_SIDES = ("front", "side", "back")


def view_side(target: HouseObject, from_xz: Sequence[float]) -> str:
    """Which side of the target a viewer at `from_xz` sees: "front" within 45 degrees of its
    front's normal (yaw_deg), "back" within 45 degrees of its back's, else "side" (the
    angle's cosine rounded to 1e-4, so a corner view exactly at 45 degrees is the front's or
    the back's)."""
    dx, dz = float(from_xz[0]) - target.position.x, float(from_xz[1]) - target.position.z
    norm = math.hypot(dx, dz)
    if norm == 0.0:
        return "front"
    yaw = math.radians(target.yaw_deg)
    cosine = round((dx * math.sin(yaw) + dz * math.cos(yaw)) / norm, 4)
    if cosine >= 0.7071:
        return "front"
    return "back" if cosine <= -0.7071 else "side"


def top_distance(top_m: float, eye_height_m: float, fov_deg: float, horizon_deg: float
                 ) -> float:
    """The least floor distance from the camera at which a point `top_m` high lies below the
    frame's top edge (the top ray rises fov/2 - horizon above the level), rounded to 0.1 mm;
    0 for a point at or below the eye, infinite when the top ray does not rise."""
    if top_m <= eye_height_m:
        return 0.0
    rise = math.radians(fov_deg / 2.0 - horizon_deg)
    if rise <= 0.0:
        return math.inf
    return round((top_m - eye_height_m) / math.tan(rise), 4)


def mask_extent(frame: Frame, body: int, margin: int) -> tuple[int, bool, bool]:
    """The body's pixels in the frame: the shorter side (pixels) of the rectangle they cover
    (0: none; the visible pixels, where a silhouette pass gives the unoccluded silhouette's),
    whether they touch the frame's top edge, and whether they keep at least `margin` pixels
    from every edge (without a segmentation: 0, False, and whether `margin` asks for more than
    being inside)."""
    if frame.segmentation is None:
        return 0, False, margin <= 1
    rows, cols = np.nonzero(frame.segmentation == body)
    if len(rows) == 0:
        return 0, False, False
    rect = (int(rows.min()), int(rows.max()) + 1, int(cols.min()), int(cols.max()) + 1)
    side = min(rect[1] - rect[0], rect[3] - rect[2])
    return side, rect[0] == 0, rect_clear_of_edges(rect, *frame.segmentation.shape, margin)


def rect_clear_of_edges(rect: Sequence[int], height: int, width: int, margin: int) -> bool:
    """Whether a (first row, end row, first column, end column) rectangle of a height x width
    frame keeps at least `margin` pixels from every edge (1: inside, touching none)."""
    return (rect[0] >= margin and rect[1] <= height - margin and rect[2] >= margin
            and rect[3] <= width - margin)


def cells_beyond_range(grid: ReachableGrid, cells: np.ndarray, footprints: Sequence[object],
                       max_distance: float) -> np.ndarray:
    """The rows of `cells` ((n, 2) grid cells) whose centres lie farther than max_distance
    from every footprint (floor distance to its nearest point, rounded to 0.1 mm as the goal
    cells' are): cells from which no such object is within the visibility distance, whatever
    way the agent turns."""
    if len(cells) == 0 or not footprints:
        return cells
    xs = grid.origin_x + cells[:, 0] * grid.cell_size
    zs = grid.origin_z + cells[:, 1] * grid.cell_size
    distance = np.round(shapely.distance(shapely.points(xs, zs), shapely.union_all(
        list(footprints))), 4)
    return cells[distance > max_distance]


CONTRAST_BAND_PX = 3  # the target's pixels and the ring round it compared, this wide
CONTRAST_WINDOW_PX = 7  # the neighbourhood (square, pixels) each outline pixel compares
CONTRAST_STEP_DE = 10.0  # a CIE76 colour difference a viewer sees as an edge at a glance


def srgb_to_lab(rgb: np.ndarray) -> np.ndarray:
    """(h, w, 3) uint8 sRGB to CIELab (D65), float64."""
    c = rgb.astype(np.float64) / 255.0
    linear = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
    xyz = linear @ np.array([[0.4124564, 0.2126729, 0.0193339],
                             [0.3575761, 0.7151522, 0.1191920],
                             [0.1804375, 0.0721750, 0.9503041]])
    xyz /= np.array([0.95047, 1.0, 1.08883])
    f = np.where(xyz > (6 / 29) ** 3, np.cbrt(xyz), xyz / (3 * (6 / 29) ** 2) + 4 / 29)
    return np.stack([116 * f[..., 1] - 16, 500 * (f[..., 0] - f[..., 1]),
                     200 * (f[..., 1] - f[..., 2])], axis=-1)


def _grow(mask: np.ndarray, steps: int) -> np.ndarray:
    """The mask dilated by `steps` pixels (a square: 8-neighbours)."""
    grown = mask.copy()
    for _ in range(steps):
        step = grown.copy()
        step[1:] |= grown[:-1]
        step[:-1] |= grown[1:]
        step[:, 1:] |= grown[:, :-1]
        step[:, :-1] |= grown[:, 1:]
        step[1:, 1:] |= grown[:-1, :-1]
        step[1:, :-1] |= grown[:-1, 1:]
        step[:-1, 1:] |= grown[1:, :-1]
        step[:-1, :-1] |= grown[1:, 1:]
        grown = step
    return grown


def _window_sums(values: np.ndarray, size: int) -> np.ndarray:
    """Sums over the size x size window centred on each pixel (zero outside the frame), by
    an integral image: exact for the counts, float64 sums for the colours."""
    half = size // 2
    padded = np.pad(values, [(half + 1, half)] * 2 + [(0, 0)] * (values.ndim - 2))
    integral = padded.cumsum(0).cumsum(1)
    return (integral[size:, size:] - integral[:-size, size:] - integral[size:, :-size]
            + integral[:-size, :-size])


def outline_contrast(rgb: np.ndarray, mask: np.ndarray) -> float:
    """The share of the target's outline a viewer sees as an edge: for each pixel just
    outside the target's mask (4-neighbour of it), the CIELab colour of the target's pixels
    within `CONTRAST_BAND_PX` of its edge and that of the ring as wide round it, each
    averaged over the `CONTRAST_WINDOW_PX` window there; the share of outline pixels where
    the two differ by at least `CONTRAST_STEP_DE` (CIE76). 1 for a target with no outline
    in the frame (it fills it); rounded to 1e-4. A dark slab on a dark shelf gives about 0,
    a white mug on a white counter a third, a chair on a floor most of its outline."""
    mask = mask.astype(bool)
    rows, cols = np.nonzero(mask)
    if len(rows) == 0:
        return 0.0
    margin = CONTRAST_BAND_PX + CONTRAST_WINDOW_PX  # all the outline's windows reach
    r0, c0 = max(int(rows.min()) - margin, 0), max(int(cols.min()) - margin, 0)
    r1, c1 = int(rows.max()) + margin + 1, int(cols.max()) + margin + 1
    return _outline_contrast(rgb[r0:r1, c0:c1], mask[r0:r1, c0:c1])


def _outline_contrast(rgb: np.ndarray, mask: np.ndarray) -> float:
    """`outline_contrast` of a crop holding the mask and the windows round its outline."""
    inner = mask & ~_erode(mask, CONTRAST_BAND_PX)
    outer = _grow(mask, CONTRAST_BAND_PX) & ~mask
    edge = outer & _grow4(mask)
    if not edge.any():
        return 1.0
    lab = srgb_to_lab(rgb)
    size = CONTRAST_WINDOW_PX
    n_in, n_out = _window_sums(inner.astype(np.float64), size), _window_sums(
        outer.astype(np.float64), size)
    sum_in = _window_sums(lab * inner[..., None], size)
    sum_out = _window_sums(lab * outer[..., None], size)
    ok = edge & (n_in > 0) & (n_out > 0)
    if not ok.any():
        return 1.0
    diff = sum_in[ok] / n_in[ok, None] - sum_out[ok] / n_out[ok, None]
    seen = np.sqrt((diff ** 2).sum(axis=1)) >= CONTRAST_STEP_DE
    return round(float(np.count_nonzero(seen)) / len(seen), 4)


def mean_lightness(rgb: np.ndarray, mask: np.ndarray) -> float:
    """The mean CIELab lightness (0 black to 100 white) of the mask's pixels, rounded to
    0.01; 0 for an empty mask."""
    mask = mask.astype(bool)
    if not mask.any():
        return 0.0
    return round(float(srgb_to_lab(rgb[mask][None])[0, :, 0].mean()), 2)


def _erode(mask: np.ndarray, steps: int) -> np.ndarray:
    """The mask eroded by `steps` pixels (a square), the frame's outside counted as mask
    (the frame's edge is not the target's outline)."""
    padded = np.pad(~mask, steps, constant_values=False)
    return ~_grow(padded, steps)[steps:-steps, steps:-steps]


def _grow4(mask: np.ndarray) -> np.ndarray:
    """The mask grown by one pixel to its 4-neighbours."""
    grown = mask.copy()
    grown[1:] |= mask[:-1]
    grown[:-1] |= mask[1:]
    grown[:, 1:] |= mask[:, :-1]
    grown[:, :-1] |= mask[:, 1:]
    return grown
