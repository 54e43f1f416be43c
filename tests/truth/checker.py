"""Every claim of every instruction sample, recomputed from the world the pipeline built.

Independent of the writer on purpose: it imports nothing from `pipeline` or `schemas`, reads the
Parquet files with pyarrow, parses the sentences with its own regular expressions and derives
every fact again from the reachable grid (artifacts/grid/grids.parquet), the episodes
(artifacts/episodes/episodes.parquet) and the steps shards (poses, actions, visibility, frames).
A sentence it cannot parse is a false claim of kind `parse`: a template change must come with a
change here.

    python -m tests.truth.checker artifacts [--params params.yaml] [--json report.json]

prints one line per claim kind (`<section> <kind>: <n> claims, <m> false`) and exits 1 when any
claim is false. From a test: `check(Path("artifacts")).false_total == 0`.

Facts, as the world defines them (headings: 0 north = +z, 90 east = +x, 180 south, 270 west):
- the difference on a heading is (goal - agent) . unit(heading), the goal being the recommended
  pose (episodes.goal); it prints with two decimals, "-0.00" as "0.00";
- the cell ahead is reachable when every grid cell the step of `sim.step_m` crosses is in the
  grid's reachable set (cell (i, j) is at origin + (i, j) * cell_size);
- "obstacles in front of me": the cell ahead is not reachable, and the goal lies ahead (a
  positive difference), else the obstacle is not why the agent turns;
- "difference ... is 0.00m ... move in another direction": the difference is exactly zero;
- MoveAhead: the difference is positive and the cell ahead reachable;
- the other direction of a turn is the heading when the agent's run of turns ends; the goal
  lies ahead in it (a positive difference);
- view adjustment: the agent stands on the goal cell and its run of turns ends with Done;
- Done: the pose is the goal pose, the step saw the target (steps.target_visible), and its frame
  is not (nearly, `BLANK_SHARE`) one flat colour: "I can see the target" must hold for a viewer;
- "find a <target> at the position <p>": houses.parquet's house_json has the target object
  (episodes.target_object_id) there under that name, and the recommended position lies within
  `sim.visibility_distance_m` of its bounding-box footprint;
- llava.json holds the samples' very turns and frame paths;
- a sample's frame is the step's: its bytes, or, for a reference (a path and no bytes, as the
  stages write them), the frame the steps hold at that path, read here from the steps shards;
- the published `sft` and `sft_full` rows (when artifacts/publish holds them) are the
  postprocess and instruct samples, every frame embedded with the bytes of the step's frame;
- a Done frame shows at least `episodes.min_target_pixels` target pixels, when the param is set
  and the build records the count (a steps column `target_pixels` or an episodes column
  `done_target_pixels`; otherwise a note says it is unchecked);
- post-processing keeps train MoveAhead number k (from 1) of an episode when
  (k - 1) % round(1 / keep) == 0, i.e. k % 4 == 1 for keep 0.25 (the DivScene release's
  `reformat_data/utils.py`), keeps every other sample unless rejected.parquet says why.
"""

from __future__ import annotations

import argparse
import hashlib
import io
import json
import math
import re
import sys
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pyarrow.dataset as ds
import pyarrow.parquet as pq
import yaml
from PIL import Image as PILImage

EPS = 1e-6
# A Done frame this much one colour shows nothing a viewer could recognise (the camera stands
# against a surface, the target's or another's), whatever the segmentation counts.
BLANK_SHARE = 0.99
ROTATIONS = ("RotateLeft", "RotateRight")
HEADINGS: dict[int, tuple[int, int, str]] = {
    0: (0, 1, "north"), 90: (1, 0, "east"), 180: (0, -1, "south"), 270: (-1, 0, "west"),
}
IMAGE = "<image>"
MAX_EXAMPLES = 5

NUM = r"-?\d+\.\d\d"
POS = rf"\(({NUM}), ({NUM})\)"
# A difference: a number, or (diff_equation) "minuend - subtrahend = difference".
DIFF = rf"((?:{NUM}) - (?:{NUM}) = (?:{NUM})|{NUM})"
INTRO = re.compile(r"Your step length is ([\d.]+) meters, and your rotation degree is (\d+)\.")
INFO = re.compile(
    rf"You need to find a (.+) at the position {POS}\. To achieve this, we recommend you move to "
    rf"the position {POS} with a rotation of (\d+)\.\nCurrently, you are at {POS} with a "
    rf"rotation of (\d+)\.(?:\nThe difference to the target object is {DIFF}m\.)?\n\n"
)
HISTORY_HEADER = "The history of recent states are:\n"
HISTORY_LINE = re.compile(
    rf"Position: {POS}, Rotation: (\d+)(, Current View: {re.escape(IMAGE)})?(?:, Action: (\w+))?"
)
RESPONSES: dict[str, re.Pattern[str]] = {
    "move": re.compile(
        rf"1\) In the direction of my rotation, (\d+) degrees \((\w+)\), the difference to the "
        rf"target object is {DIFF}m\. I need to move further (\w+)\.\n"
        r"2\) There is no obstacle in front of me in recent images\.\n3\) (MoveAhead)"
    ),
    "done": re.compile(
        r"1\) My position and rotation are equal to the recommended one\.\n2\) I can see the "
        r"target (.+) in the image of the current state\.\n3\) (Done)"
    ),
    "rotate_zero_diff": re.compile(
        rf"1\) In the direction of my rotation, (\d+) degrees \((\w+)\), the difference to the "
        rf"recommended position is {DIFF}m\. Thus, I need to move in another direction, where "
        rf"the difference is {DIFF}m, and the rotation is (\d+) degrees\.\n"
        r"2\) Obstacles don't affect rotation\.\n3\) (\w+)"
    ),
    "rotate_obstacle": re.compile(
        rf"1\) In the direction of my rotation, (\d+) degrees \((\w+)\), the difference compared "
        rf"to the target object is {DIFF}m\.\n2\) There are obstacles in front of me, as shown "
        r"in current images\. I need to rotate in another direction\. In the other direction, "
        rf"the difference is {DIFF}m, and the rotation is (\d+) degrees\.\n3\) (\w+)"
    ),
    "rotate_view": re.compile(
        rf"1\) My position is the same as the recommended one: {POS}\. However, my rotation is "
        r"(\d+) degrees, facing (\w+)\. I need to adjust the rotation to center the target "
        r"within its field of view\.\n2\) Obstacles don't affect rotation\.\n3\) (\w+)"
    ),
    "no_cot": re.compile(r"(MoveAhead|RotateLeft|RotateRight|Done)"),
}
# Where a build may record the target's pixel count: per step, or per episode for its Done frame.
PIXEL_COLUMNS = ("target_pixels", "target_pixel_count", "n_target_pixels")
EPISODE_PIXEL_COLUMNS = ("done_target_pixels", "target_pixels")


