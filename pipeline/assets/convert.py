"""One source model to one normalised, decimated, textured GLB.

The output convention (schemas/asset.py): metres, +y up, front +z, origin at the centre of the
bottom of the bounding box, the source model scaled from its box to the catalogue's width x
height x depth. Every material ends up in one texture atlas (flat colours become swatches), so a
model is one trimesh.Trimesh with TextureVisuals whatever its source had.
"""

from __future__ import annotations

import contextlib
import functools
import io
import posixpath
import re
import zipfile
from dataclasses import dataclass
from pathlib import Path

import fast_simplification
import numpy as np
import trimesh
import trimesh.exchange.obj
import trimesh.path.packing
from fast_simplification import _replay
from PIL import Image
from trimesh.resolvers import Resolver
from trimesh.visual import TextureVisuals
from trimesh.visual.material import PBRMaterial, SimpleMaterial

from pipeline.assets.glass import without_glass, without_window_panes
from pipeline.assets.polygons import triangulate_concave_faces

# A box side below this share of the largest side is taken as flat (a poster, a socket plate):
# it is centred, not stretched to the catalogue's size from nothing.
FLAT_SHARE = 1e-4
# A flat colour becomes a square of texels this wide in the atlas: the atlas packer leaves its
# padding transparent black, and a bilinear or downscaled lookup must not reach it.
SWATCH_PX = 8
# A decimated part whose box falls this share short of its source's on a side is decimated again
# with twice the triangles, at most this many times.
KEEP_SHAPE_SHORTFALL = 0.05
KEEP_SHAPE_DOUBLINGS = 3
# A decimated vertex this far (a share of the part's diagonal) outside the part's box is a stray.
STRAY_SLACK = 0.01
# A decimated part still above this multiple of its triangle budget is thinned (see _thin).
THIN_ABOVE = 1.5


# Java 3D's default OBJ materials (with_default_materials)
DEFAULT_MTL = Path(__file__).with_name("java3d_materials.mtl")


class ConversionError(ValueError):
    """A model cannot be converted; `reason` is the rejection code (unreadable, degenerate)."""

    def __init__(self, reason: str, detail: str) -> None:
        super().__init__(detail)
        self.reason = reason


@dataclass(frozen=True)
class TargetBox:
    width_m: float  # x
    height_m: float  # y
    depth_m: float  # z
    rotation: list[list[float]] | None = None  # row-major 3x3, applied before fitting the box


@dataclass(frozen=True)
class TriangleBudget:
    """Triangles a model may keep: `max_triangles` for a model whose largest side is at least
    `full_side_m`, proportionally fewer for smaller ones, never fewer than `min_triangles`
    (a cup is drawn a few pixels wide: it needs no sofa's triangles)."""

    max_triangles: int
    min_triangles: int
    full_side_m: float

    def of(self, box: TargetBox) -> int:
        side = max(box.width_m, box.height_m, box.depth_m)
        share = min(1.0, side / self.full_side_m)
        return max(self.min_triangles, min(self.max_triangles, round(self.max_triangles * share)))


class ZipFolderResolver(Resolver):
    """Reads the files an OBJ names (its MTL, the MTL's textures) from one folder of a zip;
    `overrides` serves some names with other bytes (an MTL completed with default materials)."""

    def __init__(self, archive: zipfile.ZipFile, folder: str,
                 overrides: dict[str, bytes] | None = None) -> None:
        self.archive = archive
        self.folder = folder.strip("/")
        self.overrides = dict(overrides or {})
        self._lower = {n.lower(): n for n in archive.namelist()}

    def get(self, name: str) -> bytes:
        if name in self.overrides:
            return self.overrides[name]
        path = posixpath.normpath(posixpath.join(self.folder, name.replace("\\", "/")))
        real = self._lower.get(path.lstrip("/").lower())
        if real is None:
            raise KeyError(name)
        return self.archive.read(real)

    def keys(self):  # the resolver interface; nothing iterates it here
        return iter(())

    def write(self, key: str, value: object) -> None:
        raise OSError("read-only")

    def namespaced(self, namespace: str) -> ZipFolderResolver:
        return ZipFolderResolver(self.archive, posixpath.join(self.folder, namespace))


