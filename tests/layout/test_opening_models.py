"""Library door frames and windows in a house's openings: a frame's clear passage is the
door's hole, so the reachable grid's passage is what is drawn; windows sit inside their holes;
a window the agent walks through keeps no model."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
import trimesh
from shapely.geometry import LineString

from pipeline.grid import TOUCH_TOLERANCE_M, compute_grid
from pipeline.layout.body import Body
from pipeline.layout.matching import with_opening_models
from pipeline.scene.house import house_meshes
from pipeline.scene.library import (
    WINDOW_INSET_M,
    Passage,
    frame_passage,
    open_library,
)
from tests.layout.test_matching import _textured_box, frame_model_mesh, model, write_library
from tests.support.houses import real_houses

BODY = Body(agent_radius_m=0.2, agent_height_m=1.8, step_over_m=0.05, cell_size_m=0.25,
            min_room_cells=5)


def test_the_passage_of_a_frame_and_of_things_that_are_none() -> None:
    passage = frame_passage(frame_model_mesh(0.92, 2.08, 0.1, 0.06))
    assert isinstance(passage, Passage)
    assert (passage.x0, passage.x1, passage.top) == pytest.approx((-0.4, 0.4, 2.02))
    assert frame_passage(_textured_box((0.92, 2.08, 0.1))) is None  # a door leaf
    bar = trimesh.creation.box((0.9, 0.05, 0.1))
    bar.apply_translation((0, 1.0, 0))
    barred = trimesh.util.concatenate([frame_model_mesh(), bar])
    assert frame_passage(barred) is None  # a bar across the passage at mid-height
    post = trimesh.creation.box((0.06, 2.0, 0.1))
    post.apply_translation((0.4, 1.0, 0))
    assert frame_passage(post) is None  # no post on one side


@pytest.fixture(scope="module")
def framed(tmp_path_factory):
    root = tmp_path_factory.mktemp("lib") / "assets"
    models = [model("t.frame", "Door frame", (0.92, 2.08, 0.1), door=True),
              model("t.window", "Window", (1.2, 1.2, 0.3), door=True)]
    write_library(root, models, {"t.frame": frame_model_mesh(),
                                 "t.window": _textured_box((1.2, 1.2, 0.3))})
    house = with_opening_models(real_houses(1, "match")[0], open_library(root), 1.5, BODY)
    return house, root


def test_the_grid_passes_where_the_frames_are_drawn(framed) -> None:
    """No reachable cell's disc overlaps a drawn door frame (in the agent's height band) by
    more than the grid's touch tolerance, and every framed door still has reachable cells on
    both sides of its hole."""
    house, root = framed
    doors = [d for d in house.doors if d.asset_id]
    assert doors
    grid, _ = compute_grid(house, BODY.cell_size_m, BODY.agent_radius_m, BODY.agent_height_m,
                           BODY.step_over_m)
    meshes = {m.id: m.mesh for m in house_meshes(house, assets_dir=root)}
    edges = []
    for d in doors:
        mesh = meshes[f"{d.wall0}/{d.id}"]
        tri = mesh.triangles
        band = (tri[:, :, 1].max(axis=1) > BODY.step_over_m) & \
            (tri[:, :, 1].min(axis=1) < BODY.agent_height_m)
        for t in tri[band][:, :, [0, 2]]:
            edges += [LineString([t[0], t[1]]), LineString([t[1], t[2]]),
                      LineString([t[2], t[0]])]
    i, j = np.nonzero(grid.reachable)
    xs, zs = grid.origin_x + i * grid.cell_size, grid.origin_z + j * grid.cell_size
    tree = shapely.STRtree(edges)
    hits = tree.query(shapely.points(xs, zs), predicate="dwithin",
                      distance=BODY.agent_radius_m - TOUCH_TOLERANCE_M)
    assert hits.shape[1] == 0
    # the cells right in front of each framed door, on both sides, are reachable
    walls = {w.id: w for w in house.walls}
    for d in doors:
        wall = walls[d.wall0]
        along = np.array([wall.end.x - wall.start.x, wall.end.z - wall.start.z])
        normal = np.array([-along[1], along[0]]) / np.linalg.norm(along)
        for side in (1, -1):
            x, z = np.array([d.position.x, d.position.z]) + side * 0.3 * normal
            assert grid.is_reachable(*grid.cell_of(x, z)) or d.room1 is None


def test_windows_sit_inside_their_holes_and_walkable_ones_keep_none(framed) -> None:
    house, root = framed
    windows = [w for w in house.windows if w.asset_id]
    assert windows
    meshes = {m.id: m.mesh for m in house_meshes(house, assets_dir=root)}
    walls = {w.id: w for w in house.walls}
    for w in windows:
        mesh = meshes[f"{w.wall_id}/{w.id}"]
        wall = walls[w.wall_id]
        along = np.array([wall.end.x - wall.start.x, wall.end.z - wall.start.z])
        along /= np.linalg.norm(along)
        u = (mesh.vertices[:, [0, 2]] - [w.position.x, w.position.z]) @ along
        assert np.abs(u).max() == pytest.approx(w.width_m / 2 - WINDOW_INSET_M, abs=1e-6)
        y = mesh.vertices[:, 1]
        assert (y.min(), y.max()) == pytest.approx((w.sill_m + WINDOW_INSET_M,
                                                    w.top_m - WINDOW_INSET_M), abs=1e-6)
    # a floor-to-ceiling window the grid lets the agent through gets no model
    first = windows[0]
    low = first.model_copy(update={"sill_m": 0.05, "top_m": 2.0, "asset_id": None})
    walk = house.model_copy(update={"windows": [low]})
    library = open_library(root)
    assert with_opening_models(walk, library, 1.5, BODY).windows[0].asset_id is None
    assert with_opening_models(walk, library, 1.5).windows[0].asset_id == "t.window"