def fmt(value: float) -> str:
    text = f"{value:.2f}"
    return "0.00" if text == "-0.00" else text


def fmt_pos(x: float, z: float) -> str:
    return f"({fmt(x)}, {fmt(z)})"


# ---------------------------------------------------------------------------------------------
# The world, read straight from the tables


@dataclass(frozen=True)
class Grid:
    origin_x: float
    origin_z: float
    cell: float
    reachable: frozenset[tuple[int, int]]

    def cell_of(self, x: float, z: float) -> tuple[int, int] | None:
        """The cell whose centre is (x, z), None when (x, z) is no cell centre."""
        fi = (x - self.origin_x) / self.cell
        fj = (z - self.origin_z) / self.cell
        i, j = round(fi), round(fj)
        if abs(fi - i) > 1e-4 or abs(fj - j) > 1e-4:
            return None
        return i, j

    def is_reachable(self, x: float, z: float) -> bool:
        cell = self.cell_of(x, z)
        return cell is not None and cell in self.reachable

    def ahead_clear(self, x: float, z: float, heading: int, step_m: float) -> bool:
        """Every cell a step of `step_m` along `heading` crosses is reachable."""
        cell = self.cell_of(x, z)
        if cell is None:
            return False
        di, dj, _ = HEADINGS[heading]
        n = max(1, round(step_m / self.cell))
        return all((cell[0] + k * di, cell[1] + k * dj) in self.reachable for k in range(1, n + 1))

    def around(self, x: float, z: float, radius: int = 3) -> str:
        """The grid near (x, z) as text, north up: '#' unreachable, '.' reachable, '@' here."""
        cell = self.cell_of(x, z) or (round((x - self.origin_x) / self.cell),
                                      round((z - self.origin_z) / self.cell))
        rows = []
        for j in range(cell[1] + radius, cell[1] - radius - 1, -1):
            row = ""
            for i in range(cell[0] - radius, cell[0] + radius + 1):
                row += "@" if (i, j) == cell else "." if (i, j) in self.reachable else "#"
            rows.append(row)
        return "\n".join(rows)


@dataclass(frozen=True)
class StepRow:
    step: int
    x: float
    z: float
    rotation: int
    action: str
    success: bool
    visible: bool
    image_sha: str
    image_path: str | None = None
    target_pixels: int | None = None
    flat_share: float | None = None  # Done steps: the share of the frame's commonest colour


@dataclass(frozen=True)
class EpisodeRow:
    episode_id: str
    house_id: str
    split: str
    target_type: str
    target_x: float
    target_z: float
    goal_x: float
    goal_z: float
    goal_rotation: int
    actions: tuple[str, ...]
    done_pixels: int | None = None
    target_object_id: str = ""


@dataclass
class Params:
    step_m: float = 0.25
    history_steps: int = 8
    history_images: int = 4
    moveahead_keep: float = 0.25
    min_target_pixels: int | None = None
    visibility_distance_m: float = 1.5

    @classmethod
    def load(cls, path: Path | None) -> Params:
        if path is None or not path.exists():
            return cls()
        raw = yaml.safe_load(path.read_text()) or {}
        return cls(
            step_m=float(raw.get("sim", {}).get("step_m", 0.25)),
            history_steps=int(raw.get("instruct", {}).get("history_steps", 8)),
            history_images=int(raw.get("instruct", {}).get("history_images", 4)),
            moveahead_keep=float(raw.get("postprocess", {}).get("moveahead_keep", 0.25)),
            min_target_pixels=raw.get("episodes", {}).get("min_target_pixels"),
            visibility_distance_m=float(raw.get("sim", {}).get("visibility_distance_m", 1.5)),
        )


@dataclass(frozen=True)
class HouseObject:
    """An object of a house, as its house_json states it (yaw: the way its front faces)."""

    name: str
    object_type: str
    x: float
    z: float
    yaw_deg: float
    size_x: float
    size_z: float

    def distance(self, x: float, z: float) -> float:
        """Floor distance from (x, z) to the object's bounding-box footprint (0 inside)."""
        yaw = math.radians(self.yaw_deg)
        dx, dz = x - self.x, z - self.z
        across = dx * math.cos(yaw) - dz * math.sin(yaw)  # along the object's right
        along = dx * math.sin(yaw) + dz * math.cos(yaw)  # along its front
        return math.hypot(max(abs(across) - self.size_x / 2, 0.0),
                          max(abs(along) - self.size_z / 2, 0.0))


