"""Size-bounded Parquet shards in the Hugging Face layout, streamed split by split.

`data/<config>/<split>-<index:05d>-of-<count:05d>.parquet`. Rows are read from the stage record
files in small batches, routed to one writer per split (all open at once) and written in row groups
of a fixed number of rows; memory holds at most one row group per split. A shard is closed before
the row group that would push it past `shard_size_mb`, estimated from the bytes written so far (the
compression ratio seen on earlier groups); a shard only exceeds the limit when it holds a single
row group that is larger on its own.

The samples of `sft` and `sft_full` refer to their frames (`schemas/sample.py`): each batch gets
the bytes from the steps shards, read alongside in the same episode order (`pipeline/frames.py`),
so the published rows embed every frame and memory holds one episode's frames besides the batch.

A sample embeds its step's frame and up to three earlier ones, so the rows of one episode repeat
the same frames, and the episodes of one house repeat some frames of each other (the same pose
seen on two paths): `steps`, `sft` and `sft_full` have row groups of whole houses (whole episodes
when one house is longer than a group) and their frame bytes dictionary-encoded, so each distinct
frame is stored once per row group (its dictionary page) and each row holds small indices into
it. Readers decode the rows as before: the same bytes in every
row (`datasets`, streaming, pyarrow, polars, DuckDB all read dictionary pages).
"""

from __future__ import annotations

import os
import shutil
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.parquet as pq

from pipeline.config import Params
from pipeline.frames import StepFrames
from pipeline.hf_features import hf_schema
from pipeline.hf_shards import ShardInfo, SplitWriter
from pipeline.parquet import check_schema
from pipeline.progress import track
from pipeline.publish.views import View
from schemas.base import Record, arrow_schema
from schemas.episode import Episode, Step
from schemas.house import HouseRow
from schemas.sample import Sample
from schemas.vocab import SPLITS

# The records' splits are the published files' names and the card's (schemas/vocab.py), in order.
SPLIT_ORDER = list(SPLITS)
READ_BATCH_ROWS = 128


class ShardError(ValueError):
    """A source record file cannot be published; the message names the file and row."""


@dataclass(frozen=True)
class ConfigSpec:
    name: str
    model: type[Record]
    frames: bool  # rows carry images: small row groups
    # the source rows' images are references to the steps' frames: publish embeds their bytes
    references: bool = False
    # row groups of whole houses, every column dictionary-encoded: each distinct frame of a
    # group stored once
    dedupe: bool = False
    # the config whose rows these are a subset of (pipeline/publish/views.py): published as a
    # filtered view of its files when the records allow it
    view_of: str | None = None


CONFIGS = [
    ConfigSpec("houses", HouseRow, frames=False),
    ConfigSpec("episodes", Episode, frames=False),
    ConfigSpec("steps", Step, frames=True, dedupe=True),
    ConfigSpec("sft", Sample, frames=True, references=True, dedupe=True, view_of="sft_full"),
    ConfigSpec("sft_full", Sample, frames=True, references=True, dedupe=True),
]
DEFAULT_CONFIG = "sft"
STEPS = "steps"  # the config the episodes stage writes the files of


@dataclass
class ConfigResult:
    spec: ConfigSpec
    schema: pa.Schema
    shards: dict[str, list[ShardInfo]] = field(default_factory=dict)  # split name -> shards
    # a view (pipeline/publish/views.py) or its base: the filter of the view's rows
    view: View | None = None
    # a view's own rows and in-memory bytes per split: its shards are the base's, whose rows
    # it filters
    sizes: dict[str, ShardInfo] = field(default_factory=dict)
    # the files are another stage's, linked (`reuse_config`), not written here
    reused: bool = False

    @property
    def is_view(self) -> bool:
        return self.view is not None and self.view.config == self.spec.name

    @property
    def columns(self) -> list[str]:
        """The columns a reader of this config gets: the schema's, without a view's flag."""
        hidden = {self.view.column} if self.view is not None else set()
        return [name for name in self.schema.names if name not in hidden]

    def rows(self, split: str) -> int:
        if split in self.sizes:
            return self.sizes[split].rows
        return sum(s.rows for s in self.shards.get(split, []))

    def num_bytes(self, split: str) -> int:
        if split in self.sizes:
            return self.sizes[split].num_bytes
        return sum(s.num_bytes for s in self.shards.get(split, []))

    @property
    def splits(self) -> list[str]:
        return [s for s in SPLIT_ORDER if self.shards.get(s) or s in self.sizes]


