"""Whether a converted model can be seen right: the renderer draws a face only from its front
(`pipeline/sim/kernels.py` `facing_triangles`: normal . eye > offset), so where the nearest
surface of a model faces away from the eye the frame shows what lies behind it: the model's far
inside, or the room. A model with faces pointing inwards, no top (`scopia.kids_desk_table`'s top
faces point down) or a side left open looks hollow from there.

Each model is drawn from the views the agent's camera (1.5 m up, looking 30 degrees down with a
90-degree field of view, so never steeper than `CAMERA_MAX_ELEVATION_DEG`, 75 degrees) has of
it: from the front, the front corners and the sides, level, 30, 60 and 75 degrees above,
orthographically, `VIEW_PX` pixels across, into a small z-buffer of its own (every face,
whichever way it faces); in each view the share of the silhouette whose nearest face is seen
from behind is the model's `back_share` there (a wall model only from the front and its front
corners). A model whose back share exceeds `MAX_BACK_SHARE` in any view is not used (`assets`
rejects it, reason `seen_from_behind`).

Most such faces are a surface wound the wrong way or a sheet modelled single-sided (a leaf, a
seat's cloth, a lamp's shade, a panel whose winding is reversed): the surface is there and is
the nearest thing the eye has, only the renderer skips it. `two_sided_where_seen` gives each
face that is the nearest surface seen from behind in some view the camera has (`REPAIR_VIEWS`,
finer than `VIEWS`: every 22.5 degrees round the front half, level to 75 degrees up,
`REPAIR_PX` pixels across) a twin wound the other way, so the renderer draws it as the model
is; the check then judges the model with its twins.

The z-buffer is this module's own (numba, a few lines) rather than the simulator's rasteriser:
importing `pipeline.sim` brings pybullet and the world, and would make every simulator change
rerun this stage; the rule it applies, a face is drawn from its front only, is the renderer's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import trimesh
from numba import njit

VIEW_PX = 48  # each view's pixels across its larger side
# (name, azimuth degrees from the front (+z) towards +x, elevation degrees)
CAMERA_MAX_ELEVATION_DEG = 75.0  # sim.horizon_deg (30) + half of sim.fov_deg (90): the
# steepest the default camera looks down at anything; straight above is never seen
VIEWS: tuple[tuple[str, float, float], ...] = tuple(
    (f"{side} {elevation:g} deg up", azimuth, elevation)
    for elevation in (0.0, 30.0, 60.0, CAMERA_MAX_ELEVATION_DEG)
    for side, azimuth in (("front", 0.0), ("front-right", 45.0), ("front-left", -45.0),
                          ("right", 90.0), ("left", -90.0))
)
REPAIR_PX = 64  # the twins' views, finer than the check's so that small faces are found
REPAIR_VIEWS: tuple[tuple[float, float], ...] = tuple(
    (azimuth, float(elevation))
    for elevation in (0, 15, 30, 45, 60, CAMERA_MAX_ELEVATION_DEG)
    for azimuth in (-90.0, -67.5, -45.0, -22.5, 0.0, 22.5, 45.0, 67.5, 90.0))
MAX_BACK_SHARE = 0.25  # of a view's silhouette, seen from behind
WALL_AZIMUTH_DEG = 45.0  # the views of a wall model: from the front and its corners
TIE = 1e-3  # depths within this share of the model's size are one surface
MIN_SILHOUETTE_PX = 20  # views showing fewer pixels (a thin board seen edge-on) are not judged


@dataclass(frozen=True)
class ViewCheck:
    view: str  # the worst view's name
    back_share: float  # of its silhouette, the share whose nearest face is seen from behind
    mean_back_share: float  # over the judged views

    @property
    def ok(self) -> bool:
        return self.back_share <= MAX_BACK_SHARE


def view_direction(azimuth_deg: float, elevation_deg: float) -> np.ndarray:
    """The unit vector from the model towards the eye (model frame: +y up, front +z)."""
    a, e = math.radians(azimuth_deg), math.radians(elevation_deg)
    return np.array([math.cos(e) * math.sin(a), math.sin(e), math.cos(e) * math.cos(a)])


def view_basis(towards_eye: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Screen right and up for an eye looking along -towards_eye (up: +y, or -z from above)."""
    up_hint = np.array([0.0, 1.0, 0.0]) if abs(towards_eye[1]) < 0.999 else np.array(
        [0.0, 0.0, -1.0])
    right = np.cross(up_hint, towards_eye)
    right /= np.linalg.norm(right)
    return right, np.cross(towards_eye, right)


