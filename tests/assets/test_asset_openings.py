"""Doors and windows in the assets stage: concave OBJ faces (a frame around a hole) are
triangulated on their plane so the hole stays open, and a window's glass is left out."""

from __future__ import annotations

import zipfile
from pathlib import Path

import numpy as np
import pytest
import trimesh
from shapely.geometry import Polygon
from shapely.ops import unary_union

from pipeline.assets.convert import TargetBox, convert, load_obj_from_zip, read_obj
from pipeline.assets.glass import material_alpha, without_window_panes
from pipeline.assets.polygons import triangulate_concave_faces, triangulate_polygon
from schemas.rejection import Rejection

# A door frame 1 x 2 m in the plane z = 0, front and back, as one U-shaped face each (a post,
# the lintel, a post): the passage is x in (0.2, 0.8), y in (0, 1.8). A fan from the first
# corner (0, 0) would cover the passage.
U = [(0, 0), (0.2, 0), (0.2, 1.8), (0.8, 1.8), (0.8, 0), (1, 0), (1, 2), (0, 2)]
FRAME_OBJ = "".join(f"v {x} {y} 0\n" for x, y in U) + "usemtl white\nf 1 2 3 4 5 6 7 8\n" \
    "f -1 -2 -3 -4 -5 -6 -7 -8\n"  # the back face, by negative indices
FRAME_MTL = "newmtl white\nKd 1 1 1\n"

# A window 1 x 1 m: a frame ring (one keyhole face: the outer square, a bridge, the inner square
# the other way round), a glass pane (d 0.3) in the hole at z = 0.01, and a second pane in a
# Sweet Home 3D pane group with an opaque material at z = -0.01.
RING = [(0, 0.5), (0, 0), (1, 0), (1, 1), (0, 1), (0, 0.5),
        (0.2, 0.5), (0.2, 0.8), (0.8, 0.8), (0.8, 0.2), (0.2, 0.2), (0.2, 0.5)]
PANE = [(0.2, 0.2), (0.8, 0.2), (0.8, 0.8), (0.2, 0.8)]
WINDOW_OBJ = ("mtllib window.mtl\n" + "".join(f"v {x} {y} 0\n" for x, y in RING)
              + "".join(f"v {x} {y} 0.01\n" for x, y in PANE)
              + "".join(f"v {x} {y} -0.01\n" for x, y in PANE)
              + "g frame\nusemtl paint\nf " + " ".join(str(i) for i in range(1, 13)) + "\n"
              + "g pane\nusemtl glass\nf 13 14 15 16\n"
              + "g sweethome3d_window_pane\nusemtl paint\nf 17 18 19 20\n")
WINDOW_MTL = "newmtl paint\nKd 0.9 0.9 0.9\nd 1.0\nnewmtl glass\nKd 0.8 0.9 1\nd 0.3\n"


def _zip(tmp_path: Path, files: dict[str, str]) -> zipfile.ZipFile:
    path = tmp_path / "lib.sh3f"
    with zipfile.ZipFile(path, "w") as zf:
        for name, text in files.items():
            zf.writestr(name, text)
    return zipfile.ZipFile(path)


def hits_along_z(mesh: trimesh.Trimesh, x: float, y: float) -> int:
    """How many triangles a ray along z through (x, y) crosses."""
    tri = mesh.triangles[:, :, :2]
    a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
    d1, d2, q = b - a, c - a, np.array([x, y]) - a
    det = d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]
    ok = np.abs(det) > 1e-12
    u = np.where(ok, (q[:, 0] * d2[:, 1] - q[:, 1] * d2[:, 0]) / np.where(ok, det, 1), -1)
    v = np.where(ok, (d1[:, 0] * q[:, 1] - d1[:, 1] * q[:, 0]) / np.where(ok, det, 1), -1)
    return int(np.sum(ok & (u >= 0) & (v >= 0) & (u + v <= 1)))


