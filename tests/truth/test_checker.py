"""The truth checker on a hand-made world: a 5 x 5 grid, one episode, sentences written by hand.

The world (cell (i, j) at x = 0.25 i, z = 0.25 j; '#' the one unreachable cell, north up):

    j=4  . . . . G      the episode: start S (0.50, 0.50) facing north, the cell ahead blocked;
    j=3  . . # . .      RotateRight (obstacle), MoveAhead x2 east, RotateLeft (zero difference
    j=2  . . S . .      east), MoveAhead x2 north, RotateRight (view), Done at G (1.00, 1.00) 90.
    j=1  . . . . .
    j=0  . . . . .
"""

from __future__ import annotations

import functools
import io
import json
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.parquet as pq
import pytest
import yaml
from PIL import Image

from tests.truth.checker import (
    RESPONSES,
    HouseObject,
    Params,
    World,
    check,
    check_llava,
    check_postprocess,
    check_sample,
    check_target,
    episodes_from_table,
    grids_from_table,
    main,
    steps_from_tables,
    targets_from_houses,
)
from tests.truth.look import contact_sheet, pick

BLOCKED = {(2, 3)}
ACTIONS = ["RotateRight", "MoveAhead", "MoveAhead", "RotateLeft", "MoveAhead", "MoveAhead",
           "RotateRight", "Done"]
POSES = [(0.5, 0.5, 0), (0.5, 0.5, 90), (0.75, 0.5, 90), (1.0, 0.5, 90), (1.0, 0.5, 0),
         (1.0, 0.75, 0), (1.0, 1.0, 0), (1.0, 1.0, 90)]
GOAL = (1.0, 1.0, 90)
TARGET = (1.1, 1.3)
EPISODE = "house-000000-ep0"
TEMPLATES = Path(__file__).resolve().parents[2] / "prompts" / "instruct" / "templates.yaml"

RESPONSE_TEXT = {
    0: "1) In the direction of my rotation, 0 degrees (north), the difference compared to the "
       "target object is 0.50m.\n2) There are obstacles in front of me, as shown in current "
       "images. I need to rotate in another direction. In the other direction, the difference "
       "is 0.50m, and the rotation is 90 degrees.\n3) RotateRight",
    1: "1) In the direction of my rotation, 90 degrees (east), the difference to the target "
       "object is 0.50m. I need to move further east.\n2) There is no obstacle in front of me in "
       "recent images.\n3) MoveAhead",
    2: "1) In the direction of my rotation, 90 degrees (east), the difference to the target "
       "object is 0.25m. I need to move further east.\n2) There is no obstacle in front of me in "
       "recent images.\n3) MoveAhead",
    3: "1) In the direction of my rotation, 90 degrees (east), the difference to the recommended "
       "position is 0.00m. Thus, I need to move in another direction, where the difference is "
       "0.50m, and the rotation is 0 degrees.\n2) Obstacles don't affect rotation.\n3) RotateLeft",
    4: "1) In the direction of my rotation, 0 degrees (north), the difference to the target "
       "object is 0.50m. I need to move further north.\n2) There is no obstacle in front of me "
       "in recent images.\n3) MoveAhead",
    5: "1) In the direction of my rotation, 0 degrees (north), the difference to the target "
       "object is 0.25m. I need to move further north.\n2) There is no obstacle in front of me "
       "in recent images.\n3) MoveAhead",
    6: "1) My position is the same as the recommended one: (1.00, 1.00). However, my rotation is "
       "0 degrees, facing north. I need to adjust the rotation to center the target within its "
       "field of view.\n2) Obstacles don't affect rotation.\n3) RotateRight",
    7: "1) My position and rotation are equal to the recommended one.\n2) I can see the target "
       "red mug in the image of the current state.\n3) Done",
}
SCENARIOS = ["rotate_obstacle", "move", "move", "rotate_zero_diff", "move", "move",
             "rotate_view", "done"]


@functools.cache
def png(step: int, blank: bool = False) -> bytes:
    """A frame of its own per step: a wall above a floor (or, blank, the wall only)."""
    image = Image.new("RGB", (8, 8), (30 * step, 100, 200 - 20 * step))
    if not blank:
        image.paste((200, 180, 140), (0, 5, 8, 8))
    out = io.BytesIO()
    image.save(out, format="PNG")
    return out.getvalue()