@dataclass
class World:
    grids: dict[str, Grid]
    episodes: dict[str, EpisodeRow]
    steps: dict[str, list[StepRow]]  # by episode, in step order
    pixel_column: str | None = None
    # (house_id, object_id) -> object, for the episodes' targets; None: no houses table read
    targets: dict[tuple[str, str], HouseObject] | None = None
    # (episode, a frame's path) -> the sha256 of the frame's bytes, from the steps
    frames: dict[tuple[str, str], str] = field(init=False)

    def __post_init__(self) -> None:
        self.frames = {(episode, s.image_path): s.image_sha
                       for episode, rows in self.steps.items() for s in rows if s.image_path}

    def frame_sha(self, image: dict[str, Any], episode_id: str) -> str | None:
        """The sha256 of a sample's image: of its bytes, or, for a reference (no bytes), of the
        frame the steps of the sample's episode hold at its path (None: none there)."""
        if image.get("bytes") is not None:
            return sha(image["bytes"])
        return self.frames.get((episode_id, image.get("path") or ""))


def sha(data: bytes | None) -> str:
    return hashlib.sha256(data or b"").hexdigest()


def flat_share(data: bytes | None) -> float | None:
    """The share of the frame's pixels in its commonest colour (1.0: one flat colour)."""
    if not data:
        return None
    try:
        pixels = np.asarray(PILImage.open(io.BytesIO(data)).convert("RGB")).reshape(-1, 3)
    except OSError:
        return None
    _, counts = np.unique(pixels, axis=0, return_counts=True)
    return float(counts.max() / len(pixels))


def grids_from_table(table: Any) -> dict[str, Grid]:
    out = {}
    for row in table.to_pylist():
        cells = frozenset(zip(row["cells_i"], row["cells_j"], strict=True))
        out[row["house_id"]] = Grid(row["origin_x"], row["origin_z"], row["cell_size"], cells)
    return out


def episodes_from_table(table: Any) -> dict[str, EpisodeRow]:
    out = {}
    column = next((c for c in EPISODE_PIXEL_COLUMNS if c in table.column_names), None)
    for row in table.to_pylist():
        out[row["episode_id"]] = EpisodeRow(
            row["episode_id"], row["house_id"], row["split"], row["target_type"],
            row["target_position"]["x"], row["target_position"]["z"],
            row["goal"]["x"], row["goal"]["z"], row["goal"]["rotation"], tuple(row["actions"]),
            row[column] if column else None, row.get("target_object_id", ""),
        )
    return out


def steps_from_tables(tables: Iterable[Any]) -> tuple[dict[str, list[StepRow]], str | None]:
    steps: dict[str, list[StepRow]] = {}
    pixel_column = None
    for table in tables:
        names = set(table.column_names)
        column = next((c for c in PIXEL_COLUMNS if c in names), None)
        pixel_column = pixel_column or column
        for row in table.to_pylist():
            done = row["action"] == "Done"
            steps.setdefault(row["episode_id"], []).append(StepRow(
                row["step"], row["x"], row["z"], row["rotation"], row["action"],
                row["action_success"], row["target_visible"], sha(row["image"]["bytes"]),
                row["image"].get("path"), row.get(column) if column else None,
                flat_share(row["image"]["bytes"]) if done else None,
            ))
    for rows in steps.values():
        rows.sort(key=lambda s: s.step)
    return steps, pixel_column


def targets_from_houses(rows: Iterable[dict[str, Any]], episodes: dict[str, EpisodeRow]
                        ) -> dict[tuple[str, str], HouseObject]:
    """The episodes' target objects, from rows with `house_id` and `house_json`."""
    wanted: dict[str, set[str]] = {}
    for e in episodes.values():
        wanted.setdefault(e.house_id, set()).add(e.target_object_id)
    out = {}
    for row in rows:
        ids = wanted.get(row["house_id"])
        if not ids:
            continue
        for obj in json.loads(row["house_json"]).get("objects", []):
            if obj.get("id") in ids:
                out[(row["house_id"], obj["id"])] = HouseObject(
                    obj.get("name", ""), obj.get("object_type", ""), obj["position"]["x"],
                    obj["position"]["z"], obj.get("yaw_deg", 0), obj["size"]["x"],
                    obj["size"]["z"])
    return out


def read_frames(artifacts: Path, wanted: Iterable[tuple[str, str]]
                ) -> dict[tuple[str, str], bytes]:
    """The bytes of the steps' frames at `wanted` ((episode, path) pairs; those the steps
    hold), read from the steps shards a batch at a time."""
    wanted = set(wanted)
    out: dict[tuple[str, str], bytes] = {}
    for shard in sorted((artifacts / "episodes" / "steps").glob("*.parquet")):
        for batch in pq.ParquetFile(shard).iter_batches(batch_size=256,
                                                        columns=["episode_id", "image"]):
            for row in batch.to_pylist():
                key = (row["episode_id"], row["image"]["path"])
                if key in wanted:
                    out[key] = row["image"]["bytes"]
    return out


def load_world(artifacts: Path) -> World:
    shards = sorted((artifacts / "episodes" / "steps").glob("*.parquet"))
    steps, pixel_column = steps_from_tables(pq.read_table(p) for p in shards)
    episodes = episodes_from_table(pq.read_table(artifacts / "episodes" / "episodes.parquet"))
    houses = artifacts / "houses" / "houses.parquet"
    targets = None
    if houses.exists():
        rows = (r for b in pq.ParquetFile(houses).iter_batches(
            batch_size=64, columns=["house_id", "house_json"]) for r in b.to_pylist())
        targets = targets_from_houses(rows, episodes)
    return World(grids_from_table(pq.read_table(artifacts / "grid" / "grids.parquet")),
                 episodes, steps, pixel_column, targets)


