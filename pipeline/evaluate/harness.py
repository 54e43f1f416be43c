"""Run agents on episodes in the simulator and score them.

Per house, the world is built once and every agent runs all of that house's episodes in
lockstep: at each tick every unfinished episode gets an observation and the agent decides all
of them at once. An observation carries the agent's pose and its last action's outcome; for an
agent that sees, also the instruction the `instruct` stage writes for a training sample (the
last `instruct.history_steps` steps of the agent's own trajectory, frames for the last
`instruct.history_images` states, the current one included) with the current frame.

An episode ends when the agent says Done, after `eval.max_steps` decisions, or after
`eval.unparsable_limit` unparsable answers in a row. An unparsable answer is a no-op: the
agent stays where it is, the step counts towards the limit and the agent's action count, and
the next observation shows the same state again (the history lists only actions taken).
Success: the target is visible in the final frame and within the visibility distance
(`Camera.is_visible`), and, with `eval.require_done`, the agent said Done.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import partial
from pathlib import Path

import cv2
import numpy as np
import pyarrow.parquet as pq

from pipeline.config import Params
from pipeline.evaluate.agents import (
    AGENTS,
    Agent,
    Decision,
    EvalError,
    Observation,
    Policy,
    make_agent,
)
from pipeline.evaluate.metrics import sel, spl, summarise
from pipeline.execution import map_ordered
from pipeline.grid import ReachableGrid
from pipeline.instruct.build import SampleBuilder
from pipeline.parquet import RecordFileError, check_schema, iter_records, write_records
from pipeline.paths import Artifacts, RunAssets
from pipeline.planning import DONE, MOVE
from pipeline.progress import write_metrics
from pipeline.sim import Agent as SimAgent
from pipeline.sim import Camera, World
from pipeline.sim.world import SceneMeshLike
from schemas.base import Image
from schemas.episode import Episode, Pose, Step
from schemas.eval import EvalEpisode
from schemas.grid import GridRecord
from schemas.house import House, HouseRow

UNPARSABLE = "Unparsable"
ANSWER_CHARS = 300


@dataclass(frozen=True)
class HouseTask:
    """One house's work: its world is built once for all of its episodes and agents."""

    house: HouseRow
    grid: GridRecord
    episodes: list[Episode]


def encode_png(rgb: np.ndarray) -> bytes:
    ok, buf = cv2.imencode(".png", np.ascontiguousarray(rgb[..., ::-1]))
    if not ok:
        raise RuntimeError("encode_png: OpenCV could not encode the frame")
    return buf.tobytes()


class EpisodeRun:
    """One agent's attempt at one episode."""

    def __init__(self, episode: Episode, sim_agent: SimAgent, policy: Policy,
                 params: Params) -> None:
        self.episode = episode
        self.sim = sim_agent
        self.policy = policy
        self.params = params
        self.history: list[Step] = []  # the states the agent acted from, with its actions
        self.actions: list[str] = []
        self.trajectory: list[Pose] = [sim_agent.pose]
        self.start_visible = sim_agent.is_visible(episode.target_object_id)
        self.unparsable_answers: list[str] = []
        self.unparsable_in_a_row = 0
        self.last_action: str | None = None
        self.last_success = True
        self.n_failed_moves = 0
        self.n_moves = 0
        self.end_reason: str | None = None
        self._current: Step | None = None

    @property
    def finished(self) -> bool:
        return self.end_reason is not None

    def observe(self, builder: SampleBuilder | None) -> Observation:
        pose = self.sim.pose
        obs = Observation(step=len(self.actions), pose=pose, last_action=self.last_action,
                          last_success=self.last_success)
        if builder is None:
            return obs
        frame = self.sim.observe(with_segmentation=True)
        self._current = Step(
            episode_id=self.episode.episode_id, house_id=self.episode.house_id,
            split=self.episode.split, step=len(self.history), x=pose.x, z=pose.z,
            rotation=pose.rotation,
            action="",  # not decided yet; SampleBuilder.user_turn prints no current action
            action_success=True, target_visible=self.sim.is_visible(
                self.episode.target_object_id),
            image=Image(bytes=encode_png(frame.rgb)),
        )
        steps = [*self.history, self._current]
        parts, images = builder.user_turn(self.episode, steps, len(steps) - 1)
        return Observation(step=obs.step, pose=pose, last_action=self.last_action,
                           last_success=self.last_success, parts=parts, images=images)

    def apply(self, decision: Decision) -> None:
        action = decision.action
        if action is None:
            self._no_op(decision.answer)
        else:
            self._take(action)
        self.trajectory.append(self.sim.pose)
        if self.end_reason is None and len(self.actions) >= self.params.eval.max_steps:
            self.end_reason = "max_steps"

    def _no_op(self, answer: str | None) -> None:
        self.actions.append(UNPARSABLE)
        self.unparsable_answers.append((answer or "")[:ANSWER_CHARS])
        self.unparsable_in_a_row += 1
        self.last_action, self.last_success = None, False
        if self.unparsable_in_a_row >= self.params.eval.unparsable_limit:
            self.end_reason = "unparsable"

    def _take(self, action: str) -> None:
        result = self.sim.step(action)
        self.actions.append(action)
        self.unparsable_in_a_row = 0
        self.last_action, self.last_success = action, result.success
        if action == MOVE:
            self.n_moves += int(result.success)
            self.n_failed_moves += int(not result.success)
        if self._current is not None:
            self.history.append(self._current.model_copy(
                update={"action": action, "action_success": result.success}))
            self._forget_old_frames()
            self._current = None
        if action == DONE:
            self.end_reason = "done"

    def _forget_old_frames(self) -> None:
        """Only the last `history_images` states are shown with frames: drop older bytes."""
        old = len(self.history) - self.params.instruct.history_images - 1
        if old >= 0 and self.history[old].image.bytes is not None:
            self.history[old] = self.history[old].model_copy(update={"image": Image()})

    def result(self, agent: str, camera: Camera, category: str) -> EvalEpisode:
        ep = self.episode
        pose = self.sim.pose
        visible = camera.is_visible(ep.target_object_id, pose)
        success = visible and (self.end_reason == "done" or not self.params.eval.require_done)
        agent_actions = sum(a != DONE for a in self.actions)
        gt_actions = sum(a != DONE for a in ep.actions)
        agent_path_m = self.n_moves * self.params.sim.step_m
        return EvalEpisode(
            agent=agent, episode_id=ep.episode_id, house_id=ep.house_id, split=ep.split,
            scene_type=ep.scene_type, category=category, target_object_id=ep.target_object_id,
            target_type=ep.target_type, success=success,
            spl=spl(success, ep.shortest_path_length_m, agent_path_m),
            sel=sel(success, gt_actions, agent_actions),
            agent_actions=agent_actions, gt_actions=gt_actions, agent_path_m=agent_path_m,
            shortest_path_length_m=ep.shortest_path_length_m,
            n_failed_moves=self.n_failed_moves, n_unparsable=len(self.unparsable_answers),
            final_pose=pose,
            final_distance_m=round(camera.distance(ep.target_object_id, pose.x, pose.z), 6),
            target_visible=visible, start_visible=self.start_visible,
            end_reason=self.end_reason or "max_steps", actions=self.actions,
            trajectory=self.trajectory, unparsable_answers=self.unparsable_answers,
        )