def frame(step: int, blank: bool = False) -> dict[str, Any]:
    return {"bytes": png(step, blank), "path": f"{EPISODE}/{step:03d}.png"}


def grid_table(blocked: set[tuple[int, int]] = BLOCKED) -> pa.Table:
    cells = [(i, j) for i in range(5) for j in range(5) if (i, j) not in blocked]
    return pa.Table.from_pylist([{
        "house_id": "house-000000", "split": "train", "origin_x": 0.0, "origin_z": 0.0,
        "cell_size": 0.25, "shape_i": 5, "shape_j": 5, "cells_i": [c[0] for c in cells],
        "cells_j": [c[1] for c in cells], "room_of_cell": ["room-0"] * len(cells),
        "n_reachable": len(cells), "n_islands_dropped": 0, "n_island_cells_dropped": 0,
    }])


def episode_table(goal: tuple[float, float, int] = GOAL, done_pixels: int | None = None
                  ) -> pa.Table:
    extra = {} if done_pixels is None else {"done_target_pixels": done_pixels}
    return pa.Table.from_pylist([{**extra,
        "episode_id": EPISODE, "house_id": "house-000000", "split": "train",
        "target_object_id": "room-0/mug-0",
        "target_type": "red mug", "target_position": {"x": TARGET[0], "y": 0.9, "z": TARGET[1]},
        "start": {"x": 0.5, "z": 0.5, "rotation": 0},
        "goal": {"x": goal[0], "z": goal[1], "rotation": goal[2]}, "actions": ACTIONS,
    }])


def steps_table(visible_at_done: bool = True, pixels: int | None = None,
                blank_done: bool = False) -> pa.Table:
    rows = []
    for k, ((x, z, rot), action) in enumerate(zip(POSES, ACTIONS, strict=True)):
        row = {"episode_id": EPISODE, "house_id": "house-000000", "split": "train", "step": k,
               "x": x, "z": z, "rotation": rot, "action": action, "action_success": True,
               "target_visible": visible_at_done and action == "Done",
               "image": frame(k, blank_done and action == "Done")}
        if pixels is not None:
            row["target_pixels"] = pixels
        rows.append(row)
    return pa.Table.from_pylist(rows)


def pos(x: float, z: float) -> str:
    return f"({x:.2f}, {z:.2f})"


def user_text(index: int) -> str:
    """The user turn of step `index`, written by hand (not by the pipeline's templates)."""
    x, z, rot = POSES[index]
    intro = ("You are an agent placed in a 3D environment. Your step length is 0.25 meters, and "
             "your rotation degree is 90.\nThe possible actions are: ...")
    info = (f"You need to find a red mug at the position {pos(*TARGET)}. To achieve this, we "
            f"recommend you move to the position {pos(*GOAL[:2])} with a rotation of {GOAL[2]}."
            f"\nCurrently, you are at {pos(x, z)} with a rotation of {rot}.")
    window = list(range(max(0, index - 8), index + 1))
    lines = ["The history of recent states are:"]
    for k in window:
        line = f"Position: {pos(*POSES[k][:2])}, Rotation: {POSES[k][2]}"
        if k in window[-4:]:
            line += ", Current View: <image>"
        if k != index:
            line += f", Action: {ACTIONS[k]}"
        lines.append(line)
    prediction = "Please generate the next step given the above states."
    return "\n\n".join([intro, info, "\n".join(lines), prediction])


def sample(index: int, user: str | None = None, response: str | None = None,
           images: list[int] | None = None) -> dict[str, Any]:
    text = user if user is not None else user_text(index)
    content: list[dict[str, Any]] = []
    pieces = text.split("<image>")
    for k, piece in enumerate(pieces):
        content.append({"type": "text", "text": piece})
        if k < len(pieces) - 1:
            content.append({"type": "image", "text": None})
    shown = images if images is not None else list(range(max(0, index - 3), index + 1))
    return {
        "sample_id": f"{EPISODE}-s{index:03d}", "episode_id": EPISODE, "step": index,
        "split": "train", "action": ACTIONS[index], "scenario": SCENARIOS[index],
        "input_hash": f"hash{index}",
        "messages": [
            {"role": "user", "content": content},
            {"role": "assistant", "content": [
                {"type": "text", "text": response or RESPONSE_TEXT[index]}]},
        ],
        "images": [frame(k) for k in shown],
    }