# ---------------------------------------------------------------------------------------------
# Claims and their tally


@dataclass(frozen=True)
class Claim:
    kind: str
    ok: bool
    item: str  # the sample (or episode) id
    detail: str = ""


@dataclass
class KindCount:
    claims: int = 0
    false: int = 0
    examples: list[dict[str, str]] = field(default_factory=list)


@dataclass
class Report:
    """sections: section ("instruct", "postprocess", "episodes") -> claim kind -> counts."""

    sections: dict[str, dict[str, KindCount]] = field(default_factory=dict)
    notes: list[str] = field(default_factory=list)

    def add(self, section: str, claims: Iterable[Claim]) -> None:
        kinds = self.sections.setdefault(section, {})
        for claim in claims:
            count = kinds.setdefault(claim.kind, KindCount())
            count.claims += 1
            if not claim.ok:
                count.false += 1
                if len(count.examples) < MAX_EXAMPLES:
                    count.examples.append({"item": claim.item, "detail": claim.detail})

    def count(self, section: str, kind: str) -> KindCount:
        return self.sections.get(section, {}).get(kind, KindCount())

    @property
    def false_total(self) -> int:
        return sum(c.false for kinds in self.sections.values() for c in kinds.values())

    @property
    def claims_total(self) -> int:
        return sum(c.claims for kinds in self.sections.values() for c in kinds.values())

    def lines(self) -> list[str]:
        out = [f"{section} {kind}: {c.claims} claims, {c.false} false"
               for section, kinds in self.sections.items() for kind, c in sorted(kinds.items())]
        out += [f"note: {n}" for n in self.notes]
        out.append(f"total: {self.claims_total} claims, {self.false_total} false")
        return out

    def to_json(self) -> dict[str, Any]:
        return {
            "claims_total": self.claims_total, "false_total": self.false_total,
            "notes": self.notes,
            "sections": {
                section: {kind: {"claims": c.claims, "false": c.false, "examples": c.examples}
                          for kind, c in sorted(kinds.items())}
                for section, kinds in self.sections.items()
            },
        }


# ---------------------------------------------------------------------------------------------
# One sample


def diff(heading: int, x: float, z: float, gx: float, gz: float) -> float:
    """How far the goal still lies ahead along `heading` (negative: behind)."""
    di, dj, _ = HEADINGS[heading]
    return round((gx - x) * di + (gz - z) * dj, 6)


def diff_text_ok(text: str, heading: int, x: float, z: float, gx: float, gz: float) -> bool:
    """A printed difference: the number, or an equation on the heading's axis that holds."""
    value = diff(heading, x, z, gx, gz)
    if " = " not in text:
        return text == fmt(value)
    left, result = text.split(" = ")
    minuend, subtrahend = left.split(" - ")
    di, dj, _ = HEADINGS[heading]
    agent, goal = (x, gx) if di else (z, gz)
    want = (goal, agent) if di + dj > 0 else (agent, goal)
    return (minuend, subtrahend, result) == (fmt(want[0]), fmt(want[1]), fmt(value))


def heading_after(heading: int, action: str) -> int:
    return (heading + (90 if action == "RotateRight" else -90)) % 360


def end_of_turns(steps: Sequence[StepRow], index: int) -> tuple[int, int]:
    """(heading, index of the first non-turn step) of the run of turns starting at `index`."""
    heading, k = steps[index].rotation, index
    while k < len(steps) and steps[k].action in ROTATIONS:
        heading = heading_after(heading, steps[k].action)
        k += 1
    return heading, k


def next_pose_ok(steps: Sequence[StepRow], index: int, step_m: float) -> bool:
    """The next step's pose is where this step's action takes the agent (Done ends it)."""
    s = steps[index]
    if s.action == "Done":
        return index == len(steps) - 1
    if index + 1 >= len(steps):
        return False
    n = steps[index + 1]
    if s.action == "MoveAhead":
        di, dj, _ = HEADINGS[s.rotation]
        return (abs(n.x - s.x - di * step_m) < EPS and abs(n.z - s.z - dj * step_m) < EPS
                and n.rotation == s.rotation)
    return (abs(n.x - s.x) < EPS and abs(n.z - s.z) < EPS
            and n.rotation == heading_after(s.rotation, s.action))


def text_of(message: dict[str, Any]) -> str:
    return "".join(p["text"] or "" if p["type"] == "text" else IMAGE for p in message["content"])


@dataclass
class Context:
    """Everything one sample's claims are checked against."""

    sample: dict[str, Any]
    episode: EpisodeRow
    steps: list[StepRow]
    index: int
    grid: Grid
    params: Params
    frame_sha: Callable[[dict[str, Any], str], str | None]

    @property
    def step(self) -> StepRow:
        return self.steps[self.index]

    def claim(self, kind: str, ok: bool, detail: str = "") -> Claim:
        s = self.step
        where = (f"at ({fmt(s.x)}, {fmt(s.z)}) facing {s.rotation}, goal "
                 f"({fmt(self.episode.goal_x)}, {fmt(self.episode.goal_z)}) "
                 f"{self.episode.goal_rotation}")
        return Claim(kind, bool(ok), self.sample["sample_id"], f"{detail} [{where}]" if detail
                     else where)

    def diff(self, heading: int) -> float:
        e = self.episode
        return diff(heading, self.step.x, self.step.z, e.goal_x, e.goal_z)

    def diff_ok(self, text: str, heading: int) -> bool:
        e = self.episode
        return diff_text_ok(text, heading, self.step.x, self.step.z, e.goal_x, e.goal_z)

    def ahead_clear(self) -> bool:
        s = self.step
        return self.grid.ahead_clear(s.x, s.z, s.rotation, self.params.step_m)