@dataclass(frozen=True)
class ReadStats:
    concave_faces: int  # faces triangulated on their plane instead of fanned
    glass_triangles: int  # of panes and see-through materials, left out (drop_glass)


def load_obj_from_zip(archive: zipfile.ZipFile, member: str,
                      drop_glass: bool = False) -> list[trimesh.Trimesh]:
    """The meshes of an OBJ inside a zip (read_obj without its counts)."""
    return read_obj(archive, member, drop_glass)[0]


def read_obj(archive: zipfile.ZipFile, member: str,
             drop_glass: bool = False) -> tuple[list[trimesh.Trimesh], ReadStats]:
    """The meshes of an OBJ inside a zip, one per material, with their MTL and textures;
    concave faces triangulated on their plane (pipeline/assets/polygons.py). `drop_glass`
    (doors and windows): without their panes and see-through materials (glass.py)."""
    member = member.lstrip("/")
    try:
        data = archive.read(member)
    except KeyError:
        raise ConversionError("unreadable", f"{member}: not in the archive") from None
    resolver = ZipFolderResolver(archive, posixpath.dirname(member))
    text, polygons = triangulate_concave_faces(trimesh.util.decode_text(data))
    text = with_default_materials(text, resolver)
    panes = 0
    if drop_glass:
        text, panes = without_window_panes(text)
    try:
        with _stable_sorts():
            scene = trimesh.load(io.StringIO(text), file_type="obj", resolver=resolver,
                                 force="scene", group_material=True, skip_materials=False,
                                 process=False)
    except Exception as exc:  # trimesh raises many kinds on a bad file
        raise ConversionError("unreadable", f"{member}: {type(exc).__name__}: {exc}") from None
    meshes = scene_meshes(scene)
    glass = 0
    if drop_glass:
        meshes, glass = without_glass(meshes)
    return meshes, ReadStats(polygons.concave - polygons.failed, glass + panes)


_UNMERGE_FACES = trimesh.exchange.obj.unmerge_faces


def _canonical_unmerge_faces(faces, *args, **kwargs):
    """trimesh's unmerge_faces (one vertex per distinct (v, vt, vn) of the OBJ's corners), its
    vertices put in (v, vt, vn) order. trimesh orders them by `v` alone with numpy's default
    argsort, which is not stable: the order it leaves among the copies of a vertex (one per UV)
    depends on the SIMD sort numpy picks for the CPU (AVX-512, AVX2, none), and decimation
    then collapses another mesh."""
    result = _UNMERGE_FACES(faces, *args, **kwargs)
    if kwargs.get("maintain_faces"):
        return result
    new_faces, columns = result[0], result[1:]
    order = np.lexsort(columns[::-1])  # the rows are distinct: one order, whatever the sort
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    return [rank[new_faces], *(c[order] for c in columns)]


class _NumpyStableArgsort:
    """numpy, but argsort is stable: what trimesh's rectangle packer sees while a model's
    textures are packed into one atlas. It inserts them largest first by np.argsort, and the
    order among equal sizes (a model's 8 px swatches) would follow the CPU's SIMD sort."""

    def __getattr__(self, name: str) -> object:
        return getattr(np, name)

    @staticmethod
    def argsort(a, axis=-1, kind=None, order=None):
        return np.argsort(a, axis=axis, kind="stable", order=order)


@contextlib.contextmanager
def _stable_sorts():
    """trimesh's OBJ loader and atlas packer with orders that do not depend on the CPU (see
    _canonical_unmerge_faces and _NumpyStableArgsort). It sets module attributes, so it is
    not for threads: the stage's workers are processes."""
    trimesh.exchange.obj.unmerge_faces = _canonical_unmerge_faces
    trimesh.path.packing.np = _NumpyStableArgsort()
    try:
        yield
    finally:
        trimesh.exchange.obj.unmerge_faces = _UNMERGE_FACES
        trimesh.path.packing.np = np