def _batches(paths: list[Path], model: type[Record], description: str
             ) -> Iterator[tuple[Path, int, pa.Table]]:
    """(file, index of the first row, table) for every small batch of every source file."""
    files = [(path, check_schema(path, model)) for path in paths]
    total = sum(-(-pf.metadata.num_rows // READ_BATCH_ROWS) for _, pf in files)
    yield from track(_file_batches(files), description, total=total)


def _file_batches(files: list[tuple[Path, pq.ParquetFile]]
                  ) -> Iterator[tuple[Path, int, pa.Table]]:
    for path, pf in files:
        start = 0
        for batch in pf.iter_batches(batch_size=READ_BATCH_ROWS, use_threads=False):
            yield path, start, pa.Table.from_batches([batch])
            start += batch.num_rows


def _check_splits(path: Path, start: int, splits: pa.ChunkedArray) -> None:
    known = pc.is_in(splits, value_set=pa.array(SPLIT_ORDER))
    bad = pc.invert(pc.fill_null(known, False))
    if pc.any(bad).as_py():
        index = pc.index(bad, True).as_py()
        raise ShardError(f"{path}: row {start + index}: split "
                         f"{splits[index].as_py()!r} is not one of {', '.join(SPLIT_ORDER)}")


Observer = Callable[[str, pa.Table], None]


def config_schema(spec: ConfigSpec, view: View | None = None) -> pa.Schema:
    """The published schema of a config: a view's base carries the view's flag column last."""
    schema = arrow_schema(spec.model)
    if view is not None and view.base == spec.name:
        schema = schema.append(pa.field(view.column, pa.bool_()))
    return hf_schema(schema)


MIB = 1024 * 1024


@dataclass(frozen=True)
class ShardLayout:
    """How a config's rows are cut: rows per row group, bytes per shard."""
    group_rows: int
    shard_bytes: int


def config_layout(spec: ConfigSpec, params: Params) -> ShardLayout:
    """`steps` is cut as the episodes stage cuts its steps files (`episodes.steps_*`, so that
    its files are publish's and a publish knob does not rerun episodes); the other configs by
    `publish`."""
    if spec.name == STEPS:
        e = params.episodes
        return ShardLayout(e.steps_rows_per_group, int(e.steps_shard_size_mb * MIB))
    p = params.publish
    return ShardLayout(p.image_rows_per_group if spec.frames else p.rows_per_group,
                       int(p.shard_size_mb * MIB))


def write_config(spec: ConfigSpec, sources: list[Path], root: Path, layout: ShardLayout,
                 observe: Observer | None = None, frames: StepFrames | None = None,
                 view: View | None = None) -> ConfigResult:
    """Publish one config's records under `root/data/<config>/`, one writer per split; a
    config whose rows refer to frames gets their bytes from `frames` (the steps). With a `view`
    of this config, its rows are counted and not written (the base's files hold them); with a
    view on it, every row gets the view's flag."""
    if spec.references and frames is None:
        raise ValueError(f"config {spec.name}: its images are references, give the steps' frames")
    if view is not None and spec.name not in (view.config, view.base):
        view = None
    dry = view is not None and view.config == spec.name
    schema = config_schema(spec, view)
    writers = _route(spec, sources, root / "data" / spec.name, layout, schema, observe, frames,
                     view, dry)
    result = ConfigResult(spec=spec, schema=schema, view=view)
    for split in SPLIT_ORDER:
        if split in writers:
            shards = writers[split].close(root)
            if dry:
                result.sizes[split] = shards[0]
            else:
                result.shards[split] = shards
    return result


def _route(spec: ConfigSpec, sources: list[Path], directory: Path, layout: ShardLayout,
           schema: pa.Schema, observe: Observer | None, frames: StepFrames | None,
           view: View | None, dry: bool, files_split: dict[Path, str] | None = None
           ) -> dict[str, SplitWriter]:
    """The sources' rows, batch by batch, observed and routed to one writer per split (dry:
    counted, not written). `files_split`: each source file holds only this split's rows."""
    flagged = view is not None and view.base == spec.name
    plain = hf_schema(arrow_schema(spec.model))
    writers: dict[str, SplitWriter] = {}
    for path, start, table in _batches(sources, spec.model, f"publish: {spec.name} (batches)"):
        _check_splits(path, start, table.column("split"))
        if files_split is not None:
            _check_file_split(path, start, table.column("split"), files_split[path])
        table = table.cast(plain)
        if frames is not None:
            table = frames.embed(table)
        if flagged:
            assert view is not None
            table = table.append_column(schema.field(view.column), view.flags(table))
            table = table.replace_schema_metadata(schema.metadata)
        if observe is not None:
            observe(spec.name, table)
        for split in SPLIT_ORDER:
            part = table.filter(pc.equal(table.column("split"), split))
            if part.num_rows:
                if split not in writers:
                    writers[split] = SplitWriter(directory, split, schema, layout.group_rows,
                                                 layout.shard_bytes, whole_houses=spec.dedupe,
                                                 dry=dry)
                writers[split].append(part)
    return writers


def _check_file_split(path: Path, start: int, splits: pa.ChunkedArray, split: str) -> None:
    other = pc.not_equal(splits, split)
    if pc.any(other).as_py():
        index = pc.index(other, True).as_py()
        raise ShardError(f"{path}: row {start + index}: split {splits[index].as_py()!r} in a "
                         f"file of split {split} (rerun episodes)")


def reuse_config(spec: ConfigSpec, files: dict[str, list[Path]], root: Path,
                 layout: ShardLayout, observe: Observer | None = None) -> ConfigResult | None:
    """A config whose files another stage already wrote as publish writes them (the episodes
    stage's steps, pipeline/hf_shards.py `StepShardsWriter`): their rows are read, observed and
    counted as `write_config` would write them, the files are checked to be what it writes (the
    published schema and metadata, every file of one split, zstd, the same row groups) and
    linked under `root/data/<config>/` (copied where links fail). None when
    they are not such files: the caller writes the config itself."""
    schema = config_schema(spec)
    if not _written_as_published(files, schema):
        return None
    files_split = {path: split for split, paths in files.items() for path in paths}
    sources = [path for paths in files.values() for path in paths]
    writers = _route(spec, sources, root / "data" / spec.name, layout, schema, observe, None,
                     None, True, files_split)
    for writer in writers.values():  # the last group of each split
        writer.close(root)
    groups = {split: writers[split].groups if split in writers else [] for split in files}
    if any([rows for rows, _ in groups[split]] != _row_groups(paths)
           for split, paths in files.items()):
        return None
    result = ConfigResult(spec=spec, schema=schema, reused=True)
    for split, paths in files.items():
        result.shards[split] = _link_shards(paths, root / "data" / spec.name, root,
                                            [size for _, size in groups[split]])
    return result


def _row_groups(paths: list[Path]) -> list[int]:
    return [pq.ParquetFile(p).metadata.row_group(k).num_rows
            for p in paths for k in range(pq.ParquetFile(p).metadata.num_row_groups)]


def _written_as_published(files: dict[str, list[Path]], schema: pa.Schema) -> bool:
    for split, paths in files.items():
        if split not in SPLIT_ORDER:
            return False
        for path in paths:
            metadata = pq.ParquetFile(path).metadata
            if not metadata.schema.to_arrow_schema().equals(schema, check_metadata=True):
                return False
            chunks = [metadata.row_group(g).column(c) for g in range(metadata.num_row_groups)
                      for c in range(metadata.num_columns)]
            if any(chunk.compression != "ZSTD" for chunk in chunks):
                return False
    return bool(files)


def _link_shards(paths: list[Path], directory: Path, root: Path, group_bytes: list[int]
                 ) -> list[ShardInfo]:
    """Each file linked (or copied) under its own name; its rows and in-memory bytes."""
    directory.mkdir(parents=True, exist_ok=True)
    shards, done = [], 0
    for path in paths:
        target = directory / path.name
        try:
            os.link(path, target)
        except OSError:  # another file system, or links refused
            shutil.copyfile(path, target)
        n_groups = pq.ParquetFile(path).metadata.num_row_groups
        shards.append(ShardInfo(path=target.relative_to(root).as_posix(),
                                rows=pq.ParquetFile(path).metadata.num_rows,
                                num_bytes=sum(group_bytes[done:done + n_groups])))
        done += n_groups
    return shards
