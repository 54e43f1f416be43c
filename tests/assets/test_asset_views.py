"""Models that cannot be seen right (faces pointing inwards, no top, a side left open) are found
by their views (pipeline/assets/views.py); the faces the camera would see from behind get a twin
wound the other way (`two_sided_where_seen`), and what the twins cannot mend is rejected by the
assets stage."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import trimesh

from pipeline.assets.views import (
    CAMERA_MAX_ELEVATION_DEG,
    MAX_BACK_SHARE,
    VIEWS,
    back_share,
    check_views,
    seen_from_behind_faces,
    two_sided_where_seen,
    view_direction,
    with_twins,
)

REAL_ASSETS = Path(__file__).resolve().parents[2] / "artifacts" / "assets"


def box(size=(1.0, 0.8, 0.6)) -> trimesh.Trimesh:
    mesh = trimesh.creation.box(extents=size)
    mesh.apply_translation([0.0, size[1] / 2, 0.0])
    return mesh


def test_a_closed_box_is_seen_right_from_every_view():
    mesh = box()
    check = check_views(mesh.vertices, mesh.faces)
    assert check.ok and check.back_share == 0.0


def test_a_box_turned_inside_out_is_seen_from_behind():
    mesh = box()
    check = check_views(mesh.vertices, mesh.faces[:, ::-1])
    assert not check.ok and check.back_share == 1.0 and check.mean_back_share > 0.9


def test_a_table_top_facing_down_is_hollow_from_above():
    """scopia.kids_desk_table's fault: its top faces point down, so from above the renderer
    draws the floor through it; from the front it looks right."""
    mesh = box()
    top = np.flatnonzero(mesh.face_normals[:, 1] > 0.9)
    faces = mesh.faces.copy()
    faces[top] = faces[top][:, ::-1]
    check = check_views(mesh.vertices, faces)
    assert not check.ok and check.view.endswith(f"{CAMERA_MAX_ELEVATION_DEG:g} deg up")
    corners = mesh.vertices[faces]
    cross = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    normals = cross / np.linalg.norm(cross, axis=1, keepdims=True)
    front, _ = back_share(corners, normals, view_direction(0.0, 0.0))
    assert front == 0.0


def test_an_open_side_is_hollow_from_that_side_only_when_it_is_seen():
    """A box without its front: hollow from the front (the inside of its back faces away from
    the eye); a wall model is not judged from its back or sides, a floor model is."""
    mesh = box()
    keep = mesh.face_normals[:, 2] < 0.9  # drop the two front triangles
    check = check_views(mesh.vertices, mesh.faces[keep])
    assert not check.ok and check.view.startswith("front")
    back_open = mesh.face_normals[:, 2] > -0.9  # no back: seen only from behind the wall
    assert check_views(mesh.vertices, mesh.faces[back_open], placement="wall").ok


def test_a_two_sided_sheet_is_seen_from_its_front():
    """Two faces back to back (a sheet drawn from both sides) count as seen right."""
    sheet = trimesh.creation.box(extents=(1.0, 1.0, 1e-6))
    sheet.apply_translation([0.0, 0.5, 0.0])
    assert check_views(sheet.vertices, sheet.faces).back_share <= MAX_BACK_SHARE


@pytest.mark.skipif(not (REAL_ASSETS / "rejected.parquet").exists(),
                    reason="needs the default build's assets")
def test_the_default_build_mends_the_hollow_desk():
    """scopia.kids_desk_table, rejected before the twins, is in the library with its top's
    twins, and its model is seen right from every view the check judges."""
    import pyarrow.parquet as pq

    index = pq.read_table(REAL_ASSETS / "index.parquet").to_pylist()
    rows = {r["asset_id"]: r for r in index}
    if "two_sided_faces" not in index[0]:
        pytest.skip("the assets in artifacts/ were built before the twins")
    desk = rows["scopia.kids_desk_table"]
    assert desk["two_sided_faces"] > 0
    model = trimesh.load(REAL_ASSETS / desk["model_path"], force="mesh", process=False)
    assert check_views(model.vertices, model.faces).ok
    assert len(seen_from_behind_faces(model.vertices, model.faces)) == 0


def test_the_camera_never_looks_straight_down():
    """The default camera (30 degrees down, 90-degree field of view) sees nothing steeper than
    75 degrees: the views stop there, every side of the front half at each elevation."""
    assert max(e for _, _, e in VIEWS) == CAMERA_MAX_ELEVATION_DEG == 30.0 + 90.0 / 2
    assert {a for _, a, _ in VIEWS} == {0.0, 45.0, -45.0, 90.0, -90.0}


def test_a_box_turned_inside_out_is_mended_by_twins():
    """Each face of an inside-out box the camera has a view of (all but its back and its
    bottom) is the nearest surface seen from behind somewhere: each gets a twin, the check
    then passes, and the twins share the box's vertices."""
    mesh = box()
    inside_out = mesh.faces[:, ::-1]
    faces, twins = two_sided_where_seen(mesh.vertices, inside_out)
    unseen = (mesh.face_normals[:, 2] < -0.9) | (mesh.face_normals[:, 1] < -0.9)
    assert unseen.sum() == 4 and twins == 8 and len(faces) == 20
    np.testing.assert_array_equal(faces[:12], inside_out)
    np.testing.assert_array_equal(faces[12:], inside_out[~unseen][:, ::-1])
    assert check_views(mesh.vertices, faces).back_share == 0.0


