"""Resolving samples' frame references against the episodes' steps (pipeline/frames.py): the
merge-join in dataset order, and the one-line errors when a frame is not where it should be."""

from __future__ import annotations

from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from pipeline.frames import FrameError, StepFrames
from pipeline.hf_features import hf_schema
from pipeline.parquet import ShardedRecordWriter, write_records
from schemas.base import Image, arrow_schema
from schemas.episode import Step
from schemas.sample import Sample
from tests.instruct.test_instruct import OPEN, builder, make_episode

ROUTES = [((0.0, 0.0, 90), ["MoveAhead"] * 5 + ["Done"], 90),
          ((1.0, 1.0, 0), ["RotateRight", "MoveAhead", "MoveAhead", "RotateLeft", "Done"], 0),
          ((0.0, 0.0, 90), ["MoveAhead", "MoveAhead", "Done"], 90)]

PNG = b"\x89PNG\r\n\x1a\n"


def run(root: Path) -> tuple[list[Step], list[Sample]]:
    """Three episodes' steps (in shards of 4 rows, so episodes straddle shards) and samples."""
    steps, samples = [], []
    for k, (start, actions, rotation) in enumerate(ROUTES):
        episode, episode_steps = make_episode(start, actions, rotation)
        eid = f"house-000001-ep{k}"
        episode = episode.model_copy(update={"episode_id": eid})
        episode_steps = [s.model_copy(update={
            "episode_id": eid,
            "image": Image(bytes=PNG + f"{eid}-frame{s.step}".encode(),  # publish wants a PNG
                           path=f"{eid}/{s.step:03d}.png")})
            for s in episode_steps]
        steps += episode_steps
        samples += builder().samples(episode, episode_steps, "office", OPEN)
    with ShardedRecordWriter(root / "steps", Step, rows_per_shard=4, rows_per_group=3) as out:
        out.write_all(steps)
    return steps, samples


def with_bytes(samples: list[Sample], steps: list[Step]) -> list[Sample]:
    """The samples as they were before references: every frame's bytes copied in."""
    frames = {(s.episode_id, s.image.path): s.image.bytes for s in steps}
    return [s.model_copy(update={"images": [Image(bytes=frames[(s.episode_id, im.path)],
                                                  path=im.path) for im in s.images]})
            for s in samples]


def test_references_resolve_to_the_steps_frames_in_order(tmp_path: Path) -> None:
    steps, samples = run(tmp_path)
    assert len(list((tmp_path / "steps").glob("*.parquet"))) > 3
    frames = StepFrames(tmp_path / "steps")
    expected = with_bytes(samples, steps)
    for sample, full in zip(samples, expected, strict=True):
        got = [frames.frame(sample.sample_id, sample.episode_id, im.path) for im in sample.images]
        assert got == [im.bytes for im in full.images]
    # episodes no sample asks for are passed over
    frames = StepFrames(tmp_path / "steps")
    last = expected[-1]
    assert [frames.frame(last.sample_id, last.episode_id, im.path) for im in last.images] == \
        [im.bytes for im in last.images]


def test_a_missing_frame_or_another_order_is_one_line(tmp_path: Path) -> None:
    _, samples = run(tmp_path)
    first, second = samples[0], samples[len(ROUTES[0][1])]
    assert first.episode_id != second.episode_id
    frames = StepFrames(tmp_path / "steps")
    with pytest.raises(FrameError, match=rf"^sample {first.sample_id}: frame "
                       rf"{first.episode_id}/009.png is missing in .*steps \(episode "):
        frames.frame(first.sample_id, first.episode_id, f"{first.episode_id}/009.png")
    with pytest.raises(FrameError, match=r"no steps of episode house-000001-ep7"):
        StepFrames(tmp_path / "steps").frame("x-s000", "house-000001-ep7", "x/000.png")
    frames = StepFrames(tmp_path / "steps")
    frames.frame(second.sample_id, second.episode_id, second.images[0].path)
    with pytest.raises(FrameError, match=rf"^sample {first.sample_id}: frame .*passed episode "
                       rf"{first.episode_id} already \(the samples are not in the steps' "
                       "episode order\\)$"):
        frames.frame(first.sample_id, first.episode_id, first.images[0].path)
    with pytest.raises(FrameError, match="has no path"):
        frames.frame(second.sample_id, second.episode_id, None)


def _table(path: Path, samples: list[Sample], batch_rows: int) -> list[pa.Table]:
    write_records(path, Sample, samples, rows_per_group=5)
    schema = hf_schema(arrow_schema(Sample))
    return [pa.Table.from_batches([b]).cast(schema)
            for b in pq.ParquetFile(path).iter_batches(batch_size=batch_rows)]


def test_embedding_gives_the_table_the_samples_with_bytes_gave(tmp_path: Path) -> None:
    """The published rows are the same, to the Arrow buffers publish sizes shards by."""
    steps, samples = run(tmp_path)
    references = _table(tmp_path / "refs.parquet", samples, batch_rows=4)
    full = _table(tmp_path / "full.parquet", with_bytes(samples, steps), batch_rows=4)
    frames = StepFrames(tmp_path / "steps")
    for ref, want in zip(references, full, strict=True):
        got = frames.embed(ref)
        assert got.schema == want.schema
        assert got.equals(want)
        assert got.nbytes == want.nbytes


def test_embedding_a_slice_and_refusing_carried_bytes(tmp_path: Path) -> None:
    steps, samples = run(tmp_path)
    (table,) = _table(tmp_path / "refs.parquet", samples, batch_rows=len(samples))
    (full,) = _table(tmp_path / "full.parquet", with_bytes(samples, steps),
                     batch_rows=len(samples))
    part = table.slice(3, 10)
    assert StepFrames(tmp_path / "steps").embed(part).equals(full.slice(3, 10))
    with pytest.raises(FrameError, match=rf"^sample {samples[0].sample_id}: image "
                       rf"{samples[0].images[0].path} carries bytes"):
        StepFrames(tmp_path / "steps").embed(full)
