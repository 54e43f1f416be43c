"""A house as a pybullet scene: built once, then rendered from as many poses as needed.

One pybullet DIRECT client per World, when pybullet draws the frames or a caller asks for the
physical scene (`World(physics=True)`; the raster renderer needs none). Floors and walls are
static bodies whose visual and collision shapes are their meshes (walls keep their door and
window holes); every object is one static body whose visual shapes are its mesh, one shape per
colour, and whose collision shape is its bounding box, the same box the reachable grid uses as
its footprint. `body_to_object` maps a body id (what a segmentation mask holds) to the object
id.

Visual shapes go through temporary OBJ files, not `createVisualShape(vertices=...)`: the EGL
plugin cannot draw vertex-array meshes (it segfaults on them), and the files build faster
(bench/bench_render.py measures both). pybullet caches OBJ files by path for the whole process,
so each World writes to its own temporary directory and turns the cache off. Bodies are created
objects first, floors last: TinyRenderer tests depth before shading, so drawing the near things
first saves shading the floor behind them.
"""

from __future__ import annotations

import functools
import logging
import pkgutil
import tempfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Protocol, TypeVar

import numpy as np
import trimesh

from pipeline.config import SimParams
from pipeline.memo import BoundedMemo
from pipeline.paths import Artifacts, RunAssets
from pipeline.registry import renderer
from pipeline.scene.house import house_meshes
from pipeline.scene.meshes import LOOK_KEY
from pipeline.scene.textures import catalogue_or_none
from pipeline.sim.bullet import p
from pipeline.sim.coords import to_pybullet, to_pybullet_faces, yaw_quaternion
from pipeline.sim.scene_kernels import colour_groups, texel_face_colours
from schemas.house import House, HouseObject

T = TypeVar("T")
log = logging.getLogger(__name__)

# A mesh with more distinct face colours than this has its colours coarsened (textured assets).
MAX_COLOURS_PER_MESH = 16


class SceneMeshLike(Protocol):
    kind: str  # floor, wall or object
    id: str
    mesh: trimesh.Trimesh


class WorldError(ValueError):
    """The scene cannot be built from these meshes; the message names the mesh."""


KIND_ORDER = {"object": 0, "wall": 1, "floor": 2}


@dataclass(frozen=True)
class ShapePart:
    """One colour of a mesh in pybullet's frame, flat-shaded: one normal per triangle."""

    vertices: np.ndarray  # (m, 3)
    faces: np.ndarray  # (n, 3) indices into vertices
    normals: np.ndarray  # (n, 3)
    rgba: tuple[float, float, float, float]
    source: np.ndarray | None = None  # (n,) the mesh's face index of each face

    def obj_text(self) -> str:
        vertices = "".join(f"v {x:.6f} {y:.6f} {z:.6f}\n" for x, y, z in self.vertices.tolist())
        normals = "".join(f"vn {x:.6f} {y:.6f} {z:.6f}\n" for x, y, z in self.normals.tolist())
        faces = "".join(f"f {a}//{k} {b}//{k} {c}//{k}\n"
                        for k, (a, b, c) in enumerate((self.faces + 1).tolist(), start=1))
        return vertices + normals + faces


def face_colours(mesh: trimesh.Trimesh) -> np.ndarray:
    """An (n_faces, 4) uint8 array of each face's colour, whatever visual the mesh carries;
    the texels of a texture compiled (scene_kernels.texel_face_colours, `face_colours_reference`
    the numpy)."""
    visual = mesh.visual
    if visual.kind == "texture":
        uv = getattr(visual, "uv", None)
        image = getattr(visual.material, "image", None)
        if uv is not None and len(uv) == len(mesh.vertices) and image is not None:
            colours = texel_face_colours(np.ascontiguousarray(uv, dtype=np.float64),
                                         np.ascontiguousarray(image.convert("RGBA")),
                                         np.ascontiguousarray(mesh.faces, dtype=np.int64))
            if colours.shape != (len(mesh.faces), 4):
                raise WorldError(f"face colours have shape {colours.shape}, "
                                 f"need ({len(mesh.faces)}, 4)")
            return colours
    return face_colours_reference(mesh)