def check_user(ctx: Context, text: str) -> Iterator[Claim]:
    s, e, p = ctx.step, ctx.episode, ctx.params
    intro = INTRO.search(text)
    yield ctx.claim("intro", intro is not None and float(intro[1]) == p.step_m
                    and intro[2] == "90", f"intro {intro[0] if intro else 'missing'!r}")
    info = INFO.search(text)
    if info is None:
        yield ctx.claim("parse", False, "episode information not recognised")
        return
    (obj, tx, tz, gx, gz, grot, ax, az, arot, gold) = info.groups()
    yield ctx.claim("target", obj == e.target_type and (tx, tz) == (fmt(e.target_x),
                    fmt(e.target_z)), f"find a {obj} at ({tx}, {tz})")
    yield ctx.claim("goal", (gx, gz, int(grot)) == (fmt(e.goal_x), fmt(e.goal_z),
                    e.goal_rotation) and ctx.grid.is_reachable(e.goal_x, e.goal_z),
                    f"recommended ({gx}, {gz}) rotation {grot}")
    yield ctx.claim("position", (ax, az) == (fmt(s.x), fmt(s.z))
                    and ctx.grid.is_reachable(s.x, s.z), f"currently at ({ax}, {az})")
    yield ctx.claim("rotation", int(arot) == s.rotation, f"rotation {arot}")
    if gold is not None:
        yield ctx.claim("difference", ctx.diff_ok(gold, s.rotation), f"gold difference {gold}")
    yield from check_history(ctx, text)


def check_history(ctx: Context, text: str) -> Iterator[Claim]:
    p = ctx.params
    start = text.find(HISTORY_HEADER)
    if start < 0:
        yield ctx.claim("parse", False, "no history")
        return
    block = text[start + len(HISTORY_HEADER):].split("\n\n")[0]
    window = ctx.steps[max(0, ctx.index - p.history_steps): ctx.index + 1]
    lines = block.split("\n")
    problems = []
    if len(lines) != len(window):
        problems.append(f"{len(lines)} history lines, want {len(window)}")
    with_image = []
    for k, (line, s) in enumerate(zip(lines, window, strict=False)):
        m = HISTORY_LINE.fullmatch(line)
        if m is None:
            problems.append(f"line {k} not recognised: {line!r}")
            continue
        x, z, rot, image, action = m.groups()
        last = k == len(window) - 1
        want_action = None if last else s.action
        if (x, z, int(rot), action) != (fmt(s.x), fmt(s.z), s.rotation, want_action):
            problems.append(f"line {k} {line!r} but step {s.step} is ({fmt(s.x)}, {fmt(s.z)}) "
                            f"{s.rotation} {want_action}")
        if image:
            with_image.append(s)
    n_images = min(p.history_images, len(window))
    if [s.step for s in with_image] != [s.step for s in window[len(window) - n_images:]]:
        problems.append(f"frames at steps {[s.step for s in with_image]}, want the last "
                        f"{n_images}")
    yield ctx.claim("history", not problems, "; ".join(problems[:3]))
    images = [ctx.frame_sha(im, ctx.episode.episode_id) for im in ctx.sample["images"]]
    want = [s.image_sha for s in with_image]
    paths_ok = [im.get("path") for im in ctx.sample["images"]] == [s.image_path
                                                                  for s in with_image]
    missing = [im.get("path") for im, h in zip(ctx.sample["images"], images, strict=True)
               if h is None]
    placeholders = text.count(IMAGE)
    yield ctx.claim("images", images == want and paths_ok and placeholders == len(images),
                    f"{len(images)} images, {placeholders} placeholders; "
                    f"{sum(a != b for a, b in zip(images, want, strict=False))} differ from "
                    f"the frames of steps {[s.step for s in with_image]}"
                    + ("" if paths_ok else "; their paths differ")
                    + (f"; no frame in the steps at {missing}" if missing else ""))


def check_response(ctx: Context, text: str) -> Iterator[Claim]:
    shape, m = next(((k, r.fullmatch(text)) for k, r in RESPONSES.items() if r.fullmatch(text)),
                    (None, None))
    if m is None:
        yield ctx.claim("parse", False, f"response not recognised: {text[:80]!r}")
        return
    s = ctx.step
    action = m.groups()[-1]
    yield ctx.claim("scenario", ctx.sample["scenario"] == shape or shape == "no_cot",
                    f"labelled {ctx.sample['scenario']}, written as {shape}")
    yield ctx.claim("action", action == s.action == ctx.sample["action"] and s.success
                    and next_pose_ok(ctx.steps, ctx.index, ctx.params.step_m),
                    f"says {action}, sample {ctx.sample['action']}, step took {s.action} "
                    f"(success {s.success})")
    if shape in ("move", "rotate_zero_diff", "rotate_obstacle"):
        deg, name, stated = int(m[1]), m[2], m[3]
        further = m[4] if shape == "move" else name
        yield ctx.claim("facing", deg == s.rotation and name == further
                        == HEADINGS.get(deg, (0, 0, "?"))[2], f"{deg} degrees ({name})")
        yield ctx.claim("difference", ctx.diff_ok(stated, s.rotation),
                        f"says {stated}, is {fmt(ctx.diff(s.rotation))}")
    if shape == "move":
        yield from check_move(ctx)
    elif shape in ("rotate_zero_diff", "rotate_obstacle"):
        yield from check_turn(ctx, shape, m[4], int(m[5]))
    elif shape == "rotate_view":
        yield from check_view(ctx, m)
    elif shape == "done":
        yield from check_done(ctx, m[1])


