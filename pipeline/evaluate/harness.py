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

Each attempt is a `NavEpisode` (pipeline/evaluate/run.py), the state the step API
(pipeline/env.py `NavEnv`) steps too: one set of rules for both.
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
    EvalError,
    make_agent,
)
from pipeline.evaluate.metrics import summarise
from pipeline.evaluate.run import NavEpisode
from pipeline.execution import map_ordered
from pipeline.grid import ReachableGrid
from pipeline.instruct.build import SampleBuilder
from pipeline.parquet import RecordFileError, check_schema, iter_records, write_records
from pipeline.paths import EPISODES_FILE, METRICS_FILE, EpisodeInputs, RunAssets
from pipeline.progress import write_metrics
from pipeline.sim.agent import Agent as SimAgent
from pipeline.sim.camera import Camera
from pipeline.sim.world import SceneMeshLike, World
from schemas.episode import Episode
from schemas.eval import EvalEpisode
from schemas.grid import GridRecord
from schemas.house import House, HouseRow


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


def run_agent(agent: Agent, world: World, camera: Camera, grid: ReachableGrid,
              episodes: Sequence[Episode], params: Params) -> list[EvalEpisode]:
    """One agent on every episode of one house's world, all episodes in lockstep."""
    builder = None
    if agent.sees:
        builder = SampleBuilder(params.instruct.variant, params.instruct.history_steps,
                                params.instruct.history_images, step_m=params.sim.step_m)
    runs = []
    for ep in episodes:
        missing = [i for i in [ep.target_object_id, *ep.target_object_ids]
                   if i not in world.objects]
        if missing:
            raise EvalError(f"episode {ep.episode_id}: target {missing[0]!r} is not "
                            f"an object of house {world.house.house_id}")
        runs.append((NavEpisode(ep, SimAgent(world, grid, ep.start, camera), params,
                                encode_png), agent.start(ep)))
    while True:
        active = [(run, policy) for run, policy in runs if not run.finished]
        if not active:
            break
        batch = [(policy, run.observe(builder)) for run, policy in active]
        decisions = agent.decide(batch)
        if len(decisions) != len(batch):
            raise RuntimeError(f"agent {agent.name}: {len(decisions)} decisions for "
                               f"{len(batch)} observations")
        for (run, _), decision in zip(active, decisions, strict=True):
            run.apply(decision.action, decision.answer)
    return [run.result(agent.name, camera, world.house.category) for run, _ in runs]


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


def house_tasks(houses_path: Path, grids_path: Path,
                episodes: Sequence[Episode]) -> list[HouseTask]:
    """Episodes grouped by house, houses in the order their first episode comes."""
    by_house: dict[str, list[Episode]] = {}
    for ep in episodes:
        by_house.setdefault(ep.house_id, []).append(ep)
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


def evaluate(params: Params, inputs: EpisodeInputs, agents: Sequence[str],
             splits: Sequence[str], out_root: Path, limit: int | None = None,
             cache_dir: Path | None = None) -> dict[str, dict]:
    """Run `agents` on the first `limit` episodes (all if None) of each split; write
    `<out_root>/<agent>/episodes.parquet` and `metrics.json`. Returns the metrics of each
    agent."""
    unknown = [name for name in agents if name not in AGENTS]
    if unknown:
        raise EvalError(f"unknown agent {unknown[0]!r}; choose one of "
                        f"{', '.join(AGENTS.names)}")
    episodes = select_episodes(inputs.episodes, splits, limit)
    if not episodes:
        raise EvalError(f"{inputs.episodes}: no episodes in split(s) {', '.join(splits)}")
    tasks = house_tasks(inputs.houses, inputs.grids, episodes)
    results = run_agents(tasks, agents, params, inputs.assets, cache_dir)
    order = {ep.episode_id: k for k, ep in enumerate(episodes)}
    metrics = {}
    for name, rows in results.items():
        rows.sort(key=lambda r: order[r.episode_id])
        metrics[name] = write_results(Path(out_root) / name, name, rows, params.eval.max_steps)
    return metrics


def run_agents(tasks: Sequence[HouseTask], agents: Sequence[str], params: Params,
               assets: RunAssets, cache_dir: Path | None = None) -> dict[str, list[EvalEpisode]]:
    """Every agent on every task's episodes, in the pool or on Ray: agent -> its rows."""
    fn = partial(run_task, agent_names=list(agents), params=params, cache_dir=cache_dir,
                 assets=assets)
    results: dict[str, list[EvalEpisode]] = {name: [] for name in agents}
    for per_agent in map_ordered(fn, tasks, params.execution, "eval: houses",
                                 files=[assets.library, assets.textures]):
        for name, rows in per_agent.items():
            results[name].extend(rows)
    return results


def write_results(out_dir: Path, agent: str, rows: Iterable[EvalEpisode], max_steps: int) -> dict:
    rows = list(rows)
    out_dir.mkdir(parents=True, exist_ok=True)
    write_records(out_dir / EPISODES_FILE, EvalEpisode, rows)
    metrics = summarise(agent, rows, max_steps)
    write_metrics(out_dir / METRICS_FILE, metrics)  # the paper's row stays in memory
    return metrics


def evaluate_command(params: Params, inputs: EpisodeInputs, agent: str, splits: Sequence[str],
                     limit: int | None, out_root: Path, model: str | None = None,
                     base_url: str | None = None) -> dict:
    """`divscene eval`: one agent, with the command line's overrides of `eval.llm`."""
    overrides = {k: v for k, v in (("model", model), ("base_url", base_url)) if v is not None}
    if overrides:
        llm = params.eval.llm.model_copy(update=overrides)
        params = params.model_copy(update={"eval": params.eval.model_copy(update={"llm": llm})})
    return evaluate(params, inputs, [agent], splits, out_root, limit)[agent]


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
