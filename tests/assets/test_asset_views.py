"""Models that cannot be seen right (faces pointing inwards, no top, a side left open) are found
by their views (pipeline/assets/views.py) and rejected by the assets stage."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import trimesh

from pipeline.assets.views import MAX_BACK_SHARE, back_share, check_views, view_direction

REAL_ASSETS = Path(__file__).resolve().parent.parent / "artifacts" / "assets"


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
    assert not check.ok and check.view == "above"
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
def test_the_default_build_rejects_the_hollow_desk():
    import pyarrow.parquet as pq

    rejected = pq.read_table(REAL_ASSETS / "rejected.parquet").to_pylist()
    reasons = {r["item_id"]: r["reason"] for r in rejected}
    if "seen_from_behind" not in reasons.values():
        pytest.skip("the assets in artifacts/ were built before the view check")
    assert reasons.get("scopia.kids_desk_table") == "seen_from_behind"
    index = pq.read_table(REAL_ASSETS / "index.parquet", columns=["asset_id"]).column(0)
    assert "scopia.kids_desk_table" not in index.to_pylist()
