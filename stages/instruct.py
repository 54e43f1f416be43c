"""DVC stage `instruct`: one instruction sample per step of every episode."""

from __future__ import annotations

from collections import Counter

from pipeline.config import Params
from pipeline.grid import ReachableGrid
from pipeline.hf_shards import iter_split_records
from pipeline.instruct.build import InstructError, SampleBuilder
from pipeline.instruct.stream import SplitJsonWriter, episodes_with_steps, llava_record
from pipeline.parquet import (
    RecordFileError,
    RecordWriter,
    count_rows,
    iter_records,
)
from pipeline.paths import METRICS_FILE, Artifacts
from pipeline.progress import track, write_metrics
from schemas.episode import Episode, Step
from schemas.grid import GridRecord
from schemas.sample import Sample
from schemas.vocab import action_table
from stages.common import StageError, run_stage

LLAVA_DIR = "llava"  # <split>.json, as the DivScene release ships them


def read_grids(path) -> dict[str, ReachableGrid]:
    """The houses' reachable grids: the obstacle facts the responses state."""
    try:
        return {r.house_id: ReachableGrid.from_record(r) for r in iter_records(path, GridRecord)}
    except RecordFileError as exc:
        raise StageError(str(exc)) from None


def run(params: Params, artifacts: Artifacts) -> dict:
    episodes_path = artifacts.episodes_file
    grids = read_grids(artifacts.grids_file)
    out_dir = artifacts.stage_dir("instruct")
    builder = SampleBuilder(params.instruct.variant, params.instruct.history_steps,
                            params.instruct.history_images, step_m=params.sim.step_m)
    actions: Counter[str] = Counter()
    scenarios: Counter[str] = Counter()
    splits: Counter[str] = Counter()
    n_episodes = 0
    pairs = episodes_with_steps(iter_records(episodes_path, Episode),
                                iter_split_records(artifacts.episodes / "steps", Step))
    try:
        # the samples hold no frames (references only): row groups of the default size
        with RecordWriter(artifacts.instruct_samples_file, Sample) as writer, \
                SplitJsonWriter(out_dir / LLAVA_DIR) as llava:
            for episode, steps in track(pairs, "instruct: episodes",
                                        total=count_rows(episodes_path)):
                n_episodes += 1
                grid = grids.get(episode.house_id)
                if grid is None:
                    raise StageError(f"grids.parquet: no grid for house {episode.house_id} of "
                                     f"episode {episode.episode_id}")
                for sample in builder.samples(episode, steps, episode.scene_type, grid):
                    writer.write(sample)
                    llava.write(sample.split, llava_record(sample))
                    actions[sample.action] += 1
                    scenarios[sample.scenario] += 1
                    splits[sample.split] += 1
    except InstructError as exc:
        raise StageError(str(exc)) from None
    # the one-file export of earlier builds held every split: gone, so nobody trains on it
    (out_dir / "llava.json").unlink(missing_ok=True)
    metrics = {
        "episodes": n_episodes,
        "samples": sum(actions.values()),
        "samples_per_split": dict(sorted(splits.items())),
        "scenarios": dict(sorted(scenarios.items())),
        "actions": action_table(actions),
        "variant": params.instruct.variant,
        "history_steps": params.instruct.history_steps,
        "history_images": params.instruct.history_images,
    }
    metrics = write_metrics(out_dir / METRICS_FILE, metrics)
    return metrics


def main(argv: list[str] | None = None) -> int:
    return run_stage("instruct", run, argv)


if __name__ == "__main__":
    raise SystemExit(main())
