"""The raster renderer's textured shading (`sim.shading: textured`): the masks stay the flat
frames' exactly, floor textures are perspective-correct, the outside replaces the white void,
frames are deterministic, and the finishes data covers every floor material."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest
from PIL import Image

from pipeline.config import SimParams
from pipeline.layout.walls import load_finishes as load_layout_finishes
from pipeline.scene.textures import INDEX_FILE, load_finishes, mip_levels
from pipeline.sim.camera import Camera
from pipeline.sim.kernels import sample_texel
from pipeline.sim.raster.frame import FrameCamera
from pipeline.sim.shading import Atlas, colour_stats, outside_colours, pyramid_of
from pipeline.sim.world import World
from schemas.episode import Pose
from tests.grid.test_grid import furnished_objects, two_room_house

CHECKER = 64  # texels per side; 2 x 2 squares of 32


def checker(bright: tuple[int, int, int], dark: tuple[int, int, int]) -> np.ndarray:
    rows, cols = np.indices((CHECKER, CHECKER)) // (CHECKER // 2)
    image = np.where(((rows + cols) % 2 == 0)[..., None], bright, dark)
    return image.astype(np.uint8)


@pytest.fixture(scope="module")
def catalogue_dir(tmp_path_factory) -> str:
    return write_checker_catalogue(tmp_path_factory.mktemp("textures"))


def write_checker_catalogue(root: Path) -> str:
    """Every texture the finishes name, as a 1 m checker, in a catalogue folder at root."""
    fin = load_finishes()
    ids = {f.texture for f in [*fin.floors.values(), *fin.walls.values(), fin.default_floor,
                               fin.default_wall, fin.outside.ground]}
    rows = []
    for k, tid in enumerate(sorted(ids)):
        Image.fromarray(checker((230, 200 - k, 170), (60, 40, 30))).save(root / f"{tid}.png")
        rows.append({"texture_id": tid, "name": tid, "category": "Floor", "width_m": 1.0,
                     "height_m": 1.0, "licence": "test"})
    pq.write_table(pa.Table.from_pylist(rows), root / INDEX_FILE)
    return str(root)


@pytest.fixture(scope="module")
def house():
    return two_room_house(furnished_objects())


def sims(catalogue_dir: str) -> tuple[SimParams, SimParams]:
    textured = SimParams(shading="textured", textures_dir=catalogue_dir)
    return textured, textured.model_copy(update={"shading": "flat"})


POSES = [Pose(x=x, z=z, rotation=r) for x, z in ((2.0, 1.0), (5.5, 2.5), (1.0, 3.0))
         for r in (0, 90, 180, 270)]


def test_masks_are_the_flat_frames_masks_and_no_white_is_left(house, catalogue_dir):
    textured, flat = sims(catalogue_dir)
    with World(house, textured) as tw, World(house, flat) as fw:
        tcam, fcam = Camera(tw), Camera(fw)
        white_before = 0
        for pose in POSES:
            a, b = tcam.render(pose, True), fcam.render(pose, True)
            assert np.array_equal(a.segmentation, b.segmentation), pose
            assert not (a.rgb == 255).all(axis=2).any(), pose
            white_before += int((b.rgb[b.segmentation < 0] == 255).all(axis=1).sum())
        assert white_before > 1000  # the flat frames do see out (the window, the door)


def test_floor_texture_is_perspective_correct(house, catalogue_dir):
    """Each floor pixel's checker square, from its own ray met with the floor plane, matches
    the pixel's brightness (affine, not perspective-correct, interpolation would not)."""
    textured, _ = sims(catalogue_dir)
    sim = textured
    with World(house, textured) as world:
        camera = Camera(world)
        rooms = {r.id for r in house.rooms}
        floors = [b for b, rid in world.structure_bodies.items() if rid in rooms]
        agree, total = 0, 0
        for pose in POSES:
            frame = camera.render(pose, True)
            rows, cols = np.nonzero(np.isin(frame.segmentation, floors))
            x, z = floor_points(pose, sim, rows, cols)
            square = (np.floor(2 * x) + np.floor(2 * z)) % 2
            bright = frame.rgb[rows, cols].astype(int).sum(axis=1) > 250
            inner = ((np.abs(2 * x - np.rint(2 * x)) > 0.03)
                     & (np.abs(2 * z - np.rint(2 * z)) > 0.03))  # off the squares' edges
            same = (square[inner] == bright[inner]).mean()
            agree += max(same, 1 - same) * inner.sum()
            total += inner.sum()
    assert total > 20_000
    assert agree / total >= 0.99


