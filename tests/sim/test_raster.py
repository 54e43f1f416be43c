"""The numpy rasteriser (`sim.renderer: raster`) against pybullet's TinyRenderer on the same
views of real layout houses: masks, visible objects, `is_visible`, colours, the Frame contract,
near-plane clipping, and the static cut of never-facing triangles."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest

from pipeline.config import GridParams, SimParams, parse_params
from pipeline.grid import compute_grid
from pipeline.reference.raster import (
    frustum_planes_reference,
    silhouette_extent_reference,
    visible_triangles_reference,
)
from pipeline.scene.house import house_meshes
from pipeline.sim.camera import LIGHT, LIGHT_DIRECTION, Camera, Frame
from pipeline.sim.raster.frame import FrameCamera, frustum_planes
from pipeline.sim.raster.render import Rasterizer
from pipeline.sim.raster.scene import Lighting, never_facing
from pipeline.sim.world import World, WorldError
from schemas.episode import Pose
from schemas.house import House
from tests.support.houses import real_houses as build_real_houses

SIM = SimParams(renderer="tiny")  # the reference
# the flat shading is TinyRenderer's look; the textured one (the default) is tested in
# tests/sim/test_textured.py against these flat frames, masks equal
RASTER = SIM.model_copy(update={"renderer": "raster", "shading": "flat"})
LIGHTING = Lighting(LIGHT_DIRECTION, LIGHT["lightAmbientCoeff"], LIGHT["lightDiffuseCoeff"],
                    LIGHT["lightSpecularCoeff"])


@pytest.fixture(scope="module")
def houses() -> list[House]:
    return real_houses(3)


def real_houses(n: int) -> list[House]:
    return build_real_houses(n, "house-raster")


def quarter(heading_deg: float) -> int:
    return round(heading_deg / 90.0) * 90 % 360


def poses_in(house: House, rng: np.random.Generator) -> list[tuple[str, Pose]]:
    """(kind, pose): random reachable poses; poses about 1 m from random objects, facing them
    (so objects are visible); poses 3 and 6 cm from a wall's face, facing it (the near plane,
    5 cm, cuts it); poses 2 cm from a wall's face, looking along it (its plane passes by the
    eye, seen edge-on)."""
    grid, _ = compute_grid(house, 0.25, SIM.agent_radius_m, SIM.agent_height_m,
                           GridParams().step_over_m)
    cells = grid.cells()
    spots = np.array([grid.position_of(i, j) for i, j in cells])
    poses = []
    for k in rng.choice(len(cells), 8, replace=False):
        rotation = int(rng.choice([0, 90, 180, 270]))
        poses.append(("random", Pose(x=spots[k][0], z=spots[k][1], rotation=rotation)))
    for obj in rng.choice(house.objects, 8, replace=False):
        gap = np.hypot(spots[:, 0] - obj.position.x, spots[:, 1] - obj.position.z)
        x, z = spots[int(np.argmin(np.abs(gap - 1.0)))]
        heading = math.degrees(math.atan2(obj.position.x - x, obj.position.z - z))
        poses.append(("object", Pose(x=x, z=z, rotation=quarter(heading))))
    plain = [w for w in house.walls if not w.openings][:2]
    assert len(plain) == 2, house.house_id
    for wall in plain:  # the room side of a wall is thickness / 2 off its line, to the left
        start, end = np.array([wall.start.x, wall.start.z]), np.array([wall.end.x, wall.end.z])
        along = (end - start) / np.linalg.norm(end - start)
        normal = np.array([-along[1], along[0]])
        facing = math.degrees(math.atan2(-normal[0], -normal[1]))
        for gap in (0.03, 0.06):
            x, z = (start + end) / 2.0 + normal * (wall.thickness_m / 2.0 + gap)
            poses.append(("facing-wall", Pose(x=float(x), z=float(z), rotation=quarter(facing))))
        x, z = start + along * 0.3 + normal * (wall.thickness_m / 2.0 + 0.02)
        heading = math.degrees(math.atan2(along[0], along[1]))
        poses.append(("along-wall", Pose(x=float(x), z=float(z), rotation=quarter(heading))))
    return poses


@dataclass
class View:
    house_id: str
    kind: str
    pose: Pose
    tiny: Frame
    raster: Frame
    tiny_visible: dict[str, int]
    raster_visible: dict[str, int]
    decisions: list[tuple[bool, bool]]  # is_visible (tiny, raster) for objects within range
    objects_of: np.ndarray  # body id -> itself for objects, -1 for walls and floors


@pytest.fixture(scope="module")
def views(houses) -> list[View]:
    rng = np.random.default_rng(11)
    out = []
    for house in houses:
        meshes = house_meshes(house)
        with World(house, SIM, meshes=meshes) as tiny_world, \
                World(house, RASTER, meshes=meshes) as raster_world:
            tiny, raster = Camera(tiny_world), Camera(raster_world)
            bodies = [*tiny_world.body_to_object, *tiny_world.structure_bodies]
            objects_of = np.full(max(bodies) + 2, -1)  # the extra last entry: mask value -1
            objects_of[list(tiny_world.body_to_object)] = list(tiny_world.body_to_object)
            for kind, pose in poses_in(house, rng):
                a, b = tiny.render(pose, True), raster.render(pose, True)
                near = [o.id for o in house.objects
                        if tiny.distance(o.id, pose.x, pose.z) <= SIM.visibility_distance_m]
                out.append(View(
                    house.house_id, kind, pose, a, b, tiny.visible_objects(a, pose),
                    raster.visible_objects(b, pose),
                    [(tiny.is_visible(o, pose), raster.is_visible(o, pose)) for o in near],
                    objects_of))
    return out


@pytest.mark.slow
def test_object_masks_agree_on_every_view(views):
    for v in views:
        tiny, raster = v.objects_of[v.tiny.segmentation], v.objects_of[v.raster.segmentation]
        assert (tiny == raster).mean() >= 0.97, (v.house_id, v.pose)
    assert len(views) >= 60


@pytest.mark.slow
def test_body_masks_agree_on_average(views):
    """Body ids too, walls and floors included; overlapping coplanar wall ends z-fight in
    TinyRenderer, so single views may differ there."""
    agree = [(v.tiny.segmentation == v.raster.segmentation).mean() for v in views]
    assert np.mean(agree) >= 0.99
    assert min(agree) >= 0.9


def test_visible_objects_agree(views):
    shown = 0
    for v in views:
        assert set(v.tiny_visible) == set(v.raster_visible), (v.house_id, v.pose)
        shown += bool(v.tiny_visible)
    assert shown >= 20  # the object-facing poses see their objects


def test_is_visible_decisions_agree(views):
    decisions = [d for v in views for d in v.decisions]
    assert all(a == b for a, b in decisions)
    assert sum(a for a, _ in decisions) >= 30 and sum(not a for a, _ in decisions) >= 30


def part_ties(v: View, same: np.ndarray, diff: np.ndarray) -> np.ndarray:
    """Pixels where the two renderers show two of one body's own shades: its parts overlap on
    one plane there and each lets another part win (TinyRenderer's shade is one the raster
    shows of that body elsewhere in the frame)."""
    tie = np.zeros_like(same)
    bad = same & (diff > 2)
    for body in np.unique(v.raster.segmentation[bad]):
        on = same & (v.raster.segmentation == body)
        shades = np.unique(v.raster.rgb[on & (diff <= 2)], axis=0)
        where = bad & (v.raster.segmentation == body)
        tiny = v.tiny.rgb[where]
        tie[where] = (tiny[:, None, :] == shades[None, :, :]).all(axis=2).any(axis=1)
    return tie


def test_colours_match_where_both_see_the_same_surface(views):
    """Same body, same colour, but for pixels on an edge between two faces and where an
    object's parts overlap on one plane (TinyRenderer z-fights there; here the later part
    wins): a view close to a procedural gondola shelf showed 3% of its pixels so, the shelf's
    two shades swapped, so a view's bound leaves those ties out; the overall one does not."""
    close, total = 0, 0
    for v in views:
        same = v.tiny.segmentation == v.raster.segmentation
        diff = np.abs(v.tiny.rgb.astype(np.int16) - v.raster.rgb.astype(np.int16)).max(axis=2)
        compared = same & ~part_ties(v, same, diff)
        assert (diff[compared] <= 2).mean() >= 0.97, (v.house_id, v.pose)
        close, total = close + (diff[same] <= 2).sum(), total + same.sum()
        assert (v.raster.rgb[v.raster.segmentation < 0] == 255).all()  # white background
    assert close / total >= 0.995


