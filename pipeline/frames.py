"""The episodes' frames, for the samples that refer to them.

A sample's images are references to its steps' frames: the step's `image.path`, no bytes
(`schemas/sample.py`). Samples and steps are both in dataset order (house, episode, step), so
`StepFrames` resolves the references by a merge-join: it reads the steps shards once, front to
back, and holds one episode's frames at a time; it never seeks and never holds all frames. A
reference it cannot resolve stops it with one line naming the sample and the frame.
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pyarrow as pa
import pyarrow.compute as pc

from pipeline.hf_shards import split_shards
from pipeline.parquet import check_schema
from schemas.episode import Step

READ_BATCH_ROWS = 64  # steps rows decoded at a time (each holds one frame)
# what a frame's bytes start with: PNG (episodes.image_format: png) or JPEG (jpeg)
IMAGE_SIGNATURES = (b"\x89PNG\r\n\x1a\n", b"\xff\xd8\xff")


class FrameError(ValueError):
    """A sample refers to a frame the steps do not hold where it should be; the message names
    the sample and the frame."""


def is_image(data: bytes) -> bool:
    return data.startswith(IMAGE_SIGNATURES)


def first_non_image(data: pa.Array) -> int | None:
    """The index of the first non-null bytes in `data` that are neither a PNG nor a JPEG."""
    ok = pc.or_kleene(*(pc.starts_with(data, pattern=sig) for sig in IMAGE_SIGNATURES))
    bad = pc.and_(pc.invert(ok.fill_null(True)), pc.is_valid(data))
    if not pc.any(bad).as_py():
        return None
    return bad.to_pylist().index(True)


def check_step_images(table: pa.Table, where: str) -> None:
    """Every frame of these steps rows is a PNG or a JPEG, else FrameError naming the step."""
    images = table.column("image").combine_chunks()
    bad = first_non_image(images.field("bytes"))
    if bad is not None:
        head = images.field("bytes")[bad].as_py()[:8]
        raise FrameError(f"{where}: episode {table.column('episode_id')[bad].as_py()} step "
                         f"{table.column('step')[bad].as_py()}: the frame's bytes are not a "
                         f"PNG or a JPEG (they start {head!r}); rerun episodes")


class StepFrames:
    """The frames of `artifacts/episodes/steps`, episode after episode, for samples that come in
    the same order. The steps are one file set per split (pipeline/hf_shards.py), each in the
    pipeline's order: a sample's frames are looked up in its split's files, each read front to
    back once (steps of one `part-*` file set hold every split in one stream)."""

    def __init__(self, steps_dir: Path | str) -> None:
        self.directory = Path(steps_dir)
        self._streams = {split: _EpisodeStream(self.directory, self._read(paths))
                         for split, paths in split_shards(self.directory).items()}

    def _read(self, paths: list[Path]) -> Iterator[tuple[str, dict[str, bytes | None]]]:
        files = [check_schema(path, Step) for path in paths]  # every shard's schema, up front
        current: str | None = None
        frames: dict[str, bytes | None] = {}
        for parquet_file in files:
            for batch in parquet_file.iter_batches(batch_size=READ_BATCH_ROWS,
                                                   columns=["episode_id", "image"],
                                                   use_threads=False):
                images = batch.column("image")
                rows = zip(batch.column("episode_id").to_pylist(),
                           images.field("path").to_pylist(),
                           images.field("bytes").to_pylist(), strict=True)
                for episode_id, path, data in rows:
                    if episode_id != current:
                        if current is not None:
                            yield current, frames
                        current, frames = episode_id, {}
                    frames[path] = data
        if current is not None:
            yield current, frames

    def frame(self, sample_id: str, episode_id: str, path: str | None,
              split: str | None = None) -> bytes:
        """The bytes of the frame `path` of episode `episode_id` (of `split`), which sample
        `sample_id` shows. The samples of a split must ask in the steps' episode order."""
        if not path:
            raise FrameError(f"sample {sample_id}: an image has no path (a reference names "
                             "its step's frame)")
        stream = self._streams.get(split) if split in self._streams else \
            self._streams.get(None)
        if stream is None:
            raise FrameError(f"sample {sample_id}: frame {path} is missing from "
                             f"{self.directory} (no steps of split {split} there)")
        return stream.frame(sample_id, episode_id, path)

    def _image(self, sample_id: str, episode_id: str, path: str | None,
               split: str | None = None) -> bytes:
        """`frame`, refused unless its bytes are a PNG or a JPEG: nothing else is published
        as an image."""
        data = self.frame(sample_id, episode_id, path, split)
        if not is_image(data):
            raise FrameError(f"sample {sample_id}: frame {path} in {self.directory} (episode "
                             f"{episode_id}) is not a PNG or a JPEG (it starts {data[:8]!r})")
        return data

    def embed(self, table: pa.Table, column: str = "images") -> pa.Table:
        """`table` (sample rows, in episode order) with the bytes of every image reference in
        `column` (a list of Image structs) filled in from the steps."""
        sample_ids = table.column("sample_id").to_pylist()
        episode_ids = table.column("episode_id").to_pylist()
        splits = table.column("split").to_pylist()
        index = table.schema.get_field_index(column)
        images = table.column(index)
        row = 0
        chunks = []
        for chunk in images.chunks:
            if chunk.null_count:
                raise FrameError(f"sample {sample_ids[row]}: {column} is null")
            offsets = chunk.offsets.to_pylist()
            base = offsets[0]
            flat = chunk.flatten()  # the chunk's images, in row order
            paths = flat.field("path")
            carried = flat.field("bytes")
            if carried.null_count != len(carried):
                first = next(k for k, v in enumerate(carried.is_valid().to_pylist()) if v)
                owner = next(k for k in range(len(chunk)) if offsets[k + 1] - base > first)
                raise FrameError(f"sample {sample_ids[row + owner]}: image "
                                 f"{paths[first].as_py()} carries bytes; samples refer to the "
                                 "steps' frames (rerun instruct)")
            names = paths.to_pylist()
            data = []
            for k in range(len(chunk)):
                for path in names[offsets[k] - base: offsets[k + 1] - base]:
                    data.append(self._image(sample_ids[row], episode_ids[row], path,
                                            splits[row]))
                row += 1
            resolved = pa.array(data, type=carried.type)
            struct = pa.StructArray.from_arrays(
                [resolved if f.name == "bytes" else flat.field(f.name) for f in flat.type],
                fields=list(flat.type))
            chunks.append(pa.ListArray.from_arrays(
                pa.array([o - base for o in offsets], type=pa.int32()), struct, type=chunk.type))
        return table.set_column(index, table.schema.field(index),
                                pa.chunked_array(chunks, type=images.type))