def world(blocked: set[tuple[int, int]] = BLOCKED, goal: tuple[float, float, int] = GOAL,
          visible_at_done: bool = True, blank_done: bool = False) -> World:
    steps, column = steps_from_tables([steps_table(visible_at_done, blank_done=blank_done)])
    return World(grids_from_table(grid_table(blocked)), episodes_from_table(episode_table(goal)),
                 steps, column)


def false_kinds(s: dict[str, Any], w: World | None = None) -> set[str]:
    return {c.kind for c in check_sample(s, w or world(), Params()) if not c.ok}


def test_true_samples_have_no_false_claim() -> None:
    w = world()
    for index in range(len(ACTIONS)):
        claims = check_sample(sample(index), w, Params())
        assert [c for c in claims if not c.ok] == [], index
        assert len(claims) >= 10


def test_obstacle_with_the_cell_ahead_reachable() -> None:
    # Step 0 faces north into (2, 3); unblock it and the obstacle sentence is false.
    assert false_kinds(sample(0), world(blocked=set())) == {"obstacle_ahead"}


def test_obstacle_when_the_goal_is_behind() -> None:
    # The goal moved south of the start: facing north, the difference is negative.
    goal = (1.0, 0.0, 90)
    kinds = false_kinds(sample(0), world(goal=goal))
    assert "obstacle_goal_ahead" in kinds and "obstacle_ahead" not in kinds


def test_zero_difference_that_is_not_zero() -> None:
    text = RESPONSE_TEXT[3].replace("90 degrees (east)", "0 degrees (north)")
    s = sample(3, response=text)
    assert "facing" in false_kinds(s)
    # The sentence of step 3 at step 0's pose: north, the difference is 0.50, not 0.
    moved = RESPONSE_TEXT[3].replace("RotateLeft", "RotateRight").replace(
        "90 degrees (east)", "0 degrees (north)").replace("rotation is 0 degrees", "rotation is "
                                                          "90 degrees")
    s0 = sample(0, response=moved)
    s0["scenario"] = "rotate_zero_diff"
    assert {"zero_difference", "difference"} <= false_kinds(s0)


def test_moveahead_into_an_obstacle_or_away_from_the_goal() -> None:
    assert false_kinds(sample(1), world(blocked=BLOCKED | {(3, 2)})) == {"move_ahead_clear"}
    # The goal west of the agent: moving east takes it further away.
    kinds = false_kinds(sample(1), world(goal=(0.0, 1.0, 90)))
    assert "move_goal_ahead" in kinds


@pytest.mark.parametrize(("old", "new", "kind"), [
    ("0.50m. I need", "0.75m. I need", "difference"),
    ("0.50m. I need", "-0.50m. I need", "difference"),
    ("(east), the", "(west), the", "facing"),
    ("further east", "further north", "facing"),
    ("90 degrees (east)", "180 degrees (south)", "facing"),
    ("3) MoveAhead", "3) MoveAhead now", "parse"),
])
def test_wrong_numbers_and_names_in_a_move(old: str, new: str, kind: str) -> None:
    assert kind in false_kinds(sample(1, response=RESPONSE_TEXT[1].replace(old, new)))


def test_wrong_other_direction() -> None:
    text = RESPONSE_TEXT[0].replace("the rotation is 90", "the rotation is 270")
    assert "other_direction" in false_kinds(sample(0, response=text))
    text = RESPONSE_TEXT[0].replace("difference is 0.50m, and", "difference is 1.00m, and")
    assert false_kinds(sample(0, response=text)) == {"other_direction"}


def test_stated_action_differs_from_the_step() -> None:
    text = RESPONSE_TEXT[0].replace("3) RotateRight", "3) RotateLeft")
    assert false_kinds(sample(0, response=text)) == {"action"}


def test_view_adjustment_away_from_the_goal_or_not_before_done() -> None:
    wrong_pos = RESPONSE_TEXT[6].replace("(1.00, 1.00)", "(1.00, 0.75)")
    assert false_kinds(sample(6, response=wrong_pos)) == {"view_at_goal"}
    # Step 3 turns at (1.00, 0.50), not the goal, and its turn is followed by a MoveAhead.
    at_3 = RESPONSE_TEXT[6].replace("(1.00, 1.00)", "(1.00, 0.50)").replace(
        "0 degrees, facing north", "90 degrees, facing east").replace("RotateRight", "RotateLeft")
    s = sample(3, response=at_3)
    s["scenario"] = "rotate_view"
    assert false_kinds(s) == {"view_at_goal", "view_last_turns"}


