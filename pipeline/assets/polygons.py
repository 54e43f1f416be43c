"""OBJ polygon faces triangulated on their own plane, before trimesh reads the file.

trimesh's OBJ loader cuts every face of more than three corners into a fan from its first
corner, which is right only for convex faces. Sweet Home 3D's door frames and windows draw the
front of a frame as one concave face (a U around the passage, a ring around the pane cut open
by a bridge edge): the fan fills the hole with a slab. Here every concave face of an OBJ text is
projected onto its plane (Newell's normal) and ear-clipped by manifold3d's triangulator, and
rewritten as triangles with the same corner references (vertex/uv/normal), so the loader keeps
its materials, UVs and order; convex faces are left for the loader's own fan, so a model
without concave faces is read exactly as before.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import manifold3d
import numpy as np

# A face whose every turn is at least this much (of the face's size squared) to the left is
# convex; a straight corner (0) does not break a fan.
CONVEX_TOLERANCE = 1e-9
# A face whose Newell normal is this short (against its size squared) has no plane.
FLAT_TOLERANCE = 1e-12

# Lines are matched from their newline (the text starts with one): a literal first character
# lets the regex engine skip ahead, where "^" with MULTILINE tries every position.
_VERTEX = re.compile(r"\nv[ \t]+(\S+[ \t]+\S+[ \t]+\S+)")
_POLYGON = re.compile(r"\nf[ \t]+(\S+(?:[ \t]+\S+){3,})[ \t]*(?=\n)")
_AFTER_SLASH = re.compile(r"/\S*")


@dataclass
class PolygonStats:
    polygons: int = 0  # faces of more than three corners
    concave: int = 0  # of those, faces triangulated here instead of fanned
    failed: int = 0  # concave faces the triangulator could not cut (left to the fan)


def normalised_obj_text(text: str) -> str:
    """The text as trimesh's loader reads it: unix newlines, backslash continuations joined."""
    return "\n{}\n".format(text.strip().replace("\r\n", "\n")).replace("\\\n", "")


def triangulate_concave_faces(text: str) -> tuple[str, PolygonStats]:
    """The OBJ text with each concave face replaced by triangles (see the module docstring).
    Quads, most faces of most models, are tested and cut in bulk: a concave quad is fanned
    from its one reflex corner."""
    text = normalised_obj_text(text)
    faces = list(_POLYGON.finditer(text))
    stats = PolygonStats(polygons=len(faces))
    if not faces:
        return text, stats
    quads, polygons = [], []
    for match in faces:
        (quads if len(match.group(1).split()) == 4 else polygons).append(match)
    points = _vertices(text)
    replace: dict[int, tuple[int, str]] = {}  # a face line's start -> its end, the triangles
    if quads:
        _cut_quads(text, quads, points, replace, stats)
    for match, corners in _concave_polygons(text, polygons, points):
        stats.concave += 1
        triangles = triangulate_polygon(points[corners])
        if triangles is None:
            stats.failed += 1
            continue
        replace[match.start()] = (match.end(), _face_lines(match.group(1).split(), triangles))
    return _rewritten(text, replace), stats


def _concave_polygons(text: str, polygons: list[re.Match], points: np.ndarray
                      ) -> list[tuple[re.Match, np.ndarray]]:
    """The faces of five or more corners that are concave, with their 0-based corners; faces
    of one size are tested together."""
    by_size: dict[int, list[tuple[re.Match, np.ndarray]]] = {}
    for match in polygons:
        corners = _first_indices(match.group(1))
        if (corners < 0).any():
            corners = _resolve_negative(text, match.start(), corners)
        corners = corners - 1
        if _valid(corners, points):
            by_size.setdefault(len(corners), []).append((match, corners))
    out = []
    for faces in by_size.values():
        convex = _convex(points[np.array([c for _, c in faces])])
        out += [face for face, ok in zip(faces, convex, strict=True) if not ok]
    return sorted(out, key=lambda face: face[0].start())


def _vertices(text: str) -> np.ndarray:
    """The positions of the `v` lines, in order."""
    found = _VERTEX.findall(text)
    try:
        return np.fromstring(" ".join(found), sep=" ").reshape(-1, 3)
    except ValueError:  # a malformed number: let trimesh's loader say what is wrong
        return np.zeros((0, 3))


def _first_indices(joined: str) -> np.ndarray:
    """The vertex index of each corner reference ("12/5/7" -> 12) of a joined face text."""
    return np.fromstring(_AFTER_SLASH.sub("", joined), dtype=np.int64, sep=" ")


def _valid(corners: np.ndarray, points: np.ndarray) -> bool:
    return len(points) > 0 and corners.min() >= 0 and corners.max() < len(points)


def _resolve_negative(text: str, offset: int, corners: np.ndarray) -> np.ndarray:
    """The face's 1-based indices with those counting back from the last vertex defined before
    the face (-1: that vertex) made absolute."""
    before = len(_VERTEX.findall(text, 0, offset + 1))
    return np.where(corners < 0, before + corners + 1, corners)