class _EpisodeStream:
    """One file set's episodes, taken in order: the frames of the episode asked for."""

    def __init__(self, directory: Path,
                 episodes: Iterator[tuple[str, dict[str, bytes | None]]]) -> None:
        self.directory = directory
        self._episodes = episodes
        self._episode: str | None = None
        self._frames: dict[str, bytes | None] = {}
        self._passed: set[str] = set()

    def frame(self, sample_id: str, episode_id: str, path: str) -> bytes:
        while self._episode != episode_id:
            if episode_id in self._passed:
                raise FrameError(f"sample {sample_id}: frame {path}: {self.directory} passed "
                                 f"episode {episode_id} already (the samples are not in the "
                                 "steps' episode order)")
            if self._episode is not None:
                self._passed.add(self._episode)
            following = next(self._episodes, None)
            if following is None:
                self._episode, self._frames = None, {}
                raise FrameError(f"sample {sample_id}: frame {path} is missing from "
                                 f"{self.directory} (no steps of episode {episode_id} there, "
                                 "or not after the episodes before it)")
            self._episode, self._frames = following
        data = self._frames.get(path)
        if not data:
            state = "has no bytes" if path in self._frames else "is missing"
            raise FrameError(f"sample {sample_id}: frame {path} {state} in {self.directory} "
                             f"(episode {episode_id})")
        return data
