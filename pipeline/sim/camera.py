"""The agent's egocentric camera, and visibility as AI2-THOR defines it.

The camera stands at the agent's floor position, `sim.eye_height_m` up, looks along the agent's
heading (0 north = +z, 90 east = +x) tilted down by `sim.horizon_deg`, with a vertical field of
view of `sim.fov_deg`.

An object is visible from a pose when both hold:
- its distance is within `sim.visibility_distance_m`, measured on the floor plane from the
  agent's position to the nearest point of the object's bounding-box footprint (0 when the agent
  stands over it), so a long sofa counts from its near end, not from its centre;
- at least `sim.min_visible_pixels` of its pixels are in the frame's segmentation mask.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Protocol

import numpy as np
import shapely
from shapely.geometry import Polygon

from pipeline.config import SimParams
from pipeline.geometry import object_footprint
from pipeline.registry import renderer
from pipeline.scene.textures import catalogue_or_none, load_finishes
from pipeline.sim.bullet import p
from pipeline.sim.coords import heading_xz, to_pybullet
from pipeline.sim.raster.render import Rect
from pipeline.sim.raster.scene import TexturedLook
from pipeline.sim.shading import SunLight
from pipeline.sim.world import World
from schemas.house import House

NEAR_M = 0.05
FAR_M = 30.0
# A fixed light (pybullet frame: from above, a little from the south-west) so frames are
# reproducible; ambient dominates so an object's pixels keep its colour on every face.
LIGHT_DIRECTION = (0.3, -0.4, 1.0)
LIGHT = {"lightAmbientCoeff": 0.6, "lightDiffuseCoeff": 0.35, "lightSpecularCoeff": 0.05}
MAX_VIEWS = 16384  # view matrices a camera keeps (a house has a few thousand poses)


def sun_light(house: House, sim: SimParams) -> SunLight:
    """The house's `lighting` record when it has one, else the params' light (sim.*). The
    record's intensities scale the params' ambient and sun relative to the record's defaults,
    its colour tints both."""
    record = getattr(house, "lighting", None)
    if record is None:
        sun = sim.sun_direction
        return SunLight(to_pybullet(np.array(sun)).tolist(), (sim.light_ambient,) * 3,
                        (sim.light_sun,) * 3)
    defaults = type(record).model_fields
    ambient = sim.light_ambient * record.ambient_intensity / defaults["ambient_intensity"].default
    sun = sim.light_sun * record.sun_intensity / defaults["sun_intensity"].default
    rgb = np.asarray(record.rgb, dtype=np.float64)
    d = record.sun_direction
    return SunLight(to_pybullet(np.array([d.x, d.y, d.z])).tolist(), tuple(ambient * rgb),
                    tuple(sun * rgb))


def textured_look(world: World) -> TexturedLook:
    """What the textured raster frames of this world are drawn with."""
    return TexturedLook(sun_light(world.house, world.sim), load_finishes().outside,
                        catalogue_or_none(world.assets.textures))


class PoseLike(Protocol):
    x: float
    z: float
    rotation: int


class Frame:
    """One rendered view: `rgb` (H, W, 3) uint8, `segmentation` (H, W) int32 body ids (-1 for
    background) or None, `pose`. The rgb may be shaded when first read (`shade`): checks that
    need only the mask never pay for the textured shading."""

    __slots__ = ("_rgb", "_shade", "segmentation", "pose")

    def __init__(self, rgb: np.ndarray | None = None, segmentation: np.ndarray | None = None,
                 pose: tuple[float, float, int] = (0.0, 0.0, 0),
                 shade: Callable[[], np.ndarray] | None = None) -> None:
        if (rgb is None) == (shade is None):
            raise ValueError("Frame: give the rgb or a function that shades it, not both")
        self._rgb, self._shade = rgb, shade
        self.segmentation = segmentation
        self.pose = pose

    @property
    def rgb(self) -> np.ndarray:
        if self._rgb is None:
            self._rgb = self._shade()
            self._shade = None
        return self._rgb


def pose_key(pose: PoseLike) -> tuple[float, float, int]:
    return float(pose.x), float(pose.z), int(pose.rotation) % 360


class Camera:
    def __init__(self, world: World) -> None:
        self.world = world
        sim = world.sim
        self.width, self.height = sim.width, sim.height
        self.projection = p.computeProjectionMatrixFOV(
            sim.fov_deg, sim.width / sim.height, NEAR_M, FAR_M
        )
        self._footprints: dict[str, Polygon] = {}  # built when first asked for (few are)
        self._views: dict[tuple, tuple[float, ...]] = {}
        self._distances: dict[tuple[str, float, float], float] = {}
        self._last: Frame | None = None
        self._raster = None
        self._whole = None  # pipeline/sim/silhouette.py's wider frames, built when first asked
        drawer = renderer(sim.renderer)
        if drawer.pybullet and not world.physics:
            raise ValueError(f"Camera: sim.renderer {sim.renderer} draws with pybullet, but the "
                             "world was built without its pybullet scene (physics=False)")
        if not drawer.pybullet:  # pipeline/sim/raster/: TinyRenderer's frames, faster
            from pipeline.sim.raster.render import Rasterizer
            from pipeline.sim.raster.scene import Lighting

            self._raster = Rasterizer(world, Lighting(
                LIGHT_DIRECTION, LIGHT["lightAmbientCoeff"], LIGHT["lightDiffuseCoeff"],
                LIGHT["lightSpecularCoeff"]), meshes=world.meshes,
                textured=textured_look(world) if sim.draws_textures else None)

    def view_matrix(self, pose: PoseLike) -> tuple[float, ...]:
        """pybullet's view matrix of the pose (kept per pose: the goal search and the replay
        ask for one pose's several times)."""
        key = (pose.x, pose.z, pose.rotation)
        view = self._views.get(key)
        if view is None:
            if len(self._views) >= MAX_VIEWS:
                self._views.clear()
            view = self._views[key] = self._view_matrix(pose)
        return view

    def _view_matrix(self, pose: PoseLike) -> tuple[float, ...]:
        sim = self.world.sim
        dx, dz = heading_xz(pose.rotation)
        tilt = math.radians(sim.horizon_deg)
        # pybullet frame: (east, north, up); see pipeline/sim/coords.py
        eye = (pose.x, pose.z, sim.eye_height_m)
        forward = (dx * math.cos(tilt), dz * math.cos(tilt), -math.sin(tilt))
        up = (dx * math.sin(tilt), dz * math.sin(tilt), math.cos(tilt))
        target = tuple(e + f for e, f in zip(eye, forward, strict=True))
        return p.computeViewMatrix(eye, target, up)

    def render(self, pose: PoseLike, with_segmentation: bool = False) -> Frame:
        if self.world.closed:
            raise RuntimeError("render: the world is closed")
        if self._raster is not None:
            shade, mask = self._raster.render_lazy(self.view_matrix(pose), self.projection,
                                                   with_segmentation)
            frame = Frame(segmentation=mask, pose=pose_key(pose), shade=shade)
            if with_segmentation:
                self._last = frame
            return frame
        flags = 0 if with_segmentation else p.ER_NO_SEGMENTATION_MASK
        _, _, rgba, _, seg = p.getCameraImage(
            self.width,
            self.height,
            self.view_matrix(pose),
            self.projection,
            lightDirection=LIGHT_DIRECTION,
            shadow=0,
            renderer=self.world.renderer,
            flags=flags,
            physicsClientId=self.world.client,
            **LIGHT,
        )
        rgb = np.ascontiguousarray(np.asarray(rgba, dtype=np.uint8).reshape(
            self.height, self.width, 4)[..., :3])
        mask = None
        if with_segmentation:
            mask = np.asarray(seg, dtype=np.int32).reshape(self.height, self.width)
        frame = Frame(rgb=rgb, segmentation=mask, pose=pose_key(pose))
        if with_segmentation:
            self._last = frame
        return frame

    def render_part(self, pose: PoseLike, rect: Rect) -> Frame | None:
        """The pose's frame with its segmentation (its rgb shaded when first read) cut to the
        pixels `rect` (rows, columns), drawn and shaded there alone; None with TinyRenderer."""
        if self._raster is None:
            return None
        if self.world.closed:
            raise RuntimeError("render_part: the world is closed")
        shade, mask = self._raster.render_lazy(self.view_matrix(pose), self.projection, True,
                                               rect)
        return Frame(segmentation=mask, pose=pose_key(pose), shade=shade)

    def silhouette(self, object_id: str, pose: PoseLike) -> np.ndarray | None:
        """(H, W) bool, the pixels the object would cover from this pose were nothing in front
        of it (a superset of its pixels in the frame's mask), at a fraction of a frame's
        cost; None with TinyRenderer, which has no such pass."""
        if self._raster is None:
            return None
        return self._raster.silhouette(self.view_matrix(pose), self.projection,
                                       self.world.object_to_body[object_id])

    def silhouette_extent(self, object_id: str, pose: PoseLike, at_least: int = 0
                          ) -> tuple[int, Rect | None] | None:
        """The silhouette's pixel count and bounding rectangle ((rows, columns) of output
        pixels, ends excluded; None when empty), None with TinyRenderer; (0, None) also when
        the object's box shows it cannot reach `at_least` pixels (nothing drawn then)."""
        if self._raster is None:
            return None
        return self._raster.silhouette_extent(self.view_matrix(pose), self.projection,
                                              self.world.object_to_body[object_id], at_least)

    def whole_silhouette(self, object_id: str, pose: PoseLike) -> tuple[int, bool] | None:
        """The pixels of the object's silhouette from this pose were the frame's edges not
        cutting it (the frame widened at the same focal length), and whether it reaches even
        the widened frame's edge (the count is then a lower bound); None with TinyRenderer."""
        if self._raster is None:
            return None
        if self._whole is None:
            from pipeline.sim.silhouette import WholeSilhouettes

            self._whole = WholeSilhouettes(self._raster)
        return self._whole.count(self.view_matrix(pose), self.projection,
                                 self.world.object_to_body[object_id])

    def object_mask(self, object_id: str, pose: PoseLike, rect: Rect) -> np.ndarray | None:
        """The object's pixels in the pose's frame mask inside `rect` (rows, columns), drawn
        only there: where its silhouette's rectangle bounds it, the whole of its mask at a
        fraction of a frame's cost. None with TinyRenderer."""
        if self._raster is None:
            return None
        return self._raster.body_mask(self.view_matrix(pose), self.projection,
                                      self.world.object_to_body[object_id], rect)

    def object_pixels(self, frame: Frame) -> dict[str, int]:
        """Pixels per object in the frame's segmentation mask (objects with none left out)."""
        if frame.segmentation is None:
            raise ValueError("object_pixels: the frame was rendered without segmentation")
        ids = frame.segmentation[frame.segmentation >= 0]
        counts = np.bincount(ids.ravel()) if ids.size else np.zeros(0, dtype=np.int64)
        mapping = self.world.body_to_object
        return {mapping[b]: int(counts[b]) for b in np.flatnonzero(counts) if b in mapping}

    def distance(self, object_id: str, x: float, z: float) -> float:
        """Floor-plane distance from (x, z) to the object's footprint (0 inside it); kept per
        (object, point): the turns at a cell and the visibility checks ask again."""
        key = (object_id, x, z)
        distance = self._distances.get(key)
        if distance is None:
            if len(self._distances) >= MAX_VIEWS:
                self._distances.clear()
            distance = self._distances[key] = float(
                shapely.distance(shapely.Point(x, z), self.footprint(object_id)))
        return distance

    def prefetch_distances(self, object_id: str, points: Sequence[tuple[float, float]]
                           ) -> None:
        """`distance` from each (x, z) to the object's footprint, the points not yet asked
        for in one vectorised call (GEOS's very distance of each point, a fraction of the
        calls' cost), kept for `distance` to give."""
        todo = list(dict.fromkeys(xz for xz in points if (object_id, *xz) not in self._distances))
        if not todo:
            return
        if len(self._distances) + len(todo) >= MAX_VIEWS:
            self._distances.clear()
        xs, zs = np.asarray(todo, dtype=np.float64).T
        got = shapely.distance(shapely.points(xs, zs), self.footprint(object_id))
        for (x, z), distance in zip(todo, got.tolist(), strict=True):
            self._distances[object_id, x, z] = distance

    def footprint(self, object_id: str) -> Polygon:
        """The object's floor footprint (pipeline.geometry.object_footprint)."""
        polygon = self._footprints.get(object_id)
        if polygon is None:
            polygon = object_footprint(self.world.objects[object_id])
            self._footprints[object_id] = polygon
        return polygon

    def visible_objects(self, frame: Frame, pose: PoseLike) -> dict[str, int]:
        """The objects visible in this frame from this pose, with their pixel counts."""
        sim = self.world.sim
        return {
            oid: n
            for oid, n in self.object_pixels(frame).items()
            if n >= sim.min_visible_pixels
            and self.distance(oid, pose.x, pose.z) <= sim.visibility_distance_m
        }

    def is_visible(self, object_id: str, pose: PoseLike) -> bool:
        """Renders the pose's frame with segmentation unless it was the last one rendered."""
        if object_id not in self.world.objects:
            raise KeyError(f"is_visible: no object {object_id!r} in house "
                           f"{self.world.house.house_id}")
        sim = self.world.sim
        if self.distance(object_id, pose.x, pose.z) > sim.visibility_distance_m:
            return False
        frame = self._last
        if frame is None or frame.pose != pose_key(pose):
            frame = self.render(pose, with_segmentation=True)
        return self.object_pixels(frame).get(object_id, 0) >= sim.min_visible_pixels