_MTLLIB = re.compile(r"\nmtllib[ \t]+(.+?)[ \t]*(?=\n)")
_USEMTL = re.compile(r"\nusemtl[ \t]+(.+?)[ \t]*(?=\n)")
_NEWMTL = re.compile(r"^newmtl[ \t]+(.+?)[ \t]*$", re.MULTILINE)


@functools.cache
def default_materials() -> dict[str, str]:
    """Java 3D's default OBJ materials by name (java3d_materials.mtl), each its MTL block."""
    text = DEFAULT_MTL.read_text()
    marks = list(_NEWMTL.finditer(text))
    ends = [m.start() for m in marks[1:]] + [len(text)]
    return {m.group(1): text[m.start():end].strip() + "\n" for m, end in zip(marks, ends,
                                                                           strict=True)}


def with_default_materials(text: str, resolver: ZipFolderResolver) -> str:
    """Sweet Home 3D (through Java 3D's OBJ loader) knows materials by name without an MTL
    file: its default catalogue's models say `usemtl white` and ship none. The materials an
    OBJ uses that its MTL does not define are added from Java 3D's defaults (the MTL served
    with them appended; an OBJ without an MTL gets one), so such a model keeps its colours."""
    used = set(_USEMTL.findall(text))
    library = _MTLLIB.search(text)
    name = library.group(1) if library else DEFAULT_MTL.name
    try:
        own = resolver.get(name) if library else b""
    except KeyError:
        own = b""
    defined = set(_NEWMTL.findall(trimesh.util.decode_text(own))) if own else set()
    defaults = default_materials()
    extra = [defaults[m] for m in sorted(used - defined) if m in defaults]
    if not extra:
        return text
    resolver.overrides[name] = own + ("\n" + "".join(extra)).encode()
    return text if library else f"\nmtllib {name}{text}"


def scene_meshes(scene: trimesh.Scene) -> list[trimesh.Trimesh]:
    """Every triangle mesh of a scene in world coordinates, in the scene graph's order."""
    meshes = []
    for node in scene.graph.nodes_geometry:
        transform, name = scene.graph[node]
        geometry = scene.geometry[name]
        if isinstance(geometry, trimesh.Trimesh) and len(geometry.faces):
            mesh = geometry.copy()
            apply_transform(mesh, transform)
            meshes.append(mesh)
    return meshes


def convert(meshes: list[trimesh.Trimesh], box: TargetBox, max_triangles: int,
            texture_px: int) -> tuple[trimesh.Trimesh, int]:
    """The normalised single mesh, and how many texture images the source used."""
    meshes = [m for m in meshes if len(m.faces)]
    if not meshes:
        raise ConversionError("degenerate", "no triangles")
    n_textures = len({id(img) for m in meshes if (img := _image(m)) is not None})
    rotation = np.eye(3) if box.rotation is None else np.asarray(box.rotation, dtype=np.float64)
    # the box of the source model, so that decimation never moves or rescales the result
    source = transform_points(np.vstack([m.vertices for m in meshes]), rotation)
    meshes = [_with_texture(m, texture_px) for m in meshes]
    meshes = _decimate_all(meshes, max_triangles)
    with _stable_sorts():  # the atlas's packing order
        mesh = trimesh.util.concatenate(meshes) if len(meshes) > 1 else meshes[0]
    _rotate(mesh, rotation)
    _fit_box(mesh, box, source.min(axis=0), source.max(axis=0))
    _shrink_atlas(mesh, texture_px)
    _colour_in_texture_only(mesh)
    return mesh, n_textures


def _image(mesh: trimesh.Trimesh) -> Image.Image | None:
    material = getattr(mesh.visual, "material", None)
    if isinstance(material, PBRMaterial):
        return material.baseColorTexture
    return getattr(material, "image", None)