def _cut_quads(text: str, quads: list[re.Match], points: np.ndarray,
               replace: dict[int, tuple[int, str]], stats: PolygonStats) -> None:
    raw = _first_indices(" ".join(m.group(1) for m in quads))
    if len(raw) != 4 * len(quads):
        return  # an unreadable index: trimesh's loader reports it
    corners = raw.reshape(-1, 4) - 1
    for k in np.flatnonzero((raw < 0).reshape(-1, 4).any(axis=1)):
        corners[k] = _resolve_negative(text, quads[k].start(), raw.reshape(-1, 4)[k]) - 1
    ok = (corners.min(axis=1) >= 0) & (corners.max(axis=1) < len(points))
    rows = np.flatnonzero(ok)
    if not len(rows):
        return
    quad = points[corners[rows]]
    concave = ~_convex(quad)
    if not concave.any():
        return
    rows, quad = rows[concave], quad[concave]
    reflex = np.argmin(_turns(quad)[0], axis=1)  # the fan from it covers the quad
    stats.concave += len(rows)
    for k, r in zip(rows.tolist(), reflex.tolist(), strict=True):
        fan = [(r, (r + 1) % 4, (r + 2) % 4), (r, (r + 2) % 4, (r + 3) % 4)]
        replace[quads[k].start()] = (quads[k].end(), _face_lines(quads[k].group(1).split(), fan))


def _face_lines(tokens: list[str], triangles: list[tuple[int, int, int]]) -> str:
    return "\n".join(f"f {tokens[a]} {tokens[b]} {tokens[c]}" for a, b, c in triangles)


def _rewritten(text: str, replace: dict[int, tuple[int, str]]) -> str:
    """The text with each face line (from its newline at a key of `replace` to the end the
    value gives) replaced by the value's triangle lines."""
    pieces, last = [], 0
    for start in sorted(replace):
        end, lines = replace[start]
        pieces += [text[last:start], "\n", lines]
        last = end
    pieces.append(text[last:])
    return "".join(pieces)


def _turns(poly: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(m, n, 3) faces -> each corner's turn (cross product along the face's normal), the dot
    product of its edges, and the face's squared size."""
    normal = _newell(poly)
    centred = poly - poly.mean(axis=1, keepdims=True)
    size = np.einsum("mij,mij->m", centred, centred)
    length = np.linalg.norm(normal, axis=1)
    unit = normal / np.where(length > 0, length, 1.0)[:, None]
    edges = np.roll(poly, -1, axis=1) - poly  # edge i: corner i -> i+1
    before = np.roll(edges, 1, axis=1)
    turns = np.einsum("mnk,mk->mn", _cross(before, edges), unit)
    dots = np.einsum("mnk,mnk->mn", before, edges)
    return turns, dots, size


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """np.cross without its axis juggling (a hot spot on big models)."""
    return np.stack([a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1],
                     a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2],
                     a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]], axis=-1)


def _convex(poly: np.ndarray) -> np.ndarray:
    """(m, n, 3) faces -> (m,) convex, or flat (no plane: nothing to cut better than a fan).
    A reflex corner, or turns that wind more than once around (a bow tie), is not convex."""
    turns, dots, size = _turns(poly)
    length = np.linalg.norm(_newell(poly), axis=1)
    flat = length <= FLAT_TOLERANCE * np.maximum(size, 1e-30)
    left = np.all(turns >= -CONVEX_TOLERANCE * size[:, None], axis=1)
    winding = np.abs(np.arctan2(turns, dots).sum(axis=1))
    return flat | (left & (winding < 3 * np.pi))


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The dot product along the last axis (3), as elementwise products and sums in a fixed
    order. `@` and np.linalg.norm of a vector go to OpenBLAS, whose kernel (picked per CPU at
    run time) sums in its own order, with or without FMA: the last bit of the projected corners
    then depends on the machine, and with it which ear the triangulator cuts."""
    return a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1] + a[..., 2] * b[..., 2]


def _newell(poly: np.ndarray) -> np.ndarray:
    return _cross(poly, np.roll(poly, -1, axis=1)).sum(axis=1)


def triangulate_polygon(points: np.ndarray) -> list[tuple[int, int, int]] | None:
    """Triangles (corner indices, wound as the face) covering a planar polygon of (n, 3)
    points, by ear clipping on its plane; None when it has no plane or cannot be cut."""
    normal = _newell(points[None])[0]
    length = float(np.sqrt(_dot(normal, normal)))
    if length == 0.0:
        return None
    w = normal / length
    helper = np.eye(3)[int(np.argmin(np.abs(w)))]
    u = _cross(helper, w)
    u /= np.sqrt(_dot(u, u))
    v = _cross(w, u)  # (u, v, w) right-handed: the face winds counter-clockwise in (u, v)
    flat = np.stack([_dot(points, u), _dot(points, v)], axis=1)
    try:
        triangles = np.asarray(manifold3d.triangulate([flat]), dtype=np.int64)
    except (RuntimeError, ValueError):
        return None
    if triangles.shape != (len(points) - 2, 3):
        return None
    return [tuple(int(i) for i in t) for t in triangles]