def check_move(ctx: Context) -> Iterator[Claim]:
    d = ctx.diff(ctx.step.rotation)
    yield ctx.claim("move_goal_ahead", d > EPS, f"difference {fmt(d)}")
    yield ctx.claim("move_ahead_clear", ctx.ahead_clear(),
                    "the cell ahead is not reachable\n" + ctx.grid.around(ctx.step.x, ctx.step.z))


def check_turn(ctx: Context, shape: str, other_text: str, other_rot: int) -> Iterator[Claim]:
    s = ctx.step
    d = ctx.diff(s.rotation)
    if shape == "rotate_zero_diff":
        yield ctx.claim("zero_difference", abs(d) < EPS, f"difference {d}")
    else:
        clear = ctx.ahead_clear()
        yield ctx.claim("obstacle_ahead", not clear,
                        "the cell ahead is reachable\n" + ctx.grid.around(s.x, s.z))
        yield ctx.claim("obstacle_goal_ahead", d > EPS, f"difference {fmt(d)}")
    heading, after = end_of_turns(ctx.steps, ctx.index)
    yield ctx.claim("other_direction", other_rot == heading and ctx.diff_ok(other_text, heading),
                    f"says {other_text}m at {other_rot}; the turns end at {heading} with "
                    f"{fmt(ctx.diff(heading))}m")
    yield ctx.claim("other_goal_ahead", ctx.diff(other_rot % 360) > EPS
                    if other_rot in HEADINGS else False,
                    f"other direction {other_rot}: difference {other_text}")


def check_view(ctx: Context, m: re.Match[str]) -> Iterator[Claim]:
    s, e = ctx.step, ctx.episode
    gx, gz, deg, name = m[1], m[2], int(m[3]), m[4]
    yield ctx.claim("facing", deg == s.rotation and name == HEADINGS.get(deg, (0, 0, "?"))[2],
                    f"{deg} degrees ({name})")
    at_goal = abs(s.x - e.goal_x) < EPS and abs(s.z - e.goal_z) < EPS
    yield ctx.claim("view_at_goal", at_goal and (gx, gz) == (fmt(e.goal_x), fmt(e.goal_z)),
                    f"says the recommended position is ({gx}, {gz})")
    _, after = end_of_turns(ctx.steps, ctx.index)
    ends_done = after < len(ctx.steps) and ctx.steps[after].action == "Done"
    yield ctx.claim("view_last_turns", ends_done, "the turns are not followed by Done")


def check_done(ctx: Context, obj: str) -> Iterator[Claim]:
    s, e = ctx.step, ctx.episode
    at_goal = (abs(s.x - e.goal_x) < EPS and abs(s.z - e.goal_z) < EPS
               and s.rotation == e.goal_rotation)
    yield ctx.claim("done_at_goal", at_goal, "the pose is not the recommended one")
    yield ctx.claim("done_visible", s.visible and obj == e.target_type,
                    f"target {obj!r} visible {s.visible}")
    yield ctx.claim("done_frame_not_blank", s.flat_share is None or s.flat_share < BLANK_SHARE,
                    f"{100 * (s.flat_share or 0):.1f}% of the Done frame is one colour")


def check_sample(sample: dict[str, Any], world: World, params: Params) -> list[Claim]:
    sid = sample["sample_id"]
    episode = world.episodes.get(sample["episode_id"])
    steps = world.steps.get(sample["episode_id"], [])
    index = next((k for k, s in enumerate(steps) if s.step == sample["step"]), None)
    if episode is None or index is None or episode.house_id not in world.grids:
        return [Claim("parse", False, sid, "no episode, step or grid for this sample")]
    ctx = Context(sample, episode, steps, index, world.grids[episode.house_id], params,
                  world.frame_sha)
    users = [m for m in sample["messages"] if m["role"] == "user"]
    answers = [m for m in sample["messages"] if m["role"] == "assistant"]
    if len(users) != 1 or len(answers) != 1:
        return [ctx.claim("parse", False, f"{len(users)} user, {len(answers)} assistant turns")]
    return [*check_user(ctx, text_of(users[0])), *check_response(ctx, text_of(answers[0]))]


# ---------------------------------------------------------------------------------------------
# Episodes and post-processing


def moveahead_numbers(world: World) -> dict[tuple[str, int], int]:
    """(episode, step) of every MoveAhead -> its number k in the episode, counted from 1."""
    out = {}
    for episode_id, steps in world.steps.items():
        k = 0
        for s in steps:
            if s.action == "MoveAhead":
                k += 1
                out[(episode_id, s.step)] = k
    return out


def keeps_moveahead(k: int, keep: float) -> bool:
    if keep <= 0:
        return False
    return (k - 1) % round(1 / keep) == 0


def check_postprocess(instruct: list[dict[str, Any]], post: list[dict[str, Any]],
                      rejected: dict[str, str], world: World, params: Params) -> list[Claim]:
    numbers = moveahead_numbers(world)
    kept = {s["sample_id"]: s for s in post}
    claims = []
    for s in instruct:
        sid = s["sample_id"]
        downsampled = s["split"] == "train" and s["action"] == "MoveAhead"
        k = numbers.get((s["episode_id"], s["step"]), 0)
        should_keep = not downsampled or keeps_moveahead(k, params.moveahead_keep)
        if sid in kept:
            if downsampled:
                claims.append(Claim("post_moveahead_rule", should_keep, sid,
                                    f"kept MoveAhead number {k} of its episode"))
            same = (kept[sid]["input_hash"] == s["input_hash"]
                    and kept[sid]["messages"] == s["messages"])
            claims.append(Claim("post_unchanged", same, sid, "differs from the instruct sample"))
        else:
            why = rejected.get(sid)
            claims.append(Claim("post_dropped_accounted", why is not None or not should_keep, sid,
                                f"dropped ({s['action']}, MoveAhead number {k}) with no reason"))
    extra = set(kept) - {s["sample_id"] for s in instruct}
    claims += [Claim("post_unchanged", False, sid, "not an instruct sample") for sid in extra]
    return claims