def _with_texture(mesh: trimesh.Trimesh, texture_px: int) -> trimesh.Trimesh:
    """Textures downscaled to fit texture_px; a part without a texture (or UVs) gets a swatch of
    its flat colour, every UV at the swatch's centre."""
    visual = mesh.visual
    image = _image(mesh)
    has_uv = isinstance(visual, TextureVisuals) and visual.uv is not None and len(visual.uv)
    if has_uv and image is not None:
        small = _fit_image(image, texture_px)
        material = visual.material
        if isinstance(material, PBRMaterial):
            material.baseColorTexture = small
        else:
            material.image = small
        return mesh
    colour = _main_colour(mesh)
    swatch = Image.new("RGBA", (SWATCH_PX, SWATCH_PX), tuple(int(c) for c in colour))
    material = SimpleMaterial(image=swatch)
    uv = np.full((len(mesh.vertices), 2), 0.5)
    mesh.visual = TextureVisuals(uv=uv, material=material)
    return mesh


def _main_colour(mesh: trimesh.Trimesh) -> np.ndarray:
    material = getattr(mesh.visual, "material", None)
    if material is not None and getattr(material, "main_color", None) is not None:
        return np.asarray(material.main_color, dtype=np.uint8)
    colours = getattr(mesh.visual, "face_colors", None)
    if colours is not None and len(colours):
        return np.asarray(colours[0], dtype=np.uint8)
    return np.array([200, 200, 200, 255], dtype=np.uint8)


def _fit_image(image: Image.Image, texture_px: int) -> Image.Image:
    mode = "RGBA" if image.mode in ("RGBA", "LA", "P") else "RGB"
    image = image.convert(mode)
    if max(image.size) <= texture_px:
        return image
    scale = texture_px / max(image.size)
    size = (max(1, round(image.size[0] * scale)), max(1, round(image.size[1] * scale)))
    return image.resize(size, Image.Resampling.LANCZOS)


def _decimate_all(meshes: list[trimesh.Trimesh], max_triangles: int) -> list[trimesh.Trimesh]:
    """Each part decimated to a share of the budget that grows with the square root of its
    triangles, so a small part (a tree's trunk beside 100k leaves) keeps its shape; materials
    keep their own parts. A part never shrinks below 4 triangles."""
    counts = np.array([len(m.faces) for m in meshes], dtype=np.float64)
    if counts.sum() <= max_triangles:
        return meshes
    weights = np.sqrt(counts)
    targets = np.minimum(counts, np.maximum(4, max_triangles * weights / weights.sum()))
    return [_decimate_keeping_shape(m, int(t)) if len(m.faces) > t else m
            for m, t in zip(meshes, targets, strict=True)]


def _decimate_keeping_shape(mesh: trimesh.Trimesh, target: int) -> trimesh.Trimesh:
    """Decimation collapses thin long parts (a table's legs) into nothing: while the result's
    box falls short of the part's on a side, the part gets twice the triangles (at most
    KEEP_SHAPE_DOUBLINGS times, then the last result stands)."""
    extents = mesh.extents
    out = _decimate(mesh.copy(), target)
    for _ in range(KEEP_SHAPE_DOUBLINGS):
        if np.all(out.extents >= (1 - KEEP_SHAPE_SHORTFALL) * extents) or target >= len(mesh.faces):
            break
        target = min(2 * target, len(mesh.faces))
        out = _decimate(mesh.copy(), target) if target < len(mesh.faces) else mesh
    return out


