"""Procedural object meshes: every shape fits its box at every yaw, is closed, coloured, cheap,
and has its parts where they belong; surfaces are real geometry (library models are tested in
tests/layout/test_matching.py)."""

from __future__ import annotations

from typing import get_args

import numpy as np
import pytest
import trimesh

from pipeline.scene.meshes import (
    BUILDERS,
    local_surfaces,
    object_mesh,
    support_surfaces,
)
from schemas.catalogue import Shape
from schemas.house import HouseObject, Vec3

SHAPES = list(get_args(Shape))
EPS = 1e-6


def make_obj(shape: str, yaw: int = 0, size=(0.8, 0.9, 0.5), pos=(1.0, 2.0),
             support: str = "floor", y0: float = 0.0) -> HouseObject:
    w, h, d = size
    return HouseObject(
        id="o", object_type="thing", name="thing", room_id="r",
        position=Vec3(x=pos[0], y=y0 + h / 2, z=pos[1]), yaw_deg=yaw,
        size=Vec3(x=w, y=h, z=d), support=support, placement="floor_wall", shape=shape,
        material="oak", rgb=(0.6, 0.4, 0.2))


def world_box(obj: HouseObject) -> tuple[np.ndarray, np.ndarray]:
    w, h, d = obj.size.x, obj.size.y, obj.size.z
    fx, fz = (w, d) if obj.yaw_deg % 180 == 0 else (d, w)
    c = np.array([obj.position.x, obj.position.y, obj.position.z])
    half = np.array([fx, h, fz]) / 2
    return c - half, c + half


def test_every_catalogue_shape_has_a_builder():
    assert set(SHAPES) == set(BUILDERS)


@pytest.mark.parametrize("shape", SHAPES)
@pytest.mark.parametrize("yaw", [0, 90, 180, 270])
def test_mesh_fits_its_box_is_closed_and_coloured(shape, yaw):
    for support in ("floor", "wall"):
        obj = make_obj(shape, yaw, support=support)
        mesh = object_mesh(obj)
        lo, hi = world_box(obj)
        assert np.all(mesh.bounds[0] >= lo - EPS) and np.all(mesh.bounds[1] <= hi + EPS)
        # it fills the box too: a mesh much smaller than its box would mislead the renderer
        assert np.all(mesh.extents >= 0.5 * (hi - lo))
        assert mesh.is_watertight
        assert len(mesh.faces) <= 500
        colors = mesh.visual.face_colors
        assert colors.shape == (len(mesh.faces), 4)


def test_main_colour_is_the_objects_rgb_and_details_are_darker():
    mesh = object_mesh(make_obj("table"))
    colors = {tuple(c[:3]) for c in mesh.visual.face_colors}
    main = (round(0.6 * 255), round(0.4 * 255), round(0.2 * 255))
    assert main in colors
    assert any(sum(c) < sum(main) for c in colors)


def test_table_is_a_top_and_four_legs():
    obj = make_obj("table", size=(1.2, 0.75, 0.8))
    parts = object_mesh(obj).split(only_watertight=False)
    assert len(parts) == 5
    top = max(parts, key=lambda p: p.extents[0] * p.extents[2])
    assert top.bounds[1][1] == pytest.approx(0.75)
    assert top.extents[0] == pytest.approx(1.2) and top.extents[2] == pytest.approx(0.8)
    legs = [p for p in parts if p is not top]
    assert all(p.bounds[0][1] == pytest.approx(0.0) for p in legs)


@pytest.mark.parametrize("yaw,axis,sign", [(0, 2, -1), (180, 2, 1), (90, 0, -1), (270, 0, 1)])
def test_chair_back_is_at_the_rear(yaw, axis, sign):
    """The front faces the yaw (0: +z, 90: +x), so the back sits on the opposite side."""
    obj = make_obj("chair", yaw, size=(0.5, 0.9, 0.5), pos=(0.0, 0.0))
    mesh = object_mesh(obj)
    high = mesh.triangles_center[:, 1] > 0.7  # above the seat only the back remains
    assert high.any()
    assert np.all(sign * mesh.triangles_center[high, axis] > 0.15)


def test_lamp_plant_and_screen_parts():
    lamp = object_mesh(make_obj("lamp", size=(0.4, 1.6, 0.4))).split(only_watertight=False)
    assert len(lamp) == 3  # base, stem, shade
    plant = object_mesh(make_obj("plant", size=(0.5, 1.0, 0.5))).split(only_watertight=False)
    assert len(plant) == 2  # pot and foliage
    wall_tv = object_mesh(make_obj("screen", size=(1.2, 0.7, 0.06), support="wall"))
    floor_tv = object_mesh(make_obj("screen", size=(1.2, 0.7, 0.3)))
    # a wall screen is a panel only; a standing one adds a stand
    assert len(wall_tv.split(only_watertight=False)) == 2
    assert len(floor_tv.split(only_watertight=False)) == 4