def test_done_away_from_the_goal_or_unseen() -> None:
    assert false_kinds(sample(7), world(visible_at_done=False)) == {"done_visible"}
    assert "done_at_goal" in false_kinds(sample(7), world(goal=(1.0, 1.0, 0)))
    text = RESPONSE_TEXT[7].replace("red mug", "blue mug")
    assert false_kinds(sample(7, response=text)) == {"done_visible"}
    # The camera against a surface: one flat colour, nothing to see. (The sample shows the
    # non-blank frame, so its images differ from the step's too.)
    assert "done_frame_not_blank" in false_kinds(sample(7), world(blank_done=True))


def test_wrong_position_target_and_history() -> None:
    assert "position" in false_kinds(sample(2, user=user_text(2).replace(
        "you are at (0.75, 0.50)", "you are at (0.50, 0.50)")))
    assert "target" in false_kinds(sample(2, user=user_text(2).replace("red mug", "cup")))
    assert "goal" in false_kinds(sample(2, user=user_text(2).replace(
        "rotation of 90.\nCurrently", "rotation of 0.\nCurrently")))
    history = user_text(5).replace("Action: RotateLeft", "Action: RotateRight")
    assert false_kinds(sample(5, user=history)) == {"history"}
    # Images: right frames in the wrong order, or the frame of another step.
    assert false_kinds(sample(5, images=[2, 3, 5, 4])) == {"images"}
    assert false_kinds(sample(5, images=[1, 3, 4, 5])) == {"images"}


def test_gold_diff_and_equation_forms() -> None:
    gold = user_text(1).replace("rotation of 90.\n\n", "rotation of 90.\nThe difference to the "
                                "target object is 0.50m.\n\n")
    assert false_kinds(sample(1, user=gold)) == set()
    assert "difference" in false_kinds(sample(1, user=gold.replace("is 0.50m.", "is 0.25m.")))
    # Facing east the equation is goal x - agent x; facing south it would be reversed.
    equation = RESPONSE_TEXT[1].replace("is 0.50m.", "is 1.00 - 0.50 = 0.50m.")
    assert false_kinds(sample(1, response=equation)) == set()
    reversed_ = RESPONSE_TEXT[1].replace("is 0.50m.", "is 0.50 - 1.00 = 0.50m.")
    assert "difference" in false_kinds(sample(1, response=reversed_))


def test_postprocess_keeps_moveahead_one_five_nine() -> None:
    w = world()
    instruct = [sample(k) for k in range(len(ACTIONS))]
    # MoveAheads are steps 1, 2, 4, 5 (numbers 1 to 4); keep 0.25 keeps number 1 (step 1) only.
    good = [s for s in instruct if s["step"] not in (2, 4, 5)]
    claims = check_postprocess(instruct, good, {}, w, Params(moveahead_keep=0.25))
    assert [c for c in claims if not c.ok] == []
    # Today's rule (the 4th, 8th, ...): keeps step 5 (number 4), drops number 1.
    today = [s for s in instruct if s["step"] not in (1, 2, 4)]
    claims = check_postprocess(instruct, today, {}, w, Params(moveahead_keep=0.25))
    false = {(c.kind, c.item[-4:]) for c in claims if not c.ok}
    assert false == {("post_moveahead_rule", "s005"), ("post_dropped_accounted", "s001")}
    # A dropped Done is accounted for only by a rejection.
    no_done = [s for s in good if s["step"] != 7]
    claims = check_postprocess(instruct, no_done, {}, w, Params(moveahead_keep=0.25))
    assert {c.kind for c in claims if not c.ok} == {"post_dropped_accounted"}
    rejected = {f"{EPISODE}-s007": "conflict"}
    claims = check_postprocess(instruct, no_done, rejected, w, Params(moveahead_keep=0.25))
    assert all(c.ok for c in claims)