def check_episodes(world: World, params: Params) -> tuple[list[Claim], list[str]]:
    claims, notes = [], []
    for episode_id, e in world.episodes.items():
        steps = world.steps.get(episode_id, [])
        claims.append(Claim("episode_actions", tuple(s.action for s in steps) == e.actions
                            and [s.step for s in steps] == list(range(len(steps))), episode_id,
                            "the steps' actions differ from the episode's"))
        if world.targets is not None:
            claims += check_target(e, world.targets.get((e.house_id, e.target_object_id)),
                                   params)
    if params.min_target_pixels is None:
        return claims, notes
    episode_column = any(e.done_pixels is not None for e in world.episodes.values())
    if world.pixel_column is None and not episode_column:
        notes.append("episodes.min_target_pixels is set but neither the steps "
                     f"({', '.join(PIXEL_COLUMNS)}) nor the episodes "
                     f"({', '.join(EPISODE_PIXEL_COLUMNS)}) carry a pixel count: the Done "
                     "frames' target area is unchecked")
        return claims, notes
    for episode_id, steps in world.steps.items():
        for s in steps:
            if s.action != "Done":
                continue
            pixels = s.target_pixels if world.pixel_column else None
            if pixels is None and episode_id in world.episodes:
                pixels = world.episodes[episode_id].done_pixels
            claims.append(Claim("done_target_pixels", pixels is not None
                                and pixels >= params.min_target_pixels, episode_id,
                                f"{pixels} target pixels at Done, want {params.min_target_pixels}"))
    return claims, notes


def check_target(e: EpisodeRow, obj: HouseObject | None, params: Params) -> list[Claim]:
    """"Find a <target_type> at <target_position>": the house has it there; the recommended
    position is within the visibility distance of it."""
    if obj is None:
        return [Claim("target_in_house", False, e.episode_id,
                      f"no object {e.target_object_id!r} in {e.house_id}")]
    there = abs(obj.x - e.target_x) < 1e-4 and abs(obj.z - e.target_z) < 1e-4
    named = e.target_type in (obj.name, obj.object_type)
    distance = obj.distance(e.goal_x, e.goal_z)
    return [
        Claim("target_in_house", there and named, e.episode_id,
              f"{e.target_type!r} at ({fmt(e.target_x)}, {fmt(e.target_z)}); the house has "
              f"{obj.name!r} ({obj.object_type}) at ({fmt(obj.x)}, {fmt(obj.z)})"),
        Claim("goal_in_range", distance <= params.visibility_distance_m + EPS, e.episode_id,
              f"the recommended position is {distance:.2f} m from the target"),
    ]


def check_llava(entries: list[dict[str, Any]], samples: list[dict[str, Any]]) -> list[Claim]:
    """The LLaVA files say what samples.parquet says: the same turns, the same frames in order,
    each entry naming its sample's split and, read from a file (`file`), in `<split>.json`."""
    by_id = {s["sample_id"]: s for s in samples}
    claims = []
    for entry in entries:
        sid = entry.get("id", "?")
        s = by_id.pop(sid, None)
        if s is None:
            claims.append(Claim("llava", False, sid, "no such sample"))
            continue
        turns = [(t["from"], t["value"]) for t in entry.get("conversations", [])]
        want = [("human" if m["role"] == "user" else "gpt", text_of(m)) for m in s["messages"]]
        paths = [im["path"] for im in s["image_paths"]]
        image = entry.get("image", [])
        image = [image] if isinstance(image, str) else image
        claims.append(Claim("llava", turns == want and image == paths, sid,
                            "turns or frames differ from the sample"))
        claims.append(Claim("llava_split", entry.get("split") == s["split"], sid,
                            f"says split {entry.get('split')!r}, the sample is {s['split']!r}"))
        if "file" in entry:
            claims.append(Claim("llava_split", entry["file"] == f"{s['split']}.json", sid,
                                f"a {s['split']} sample in {entry['file']}"))
    claims += [Claim("llava", False, sid, "missing from the LLaVA files") for sid in by_id]
    return claims


def check_published(rows: Iterable[dict[str, Any]], source: list[dict[str, Any]],
                    world: World) -> list[Claim]:
    """The published rows of a config are its source samples (`source`, without frames), each
    once, with the bytes of the steps' frames embedded at the paths the samples name."""
    by_id = {s["sample_id"]: s for s in source}
    claims = []
    for row in rows:
        sid = row["sample_id"]
        s = by_id.pop(sid, None)
        paths = [im.get("path") for im in row["images"]]
        same = s is not None and (row["messages"], row["input_hash"], paths) == (
            s["messages"], s["input_hash"], [im["path"] for im in s["image_paths"]])
        claims.append(Claim("published_rows", same, sid, "not a sample of the source, or once "
                            "more" if s is None else "differs from its sample"))
        stored = [world.frames.get((row["episode_id"], p or "")) for p in paths]
        wrong = [p for im, p, h in zip(row["images"], paths, stored, strict=True)
                 if im.get("bytes") is None or h is None or sha(im["bytes"]) != h]
        claims.append(Claim("published_frames", not wrong, sid,
                            f"frames without the bytes of the steps' frame: {wrong[:3]}"))
    claims += [Claim("published_rows", False, sid, "missing from the published config")
               for sid in by_id]
    return claims