def face_colours_reference(mesh: trimesh.Trimesh) -> np.ndarray:
    """`face_colours` by trimesh's own functions."""
    visual = mesh.visual
    if visual.kind == "texture":  # the texels at the vertices' uv (to_color() has no faces)
        uv = getattr(visual, "uv", None)
        image = getattr(visual.material, "image", None)
        if uv is not None and len(uv) == len(mesh.vertices) and image is not None:
            vertex = np.asarray(trimesh.visual.color.uv_to_color(uv, image), dtype=np.uint8)
        else:  # no image, uv missing or short: the material's colour
            main = getattr(visual.material, "main_color", None)
            rgba = np.asarray(main if main is not None else (128, 128, 128, 255), np.uint8)
            vertex = np.tile(rgba[:4], (len(mesh.vertices), 1))
        colours = trimesh.visual.color.vertex_to_face_color(vertex, mesh.faces)
    else:
        colours = np.asarray(visual.face_colors, dtype=np.uint8)
    if colours.shape != (len(mesh.faces), 4):
        raise WorldError(f"face colours have shape {colours.shape}, need ({len(mesh.faces)}, 4)")
    return colours


def _packed(colours: np.ndarray) -> np.ndarray:
    """(n, 4) uint8 rows as uint32, big-endian: sorted as the rows sort lexicographically."""
    c = colours.astype(np.uint32)
    return (c[:, 0] << 24) | (c[:, 1] << 16) | (c[:, 2] << 8) | c[:, 3]


def _coarsen(colours: np.ndarray) -> np.ndarray:
    shift = 0
    while len(np.unique(_packed(colours))) > MAX_COLOURS_PER_MESH and shift < 7:
        shift += 1
        colours = ((colours >> shift) << shift) | (1 << (shift - 1))
    return colours


@dataclass(frozen=True)
class ShapeFaces:
    """A mesh's faces as `shape_parts` gives them, part after part, without the per-part
    vertex lists (what the raster renderer reads)."""

    corners: np.ndarray  # (n, 3, 3) pybullet frame
    normals: np.ndarray  # (n, 3)
    rgba: np.ndarray  # (n, 4) float64 in [0, 1], the part's colour
    source: np.ndarray  # (n,) the mesh's face index of each face


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """np.cross of (n, 3) rows, the same products and differences without its overhead."""
    return np.stack([a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1], a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
                     a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]], axis=1)


def _faces_by_colour(mesh: trimesh.Trimesh) -> tuple[np.ndarray, ...]:
    """(vertices, faces, corners, normals, the colours (k, 4) uint8 in order, each face's
    colour index)."""
    vertices = to_pybullet(mesh.vertices)
    faces = to_pybullet_faces(mesh.faces)
    corners = vertices[faces]  # (n, 3, 3)
    normals = cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    length = np.linalg.norm(normals, axis=1, keepdims=True)
    normals = np.divide(normals, length, out=np.zeros_like(normals), where=length > 0)
    unique, inverse = _colour_groups(mesh)
    return vertices, faces, corners, normals, unique, inverse