def test_views_facing_a_wall_clip_at_the_near_plane(views):
    """At 3 cm the near plane (5 cm) cuts the wall open and shows what is behind it. Coplanar
    wall faces there z-fight in TinyRenderer, so body ids agree a little less than objects."""
    close = [v for v in views if v.kind == "facing-wall"]
    assert len(close) == 12
    body = []
    for v in close:
        tiny, raster = v.objects_of[v.tiny.segmentation], v.objects_of[v.raster.segmentation]
        assert (tiny == raster).mean() >= 0.99, v.pose
        body.append((v.tiny.segmentation == v.raster.segmentation).mean())
    assert np.mean(body) >= 0.97
    cut_open = [v for v in close[::2] if len(np.unique(v.raster.segmentation)) > 2]
    assert cut_open  # at 3 cm some views see past the wall they face


def test_views_along_a_wall_seen_edge_on(views):
    """A wall's plane 2 cm from the eye: its depth per column changes fast, and extrapolated
    to the row's first column runs far beyond any face's depth; it must still come out right."""
    along = [v for v in views if v.kind == "along-wall"]
    assert len(along) == 6
    for v in along:
        tiny, raster = v.objects_of[v.tiny.segmentation], v.objects_of[v.raster.segmentation]
        assert (tiny == raster).mean() >= 0.99, v.pose
        assert (v.tiny.segmentation == v.raster.segmentation).mean() >= 0.97, v.pose


