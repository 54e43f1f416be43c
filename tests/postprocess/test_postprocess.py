"""Downsampling, conflict removal, and the instruct/postprocess stages on synthetic episodes."""

from __future__ import annotations

import json
from pathlib import Path

import pyarrow.parquet as pq
import pytest

from pipeline.config import Params
from pipeline.grid import GridStats
from pipeline.parquet import ShardedRecordWriter, read_records, write_records
from pipeline.paths import Artifacts
from pipeline.postprocess import Postprocessor, keep_moveahead, response_text
from schemas.episode import Episode, Step
from schemas.grid import GridRecord
from schemas.rejection import Rejection
from schemas.sample import Sample
from stages import instruct, postprocess
from tests.instruct.test_instruct import OPEN, builder, make_episode


def test_keep_moveahead_as_the_release() -> None:
    # reformat_data/utils.py: move_count counted from 1, skipped when move_count % 4 != 1
    kept = [k for k in range(1, 17) if keep_moveahead(k, 0.25)]
    assert kept == [1, 5, 9, 13]
    assert [k for k in range(1, 8) if keep_moveahead(k, 0.5)] == [1, 3, 5, 7]
    assert [k for k in range(1, 8) if keep_moveahead(k, 0.4)] == [1, 4, 7]  # rate round(2.5) = 3
    assert not any(keep_moveahead(k, 0.0) for k in range(1, 10))
    assert all(keep_moveahead(k, 1.0) for k in range(1, 10))
    with pytest.raises(ValueError, match="counted from 1"):
        keep_moveahead(0, 0.25)


def _samples(split: str, episode_suffix: str = "0", start=(0.0, 0.0, 0)) -> list[Sample]:
    episode, steps = make_episode(start, ["MoveAhead"] * 9 + ["RotateRight", "MoveAhead",
                                                              "Done"], 90)
    episode = episode.model_copy(update={"split": split,
                                         "episode_id": f"house-000001-ep{episode_suffix}"})
    steps = [s.model_copy(update={"split": split, "episode_id": episode.episode_id})
             for s in steps]
    return builder().samples(episode, steps, "office", OPEN)


def test_downsampling_only_touches_train_moveahead() -> None:
    train = _samples("train")
    out = list(Postprocessor(0.25).process(train))
    actions = [s.action for s in out]
    assert actions.count("MoveAhead") == 3  # numbers 1, 5 and 9 of 10
    kept_steps = [s.step for s in out if s.action == "MoveAhead"]
    assert kept_steps == [0, 4, 8]
    assert actions.count("RotateRight") == 1 and actions.count("Done") == 1
    valid = _samples("validation")
    assert len(list(Postprocessor(0.25).process(valid))) == len(valid)


def test_conflicts_are_same_input_different_output() -> None:
    a = _samples("validation", "0")
    b = _samples("validation", "1")
    # Same input as a[0], but a different response: a conflict.
    changed = b[0].model_copy(deep=True)
    changed.messages[1].content[0].text = "RotateLeft"
    # Same input and same response: a duplicate, not a conflict.
    processor = Postprocessor(1.0)
    out = list(processor.process([*a, changed, b[1]]))
    rejections = [x for x in out if isinstance(x, Rejection)]
    assert len(rejections) == 1
    assert rejections[0].item_id == changed.sample_id
    assert rejections[0].related_id == a[0].sample_id
    assert changed.input_hash == a[0].input_hash
    assert response_text(changed) != response_text(a[0])
    assert processor.conflicts == 1


def _write_episodes(root: Path) -> None:
    episodes, steps = [], []
    for k, (start, actions, rot) in enumerate([
        ((0.0, 0.0, 90), ["MoveAhead"] * 7 + ["Done"], 90),
        ((1.0, 1.0, 0), ["RotateRight", "MoveAhead", "MoveAhead", "RotateLeft", "Done"], 0),
    ]):
        episode, episode_steps = make_episode(start, actions, rot)
        eid = f"house-000001-ep{k}"
        episodes.append(episode.model_copy(update={"episode_id": eid}))
        steps += [s.model_copy(update={"episode_id": eid}) for s in episode_steps]
    write_records(root / "episodes" / "episodes.parquet", Episode, episodes)
    with ShardedRecordWriter(root / "episodes" / "steps", Step, rows_per_shard=5) as writer:
        writer.write_all(steps)
    stats = GridStats(OPEN.n_reachable, OPEN.n_reachable, OPEN.n_reachable, 0, 0)
    write_records(root / "grid" / "grids.parquet", GridRecord,
                  [OPEN.to_record("house-000001", "train", stats)])


def test_instruct_and_postprocess_stages(tmp_path: Path) -> None:
    _write_episodes(tmp_path)
    artifacts = Artifacts(tmp_path)
    metrics = instruct.run(Params(), artifacts)
    assert metrics["samples"] == 13 and metrics["episodes"] == 2
    samples = read_records(tmp_path / "instruct" / "samples.parquet", Sample)
    assert [s.step for s in samples[:8]] == list(range(8))
    # no frame bytes: every image refers to its step's frame by path
    images = pq.read_table(tmp_path / "instruct" / "samples.parquet",
                           columns=["images"]).column("images").combine_chunks().flatten()
    assert len(images) == sum(len(s.images) for s in samples) > 0
    assert images.field("bytes").null_count == len(images)
    assert all(im.path == f"ep/{s.step - k:03d}.png" for s in samples
               for k, im in enumerate(reversed(s.images)))
    files = {s: json.loads((tmp_path / "instruct" / "llava" / f"{s}.json").read_text())
             for s in ("train", "validation", "test")}
    assert {s: len(v) for s, v in files.items()} == {
        s: sum(x.split == s for x in samples) for s in files}
    assert all(r["split"] == s for s, records in files.items() for r in records)
    llava = [r for records in files.values() for r in records]
    assert len(llava) == 13
    first = next(r for r in llava if r["id"] == samples[3].sample_id)
    assert first["id"] == samples[3].sample_id
    assert first["conversations"][0]["from"] == "human"
    assert first["conversations"][0]["value"].count("<image>") == len(first["image"]) == 4
    assert first["image"][-1] == "ep/003.png"
    before = (tmp_path / "instruct" / "samples.parquet").read_bytes()
    instruct.run(Params(), artifacts)
    assert (tmp_path / "instruct" / "samples.parquet").read_bytes() == before

    post = postprocess.run(Params(), artifacts)
    assert post["samples_before"] == 13
    assert post["actions_after"]["MoveAhead"]["count"] == 2 + 1  # numbers 1, 5 of 7; 1 of 2
    assert post["actions_after"]["Done"]["count"] == 2
    assert post["actions_after_per_split"]["train"]["MoveAhead"]["count"] == 3
    kept = read_records(tmp_path / "postprocess" / "samples.parquet", Sample)
    assert len(kept) == post["samples_after"]
    by_id = {s.sample_id: s for s in samples}
    assert all(s.images == by_id[s.sample_id].images for s in kept)  # references passed on
    assert all(im.bytes is None for s in kept for im in s.images)
