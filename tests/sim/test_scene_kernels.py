"""The raster renderer's compiled per-house setup (pipeline/sim/scene_kernels.py) against the
numpy references it replaced: the same bits, on synthetic edge cases and on a textured house's
own triangles."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh
from PIL import Image

from pipeline.config import SimParams
from pipeline.memo import BoundedMemo
from pipeline.reference.raster import (
    chunk_radii_reference,
    collect_reference,
    snap_planes_reference,
    surface_faces_reference,
)
from pipeline.reference.shading import uv_maps_reference
from pipeline.scene.house import SceneMesh, house_meshes, object_pose
from pipeline.scene.meshes import LOOK_KEY
from pipeline.scene.textures import load_catalogue
from pipeline.sim.camera import Camera
from pipeline.sim.raster import scene as raster_module
from pipeline.sim.raster.scene import _collect, snap_planes
from pipeline.sim.scene_kernels import chunk_radii
from pipeline.sim.shading import uv_maps
from pipeline.sim.world import World
from tests.grid.test_grid import furnished_objects, two_room_house
from tests.sim.test_textured import catalogue_dir  # noqa: F401 (a fixture)


@pytest.fixture(scope="module")
def house():
    return two_room_house(furnished_objects())


def _same(a: np.ndarray, b: np.ndarray) -> bool:
    return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()


def tricky_planes(rng: np.random.Generator, n: int = 20000) -> tuple[np.ndarray, np.ndarray]:
    """Unit-ish normals and offsets with many repeats, values that differ below the rounding,
    halfway cases of the rounding, signed zeros and a few nans."""
    base = rng.normal(size=(300, 3))
    base /= np.sqrt((base * base).sum(axis=1))[:, None]
    base[:40] = np.round(base[:40])  # axis-aligned: zeros
    normals = base[rng.integers(0, len(base), n)].copy()
    normals += rng.choice([0.0, 1e-9, -1e-9, 4e-7], size=(n, 3))
    offsets = rng.choice(np.round(rng.uniform(-5, 5, 50), 3), n)
    offsets += rng.choice([0.0, 1e-10, 5e-7, -5e-7], size=n)
    halfway = rng.random(n) < 0.05
    offsets[halfway] = (np.floor(offsets[halfway] * 1e6) + 0.5) / 1e6
    zeros = rng.random((n, 3)) < 0.05
    normals[zeros] = rng.choice([0.0, -0.0], size=zeros.sum())
    offsets[rng.random(n) < 0.02] = -0.0
    normals[rng.integers(0, n, 5), rng.integers(0, 3, 5)] = np.nan
    offsets[rng.integers(0, n, 3)] = np.nan
    return normals, offsets


def test_snap_planes_kernel_equals_its_numpy_reference():
    rng = np.random.default_rng(7)
    normals, offsets = tricky_planes(rng)
    for decimals in (6, 3):
        got = snap_planes(normals, offsets, decimals)
        expected = snap_planes_reference(normals, offsets, decimals)
        assert _same(got[0], expected[0]) and _same(got[1], expected[1])
    # the cases the kernel must get right do occur
    snapped, _ = snap_planes(normals, offsets)
    assert (snapped != normals).any(axis=1).sum() > 1000
    assert len(snap_planes(np.zeros((0, 3)), np.zeros(0))[0]) == 0


def tricky_triangles(rng: np.random.Generator, n: int = 5000) -> tuple[np.ndarray, np.ndarray]:
    corners = rng.uniform(-10, 10, (n, 3, 3))
    corners[: n // 10, 2] = corners[: n // 10, 0]  # degenerate: det 0
    corners[n // 10: n // 5, 2] = corners[n // 10: n // 5, 0] + 1e-7  # tiny
    uv = rng.uniform(-3, 3, (n, 3, 2))
    corners[rng.integers(0, n, 3), 1, 0] = np.nan
    return corners, uv


def test_uv_maps_kernel_equals_its_numpy_reference():
    corners, uv = tricky_triangles(np.random.default_rng(11))
    maps, valid = uv_maps(corners, uv)
    ref_maps, ref_valid = uv_maps_reference(corners, uv)
    assert _same(maps, ref_maps) and _same(valid, ref_valid)
    assert (~valid).sum() >= 500 and valid.sum() >= 4000


def test_chunk_radii_kernel_equals_its_numpy_reference():
    """Chunks of one to many triangles, a nan corner in a few, corners at -0.0 and 0.0."""
    rng = np.random.default_rng(5)
    sizes = rng.integers(1, 40, 300)
    starts = np.cumsum(np.r_[0, sizes[:-1]]).astype(np.int64)
    points = rng.uniform(-5, 5, (3 * int(sizes.sum()), 3))
    points[rng.integers(0, len(points), 6)] = np.nan
    points[:9, 1] = np.array([0.0, -0.0] * 5)[:9]
    centres = (np.minimum.reduceat(points, 3 * starts) + np.maximum.reduceat(points, 3 * starts)
               ) / 2.0
    radii = np.empty(len(starts))
    chunk_radii(points, starts, centres, radii)
    assert _same(radii, chunk_radii_reference(points, starts, sizes, centres))
    assert np.isnan(radii).sum() >= 1 and np.isfinite(radii).sum() >= 290


def _scene_arrays(scene) -> list[np.ndarray]:
    out = [scene.corners, scene.normals, scene.offsets, scene.rgb, scene.body, scene.chunk_start,
           scene.chunk_size, scene.chunk_centre, scene.chunk_radius]
    if scene.surfaces is not None:
        s = scene.surfaces
        out += [s.lit, s.texture, s.uv, s.density, s.atlas.texels, s.atlas.offsets]
    return [np.asarray(a) for a in out]


def test_a_textured_scene_is_the_same_with_the_numpy_references(house, catalogue_dir,  # noqa: F811
                                                                 monkeypatch):
    """The whole scene (library-like models with look keys, textured walls and floors)
    built with every compiled setup step and with every numpy reference, caches emptied."""
    from pipeline.reference.raster import shade_reference
    from pipeline.sim import world as world_module
    from pipeline.sim.world import colour_groups_reference, face_colours_reference

    sim = SimParams(shading="textured", textures_dir=catalogue_dir)
    meshes = looked_meshes(house, catalogue_dir)
    with World(house, sim, meshes=meshes) as world:
        compiled = Camera(world)._raster.scene
        for name, reference in (("snap_planes", snap_planes_reference),
                                ("uv_maps", uv_maps_reference), ("shade", shade_reference),
                                ("_collect", collect_reference),
                                ("_surface_faces", surface_faces_reference)):
            monkeypatch.setattr(raster_module, name, reference)
        monkeypatch.setattr(world_module, "face_colours", face_colours_reference)
        monkeypatch.setattr(world_module, "colour_groups",
                            lambda colours, _: colour_groups_reference(colours))
        monkeypatch.setattr(world_module, "_GROUPS", BoundedMemo(world_module.MAX_GROUPS))
        monkeypatch.setattr(world_module, "_ORDERS", BoundedMemo(world_module.MAX_GROUPS))
        reference = Camera(world)._raster.scene
    assert compiled.surfaces is not None and compiled.n > 100
    for got, expected in zip(_scene_arrays(compiled), _scene_arrays(reference), strict=True):
        assert _same(got, expected)


def _model(seed: int) -> trimesh.Trimesh:
    """A library-like model: a textured sphere whose faces sample several texel colours."""
    rng = np.random.default_rng(seed)
    mesh = trimesh.creation.icosphere(subdivisions=2)
    image = Image.fromarray(rng.integers(0, 4, (4, 4, 3), dtype=np.uint8) * 60, "RGB")
    mesh.visual = trimesh.visual.TextureVisuals(
        uv=rng.uniform(0, 1, (len(mesh.vertices), 2)), image=image)
    return mesh


def looked_meshes(house, catalogue: str) -> list[SceneMesh]:
    """The house's textured floors and walls; its objects drawn with two library-like models
    (a look key each, as pipeline/scene/meshes.py gives them) at their poses and sizes, and
    every third object with its procedural mesh."""
    models = [_model(1), _model(2)]
    procedural = {obj.id for obj in house.objects[::3]}
    out = [m for m in house_meshes(house, textures=load_catalogue(catalogue))
           if m.kind != "object" or m.id in procedural]
    for k, obj in enumerate(house.objects):
        if k % 3 == 0:
            continue
        model = models[k % 2]
        mesh = trimesh.Trimesh(model.vertices * [obj.size.x, obj.size.y, obj.size.z] / 2,
                               model.faces, visual=model.visual.copy(), process=False)
        mesh.vertices = trimesh.transform_points(mesh.vertices, object_pose(obj))
        mesh.metadata[LOOK_KEY] = ("test-library", f"model-{k % 2}", "xyz")
        out.append(SceneMesh("object", obj.id, mesh))
    return out


@pytest.mark.parametrize("textured", [True, False])
def test_collected_faces_are_the_numpy_references(house, catalogue_dir,  # noqa: F811
                                                  textured):
    """scene_kernels.gather_faces over the face orders (cached per look: collected twice)
    against shape_faces mesh by mesh."""
    sim = SimParams(shading="textured" if textured else "flat", textures_dir=catalogue_dir)
    meshes = looked_meshes(house, catalogue_dir)
    assert sum(LOOK_KEY in m.mesh.metadata for m in meshes) >= 4
    with World(house, sim, meshes=meshes) as world:
        for _ in range(2):
            got = _collect(world, meshes, textured)
            expected = collect_reference(world, meshes, textured)
            for name in ("corners", "normals", "offsets", "nonzero", "rgba", "bodies", "uv",
                         "texture", "multiplier"):
                a, b = getattr(got, name), getattr(expected, name)
                assert (a is None) == (b is None) == (not textured and name in
                                                       ("uv", "texture", "multiplier")), name
                assert a is None or _same(a, b), name
            assert got.images.keys() == expected.images.keys()
    assert len(np.unique(got.rgba, axis=0)) > 10 and (~got.nonzero).sum() == 0


def test_texel_face_colours_are_trimeshs():
    """world.face_colours (compiled) against face_colours_reference (trimesh's uv_to_color and
    vertex_to_face_color) on uv inside, outside and halfway between texels, images of odd
    sizes and modes."""
    from pipeline.sim.world import face_colours, face_colours_reference

    rng = np.random.default_rng(5)
    for h, w, mode in ((7, 5, "RGB"), (64, 33, "RGBA"), (1, 1, "RGB"), (16, 16, "L")):
        n = 3000
        uv = rng.uniform(-3.0, 3.0, (n, 2))
        half = rng.random(n) < 0.2  # u (w - 1) on a texel's edge
        uv[half, 0] = (rng.integers(-40, 40, half.sum()) + 0.5) / max(w - 1, 1)
        uv[rng.random(n) < 0.05] = rng.choice([0.0, -0.0, 1.0], size=2)
        pixels = rng.integers(0, 256, (h, w, 4), dtype=np.uint8)
        image = Image.fromarray(pixels, "RGBA").convert(mode)
        faces = rng.integers(0, n, (5000, 3))
        mesh = trimesh.Trimesh(rng.normal(size=(n, 3)), faces, process=False,
                               visual=trimesh.visual.TextureVisuals(uv=uv, image=image))
        got, expected = face_colours(mesh), face_colours_reference(mesh)
        assert _same(got, expected), (h, w, mode)
        assert len(np.unique(got, axis=0)) > min(100, h * w // 2)


def test_tinted_pixels_by_table_are_the_float_images():
    """scene.library.tinted_pixels (a table per channel) against the whole image in float64,
    with gains and offsets that clip at both ends and land on halves."""
    from pipeline.scene.library import tinted_pixels, tinted_pixels_reference

    rng = np.random.default_rng(9)
    rgba = rng.integers(0, 256, (37, 61, 4), dtype=np.uint8)
    for gain, offset in ((rng.uniform(0, 3, 3), rng.uniform(0, 80, 3)),
                         (np.array([0.5, 1.0, 2.5]), np.array([0.0, 0.5, 100.0])),
                         (np.zeros(3), np.array([255.5, 0.0, -3.0]))):
        assert _same(tinted_pixels(rgba, gain, offset),
                     tinted_pixels_reference(rgba, gain, offset))


def test_colour_groups_kernel_equals_its_numpy_reference():
    """scene_kernels.colour_groups against world.colour_groups_reference: few colours, many
    (coarsened by 1 to 7 bits), one, one face."""
    from pipeline.sim.scene_kernels import colour_groups
    from pipeline.sim.world import MAX_COLOURS_PER_MESH, colour_groups_reference

    rng = np.random.default_rng(13)
    cases = [rng.integers(0, 256, (1, 4)), np.tile([[7, 8, 9, 255]], (50, 1))]
    palette = rng.integers(0, 256, (300, 4))
    for k in (3, 16, 17, 40, 300):
        cases.append(palette[rng.integers(0, k, 2000)])
    for spread in (4, 12, 40, 128, 256):  # colours near each other need more bits dropped
        cases.append(rng.integers(100, 100 + spread, (3000, 4)).clip(0, 255))
    coarsened = 0
    for colours in cases:
        colours = np.ascontiguousarray(colours, dtype=np.uint8)
        got = colour_groups(colours, MAX_COLOURS_PER_MESH)
        expected = colour_groups_reference(colours)
        assert _same(got[0], expected[0]) and _same(got[1], expected[1])
        assert len(got[0]) <= MAX_COLOURS_PER_MESH
        coarsened += not np.array_equal(got[0][got[1]], colours)
    assert coarsened >= 5


def test_flat_shading_kernel_equals_its_numpy_reference():
    """raster.shade (scene_kernels.flat_colours) against shade_reference: random and
    axis-aligned normals (signed zeros, faces away from the light, zero normals), colours at
    0 and 1, lightings that saturate."""
    from pipeline.reference.raster import shade_reference
    from pipeline.sim.raster.scene import Lighting, shade

    rng = np.random.default_rng(17)
    n = 20000
    normals = rng.normal(size=(n, 3))
    normals /= np.sqrt((normals * normals).sum(axis=1))[:, None]
    normals[: n // 4] = np.round(normals[: n // 4])
    normals[n // 4: n // 4 + 100] = rng.choice([0.0, -0.0], size=(100, 3))
    rgba = rng.uniform(0, 1, (n, 4))
    rgba[rng.random((n, 4)) < 0.1] = rng.choice([0.0, 1.0])
    for lighting in (Lighting((0.4, -0.3, 0.86), 0.6, 0.35, 0.05),
                     Lighting((0.0, 0.0, 1.0), 0.9, 0.8, 0.7), Lighting((1.0, 2.0, -3.0), 0, 1, 1)):
        assert _same(shade(rgba, normals, lighting), shade_reference(rgba, normals, lighting))


def test_surface_faces_kernel_equals_its_numpy_reference(house, catalogue_dir):  # noqa: F811
    """raster._surface_faces (scene_kernels.surface_faces) against its numpy reference on a
    house's collected faces: textured, untextured and degenerate (unmappable) ones."""
    from pipeline.sim.shading import SunLight

    sim = SimParams(shading="textured", textures_dir=catalogue_dir)
    meshes = looked_meshes(house, catalogue_dir)
    rng = np.random.default_rng(19)
    with World(house, sim, meshes=meshes) as world:
        got = _collect(world, meshes, True)
    got.corners[::50, 2] = got.corners[::50, 0]  # no uv map
    keep = rng.random(len(got.corners)) < 0.8
    sizes = rng.integers(1, 512, (len(got.images) + 1, 2)).astype(float)
    for sun in (SunLight((0.36, 0.8, 0.48), (0.55, 0.5, 0.6), (0.5, 0.45, 0.4)),
                SunLight((0.0, -1.0, 0.2), (1.0, 1.0, 1.0), (0.0, 2.0, 0.0))):
        compiled = raster_module._surface_faces(got, keep, got.corners[keep],
                                                got.normals[keep], sizes, sun)
        expected = surface_faces_reference(got, keep, got.corners[keep], got.normals[keep],
                                           sizes, sun)
        for a, b in zip(compiled, expected, strict=True):
            assert _same(a, b)
    texture = compiled[1]
    assert (texture > 0).sum() > 100 and (texture[:-1] == 0).sum() > 50


def test_compiled_mip_pyramids_are_mip_levels():
    """shading._pyramid (scene_kernels.mip_texels: every level in one buffer) gives the
    pyramid of pipeline.scene.textures.mip_levels (numpy), texel for texel, on images of odd,
    even and one-pixel sides."""
    from pipeline.reference.shading import pyramid_reference
    from pipeline.sim.shading import _pyramid

    rng = np.random.default_rng(13)
    for shape in ((1, 1), (1, 9), (6, 1), (5, 3), (64, 33), (128, 128), (97, 200)):
        image = rng.integers(0, 256, (*shape, 3), dtype=np.uint8)
        got = _pyramid.__wrapped__("test", shape, image.tobytes())
        want = pyramid_reference(image)
        for name in ("texels", "offsets", "widths", "heights"):
            a, b = getattr(got, name), getattr(want, name)
            assert a.dtype == b.dtype and np.array_equal(a, b), (shape, name)