@njit(cache=True, nogil=True)
def _nearest_faces(xs: np.ndarray, ys: np.ndarray, zs: np.ndarray, front: np.ndarray,
                   size: int, tie: float) -> np.ndarray:
    """(size * size,) the index of the nearest face at each pixel centre (-1: none), faces
    given by their corners' screen x, y in pixels and depth z towards the eye ((n, 3) each);
    within `tie` of the nearest, a face seen from the front wins (a two-sided sheet made of
    two faces back to back is seen from its front)."""
    depth = np.full(size * size, -np.inf)
    nearest = np.full(size * size, -1, dtype=np.int64)
    for t in range(xs.shape[0]):
        x0, y0, x1, y1, x2, y2 = xs[t, 0], ys[t, 0], xs[t, 1], ys[t, 1], xs[t, 2], ys[t, 2]
        area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0)
        if abs(area) < 1e-12:
            continue
        c_lo = max(0, int(math.floor(min(x0, x1, x2))))
        c_hi = min(size - 1, int(math.ceil(max(x0, x1, x2))))
        r_lo = max(0, int(math.floor(min(y0, y1, y2))))
        r_hi = min(size - 1, int(math.ceil(max(y0, y1, y2))))
        for r in range(r_lo, r_hi + 1):
            py = r + 0.5
            for c in range(c_lo, c_hi + 1):
                px = c + 0.5
                w0 = ((x1 - px) * (y2 - py) - (x2 - px) * (y1 - py)) / area
                w1 = ((x2 - px) * (y0 - py) - (x0 - px) * (y2 - py)) / area
                w2 = 1.0 - w0 - w1
                if w0 < 0.0 or w1 < 0.0 or w2 < 0.0:
                    continue
                z = w0 * zs[t, 0] + w1 * zs[t, 1] + w2 * zs[t, 2]
                k = r * size + c
                if z > depth[k] + tie or (z > depth[k] - tie and front[t]
                                          and not front[nearest[k]]):
                    depth[k] = max(z, depth[k])
                    nearest[k] = t
    return nearest


def _nearest(corners: np.ndarray, normals: np.ndarray, towards_eye: np.ndarray,
             size: int) -> tuple[np.ndarray, np.ndarray]:
    """Each pixel's nearest face (-1: none) and which faces are seen from their front."""
    right, up = view_basis(towards_eye)
    sx, sy, sz = corners @ right, corners @ up, corners @ towards_eye
    lo_x, lo_y = sx.min(), sy.min()
    extent = max(sx.max() - lo_x, sy.max() - lo_y, 1e-9)
    scale = (size - 1) / extent
    front = (normals @ towards_eye) > 0.0
    nearest = _nearest_faces(np.ascontiguousarray((sx - lo_x) * scale),
                             np.ascontiguousarray((sy - lo_y) * scale),
                             np.ascontiguousarray(sz), front, size, TIE * extent)
    return nearest, front


def back_share(corners: np.ndarray, normals: np.ndarray, towards_eye: np.ndarray,
               size: int = VIEW_PX) -> tuple[float, int]:
    """Of the model's orthographic silhouette seen from `towards_eye`, the share of pixels whose
    nearest face is seen from behind (normal . towards_eye <= 0), and the silhouette's pixels.
    corners (n, 3, 3), normals (n, 3) from the faces' winding."""
    nearest, front = _nearest(corners, normals, towards_eye, size)
    hit = nearest[nearest >= 0]
    if not len(hit):
        return 0.0, 0
    return float(np.count_nonzero(~front[hit])) / len(hit), len(hit)