def floor_points(pose: Pose, sim: SimParams, rows: np.ndarray,
                 cols: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Where the pixels' rays meet y = 0, in house coordinates, from the camera's definition."""
    heading, tilt = math.radians(pose.rotation), math.radians(sim.horizon_deg)
    forward = np.array([math.sin(heading) * math.cos(tilt), -math.sin(tilt),
                        math.cos(heading) * math.cos(tilt)])
    up = np.array([math.sin(heading) * math.sin(tilt), math.cos(tilt),
                   math.cos(heading) * math.sin(tilt)])
    right = np.cross(up, forward)  # the house frame is left-handed: x east, y up, z north
    f = 1.0 / math.tan(math.radians(sim.fov_deg) / 2)
    ndc_x = 2.0 * cols / sim.width - 1.0
    ndc_y = 2.0 * (sim.height - 1 - rows) / sim.height - 1.0
    rays = forward + np.outer(ndc_x / f, right) + np.outer(ndc_y / f, up)
    t = -sim.eye_height_m / rays[:, 1]
    return pose.x + t * rays[:, 0], pose.z + t * rays[:, 2]


def test_the_outside_is_sky_above_and_ground_below(house, catalogue_dir):
    textured, _ = sims(catalogue_dir)
    sky = np.array(load_finishes().outside.sky_horizon_rgb) * 255
    with World(house, textured) as world:
        camera = Camera(world)
        frame = camera.render(Pose(x=5.5, z=2.5, rotation=0), True)  # B's north window
        outside = frame.segmentation < 0
        assert outside.sum() > 500
        # the horizon is 150 tan(30) / tan(45) = 87 rows above the centre: row 63
        top = frame.rgb[:55][outside[:55]].astype(float)
        below = frame.rgb[70:][outside[70:]].astype(float)
        assert len(top) > 200 and len(below) > 200
        assert below[:, 1].mean() > below[:, 2].mean()  # the ground is greener than blue
        assert (np.abs(top - sky).max(axis=1) < 60).mean() > 0.9  # sky-coloured
        assert top[:, 2].mean() > top[:, 0].mean() + 20  # and blue


def test_frames_are_the_same_bytes_from_a_fresh_world(house, catalogue_dir):
    textured, _ = sims(catalogue_dir)
    frames = []
    for _ in range(2):
        with World(house, textured) as world:
            camera = Camera(world)
            frames.append(b"".join(camera.render(p, True).rgb.tobytes() for p in POSES))
    assert frames[0] == frames[1]


def test_a_frame_drawn_inside_a_rectangle_is_the_whole_frame_there(house, catalogue_dir):
    """Drawn and shaded only inside a rectangle (`Camera.render_part`: the scissored
    z-buffer, then the textured shading and the outside of those pixels alone), a frame's rgb
    and mask are the whole frame's cut to it: at the frame's corners, of one pixel, whole."""
    textured, _ = sims(catalogue_dir)
    rng = np.random.default_rng(5)
    h, w = textured.height, textured.width
    outside = 0
    with World(house, textured) as world:
        camera = Camera(world)
        for pose in POSES:
            whole = camera.render(pose, True)
            y, x = int(rng.integers(1, h)), int(rng.integers(1, w))
            for r0, r1, c0, c1 in ((0, y, 0, x), (y, h, x, w), (0, y, x, w), (y - 1, y, x, x + 1),
                                   (0, h, 0, w)):
                part = camera.render_part(pose, (r0, r1, c0, c1))
                assert np.array_equal(part.segmentation, whole.segmentation[r0:r1, c0:c1])
                assert np.array_equal(part.rgb, whole.rgb[r0:r1, c0:c1]), (pose, (r0, r1, c0))
                outside += int((part.segmentation < 0).sum())
    assert outside > 100  # the outside's shading was cut too


def test_without_a_catalogue_floors_are_flat_but_lit_and_outside_drawn(house, tmp_path):
    sim = SimParams(shading="textured", textures_dir=str(tmp_path / "none"))
    with World(house, sim) as world:
        frame = Camera(world).render(Pose(x=5.5, z=2.5, rotation=0), True)
        assert not (frame.rgb == 255).all(axis=2).any()


def test_every_floor_material_has_its_own_finish():
    listed = load_finishes().floors
    missing = sorted(m for m in load_layout_finishes().floor_materials if m not in listed)
    assert not missing


def test_mip_levels_halve_and_keep_the_mean():
    image = np.random.default_rng(0).integers(0, 256, (172, 256, 3)).astype(np.uint8)
    levels = mip_levels(image)
    assert [lv.shape[:2] for lv in levels[:3]] == [(172, 256), (86, 128), (43, 64)]
    assert levels[-1].shape[:2] == (1, 1)
    assert np.abs(levels[-1][0, 0].astype(float) - image.reshape(-1, 3).mean(axis=0)).max() < 4


def test_colour_stats_count_colours_and_white():
    rgb = np.zeros((10, 10, 3), dtype=np.uint8)
    rgb[:2] = 255
    rgb[5, 5] = (1, 2, 3)
    rgb[6, 6] = (3, 2, 1)
    assert colour_stats(rgb) == (4, 0.2)


def test_the_compiled_sampler_gives_the_numpy_samplers_bytes():
    """kernels.sample_texel, pixel by pixel, against Atlas.sample on whole arrays: the same
    float32 values for nearest and bilinear texels at every mip level."""
    rng = np.random.default_rng(3)
    atlas = Atlas.of([pyramid_of(rng.integers(0, 256, shape, dtype=np.uint8))
                      for shape in ((1, 1, 3), (37, 64, 3), (128, 96, 3))])
    n = 4000
    texture = rng.integers(0, 3, n).astype(np.int32)
    u = rng.uniform(-20.0, 20.0, n).astype(np.float32)
    v = rng.uniform(-20.0, 20.0, n).astype(np.float32)
    foot = np.exp2(rng.uniform(-3.0, 9.0, n)).astype(np.float32)
    expected = atlas.sample(texture, u, v, foot)
    got = np.empty((n, 3), dtype=np.float32)
    for k in range(n):
        sample_texel(atlas.texels, atlas.depth, atlas.offsets, atlas.widths, atlas.heights,
                     atlas.widths_f, atlas.heights_f, atlas.last_level, int(texture[k]), u[k],
                     v[k], foot[k], got[k])
    assert (foot < 1.0).sum() > 500 and (foot > 8.0).sum() > 500
    assert np.array_equal(got, expected)


def test_the_compiled_outside_is_the_numpy_outside(house, catalogue_dir):
    """kernels.shade_outside against shading.outside_colours on every background pixel of
    frames that look out of the window and the door (sky and textured ground)."""
    textured, _ = sims(catalogue_dir)
    with World(house, textured) as world:
        camera = Camera(world)
        raster = camera._raster
        compared = 0
        for pose in POSES:
            frame = camera.render(pose, True)
            rgb = frame.rgb  # shaded now: the ray lengths are set
            view = FrameCamera.from_pybullet(camera.view_matrix(pose), camera.projection)
            bg = np.flatnonzero(frame.segmentation.reshape(-1) < 0)
            if not len(bg):
                continue
            colours = outside_colours(raster.scene.surfaces.outside, raster.scene.surfaces.atlas,
                                      view.eye, raster.rays(bg, view), raster._e_len[bg],
                                      raster._pixel_angle(view)).astype(np.float32)
            expected = np.minimum(colours, np.float32(255.0)).astype(np.uint8)
            assert np.array_equal(rgb.reshape(-1, 3)[bg], expected), pose
            compared += len(bg)
        assert compared > 1000


def test_face_coefficients_kernel_equals_its_numpy_reference(house, catalogue_dir):
    from pipeline.reference.raster import face_coefficients_reference

    textured, _ = sims(catalogue_dir)
    with World(house, textured) as world:
        camera = Camera(world)
        raster = camera._raster
        faces = np.arange(raster.scene.n, dtype=np.int64)
        for pose in POSES[::3]:
            frame_camera = FrameCamera.from_pybullet(camera.view_matrix(pose), camera.projection)
            raster._coef[:] = np.nan
            raster._face_coefficients(frame_camera, faces)
            expected = face_coefficients_reference(raster, frame_camera, faces)
            assert np.array_equal(raster._coef[:-1], expected), pose


def test_colour_counts_equal_numpy_unique():
    """The compiled count (a bitset, runs of one colour looked up once, only the set words
    cleared) gives np.unique's count and the white pixels, and leaves its table all zero."""
    from pipeline.reference.kernels import count_colours_reference
    from pipeline.sim.kernels import count_colours
    from pipeline.sim.shading import _seen_colours

    rng = np.random.default_rng(4)
    for n in (0, 1, 2, 7, 1000, 90000):
        for top in (2, 40, 256):
            pixels = rng.integers(0, top, (n, 3), dtype=np.uint8)
            pixels[: n // 5] = 255  # white, in a run
            for rgb in (pixels, np.repeat(pixels, 3, axis=0)):  # runs along a row
                assert count_colours(rgb, _seen_colours()) == count_colours_reference(rgb)
                assert not _seen_colours().any()
    rgb = rng.integers(0, 256, (300, 300, 3), dtype=np.uint8)
    distinct, white = count_colours_reference(rgb.reshape(-1, 3))
    assert colour_stats(rgb) == (distinct, white / 90000)