def test_frame_contract_and_determinism(houses):
    house = houses[0]
    kind, pose = poses_in(house, np.random.default_rng(2))[8]
    assert kind == "object"
    with World(house, RASTER) as world:
        camera = Camera(world)
        plain = camera.render(pose)
        frame = camera.render(pose, with_segmentation=True)
        again = camera.render(pose, with_segmentation=True)
        assert plain.segmentation is None
        assert plain.rgb.shape == (SIM.height, SIM.width, 3) and plain.rgb.dtype == np.uint8
        assert plain.rgb.flags.c_contiguous
        assert frame.segmentation.dtype == np.int32
        assert frame.segmentation.shape == (SIM.height, SIM.width)
        assert np.array_equal(plain.rgb, frame.rgb) and np.array_equal(frame.rgb, again.rgb)
        assert np.array_equal(frame.segmentation, again.segmentation)
        ids = set(np.unique(frame.segmentation)) - {-1}
        assert ids <= set(world.body_to_object) | set(world.structure_bodies)
        assert camera.object_pixels(frame)  # some object shows


def test_a_scissored_frame_is_the_whole_frame_inside_its_rectangle(houses):
    """Drawn only inside a rectangle (chunks culled to its frustum, spans clamped to it), the
    z-buffer's winners there are the whole frame's: on every object's silhouette rectangle
    (`object_mask`, what the goal search counts, which must hold all the object's pixels)
    and on rectangles at the frame's corners, inside it and of one pixel."""
    rng = np.random.default_rng(3)
    h, w = SIM.height, SIM.width
    objects = culled = 0
    for house in houses[:2]:
        with World(house, RASTER) as world:
            camera = Camera(world)
            raster = camera._raster
            for _, pose in poses_in(house, rng):
                frame_camera = FrameCamera.from_pybullet(camera.view_matrix(pose),
                                                         camera.projection)
                whole = raster._resolve(frame_camera).reshape(h, w)
                mask = raster.scene.body[whole]
                for object_id, body in world.object_to_body.items():
                    count, rect = camera.silhouette_extent(object_id, pose)
                    pixels = mask == body
                    if rect is None:
                        assert count == 0 and not pixels.any()
                        continue
                    r0, r1, c0, c1 = rect
                    part = camera.object_mask(object_id, pose, rect)
                    assert np.array_equal(part, pixels[r0:r1, c0:c1])
                    assert count >= part.sum() == pixels.sum()
                    objects += 1
                y, x = rng.integers(1, h), rng.integers(1, w)
                rects = [(0, y, 0, x), (0, y, x, w), (y, h, 0, x), (y, h, x, w),
                         (y - 1, y, x, x + 1), (min(y, h // 2), max(y, h // 2) + 1,
                                                min(x, w // 2), max(x, w // 2) + 1)]
                for r0, r1, c0, c1 in rects:
                    part = raster._resolve(frame_camera, rect=(r0, r1, c0, c1))
                    assert np.array_equal(part, whole[r0:r1, c0:c1]), (house.house_id, pose)
                    culled += len(raster._visible_triangles(frame_camera, rect=(r0, r1, c0, c1))
                                  ) < len(raster._visible_triangles(frame_camera))
    assert objects > 50 and culled > 50  # the scissor drew fewer triangles on most


def test_a_world_built_from_other_meshes_is_refused(houses):
    house = houses[0].model_copy(update={"objects": []})
    meshes = [m for m in house_meshes(house) if m.id != house.walls[0].id]
    with World(house, SIM, meshes=meshes) as world, pytest.raises(WorldError, match="built from"):
        Rasterizer(world, LIGHTING, house_meshes(house))  # not the ones it was built from


def test_never_facing_cuts_undersides_below_and_tops_above_the_eye():
    normals = np.array([[0, 0, -1], [0, 0, -1], [0, 0, 1], [0, 0, 1], [1, 0, 0], [1, 0, 0]],
                       dtype=float)
    offsets = np.array([-0.8, -2.0, 0.8, 2.0, 3.0, 12.0])  # last two: planes x = 3, x = 12
    cut = never_facing(normals, offsets, 1.5, np.array([0.0, 0.0]), np.array([10.0, 10.0]))
    # an underside at 0.8 m faces no eye at 1.5 m, one at 2.0 m does; the reverse for tops;
    # a wall facing +x at x = 3 faces eyes east of it, one at x = 12 none inside the house
    assert cut.tolist() == [True, False, False, True, False, True]


def test_params_take_the_raster_renderer():
    assert parse_params({"sim": {"renderer": "raster"}}).sim.renderer == "raster"


def test_depth_plane_kernel_equals_its_numpy_reference():
    import pybullet as p

    from pipeline.sim.kernels import depth_planes
    from pipeline.sim.raster.render import DEPTH_SCALE, INDEX_BITS, MAX_FIXED, _fixed

    rng = np.random.default_rng(5)
    normals = rng.normal(size=(500, 3))
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    offsets = rng.uniform(-5, 5, 500)
    sim = SimParams()
    camera = Camera.__new__(Camera)  # only its matrices: no world needed
    camera.world = type("W", (), {"sim": sim})()
    camera._views = {}
    for pose in (Pose(x=1.3, z=2.2, rotation=0), Pose(x=-4.0, z=0.7, rotation=270)):
        projection = p.computeProjectionMatrixFOV(sim.fov_deg, 1.0, 0.05, 30.0)
        fc = FrameCamera.from_pybullet(camera.view_matrix(pose), projection)
        index = np.arange(500, dtype=np.int64)
        plane = fc.inverse_depth_planes(normals, offsets, 300, 300)
        step, b, c = np.empty(500, dtype=np.int64), np.empty(500), np.empty(500)
        depth_planes(index, normals, offsets, np.ascontiguousarray(fc.view[:3, :3]),
                     np.ascontiguousarray(fc.view[:3, 3]), float(fc.projection[0, 0]),
                     float(fc.projection[1, 1]), 300, 300, DEPTH_SCALE, MAX_FIXED, INDEX_BITS,
                     step, b, c)
        with np.errstate(over="ignore"):
            assert np.array_equal(step, _fixed(plane[:, 0]) << INDEX_BITS)
        assert np.array_equal(b, plane[:, 1]) and np.array_equal(c, plane[:, 2])


def test_compiled_culling_extents_and_key_split_equal_their_numpy_references(houses):
    """The per-frame passes compiled for speed give what their numpy formulations give: the
    scissor's frustum planes, the chunks' frustum and facing test (whole frame, scissored, one
    body's chunks), the
    silhouette's count and rectangle, and the winners and mask split from the z-buffer."""
    rng = np.random.default_rng(11)
    h, w = SIM.height, SIM.width
    checked = 0
    for house in houses[:2]:
        with World(house, RASTER) as world:
            camera = Camera(world)
            raster = camera._raster
            for _, pose in poses_in(house, rng)[:6]:
                fc = FrameCamera.from_pybullet(camera.view_matrix(pose), camera.projection)
                y, x = int(rng.integers(1, h)), int(rng.integers(1, w))
                for rect in (None, (0, y, 0, x), (y - 1, y, x, x + 1), (y - 1, h, 0, w)):
                    assert np.array_equal(raster._visible_triangles(fc, rect=rect),
                                          visible_triangles_reference(raster, fc, rect=rect))
                    assert np.array_equal(frustum_planes(fc, rect, w, h),
                                          frustum_planes_reference(fc, rect, w, h))
                for body in list(world.object_to_body.values())[:12]:
                    chunks = raster._body_chunks[body]
                    assert np.array_equal(raster._visible_triangles(fc, chunks),
                                          visible_triangles_reference(raster, fc, chunks))
                    view = camera.view_matrix(pose)
                    assert (raster.silhouette_extent(view, camera.projection, body)
                            == silhouette_extent_reference(raster, view, camera.projection,
                                                           body))
                    checked += 1
                shade, mask = raster.render_lazy(camera.view_matrix(pose), camera.projection,
                                                 with_segmentation=True)
                winner = raster._resolve(fc)
                assert mask.dtype == np.int32
                assert np.array_equal(mask.reshape(-1), raster.scene.body[winner])
                assert np.array_equal(shade(), raster.render(camera.view_matrix(pose),
                                                             camera.projection)[0])
    assert checked > 20


def test_whole_silhouettes_and_camera_products_equal_their_numpy_references(houses):
    """The goal search's whole silhouettes (kernels.cover_chunks on the wider frame, with no
    z-buffer) count and touch the edge as the z-buffered mask of the wider frame does, and
    the compiled camera products (mvp, eye, frustum) are numpy's bits, for the frame's
    projection and the wider one."""
    from pipeline.reference.raster import (
        camera_products_reference,
        whole_silhouette_reference,
    )
    from pipeline.sim.silhouette import WHOLE_SILHOUETTE_SCALE

    rng = np.random.default_rng(17)
    checked = touching = 0
    house = houses[0]
    with World(house, RASTER) as world:
        camera = Camera(world)
        raster = camera._raster
        for _, pose in poses_in(house, rng)[:10]:
            view = camera.view_matrix(pose)
            wide = list(camera.projection)
            wide[0], wide[5] = wide[0] / 3, wide[5] / 3
            for projection in (camera.projection, wide):
                fc = FrameCamera.from_pybullet(view, projection)
                for got, want in zip((fc.mvp, fc.eye, fc.frustum),
                                     camera_products_reference(fc), strict=True):
                    assert np.array_equal(got, want)
            for object_id, body in list(world.object_to_body.items())[:15]:
                got = camera.whole_silhouette(object_id, pose)
                assert got == whole_silhouette_reference(raster, view, camera.projection, body,
                                                         WHOLE_SILHOUETTE_SCALE)
                checked += got[0] > 0
                touching += got[1]
    assert checked > 20 and touching > 0


def test_covered_pixels_are_the_z_buffers_on_extreme_planes():
    """kernels.cover_triangles (a span whose end keys pass flagged whole) flags exactly the
    pixels draw_triangles wins against a buffer filled with the floor key, and counts and
    bounds them, on random triangles with ordinary depth planes and with planes seen nearly
    edge-on (keys that clamp, wrap or fall below the floor or far key), and leaves its
    buffer all zero."""
    from pipeline.sim.kernels import cover_triangles, draw_triangles
    from pipeline.sim.raster.render import DEPTH_SCALE, INDEX_BITS, MAX_FIXED

    rng = np.random.default_rng(23)
    w, h = 64, 48
    covered = np.zeros(w * h, dtype=np.uint8)
    for trial in range(300):
        m = int(rng.integers(1, 12))
        sx = rng.uniform(-20, w + 20, (m, 3))
        sy = rng.uniform(-20, h + 20, (m, 3))
        scale = 10.0 ** rng.uniform(-4, 12) if trial % 2 else 1e-3
        b = rng.normal(size=m) * scale
        c = rng.normal(size=m) * scale + (0.5 if trial % 3 else 0.0)
        a = rng.normal(size=m) * scale
        scaled = np.clip(a * DEPTH_SCALE, -MAX_FIXED, MAX_FIXED)
        with np.errstate(over="ignore"):
            step = np.rint(scaled).astype(np.int64) << INDEX_BITS
        index = np.arange(m, dtype=np.int64)
        floor_key = np.int64(m)
        far_key = np.int64(-(1 << 63)) if trial % 4 else np.int64(int(rng.integers(0, 1 << 40)))
        zbuf = np.full(w * h, floor_key, dtype=np.int64)
        draw_triangles(sx, sy, step, b, c, index, w, h, 0, h - 1, 0, w - 1, far_key,
                       DEPTH_SCALE, MAX_FIXED, INDEX_BITS, zbuf)
        want = (zbuf != floor_key).reshape(h, w)
        count, r0, r1, c0, c1 = cover_triangles(sx, sy, step, b, c, index, w, h, far_key,
                                                floor_key, DEPTH_SCALE, MAX_FIXED, INDEX_BITS,
                                                covered)
        assert count == want.sum()
        if count:
            rows, cols = np.flatnonzero(want.any(axis=1)), np.flatnonzero(want.any(axis=0))
            assert (r0, r1, c0, c1) == (rows[0], rows[-1] + 1, cols[0], cols[-1] + 1)
        assert not covered.any()


def test_clip_and_project_equals_its_numpy_reference(houses):
    """kernels.clip_and_project (one pass, the cut triangles listed for later) gives the numpy
    formulation's screen corners, indices and beyond-far flag bit for bit, on whole frames
    and on scissored ones, near-plane cuts included (poses 3 and 6 cm from a wall)."""
    from pipeline.reference.raster import clip_and_project_reference
    from pipeline.sim.kernels import clip_and_project
    from pipeline.sim.raster.render import MIN_DOUBLE_AREA

    rng = np.random.default_rng(29)
    cut = checked = 0
    for house in houses[:2]:
        with World(house, RASTER) as world:
            camera = Camera(world)
            raster = camera._raster
            for kind, pose in poses_in(house, rng):
                fc = FrameCamera.from_pybullet(camera.view_matrix(pose), camera.projection)
                for rect in (None, (40, 200, 10, 120)):
                    idx = raster._visible_triangles(fc, rect=rect).astype(np.int64)
                    sx, sy = np.empty((2 * len(idx), 3)), np.empty((2 * len(idx), 3))
                    kept = np.empty(2 * len(idx), dtype=np.int64)
                    n, far = clip_and_project(raster.scene.corners, idx, fc.mvp, SIM.width,
                                              SIM.height, MIN_DOUBLE_AREA, sx, sy, kept)
                    want = clip_and_project_reference(raster.scene.corners, idx, fc.mvp,
                                                      SIM.width, SIM.height, MIN_DOUBLE_AREA)
                    assert np.array_equal(sx[:n], want[0]) and np.array_equal(sy[:n], want[1])
                    assert np.array_equal(kept[:n], want[2]) and far == want[3]
                    cut += kind == "facing-wall" and len(np.unique(kept[:n])) < n
                    checked += 1
    assert checked > 40 and cut > 0


def test_a_box_bounds_the_silhouette_and_only_skips_small_ones(houses):
    """kernels.box_samples (a body's box projected) equals its numpy reference and is at
    least the body's silhouette pixels whenever it gives a bound; `silhouette_extent` with
    `at_least` gives the exact extent, or (0, None) only for a silhouette under it."""
    from pipeline.reference.raster import box_samples_reference

    rng = np.random.default_rng(31)
    bounded = skipped = 0
    house = houses[0]
    with World(house, RASTER) as world:
        camera = Camera(world)
        raster = camera._raster
        for _, pose in poses_in(house, rng):
            view = camera.view_matrix(pose)
            fc = FrameCamera.from_pybullet(view, camera.projection)
            for body in world.object_to_body.values():
                bound = raster.box_bound(view, camera.projection, body)
                lo, hi = raster._boxes.box(body)
                assert bound == box_samples_reference(lo, hi, fc.mvp, SIM.width, SIM.height)
                extent = raster.silhouette_extent(view, camera.projection, body)
                if bound >= 0:
                    assert bound >= extent[0]
                    bounded += 1
                for at_least in (10, 450, 5000):
                    got = raster.silhouette_extent(view, camera.projection, body, at_least)
                    assert got == extent or (got == (0, None) and extent[0] < at_least)
                    skipped += got != extent
    assert bounded > 100 and skipped > 10