# ---------------------------------------------------------------------------------------------
# Entry points

SAMPLE_COLUMNS = ["sample_id", "episode_id", "step", "split", "action", "scenario", "messages",
                  "images", "input_hash"]


def read_samples(path: Path, batch_size: int = 512) -> Iterator[dict[str, Any]]:
    for batch in pq.ParquetFile(path).iter_batches(batch_size=batch_size,
                                                   columns=SAMPLE_COLUMNS):
        yield from batch.to_pylist()


def card_filters(root: Path, config: str) -> Any:
    """The `filters` of the config's entry in the card's front matter (README.md), which
    `datasets`' Parquet builder applies to the rows of its files; None when there are none."""
    card = root / "README.md"
    if not card.is_file() or not card.read_text().startswith("---\n"):
        return None
    meta = yaml.safe_load(card.read_text().split("---\n")[1]) or {}
    entry = next((c for c in meta.get("configs", []) if c.get("config_name") == config), {})
    return entry.get("filters")


def read_filtered(path: Path, filters: Any, batch_size: int) -> Iterator[dict[str, Any]]:
    """The rows of a Parquet file that `filters` (pyarrow's list form, as the card holds it)
    keeps, as `datasets` reads them."""
    expression = pq.filters_to_expression(filters)
    for batch in ds.dataset(str(path), format="parquet").to_batches(
            columns=SAMPLE_COLUMNS, filter=expression, batch_size=batch_size):
        yield from batch.to_pylist()


def read_published(artifacts: Path, config: str) -> Iterator[dict[str, Any]] | None:
    """The rows of a published config (artifacts/publish/data/<config>/, and the files of
    another config it shares a split with, as manifest.json lists them, filtered as the card's
    `filters` for it say), None when not published; a few rows at a time, each carrying its
    frames."""
    root = artifacts / "publish"
    shards = sorted((root / "data" / config).glob("*.parquet"))
    if (root / "manifest.json").is_file():
        files = json.loads((root / "manifest.json").read_text())["files"]
        shards = sorted(root / f["path"] for f in files if f["path"].endswith(".parquet")
                        and config in [f.get("config"), *f.get("shared_with", [])])
    if not shards:
        return None
    filters = card_filters(root, config)
    if filters is not None:
        return (row for shard in shards for row in read_filtered(shard, filters, 32))
    return (row for shard in shards for row in read_samples(shard, batch_size=32))


def check_samples(samples: Iterable[dict[str, Any]], world: World, params: Params,
                  report: Report, section: str) -> list[dict[str, Any]]:
    """Checks every sample; returns them without their frames (for the postprocess check)."""
    light = []
    for sample in samples:
        report.add(section, check_sample(sample, world, params))
        row = {k: v for k, v in sample.items() if k != "images"}
        row["image_paths"] = [{"path": im.get("path")} for im in sample["images"]]
        light.append(row)
    return light


def check(artifacts: Path, params_path: Path | None = None) -> Report:
    """Every claim of artifacts/instruct and artifacts/postprocess, against the world built.
    `params_path` defaults to the params.yaml beside `artifacts`."""
    artifacts = Path(artifacts)
    params = Params.load(params_path or artifacts.parent / "params.yaml")
    world = load_world(artifacts)
    report = Report()
    episode_claims, notes = check_episodes(world, params)
    report.add("episodes", episode_claims)
    report.notes += notes
    instruct = check_samples(read_samples(artifacts / "instruct" / "samples.parquet"), world,
                             params, report, "instruct")
    llava_dir = artifacts / "instruct" / "llava"
    if llava_dir.is_dir():
        entries = [{**entry, "file": path.name} for path in sorted(llava_dir.glob("*.json"))
                   for entry in json.loads(path.read_text())]
        report.add("instruct", check_llava(entries, instruct))
    post_path = artifacts / "postprocess" / "samples.parquet"
    if post_path.exists():
        post = check_samples(read_samples(post_path), world, params, report, "postprocess")
        rejected_path = artifacts / "postprocess" / "rejected.parquet"
        rejected = ({r["item_id"]: r["reason"] for r in pq.read_table(rejected_path).to_pylist()}
                    if rejected_path.exists() else {})
        report.add("postprocess", check_postprocess(instruct, post, rejected, world, params))
    else:
        post = None
        report.notes.append(f"{post_path}: missing, post-processing unchecked")
    for config, source in (("sft", post), ("sft_full", instruct)):
        rows = read_published(artifacts, config)
        if rows is None or source is None:
            report.notes.append(f"{artifacts / 'publish'}: no {config} config, unchecked")
            continue
        report.add("publish", check_published(rows, source, world))
    return report


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m tests.truth.checker", description=__doc__
                                     .split("\n\n")[0])
    parser.add_argument("artifacts", type=Path, help="the artifacts directory of a build")
    parser.add_argument("--params", type=Path, default=None,
                        help="the params.yaml of the build (default: beside ARTIFACTS)")
    parser.add_argument("--json", type=Path, default=None,
                        help="write counts and examples of false claims here ('-': stdout)")
    args = parser.parse_args(argv)
    for needed in ("grid/grids.parquet", "episodes/episodes.parquet", "instruct/samples.parquet"):
        if not (args.artifacts / needed).exists():
            print(f"truth checker: {args.artifacts / needed}: missing", file=sys.stderr)
            return 2
    report = check(args.artifacts, args.params)
    print("\n".join(report.lines()))
    if args.json is not None:
        text = json.dumps(report.to_json(), indent=2)
        if str(args.json) == "-":
            print(text)
        else:
            args.json.write_text(text + "\n")
    return 1 if report.false_total else 0


if __name__ == "__main__":
    raise SystemExit(main())