def test_round_shapes_are_round():
    mesh = object_mesh(make_obj("cylinder", size=(0.4, 0.4, 0.4), pos=(0.0, 0.0)))
    radii = np.hypot(mesh.vertices[:, 0], mesh.vertices[:, 2])
    assert radii.max() == pytest.approx(0.2, abs=1e-6)
    assert radii[radii > 0.01].min() > 0.18  # no corners: a box would reach 0.28


def drop_height(mesh: trimesh.Trimesh, x: float, z: float, y_from: float) -> float | None:
    """Where a point dropped straight down from (x, y_from, z) first meets the mesh."""
    tri = mesh.triangles
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    # barycentric coordinates of (x, z) in each triangle's floor projection
    v0, v1 = b[:, [0, 2]] - a[:, [0, 2]], c[:, [0, 2]] - a[:, [0, 2]]
    v2 = np.array([x, z]) - a[:, [0, 2]]
    den = v0[:, 0] * v1[:, 1] - v1[:, 0] * v0[:, 1]
    ok = np.abs(den) > 1e-12
    den = np.where(ok, den, 1.0)
    u = (v2[:, 0] * v1[:, 1] - v1[:, 0] * v2[:, 1]) / den
    v = (v0[:, 0] * v2[:, 1] - v2[:, 0] * v0[:, 1]) / den
    inside = ok & (u >= -1e-9) & (v >= -1e-9) & (u + v <= 1 + 1e-9)
    y = a[:, 1] + u * (b[:, 1] - a[:, 1]) + v * (c[:, 1] - a[:, 1])
    below = inside & (y <= y_from + 1e-9)
    return float(y[below].max()) if below.any() else None


@pytest.mark.parametrize("shape", [s for s in SHAPES if local_surfaces(s, (0.9, 1.8, 0.5))])
@pytest.mark.parametrize("yaw", [0, 90])
def test_surfaces_are_on_the_mesh(shape, yaw):
    """Dropping a point onto any surface lands on the mesh at the surface's height."""
    obj = make_obj(shape, yaw, size=(0.9, 1.8, 0.5))
    mesh = object_mesh(obj)
    surfaces = support_surfaces(obj)
    assert surfaces
    for f in surfaces:
        for tx in (0.2, 0.5, 0.8):
            for tz in (0.2, 0.5, 0.8):
                x, z = f.x0 + tx * (f.x1 - f.x0), f.z0 + tz * (f.z1 - f.z0)
                start = f.y + min(f.clearance, 1.0) - 1e-3
                hit = drop_height(mesh, x, z, start)
                assert hit == pytest.approx(f.y, abs=1e-6), (shape, f)


def test_shelf_boards_are_surfaces_with_clearance():
    surfaces = local_surfaces("shelf", (1.0, 1.8, 0.4))
    assert len(surfaces) >= 4
    assert surfaces[-1].y == pytest.approx(1.8) and surfaces[-1].clearance == np.inf
    heights = [f.y for f in surfaces]
    assert heights == sorted(heights)
    assert all(0.2 < f.clearance < 0.5 for f in surfaces[:-1])


def test_non_flat_shapes_hold_nothing():
    for shape in ("lamp", "plant", "sphere", "bottle", "mirror"):
        assert local_surfaces(shape, (0.5, 0.5, 0.5)) == []


def test_bad_shape_or_size_is_a_clear_error():
    with pytest.raises(ValueError, match="unknown mesh kind"):
        object_mesh(make_obj("teapot"))
    with pytest.raises(ValueError, match="size"):
        object_mesh(make_obj("box", size=(0.0, 1.0, 1.0)))




def test_a_library_model_without_a_library_is_one_line_not_the_repository_s():
    """The scene code reads no artifacts root of its own: an object drawn with a library model
    needs the caller's asset library (main fell back to the repository's artifacts/assets)."""
    obj = make_obj("box").model_copy(update={"asset_id": "lib.chair"})
    with pytest.raises(FileNotFoundError, match=r"^object o: drawn with library model lib\.chair,"
                                                r" but no asset library was given"):
        object_mesh(obj)


def test_the_scene_package_names_no_artifacts_root():
    import ast
    from pathlib import Path

    scene = Path(__file__).resolve().parents[2] / "pipeline" / "scene"
    named = {(path.name, alias.name) for path in sorted(scene.glob("*.py"))
             for node in ast.walk(ast.parse(path.read_text()))
             if isinstance(node, ast.ImportFrom) for alias in node.names
             if alias.name in {"REPO_ROOT", "Artifacts", "RunAssets"}}
    assert named == set()
