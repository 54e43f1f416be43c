"""The look sheet's tiles are the sides the list's `sides` name: its +0 tile is what
`view_side` calls the front, +90 a side and +180 the back, whatever the object's yaw."""

from __future__ import annotations

from bench.target_models_sheet import view_poses
from pipeline.episodes.sight import view_side
from tests.grid.test_grid import box_object


def test_the_sheets_tiles_are_the_sides_view_side_names():
    for yaw in (0, 90, 180, 270):
        case = box_object("bookcase-0", "r", 2.0, 2.0, (1.2, 1.8, 0.3), yaw=yaw)
        sides = {off: view_side(case, (pose.x, pose.z)) for off, pose in view_poses(case)}
        assert sides == {0: "front", 45: "front", 90: "side", 180: "back"}, yaw