def _decimate(mesh: trimesh.Trimesh, target: int) -> trimesh.Trimesh:
    """Quadric decimation; each kept vertex keeps the UV of a source vertex collapsed into it.
    Parts made of many separate pieces (a tree's leaves) cannot collapse far: of what is left
    above the target, an evenly spaced subset of the triangles is kept."""
    mesh.remove_unreferenced_vertices()
    points = np.ascontiguousarray(mesh.vertices, dtype=np.float64)
    faces = np.ascontiguousarray(mesh.faces, dtype=np.int32)
    new_points, new_faces, collapses = fast_simplification.simplify(
        points, faces, target_count=target, return_collapses=True)
    mapping = _replay.compute_indice_mapping(collapses, len(points))
    if mapping.max(initial=-1) + 1 != len(new_points):  # isolated points: let replay renumber
        new_points, new_faces, mapping = fast_simplification.replay_simplification(
            points, faces, collapses)
    if not len(new_faces) or not np.all(np.isfinite(new_points)):
        return _thin(mesh, target)
    new_points = _snap_strays(points, new_points, mapping)
    uv = mesh.visual.uv
    new_uv = np.zeros((len(new_points), 2))
    kept = mapping >= 0
    new_uv[mapping[kept]] = uv[kept]  # the last source vertex mapped to each new one wins
    visual = TextureVisuals(uv=new_uv, material=mesh.visual.material)
    out = trimesh.Trimesh(new_points, new_faces, visual=visual, process=False)
    return _thin(out, target) if len(out.faces) > THIN_ABOVE * target else out


def _snap_strays(points: np.ndarray, new_points: np.ndarray, mapping: np.ndarray) -> np.ndarray:
    """A collapse can put a vertex at the 'optimal' point of a nearly flat quadric, metres or
    kilometres away from the part (seen on Scopia's iron bed): such a vertex goes back to the
    position of a source vertex collapsed into it."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    side = hi - lo  # its length summed in a fixed order (np.linalg.norm: OpenBLAS, see below)
    slack = STRAY_SLACK * float(np.sqrt(side[0] * side[0] + side[1] * side[1] + side[2] * side[2]))
    stray = np.any((new_points < lo - slack) | (new_points > hi + slack), axis=1)
    if not stray.any():
        return new_points
    source = np.full(len(new_points), -1, dtype=np.int64)
    kept = np.flatnonzero(mapping >= 0)
    source[mapping[kept]] = kept
    fixed = new_points.copy()
    rows = np.flatnonzero(stray & (source >= 0))
    fixed[rows] = points[source[rows]]
    return np.clip(fixed, lo, hi)


def _thin(mesh: trimesh.Trimesh, target: int) -> trimesh.Trimesh:
    """What decimation cannot bring to the target: whole parts, largest area first, while they
    fit (the largest always). Small parts (a desk's carvings, some of a plant's leaves) go and
    the parts kept stay closed; an evenly spaced subset of the triangles left holes that showed
    the inside of a desk."""
    if len(mesh.faces) <= target:
        return mesh
    labels = part_labels(mesh)
    n_parts = int(labels.max()) + 1
    area = np.bincount(labels, weights=mesh.area_faces, minlength=n_parts)
    count = np.bincount(labels, minlength=n_parts)
    order = np.lexsort((np.arange(n_parts), -area))  # largest first; ties by first face
    fits = order[np.cumsum(count[order]) <= target]
    keep = np.flatnonzero(np.isin(labels, fits if len(fits) else order[:1]))
    out = mesh.submesh([keep], append=True, repair=False)
    out.remove_unreferenced_vertices()
    return out


def part_labels(mesh: trimesh.Trimesh) -> np.ndarray:
    """Each face's connected part, by shared vertex positions (a UV seam splits no part)."""
    merged = trimesh.Trimesh(mesh.vertices, mesh.faces, process=False)
    merged.merge_vertices(merge_tex=True, merge_norm=True)
    return trimesh.graph.connected_component_labels(merged.face_adjacency,
                                                    node_count=len(merged.faces))


def _rotate(mesh: trimesh.Trimesh, rotation: np.ndarray) -> None:
    if np.array_equal(rotation, np.eye(3)):
        return
    apply_transform(mesh, rotation)