def houses_table(x: float = TARGET[0], name: str = "red mug") -> pa.Table:
    mug = {"id": "room-0/mug-0", "object_type": "mug", "name": name,
           "position": {"x": x, "y": 0.9, "z": TARGET[1]}, "yaw_deg": 90,
           "size": {"x": 0.1, "y": 0.1, "z": 0.1}}
    return pa.Table.from_pylist([{"house_id": "house-000000",
                                  "house_json": json.dumps({"objects": [mug]})}])


def test_target_is_in_the_house_and_in_range() -> None:
    w = world()
    e = w.episodes[EPISODE]
    rows = houses_table().to_pylist()
    obj = targets_from_houses(rows, w.episodes)[("house-000000", "room-0/mug-0")]
    assert all(c.ok for c in check_target(e, obj, Params()))
    moved = targets_from_houses(houses_table(x=4.0).to_pylist(), w.episodes)
    kinds = {c.kind for c in check_target(e, moved[("house-000000", "room-0/mug-0")], Params())
             if not c.ok}
    assert kinds == {"target_in_house", "goal_in_range"}
    renamed = targets_from_houses(houses_table(name="blue cup").to_pylist(), w.episodes)
    assert not check_target(e, renamed[("house-000000", "room-0/mug-0")], Params())[0].ok
    assert not check_target(e, None, Params())[0].ok


def test_footprint_distance_turns_with_the_object() -> None:
    # 2 m across its front, 0.5 m deep; facing north its long side runs east-west.
    north = HouseObject("sofa", "sofa", 0.0, 0.0, 0, 2.0, 0.5)
    east = HouseObject("sofa", "sofa", 0.0, 0.0, 90, 2.0, 0.5)
    assert north.distance(1.5, 0.0) == pytest.approx(0.5)
    assert east.distance(1.5, 0.0) == pytest.approx(1.25)
    assert east.distance(0.0, 1.5) == pytest.approx(0.5)
    assert north.distance(0.2, 0.1) == 0.0


def write_artifacts(root: Path, samples: list[dict[str, Any]], pixels: int | None = None,
                    min_pixels: int | None = None, done_pixels: int | None = None) -> Path:
    artifacts = root / "artifacts"
    for sub in ("grid", "episodes/steps", "instruct", "postprocess"):
        (artifacts / sub).mkdir(parents=True, exist_ok=True)
    (artifacts / "houses").mkdir(exist_ok=True)
    pq.write_table(houses_table(), artifacts / "houses" / "houses.parquet")
    pq.write_table(grid_table(), artifacts / "grid" / "grids.parquet")
    pq.write_table(episode_table(done_pixels=done_pixels),
                   artifacts / "episodes" / "episodes.parquet")
    pq.write_table(steps_table(pixels=pixels), artifacts / "episodes" / "steps" /
                   "part-00000.parquet")
    pq.write_table(pa.Table.from_pylist(samples), artifacts / "instruct" / "samples.parquet")
    (artifacts / "instruct" / "llava").mkdir(exist_ok=True)
    for split in ("train", "validation", "test"):
        (artifacts / "instruct" / "llava" / f"{split}.json").write_text(
            json.dumps([llava_entry(s) for s in samples if s["split"] == split]))
    kept = [s for s in samples if s["step"] not in (2, 4, 5)]
    pq.write_table(pa.Table.from_pylist(kept), artifacts / "postprocess" / "samples.parquet")
    params: dict[str, Any] = {"sim": {"step_m": 0.25}, "postprocess": {"moveahead_keep": 0.25}}
    if min_pixels is not None:
        params["episodes"] = {"min_target_pixels": min_pixels}
    (root / "params.yaml").write_text(yaml.safe_dump(params))
    return artifacts