def test_a_door_frames_passage_stays_open(tmp_path: Path) -> None:
    archive = _zip(tmp_path, {"d/frame.obj": "mtllib frame.mtl\n" + FRAME_OBJ,
                              "d/frame.mtl": FRAME_MTL})
    mesh = trimesh.util.concatenate(load_obj_from_zip(archive, "d/frame.obj"))
    assert len(mesh.faces) == 2 * (len(U) - 2)
    for x, y in [(0.5, 0.9), (0.3, 0.1), (0.75, 1.75)]:  # in the passage
        assert hits_along_z(mesh, x, y) == 0
    for x, y in [(0.1, 1.0), (0.9, 0.5), (0.5, 1.9)]:  # posts and lintel: front and back
        assert hits_along_z(mesh, x, y) == 2


def test_triangles_cover_exactly_the_face_as_shapely_has_it() -> None:
    for corners in (U, RING, list(reversed(U))):
        points = np.c_[np.asarray(corners, float), np.zeros(len(corners))]
        # tilt the face out of every axis plane: the projection must not depend on it
        points = points @ trimesh.transformations.random_rotation_matrix(
            np.random.default_rng(3).random(3))[:3, :3].T
        triangles = triangulate_polygon(points)
        assert triangles is not None
        face = Polygon(corners).buffer(0)
        pieces = [Polygon(np.asarray(corners)[list(t)]) for t in triangles]
        assert sum(p.area for p in pieces) == pytest.approx(face.area, rel=1e-9)
        assert unary_union(pieces).symmetric_difference(face).area < 1e-9
        # wound as the face: each triangle's normal on the side of the face's (Newell) normal
        normal = np.cross(points, np.roll(points, -1, axis=0)).sum(axis=0)
        for t in triangles:
            assert np.dot(np.cross(points[t[1]] - points[t[0]], points[t[2]] - points[t[0]]),
                          normal) > 0


def test_convex_faces_are_left_to_the_loader() -> None:
    obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0.5 1.5 0\nv 0 1 0\nf 1 2 3 4 5\nf 1 2 3\n"
    text, stats = triangulate_concave_faces(obj)
    assert (stats.polygons, stats.concave) == (1, 0)
    assert "f 1 2 3 4 5" in text
    text, stats = triangulate_concave_faces(FRAME_OBJ)
    assert (stats.polygons, stats.concave, stats.failed) == (2, 2, 0)
    assert "f 1 2 3 4 5 6 7 8" not in text and text.count("\nf ") == 2 * (len(U) - 2)


def test_a_windows_glass_is_dropped_and_its_frame_kept(tmp_path: Path) -> None:
    archive = _zip(tmp_path, {"w/window.obj": WINDOW_OBJ, "w/window.mtl": WINDOW_MTL})
    kept = load_obj_from_zip(archive, "w/window.obj")
    opaque = trimesh.util.concatenate(kept)
    assert hits_along_z(opaque, 0.4, 0.55) == 2  # furniture keeps its glass: two panes
    meshes, read = read_obj(archive, "w/window.obj", drop_glass=True)
    assert (read.concave_faces, read.glass_triangles) == (1, 4)  # the ring; two panes
    mesh, _ = convert(meshes, TargetBox(1.0, 1.0, 0.1), 1000, 64)
    assert hits_along_z(mesh, -0.1, 0.55) == 0  # the pane's place (now centred at x = 0)
    assert hits_along_z(mesh, -0.45, 0.45) == 1 and hits_along_z(mesh, 0.0, 0.95) == 1


def test_glass_rules() -> None:
    text, dropped = without_window_panes(WINDOW_OBJ)
    assert dropped == 2 and "f 17 18 19 20" not in text and "f 13 14 15 16" in text
    assert without_window_panes(FRAME_OBJ) == (FRAME_OBJ, 0)
    glass = trimesh.visual.material.SimpleMaterial(d=["0.3"])
    assert material_alpha(glass) == pytest.approx(0.3)
    assert material_alpha(trimesh.visual.material.SimpleMaterial(tr=["0.6"])) == \
        pytest.approx(0.4)
    assert material_alpha(trimesh.visual.material.SimpleMaterial()) == 1.0