def run_agent(agent: Agent, world: World, camera: Camera, grid: ReachableGrid,
              episodes: Sequence[Episode], params: Params) -> list[EvalEpisode]:
    """One agent on every episode of one house's world, all episodes in lockstep."""
    builder = None
    if agent.sees:
        builder = SampleBuilder(params.instruct.variant, params.instruct.history_steps,
                                params.instruct.history_images, step_m=params.sim.step_m)
    runs = []
    for ep in episodes:
        if ep.target_object_id not in world.objects:
            raise EvalError(f"episode {ep.episode_id}: target {ep.target_object_id!r} is not "
                            f"an object of house {world.house.house_id}")
        runs.append(EpisodeRun(ep, SimAgent(world, grid, ep.start, camera), agent.start(ep),
                               params))
    while True:
        active = [run for run in runs if not run.finished]
        if not active:
            break
        batch = [(run.policy, run.observe(builder)) for run in active]
        decisions = agent.decide(batch)
        if len(decisions) != len(batch):
            raise RuntimeError(f"agent {agent.name}: {len(decisions)} decisions for "
                               f"{len(batch)} observations")
        for run, decision in zip(active, decisions, strict=True):
            run.apply(decision)
    return [run.result(agent.name, camera, world.house.category) for run in runs]


def run_house(house: House, grid: ReachableGrid, episodes: Sequence[Episode],
              agents: Sequence[Agent], params: Params,
              meshes: Sequence[SceneMeshLike] | None = None,
              assets: RunAssets | None = None) -> dict[str, list[EvalEpisode]]:
    """Every agent on one house's episodes; the world is built once (meshes: for tests)."""
    with World(house, params.sim, meshes=meshes, assets=assets) as world:
        camera = Camera(world)
        return {agent.name: run_agent(agent, world, camera, grid, episodes, params)
                for agent in agents}


def run_task(task: HouseTask, agent_names: Sequence[str], params: Params,
             cache_dir: Path | None = None,
             assets: RunAssets | None = None) -> dict[str, list[EvalEpisode]]:
    """A pool worker's unit of work (top level, so it pickles)."""
    agents = [make_agent(name, params, cache_dir) for name in agent_names]
    grid = ReachableGrid.from_record(task.grid)
    return run_house(task.house.house(), grid, task.episodes, agents, params, assets=assets)


# ---------------------------------------------------------------------------------------------
# Inputs


def select_episodes(path: Path, splits: Sequence[str], limit: int | None) -> list[Episode]:
    """The episodes of these splits in file order, at most `limit` of each split."""
    taken: dict[str, int] = dict.fromkeys(splits, 0)
    chosen = []
    for ep in iter_records(path, Episode):
        if ep.split in taken and (limit is None or taken[ep.split] < limit):
            taken[ep.split] += 1
            chosen.append(ep)
    return chosen