def test_check_reads_a_build_and_counts(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    samples = [sample(k) for k in range(len(ACTIONS))]
    samples[1] = sample(1, response=RESPONSE_TEXT[1].replace("0.50m", "0.75m"))
    artifacts = write_artifacts(tmp_path, samples)
    report = check(artifacts)
    assert report.count("instruct", "difference").false == 1
    assert report.count("postprocess", "difference").false == 1  # the sample was kept
    assert report.false_total == 2
    assert report.count("instruct", "obstacle_ahead").claims == 1
    assert report.count("instruct", "llava").claims == len(ACTIONS)
    assert report.count("instruct", "llava_split").claims == 2 * len(ACTIONS)
    assert report.count("episodes", "target_in_house").claims == 1
    assert main([str(artifacts), "--json", str(tmp_path / "r.json")]) == 1
    out = capsys.readouterr().out
    assert "instruct difference: 6 claims, 1 false" in out
    assert '"false_total": 2' in (tmp_path / "r.json").read_text()


def test_done_target_pixels_when_the_param_exists(tmp_path: Path) -> None:
    samples = [sample(k) for k in range(len(ACTIONS))]
    report = check(write_artifacts(tmp_path, samples, pixels=50, min_pixels=100))
    assert report.count("episodes", "done_target_pixels").false == 1
    report = check(write_artifacts(tmp_path, samples, pixels=150, min_pixels=100))
    assert report.count("episodes", "done_target_pixels").claims == 1
    assert report.false_total == 0
    report = check(write_artifacts(tmp_path, samples, done_pixels=99, min_pixels=100))
    assert report.count("episodes", "done_target_pixels").false == 1
    report = check(write_artifacts(tmp_path, samples, min_pixels=100))
    assert any("min_target_pixels" in note for note in report.notes)


def llava_entry(s: dict[str, Any]) -> dict[str, Any]:
    value = "".join(p["text"] if p["type"] == "text" else "<image>"
                    for p in s["messages"][0]["content"])
    return {"id": s["sample_id"], "split": s["split"], "image": [im["path"] for im in s["images"]],
            "conversations": [{"from": "human", "value": value},
                              {"from": "gpt", "value": s["messages"][1]["content"][0]["text"]}]}


def test_llava_says_what_the_samples_say() -> None:
    samples = [sample(k) for k in range(3)]
    light = [{**s, "image_paths": [{"path": im["path"]} for im in s["images"]]} for s in samples]
    entries = [llava_entry(s) for s in samples]
    assert all(c.ok for c in check_llava(entries, light))
    entries[1]["image"] = entries[1]["image"][::-1]
    entries[2]["conversations"][1]["value"] = "RotateLeft"
    del entries[0]
    claims = check_llava(entries, light)
    assert sorted(c.item[-4:] for c in claims if not c.ok) == ["s000", "s001", "s002"]
    # a sample in another split's file, or naming another split, is a false claim
    wrong = [{**llava_entry(samples[0]), "file": "test.json"},
             {**llava_entry(samples[1]), "split": "test", "file": "train.json"}]
    claims = check_llava(wrong, light[:2])
    assert [c.kind for c in claims if not c.ok] == ["llava_split", "llava_split"]


def test_the_checker_parses_every_response_template() -> None:
    """Drift guard: the templates file's responses, filled in, are sentences the checker
    reads (a new or reworded template must come with a checker change)."""
    responses = yaml.safe_load(TEMPLATES.read_text())["responses"]
    values = {"agent_rotation": 90, "cardinal_direction": "east", "position_diff": "0.50",
              "other_position_diff": "0.25", "other_agent_rotation": 0, "action": "RotateLeft",
              "obj_type": "red mug", "grid_obj_pos": "(1.00, 1.00)"}
    for name, template in responses.items():
        if name == "move":
            values_ = {**values, "action": "MoveAhead"}
        elif name == "done":
            values_ = {**values, "action": "Done"}
        else:
            values_ = values
        assert name in RESPONSES, f"responses.{name}: the checker has no parser for it"
        assert RESPONSES[name].fullmatch(template.format(**values_)), name


def test_contact_sheet_shows_every_shape(tmp_path: Path) -> None:
    samples = [sample(k) for k in range(len(ACTIONS))]
    chosen = pick(samples, 5, seed=1)
    assert {s["scenario"] for s in chosen} == set(SCENARIOS)
    sheet = contact_sheet(write_artifacts(tmp_path, samples), n=5, seed=1)
    assert sheet.height > 5 * 200 and sheet.width > 1000


def reference(s: dict[str, Any]) -> dict[str, Any]:
    """The sample as the stages write it: each image a path, no bytes."""
    return {**s, "images": [{"bytes": None, "path": im["path"]} for im in s["images"]]}


def test_references_are_resolved_through_the_steps() -> None:
    w = world()
    for index in range(len(ACTIONS)):
        assert false_kinds(reference(sample(index)), w) == set(), index
    # a path the steps do not hold, or another step's frame
    wrong = reference(sample(5))
    wrong["images"][1]["path"] = f"{EPISODE}/099.png"
    claims = [c for c in check_sample(wrong, w, Params()) if not c.ok]
    assert [c.kind for c in claims] == ["images"]
    assert f"no frame in the steps at ['{EPISODE}/099.png']" in claims[0].detail
    assert false_kinds(reference(sample(5, images=[1, 3, 4, 5])), w) == {"images"}
    # the path of the right frame in another episode does not resolve
    other = {**reference(sample(5)), "episode_id": "house-000000-ep9"}
    assert w.frame_sha(other["images"][0], "house-000000-ep9") is None


def write_published(artifacts: Path, config: str, rows: list[dict[str, Any]]) -> None:
    directory = artifacts / "publish" / "data" / config
    directory.mkdir(parents=True, exist_ok=True)
    pq.write_table(pa.Table.from_pylist(rows), directory / "train-00000-of-00001.parquet")


def test_published_rows_embed_the_steps_frames(tmp_path: Path) -> None:
    full = [sample(k) for k in range(len(ACTIONS))]  # frames embedded, as publish writes them
    artifacts = write_artifacts(tmp_path, [reference(s) for s in full])
    report = check(artifacts)
    assert report.false_total == 0
    assert report.count("instruct", "images").claims == len(ACTIONS)
    assert any("no sft config" in note for note in report.notes)
    kept = [s for s in full if s["step"] not in (2, 4, 5)]
    write_published(artifacts, "sft", kept)
    write_published(artifacts, "sft_full", full)
    report = check(artifacts)
    assert report.false_total == 0
    assert report.count("publish", "published_frames").claims == len(kept) + len(full)
    # another step's frame at the right path, a row changed, a row missing
    bad = [dict(s) for s in full[:-1]]
    bad[1] = {**bad[1], "images": [{**frame(0), "bytes": frame(3)["bytes"]}]
              + bad[1]["images"][1:]}
    bad[2] = {**bad[2], "input_hash": "other"}
    write_published(artifacts, "sft_full", bad)
    report = check(artifacts)
    assert report.count("publish", "published_frames").false == 1
    assert report.count("publish", "published_rows").false == 2  # row 2, and the Done missing
    assert report.false_total == 3


def test_published_view_rows_are_filtered_as_the_card_says(tmp_path: Path) -> None:
    """sft published as a view of sft_full's files (its rows flagged `in_sft`, the card's
    `filters` naming the flag, the manifest listing the file for both configs): the checker
    reads sft's rows, not all the file's; without the card's filters it would find sft_full's
    other rows in sft."""
    full = [sample(k) for k in range(len(ACTIONS))]
    artifacts = write_artifacts(tmp_path, [reference(s) for s in full])
    kept = {s["sample_id"] for s in full if s["step"] not in (2, 4, 5)}
    flagged = [{**s, "in_sft": s["sample_id"] in kept} for s in full]
    write_published(artifacts, "sft_full", flagged)
    root = artifacts / "publish"
    shard = "data/sft_full/train-00000-of-00001.parquet"
    (root / "manifest.json").write_text(json.dumps({"files": [
        {"path": shard, "config": "sft_full", "split": "train", "shared_with": ["sft"]}]}))
    header = {"configs": [
        {"config_name": "sft", "data_files": [{"split": "train", "path": shard}],
         "filters": [["in_sft", "==", True]]},
        {"config_name": "sft_full", "data_files": [{"split": "train", "path": shard}]}]}
    (root / "README.md").write_text(f"---\n{yaml.safe_dump(header)}---\n")
    report = check(artifacts)
    assert report.false_total == 0
    assert report.count("publish", "published_rows").claims == len(kept) + len(full)
    del header["configs"][0]["filters"]
    (root / "README.md").write_text(f"---\n{yaml.safe_dump(header)}---\n")
    report = check(artifacts)
    assert report.count("publish", "published_rows").false == len(full) - len(kept)


def test_contact_sheet_reads_referenced_frames(tmp_path: Path) -> None:
    samples = [reference(sample(k)) for k in range(len(ACTIONS))]
    sheet = contact_sheet(write_artifacts(tmp_path, samples), n=2, seed=1)
    # the frames are drawn from the steps: the first tile is not the grey of a missing frame
    assert sheet.getpixel((20, 20)) != (128, 128, 128)