def _faces_and_normals(vertices: np.ndarray, faces: np.ndarray
                       ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The corners and unit normals of the faces with an area, and those faces' indices."""
    corners = np.asarray(vertices, dtype=np.float64)[np.asarray(faces)]
    cross = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    length = np.linalg.norm(cross, axis=1)
    keep = np.flatnonzero(length > 0)
    return corners[keep], cross[keep] / length[keep, None], keep


def seen_from_behind_faces(vertices: np.ndarray, faces: np.ndarray,
                           placement: str = "floor") -> np.ndarray:
    """The indices (sorted) of the faces that are the nearest surface, seen from behind, at some
    pixel of some view in `REPAIR_VIEWS` (a wall model's within `WALL_AZIMUTH_DEG`)."""
    corners, normals, keep = _faces_and_normals(vertices, faces)
    if not len(keep):
        return np.zeros(0, dtype=np.int64)
    behind = np.zeros(len(keep), dtype=bool)
    for azimuth, elevation in REPAIR_VIEWS:
        if placement == "wall" and abs(azimuth) > WALL_AZIMUTH_DEG:
            continue
        nearest, front = _nearest(corners, normals, view_direction(azimuth, elevation),
                                  REPAIR_PX)
        hit = nearest[nearest >= 0]
        behind[hit[~front[hit]]] = True
    return keep[behind]


def two_sided_where_seen(vertices: np.ndarray, faces: np.ndarray,
                         placement: str = "floor") -> tuple[np.ndarray, int]:
    """`faces` with a twin, wound the other way, after them for each face the camera would see
    from behind (`seen_from_behind_faces`), and how many twins: the renderer then draws those
    faces from both sides, as the model's author saw them."""
    faces = np.asarray(faces)
    behind = seen_from_behind_faces(vertices, faces, placement)
    if not len(behind):
        return faces, 0
    return np.vstack([faces, faces[behind][:, ::-1]]), len(behind)


def with_twins(mesh: trimesh.Trimesh, placement: str = "floor") -> tuple[trimesh.Trimesh, int]:
    """The converted model with `two_sided_where_seen`'s twins (same vertices, so the same
    texture coordinates), and how many; the mesh itself when none is needed."""
    faces, twins = two_sided_where_seen(mesh.vertices, mesh.faces, placement)
    if not twins:
        return mesh, 0
    return trimesh.Trimesh(mesh.vertices, faces, visual=mesh.visual.copy(), process=False), twins


def check_views(vertices: np.ndarray, faces: np.ndarray, placement: str = "floor") -> ViewCheck:
    """The model's worst view (by back share) among `VIEWS` showing at least
    `MIN_SILHOUETTE_PX` pixels, and its mean back share over them. A wall model is judged
    from the front and its corners only (its back is on the wall, its sides seen edge-on)."""
    corners, normals, _ = _faces_and_normals(vertices, faces)
    shares = []
    for name, azimuth, elevation in VIEWS:
        if placement == "wall" and abs(azimuth) > WALL_AZIMUTH_DEG:
            continue
        share, pixels = back_share(corners, normals, view_direction(azimuth, elevation))
        if pixels >= MIN_SILHOUETTE_PX:
            shares.append((share, name))
    if not shares:
        return ViewCheck("none", 0.0, 0.0)
    worst, name = max(shares, key=lambda s: s[0])
    return ViewCheck(name, round(worst, 4), round(sum(s for s, _ in shares) / len(shares), 4))


def hollow_detail(views: ViewCheck, what: str) -> str:
    """The `seen_from_behind` rejection's detail for a model `what` names."""
    return (f"{what}: from the {views.view} view {views.back_share:.0%} of its silhouette is "
            f"faces seen from behind, which the renderer does not draw (inward faces, no top or "
            f"an open side; at most {MAX_BACK_SHARE:.0%})")