def test_twins_go_only_where_the_camera_sees_from_behind():
    """A box with its top turned down: the top's two triangles get twins (and at most a face
    the z-buffer glimpses through the crack of the top's diagonal on an exact view), never the
    front or the sides the camera sees from their front; a wall model's reversed back (against
    the wall, never seen) gets none."""
    mesh = box()
    top = np.flatnonzero(mesh.face_normals[:, 1] > 0.9)
    faces = mesh.faces.copy()
    faces[top] = faces[top][:, ::-1]
    seen = set(seen_from_behind_faces(mesh.vertices, faces).tolist())
    facing_the_camera = np.flatnonzero((mesh.face_normals[:, 2] > 0.9)
                                       | (np.abs(mesh.face_normals[:, 0]) > 0.9)
                                       & (mesh.face_normals[:, 0] > 0))
    assert set(top.tolist()) <= seen and not seen & set(facing_the_camera.tolist())
    mended, _ = two_sided_where_seen(mesh.vertices, faces)
    assert check_views(mesh.vertices, mended).back_share == 0.0
    back = np.flatnonzero(mesh.face_normals[:, 2] < -0.9)
    faces = mesh.faces.copy()
    faces[back] = faces[back][:, ::-1]
    assert len(seen_from_behind_faces(mesh.vertices, faces, placement="wall")) == 0
    closed = box()
    same, twins = with_twins(closed)
    assert twins == 0 and same is closed


def test_an_open_side_is_drawn_as_modelled_after_the_twins():
    """A box without its front: from the front the eye sees the inside of its back, which
    faces away; with twins the renderer draws that inside (the box is open, as modelled)."""
    mesh = box()
    keep = mesh.face_normals[:, 2] < 0.9
    faces, twins = two_sided_where_seen(mesh.vertices, mesh.faces[keep])
    assert twins > 0 and check_views(mesh.vertices, faces).ok


def test_models_on_the_looked_wrong_list_are_rejected_with_the_note(tmp_path):
    """prompts/assets/looked_wrong.yaml: a listed model comes back as a `looked_wrong`
    rejection naming what was seen; others pass; a malformed list is one clear error."""
    from pipeline.assets.build import LOOKED_WRONG_FILE, left_out, looked_wrong
    from pipeline.assets.catalogue import CatalogueError
    from schemas.asset import AssetRecord
    from schemas.rejection import Rejection

    wrong = looked_wrong()
    assert "infinigen.coffee_table_0001" in wrong and all(wrong.values())
    row = dict(library="Infinigen", source_id="CoffeeTableFactory:1", name="coffee table",
               category="Living room", tags=[], width_m=1.0, depth_m=0.6, height_m=0.45,
               elevation_m=0.0, door_or_window=False, placement="floor", licence="bsd-3-clause",
               licence_text="BSD", creator="x", source_sha256="0" * 64, source_triangles=10,
               triangles=10, textures=1, model_path="models/x.glb")
    out = left_out(AssetRecord(asset_id="infinigen.coffee_table_0001", **row), wrong)
    assert isinstance(out, Rejection) and out.reason == "looked_wrong"
    assert wrong["infinigen.coffee_table_0001"] in out.detail
    assert LOOKED_WRONG_FILE.name in out.detail
    kept = AssetRecord(asset_id="infinigen.coffee_table_0009", **row)
    assert left_out(kept, wrong) is kept
    bad = tmp_path / "bad.yaml"
    bad.write_text("models: [a, b]\n")
    with pytest.raises(CatalogueError, match="bad.yaml: `models` must map asset ids to notes"):
        looked_wrong(bad)