def transform_points(points: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    """(n, 3) points by a (3, 3) or (4, 4) matrix, each coordinate x*m0 + y*m1 + z*m2 (+ m3) in
    elementwise float64 ufuncs, so the same bits on every machine. trimesh's apply_transform
    and `@` hand the product to OpenBLAS, whose kernel (Haswell, SkylakeX, ..., picked per CPU
    at run time) sums in its own order, with or without FMA, so a rotated model's vertices
    could differ in the last bit from one machine to another (a scale or a shift alone is
    exact in any order)."""
    points = np.asarray(points, dtype=np.float64)
    m = np.asarray(matrix, dtype=np.float64)
    x, y, z = points[:, 0], points[:, 1], points[:, 2]
    out = np.empty_like(points)
    for i in range(3):
        out[:, i] = x * m[i, 0] + y * m[i, 1] + z * m[i, 2]
        if m.shape == (4, 4):
            out[:, i] += m[i, 3]
    return out


def apply_transform(mesh: trimesh.Trimesh, matrix: np.ndarray) -> None:
    """mesh.apply_transform by transform_points: the vertices moved, the winding flipped for a
    mirroring matrix (as trimesh does), the caches dropped (the GLB stores no normals)."""
    m = np.asarray(matrix, dtype=np.float64)
    if np.array_equal(m, np.eye(len(m))):
        return
    a = m[:3, :3]  # its determinant, by cofactors (np.linalg.det: LAPACK)
    det = (a[0, 0] * (a[1, 1] * a[2, 2] - a[1, 2] * a[2, 1])
           - a[0, 1] * (a[1, 0] * a[2, 2] - a[1, 2] * a[2, 0])
           + a[0, 2] * (a[1, 0] * a[2, 1] - a[1, 1] * a[2, 0]))
    vertices = transform_points(mesh.vertices, m)
    if det < 0:
        mesh.faces = np.ascontiguousarray(mesh.faces[:, ::-1])
    mesh.vertices = vertices


def _fit_box(mesh: trimesh.Trimesh, box: TargetBox, lo: np.ndarray, hi: np.ndarray) -> None:
    """Scale the source box [lo, hi] to the target box (the decimated mesh, whose extremes can
    differ a little from the source's, is not stretched to it), then put the mesh's own bottom
    centre at the origin."""
    extents = hi - lo
    if not np.all(np.isfinite(extents)) or extents.max() <= 0:
        raise ConversionError("degenerate", f"bounding box {extents.tolist()}")
    target = np.array([box.width_m, box.height_m, box.depth_m])
    flat = extents < FLAT_SHARE * extents.max()
    scale = np.where(flat, 1.0, target / np.where(flat, 1.0, extents))
    apply_transform(mesh, np.diag([*scale, 1.0]))
    low, high = mesh.bounds
    centre = (low + high) / 2
    offset = np.array([-centre[0], -centre[1] if flat[1] else -low[1], -centre[2]])
    shift = np.eye(4)
    shift[:3, 3] = offset
    apply_transform(mesh, shift)
    if mesh.area <= 0:
        raise ConversionError("degenerate", "zero surface area")


def _shrink_atlas(mesh: trimesh.Trimesh, texture_px: int) -> None:
    material = mesh.visual.material
    if isinstance(material, PBRMaterial):
        if material.baseColorTexture is not None:
            material.baseColorTexture = _fit_image(material.baseColorTexture, texture_px)
    elif getattr(material, "image", None) is not None:
        material.image = _fit_image(material.image, texture_px)


def _colour_in_texture_only(mesh: trimesh.Trimesh) -> None:
    """The model's colours are all in its atlas (flat colours as swatches): its material's
    colour factor is white. trimesh gives a new material (a swatch's, the packed atlas's) its
    default grey (102), which glTF's baseColorFactor then multiplies every texel by (0.4)."""
    material = mesh.visual.material
    if isinstance(material, PBRMaterial):
        material.baseColorFactor = np.array([255, 255, 255, 255], dtype=np.uint8)
    else:
        material.diffuse = np.array([255, 255, 255, 255], dtype=np.uint8)


def glb_bytes(mesh: trimesh.Trimesh) -> bytes:
    return mesh.export(file_type="glb", include_normals=False)