@pytest.mark.slow
# it fetches and unpacks into the repository's assets.cache_dir: one such test at a time under
# `make test` (tests/conftest.py)
@pytest.mark.xdist_group("libraries")
def test_the_real_door_frame_and_windows_are_open(tmp_path: Path) -> None:
    """Sweet Home 3D's default door frame keeps its passage, and windows of the default
    catalogue and of Scopia show through their panes (the fan and the glass filled them)."""
    from pipeline.assets.build import convert_job, plan_sweethome3d
    from pipeline.assets.convert import TriangleBudget
    from pipeline.assets.sources import library_files
    from pipeline.config import REPO_ROOT, load_params

    settings = load_params(REPO_ROOT / "params.yaml").assets
    plan = plan_sweethome3d(library_files(settings.sources, REPO_ROOT / settings.cache_dir))
    jobs = {j.asset_id: j for j in plan.jobs}
    # (asset, points (x, y) in the model's frame: open, solid), x from the centre, y from floor
    cases = {
        "sweethome3d_default.doorframe": ([(0.0, 1.0), (0.3, 0.1)], [(-0.44, 1.0), (0.0, 2.06)]),
        "sweethome3d_default.window85x123": ([(0.0, 0.67)], [(-0.44, 0.67)]),
        "scopia.window_2x4": ([(-0.25, 1.1), (0.25, 0.5)], [(0.0, 0.03)]),
    }
    for asset_id, (open_points, solid_points) in cases.items():
        record = convert_job(jobs[asset_id], TriangleBudget(2000, 200, 1.5), 64, tmp_path)
        assert not isinstance(record, Rejection), record
        mesh = trimesh.load(tmp_path / f"{asset_id}.glb", force="mesh")
        for x, y in open_points:
            assert hits_along_z(mesh, x, y) == 0, (asset_id, x, y)
        for x, y in solid_points:
            assert hits_along_z(mesh, x, y) > 0, (asset_id, x, y)


def test_materials_named_without_an_mtl_take_java3ds_defaults(tmp_path: Path) -> None:
    """Sweet Home 3D's default catalogue says `usemtl white` with no MTL file; an MTL's own
    definition wins over the default of the same name."""
    two = ("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 3 0 0\nv 3 1 0\nv 2 1 0\n"
           "usemtl white\nf 1 2 3 4\nusemtl red\nf 5 6 7 8\n")
    archive = _zip(tmp_path, {"a/bare.obj": two, "a/own.obj": "mtllib own.mtl\n" + two,
                              "a/own.mtl": "newmtl white\nKd 0 0 1\n"})

    def colours(member: str) -> set[tuple[int, ...]]:
        meshes = load_obj_from_zip(archive, member)
        return {tuple(int(c) for c in m.visual.material.main_color[:3]) for m in meshes}

    red = (197, 0, 0)  # Java 3D's red: Kd 0.7714 0 0
    assert colours("a/bare.obj") == {(255, 255, 255), red}
    assert colours("a/own.obj") == {(0, 0, 255), red}


def test_a_converted_model_is_drawn_at_its_texture_colours(tmp_path: Path) -> None:
    """The colours live in the atlas: the material's factor, which the textured renderer
    multiplies every texel by, is white (trimesh's default grey drew models at 40%)."""
    from pipeline.scene.assets import load_model
    from pipeline.scene.library import tinted
    from pipeline.sim.raster.scene import mesh_texture

    archive = _zip(tmp_path, {"d/frame.obj": "mtllib frame.mtl\n" + FRAME_OBJ,
                              "d/frame.mtl": FRAME_MTL})
    mesh, _ = convert(load_obj_from_zip(archive, "d/frame.obj"), TargetBox(1, 2, 0.1), 100, 64)
    (tmp_path / "models").mkdir()
    (tmp_path / "models" / "t.frame.glb").write_bytes(mesh.export(file_type="glb"))
    loaded = load_model(tmp_path, "t.frame")
    image, _, factor = mesh_texture(loaded)
    assert factor.tolist() == [1.0, 1.0, 1.0]
    assert np.asarray(image.convert("RGB")).min() == 255  # Kd 1 1 1: white
    image, _, factor = mesh_texture(tinted(loaded, (0.5, 0.2, 0.1)))
    assert factor.tolist() == [1.0, 1.0, 1.0]
    assert np.asarray(image.convert("RGB")).reshape(-1, 3).mean(axis=0) / 255 == \
        pytest.approx((0.5, 0.2, 0.1), abs=0.01)