def _rows_by_house(path: Path, model: type[HouseRow] | type[GridRecord], house_ids: set[str]
                   ) -> dict:
    check_schema(path, model)
    table = pq.read_table(path, filters=[("house_id", "in", sorted(house_ids))])
    rows = {}
    for row in table.to_pylist():
        try:
            rows[row["house_id"]] = model.model_validate(row)
        except ValueError as exc:
            raise RecordFileError(f"{path}: house {row['house_id']}: {exc}") from None
    return rows


def house_tasks(artifacts_houses: Path, artifacts_grid: Path,
                episodes: Sequence[Episode]) -> list[HouseTask]:
    """Episodes grouped by house, houses in the order their first episode comes."""
    by_house: dict[str, list[Episode]] = {}
    for ep in episodes:
        by_house.setdefault(ep.house_id, []).append(ep)
    houses_path = artifacts_houses / "houses.parquet"
    grids_path = artifacts_grid / "grids.parquet"
    houses = _rows_by_house(houses_path, HouseRow, set(by_house))
    grids = _rows_by_house(grids_path, GridRecord, set(by_house))
    tasks = []
    for house_id, eps in by_house.items():
        for path, rows in ((houses_path, houses), (grids_path, grids)):
            if house_id not in rows:
                raise EvalError(f"{path}: no house {house_id!r} (episode {eps[0].episode_id})")
        tasks.append(HouseTask(houses[house_id], grids[house_id], eps))
    return tasks


# ---------------------------------------------------------------------------------------------
# The whole run


def evaluate(params: Params, artifacts: Artifacts, agents: Sequence[str], splits: Sequence[str],
             limit: int | None = None, out_root: Path | None = None,
             cache_dir: Path | None = None) -> dict[str, dict]:
    """Run `agents` on the first `limit` episodes (all if None) of each split; write
    `<out_root>/<agent>/episodes.parquet` and `metrics.json` (out_root: artifacts.eval).
    Returns the metrics of each agent."""
    unknown = [name for name in agents if name not in AGENTS]
    if unknown:
        raise EvalError(f"unknown agent {unknown[0]!r}; choose one of {', '.join(AGENTS)}")
    episodes = select_episodes(artifacts.episodes / "episodes.parquet", splits, limit)
    if not episodes:
        raise EvalError(f"{artifacts.episodes / 'episodes.parquet'}: no episodes in split(s) "
                        f"{', '.join(splits)}")
    tasks = house_tasks(artifacts.houses, artifacts.grid, episodes)
    assets = artifacts.run_assets(params.sim)
    fn = partial(run_task, agent_names=list(agents), params=params, cache_dir=cache_dir,
                 assets=assets)
    results: dict[str, list[EvalEpisode]] = {name: [] for name in agents}
    for per_agent in map_ordered(fn, tasks, params.execution, "eval: houses",
                                 files=[assets.library, assets.textures]):
        for name, rows in per_agent.items():
            results[name].extend(rows)
    order = {ep.episode_id: k for k, ep in enumerate(episodes)}
    out_root = Path(out_root) if out_root is not None else artifacts.eval
    metrics = {}
    for name, rows in results.items():
        rows.sort(key=lambda r: order[r.episode_id])
        metrics[name] = write_results(out_root / name, name, rows, params.eval.max_steps)
    return metrics


def write_results(out_dir: Path, agent: str, rows: Iterable[EvalEpisode], max_steps: int) -> dict:
    rows = list(rows)
    out_dir.mkdir(parents=True, exist_ok=True)
    write_records(out_dir / "episodes.parquet", EvalEpisode, rows)
    metrics = summarise(agent, rows, max_steps)
    write_metrics(out_dir / "metrics.json", metrics)  # the paper's row stays in memory
    return metrics


def evaluate_command(params: Params, artifacts: Artifacts, agent: str, splits: Sequence[str],
                     limit: int | None, out_root: Path | None = None, model: str | None = None,
                     base_url: str | None = None) -> dict:
    """`divscene eval`: one agent, with the command line's overrides of `eval.llm`."""
    overrides = {k: v for k, v in (("model", model), ("base_url", base_url)) if v is not None}
    if overrides:
        llm = params.eval.llm.model_copy(update=overrides)
        params = params.model_copy(update={"eval": params.eval.model_copy(update={"llm": llm})})
    return evaluate(params, artifacts, [agent], splits, limit, out_root)[agent]


def summary_lines(metrics: dict) -> list[str]:
    """SR / SPL / SEL per split, with the paper's Random row beside ours for the random agent."""
    paper = metrics.get("paper_random", {})
    lines = []
    for split, m in metrics["splits"].items():
        line = (f"{metrics['agent']} {split}: {m['episodes']} episodes, SR {m['sr']:.2f}, "
                f"SPL {m['spl']:.2f}, SEL {m['sel']:.2f}, {m['n_unparsable']} unparsable")
        if split in paper:
            p = paper[split]
            line += f" (paper Random: SR {p['sr']}, SPL {p['spl']}, SEL {p['sel']})"
        lines.append(line)
    return lines