def colour_groups_reference(colours: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(the colours (k, 4) uint8 in order, each face's colour index) of (n, 4) uint8 face
    colours, coarsened to at most MAX_COLOURS_PER_MESH where it can be; the numpy reference of
    scene_kernels.colour_groups, which `_colour_groups` runs."""
    colours = _coarsen(colours)
    _, first, inverse = np.unique(_packed(colours), return_index=True, return_inverse=True)
    return colours[first], inverse.reshape(-1)


# (look key, faces) -> (unique colours, each face's index): a library model's faces' colours
# do not depend on its size or pose, and the same model stands in many houses
MAX_GROUPS = 8192
_GROUPS: BoundedMemo[tuple, tuple[np.ndarray, np.ndarray]] = BoundedMemo(MAX_GROUPS)


def _per_look(memo: BoundedMemo, mesh: trimesh.Trimesh, build: Callable[[], T],
              arrays: Callable[[T], Sequence[np.ndarray]]) -> T:
    """`build()`, once per process for meshes whose metadata carries a look key
    (pipeline/scene/meshes.py LOOK_KEY), its `arrays` then read-only as they are shared."""
    look = mesh.metadata.get(LOOK_KEY)
    if look is None:
        return build()

    def shared() -> T:
        value = build()
        for a in arrays(value):
            a.flags.writeable = False
        return value

    return memo.get((look, len(mesh.faces)), shared)


def _colour_groups(mesh: trimesh.Trimesh) -> tuple[np.ndarray, np.ndarray]:
    """(the colours (k, 4) uint8 in order, each face's colour index), cached per look."""
    return _per_look(_GROUPS, mesh, lambda: colour_groups(
        np.ascontiguousarray(face_colours(mesh), dtype=np.uint8), MAX_COLOURS_PER_MESH),
        lambda groups: groups)

@dataclass(frozen=True)
class FaceOrder:
    """What of `shape_faces(mesh)` does not depend on where the mesh stands: its faces in
    that order (by colour, then the mesh's order) and their colours."""

    faces: np.ndarray  # (n, 3) int64 indices into the mesh's vertices, pybullet's winding
    colour: np.ndarray  # (n,) each face's row of `palette`
    palette: np.ndarray  # (k, 4) float64 in [0, 1], the parts' colours
    source: np.ndarray  # (n,) the mesh's face index of each face


_ORDERS: BoundedMemo[tuple, FaceOrder] = BoundedMemo(MAX_GROUPS)  # as _GROUPS


def face_order(mesh: trimesh.Trimesh) -> FaceOrder:
    """The mesh's FaceOrder, cached per look: the raster renderer gathers the corners itself
    (pipeline/sim/scene_kernels.py)."""
    def build() -> FaceOrder:
        colours, inverse = _colour_groups(mesh)
        order = np.argsort(inverse, kind="stable")
        return FaceOrder(faces=to_pybullet_faces(mesh.faces)[order], colour=inverse[order],
                         palette=colours.astype(np.float64) / 255.0, source=order)

    return _per_look(_ORDERS, mesh, build, lambda o: (o.faces, o.colour, o.palette, o.source))

def shape_faces(mesh: trimesh.Trimesh) -> ShapeFaces:
    """The faces of `shape_parts(mesh)`, in its order (by colour, then the mesh's order)."""
    _, _, corners, normals, colours, inverse = _faces_by_colour(mesh)
    order = np.argsort(inverse, kind="stable")
    return ShapeFaces(corners=corners[order], normals=normals[order],
                      rgba=colours[inverse[order]].astype(np.float64) / 255.0, source=order)


def shape_parts(mesh: trimesh.Trimesh) -> list[ShapePart]:
    """A house-frame mesh as flat-shaded single-colour parts in pybullet's frame."""
    vertices, faces, _, normals, unique, inverse = _faces_by_colour(mesh)
    parts = []
    for k, colour in enumerate(unique):
        chosen = np.flatnonzero(inverse == k)
        used, local = np.unique(faces[chosen], return_inverse=True)
        parts.append(
            ShapePart(
                vertices=vertices[used],
                faces=local.reshape(-1, 3),
                normals=normals[chosen],
                rgba=tuple(float(c) / 255.0 for c in colour),  # type: ignore[arg-type]
                source=chosen,
            )
        )
    return parts


def pick_renderer(requested: str, client: int) -> int:
    """ER_BULLET_HARDWARE_OPENGL when the EGL plugin loads, else TinyRenderer (logged once)."""
    if not renderer(requested).hardware:
        return p.ER_TINY_RENDERER
    loader = pkgutil.get_loader("eglRenderer")
    if loader is not None:
        plugin = p.loadPlugin(loader.get_filename(), "_eglRendererPlugin", physicsClientId=client)
        if plugin >= 0:
            return p.ER_BULLET_HARDWARE_OPENGL
    _warn_no_egl()
    return p.ER_TINY_RENDERER


@functools.cache
def _warn_no_egl() -> None:
    """Once per process, not once per house."""
    log.warning("sim.renderer=egl: the EGL plugin did not load; rendering with TinyRenderer")


def default_meshes(house: House, sim: SimParams, assets: RunAssets) -> list:
    """house_meshes of the house, with floor and wall textures when the raster renderer
    draws them (sim.shading: textured and a catalogue in the run's sim.textures_dir); library
    models come from the run's asset library."""
    textures = catalogue_or_none(assets.textures) if sim.draws_textures else None
    return house_meshes(house, assets.library, textures=textures)


class World:
    """The scene of one house. Use as a context manager, or call close().

    `physics`: build the pybullet scene (default: only when pybullet draws the frames,
    sim.renderer tiny or egl). The raster renderer needs only the body ids, which are given in
    the same order pybullet gives them, so the scene is not built for it: building it was a
    sixth of a house's setup."""

    def __init__(
        self,
        house: House,
        sim: SimParams,
        meshes: Sequence[SceneMeshLike] | None = None,
        assets: RunAssets | None = None,
        physics: bool | None = None,
    ) -> None:
        # what the run draws from: its own artifacts root's (default: the repository's)
        self.assets = assets if assets is not None else Artifacts().run_assets(sim)
        if meshes is None:
            meshes = default_meshes(house, sim, self.assets)
        self.meshes = list(meshes)  # the raster renderer draws these very meshes
        self.house = house
        self.sim = sim
        self.objects: dict[str, HouseObject] = {o.id: o for o in house.objects}
        self.body_to_object: dict[int, str] = {}
        self.object_to_body: dict[str, int] = {}
        self.structure_bodies: dict[int, str] = {}  # floors and walls: body id -> room/wall id
        self.physics = renderer(sim.renderer).pybullet if physics is None else physics
        self.client = p.connect(p.DIRECT) if self.physics else -1
        self._closed = False
        self._n_bodies = 0
        self._n_files = 0
        # pybullet only needs visual shapes when it renders the frames itself
        self._visuals = renderer(sim.renderer).pybullet
        try:
            self.renderer = -1
            if self.physics:
                p.setPhysicsEngineParameter(enableFileCaching=0, physicsClientId=self.client)
                self.renderer = pick_renderer(sim.renderer, self.client)
            if self._visuals:  # the OBJ files of pybullet's visual shapes
                with tempfile.TemporaryDirectory(prefix="divscene-world-") as tmp:
                    self._tmp = tmp
                    self._add_all()
            else:  # no files: a directory made and removed per house cost a few ms
                self._add_all()
        except BaseException:
            self.close()
            raise
        missing = sorted(set(self.objects) - set(self.object_to_body))
        if missing:
            self.close()
            raise WorldError(f"house {house.house_id}: no mesh for objects {missing[:5]}")

    # -- building --------------------------------------------------------------------------

    def _add_all(self) -> None:
        for scene_mesh in sorted(self.meshes, key=lambda m: KIND_ORDER.get(m.kind, 3)):
            self._add(scene_mesh)

    def _add(self, scene_mesh: SceneMeshLike) -> None:
        where = f"house {self.house.house_id}: {scene_mesh.kind} mesh {scene_mesh.id!r}"
        if len(scene_mesh.mesh.faces) == 0:
            raise WorldError(f"{where} has no faces")
        if scene_mesh.kind == "object":
            obj = self.objects.get(scene_mesh.id)
            if obj is None:
                raise WorldError(f"{where}: no such object in the house")
            if scene_mesh.id in self.object_to_body:
                raise WorldError(f"{where}: a second mesh for the same object")
            body = self._body(scene_mesh.mesh, lambda: self._box_collider(obj), where)
            self.body_to_object[body] = obj.id
            self.object_to_body[obj.id] = body
        elif scene_mesh.kind in ("floor", "wall"):
            body = self._body(scene_mesh.mesh, lambda: self._mesh_collider(scene_mesh.mesh),
                              where)
            self.structure_bodies[body] = scene_mesh.id
        else:
            raise WorldError(f"{where}: kind must be floor, wall or object")

    def _box_collider(self, obj: HouseObject) -> int:
        centre = to_pybullet(np.array([obj.position.x, obj.position.y, obj.position.z]))
        half = (obj.size.x / 2.0, obj.size.z / 2.0, obj.size.y / 2.0)
        return p.createCollisionShape(
            p.GEOM_BOX,
            halfExtents=half,
            collisionFramePosition=centre.tolist(),
            collisionFrameOrientation=yaw_quaternion(obj.yaw_deg),
            physicsClientId=self.client,
        )

    def _mesh_collider(self, mesh: trimesh.Trimesh) -> int:
        return p.createCollisionShape(
            p.GEOM_MESH,
            vertices=to_pybullet(mesh.vertices).tolist(),
            indices=to_pybullet_faces(mesh.faces).reshape(-1).tolist(),
            flags=p.GEOM_FORCE_CONCAVE_TRIMESH,
            physicsClientId=self.client,
        )

    def _visual(self, part: ShapePart, where: str) -> int:
        path = f"{self._tmp}/{self._n_files}.obj"
        self._n_files += 1
        with open(path, "w") as f:
            f.write(part.obj_text())
        shape = p.createVisualShape(
            p.GEOM_MESH, fileName=path, rgbaColor=part.rgba, physicsClientId=self.client
        )
        if shape < 0:
            raise WorldError(f"{where}: pybullet refused a visual shape")
        return shape

    def _body(self, mesh: trimesh.Trimesh, make_collider: Callable[[], int], where: str) -> int:
        if not self.physics:  # pybullet's ids: 0, 1, 2, ... in the order bodies are made
            self._n_bodies += 1
            return self._n_bodies - 1
        collider = make_collider()
        if collider < 0:
            raise WorldError(f"{where}: pybullet refused the collision shape")
        if not self._visuals:
            return p.createMultiBody(baseMass=0, baseCollisionShapeIndex=collider,
                                     baseVisualShapeIndex=-1, physicsClientId=self.client)
        visuals = [self._visual(part, where) for part in shape_parts(mesh)]
        n = len(visuals) - 1
        return p.createMultiBody(
            baseMass=0,
            baseCollisionShapeIndex=collider,
            baseVisualShapeIndex=visuals[0],
            linkMasses=[0] * n,
            linkCollisionShapeIndices=[-1] * n,
            linkVisualShapeIndices=visuals[1:],
            linkPositions=[(0, 0, 0)] * n,
            linkOrientations=[(0, 0, 0, 1)] * n,
            linkInertialFramePositions=[(0, 0, 0)] * n,
            linkInertialFrameOrientations=[(0, 0, 0, 1)] * n,
            linkParentIndices=[0] * n,
            linkJointTypes=[p.JOINT_FIXED] * n,
            linkJointAxis=[(0, 0, 1)] * n,
            physicsClientId=self.client,
        )

    # -- lifetime --------------------------------------------------------------------------

    @property
    def closed(self) -> bool:
        return self._closed

    def close(self) -> None:
        self._closed = True
        if self.client >= 0:
            p.disconnect(physicsClientId=self.client)
            self.client = -1

    def __enter__(self) -> World:
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        self.close()
