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

import io
import os
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.parquet as pq

from pipeline.config import PublishParams
from pipeline.frames import StepFrames
from pipeline.parquet import check_schema
from pipeline.progress import track
from pipeline.publish.features import hf_schema
from pipeline.publish.views import View
from schemas.base import Record, arrow_schema
from schemas.episode import Episode, Step
from schemas.house import HouseRow
from schemas.sample import Sample
from schemas.vocab import SPLITS

# The records' splits are the published files' names and the card's (schemas/vocab.py), in order.
SPLIT_ORDER = list(SPLITS)
READ_BATCH_ROWS = 128
ESTIMATE_SLACK = 1.1  # headroom on the compression ratio seen so far
CHUNK_META_BYTES = 128  # a column chunk's footer entry, besides its path and statistics
MAX_STATISTICS_BYTES = 4096  # Parquet writers drop min/max values longer than this
# The largest dictionary page of a column chunk: far above a row group's distinct frames (a
# page's size is an int32 in Parquet), so a deduplicated group never falls back to plain pages.
DICTIONARY_PAGE_LIMIT = 1 << 30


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


@dataclass
class ShardInfo:
    path: str  # relative to the dataset root
    rows: int
    num_bytes: int  # in-memory Arrow bytes, as the Hub's `num_bytes`
    sha256: str = ""  # of the file, once written (the manifest's)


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


def shard_name(split: str, index: int, count: int) -> str:
    return f"{split}-{index:05d}-of-{count:05d}.parquet"


_WRITE_OPTIONS = {"compression": "zstd"}


def _stat_columns(schema: pa.Schema) -> list[str]:
    """Columns that get min/max statistics: top-level scalars (ids, split, action, numbers).

    Nested text and image bytes get none: no reader filters on them and they would bloat footers.
    """
    return [f.name for f in schema
            if not pa.types.is_nested(f.type) and not pa.types.is_binary(f.type)]


def _layout(schema: pa.Schema) -> tuple[list[str], list[str], int]:
    """Parquet leaf column paths, the non-binary ones (dictionary-encoded unless frames are
    deduplicated too), and the footer size of a file with no row groups."""
    buf = io.BytesIO()
    pq.write_table(schema.empty_table(), buf, **_WRITE_OPTIONS)
    parquet_file = pq.ParquetFile(io.BytesIO(buf.getvalue()))
    columns = [parquet_file.schema.column(i) for i in range(len(parquet_file.schema))]
    paths = [c.path for c in columns]
    text = [c.path for c in columns
            if not (c.physical_type == "BYTE_ARRAY" and c.logical_type.type == "NONE")]
    return paths, text, len(buf.getvalue()) - 4  # minus the leading magic


def _statistics_bytes(group: pa.Table, columns: list[str]) -> int:
    total = 0
    for name in columns:
        column = group.column(name)
        if pa.types.is_string(column.type) or pa.types.is_large_string(column.type):
            lengths = pc.min_max(pc.binary_length(column))
            longest = lengths["max"].as_py() or 0
            total += 2 * longest if longest <= MAX_STATISTICS_BYTES else 0
        else:
            total += 2 * column.type.byte_width if column.type.bit_width >= 8 else 2
    return total


class SplitWriter:
    """Writes one split of one config as shards with fixed-size row groups."""

    def __init__(self, directory: Path, split: str, schema: pa.Schema, group_rows: int,
                 shard_bytes: int, whole_houses: bool = False, dry: bool = False) -> None:
        """`whole_houses`: row groups end only where a house ends (or, in a house longer than
        a group, an episode), but the last, and every column (the frames' bytes too) is
        dictionary-encoded, so a frame the rows of one house repeat is stored once. `dry`: the
        same groups, counted (rows, in-memory bytes) and not written: a view's rows, which the
        base's files hold."""
        self.directory = directory
        self.dry = dry
        self.whole_houses = whole_houses
        self.split = split
        self.schema = schema
        self.group_rows = group_rows
        self.shard_bytes = shard_bytes
        self.max_group_bytes = max(shard_bytes // 4, 1)
        paths, text_paths, self.footer_base = _layout(schema)
        self.dictionary_paths = paths if whole_houses else text_paths
        self.chunk_meta = sum(CHUNK_META_BYTES + len(p) for p in paths)
        self.stat_columns = _stat_columns(schema)
        self.pending: list[pa.Table] = []
        self.pending_rows = 0
        self.pending_bytes = 0
        self.ratio: float | None = None
        self.done: list[tuple[Path, ShardInfo]] = []
        self._sink: pa.NativeFile | None = None
        self._writer: pq.ParquetWriter | None = None
        self._shard: ShardInfo | None = None
        self._footer = 0  # estimated footer bytes of the groups in the open shard
        if not dry:
            directory.mkdir(parents=True, exist_ok=True)

    def append(self, table: pa.Table) -> None:
        if table.num_rows == 0:
            return
        self.pending.append(table)
        self.pending_rows += table.num_rows
        self.pending_bytes += table.nbytes
        while self.pending_rows >= self.group_rows:
            cut = self._cut(self.group_rows)
            if cut is None:
                break
            self._emit(cut)
        # Very wide rows (houses) close a group early, so one group stays well inside a shard.
        if self.pending_bytes >= self.max_group_bytes:
            cut = self._cut(self.pending_rows)
            if cut is not None:
                self._emit(cut)

    def _cut(self, n_rows: int) -> int | None:
        """Where the next group ends: after `n_rows` rows, or with `whole_houses` at the last
        house boundary within them, else the last episode boundary within them (a house
        longer than a group), else the first episode boundary after them (an episode longer
        than a group); None while the pending rows hold no boundary yet."""
        if not self.whole_houses:
            return n_rows
        houses = self._starts("house_id")
        within = [k for k in houses if k <= n_rows]
        if within:
            return within[-1]
        episodes = self._starts("episode_id")
        within = [k for k in episodes if k <= n_rows]
        if within:
            return within[-1]
        return episodes[0] if episodes else None

    def _starts(self, column: str) -> list[int]:
        """The pending rows' indices where a new value of `column` begins."""
        ids = pa.chunked_array([t.column(column) for t in self.pending]).to_pylist()
        return [k for k in range(1, len(ids)) if ids[k] != ids[k - 1]]

    def _emit(self, n_rows: int) -> None:
        table = pa.concat_tables(self.pending)
        group, rest = table.slice(0, n_rows).combine_chunks(), table.slice(n_rows)
        self.pending = [rest] if rest.num_rows else []
        self.pending_rows = rest.num_rows
        self.pending_bytes = rest.nbytes if rest.num_rows else 0
        self._write_group(group)

    def _group_footer(self, group: pa.Table) -> int:
        return self.chunk_meta + _statistics_bytes(group, self.stat_columns)

    def _write_group(self, group: pa.Table) -> None:
        if self.dry:
            if not self.done:
                self.done.append((self.directory, ShardInfo(path="", rows=0, num_bytes=0)))
            self.done[0][1].rows += group.num_rows
            self.done[0][1].num_bytes += group.nbytes
            return
        footer = self._group_footer(group)
        if self._writer is not None and self._sink is not None:
            ratio = 1.0 if self.ratio is None else self.ratio * ESTIMATE_SLACK
            data = int(group.nbytes * ratio)
            if self._sink.tell() + data + self.footer_base + self._footer + footer \
                    > self.shard_bytes:
                self._close_shard()
        if self._writer is None:
            self._open_shard()
        assert self._sink is not None and self._writer is not None and self._shard is not None
        before = self._sink.tell()
        self._writer.write_table(group, row_group_size=group.num_rows)
        written = self._sink.tell() - before
        ratio = written / max(group.nbytes, 1)
        self.ratio = ratio if self.ratio is None else max(self.ratio, ratio)
        self._footer += footer
        self._shard.rows += group.num_rows
        self._shard.num_bytes += group.nbytes

    def _open_shard(self) -> None:
        tmp = self.directory / f".{self.split}-{len(self.done):05d}.tmp"
        self._sink = pa.OSFile(str(tmp), "wb")
        self._writer = pq.ParquetWriter(
            self._sink, self.schema, use_dictionary=self.dictionary_paths,
            write_statistics=self.stat_columns, **self._page_options(), **_WRITE_OPTIONS,
        )
        self._shard = ShardInfo(path="", rows=0, num_bytes=0)
        self.done.append((tmp, self._shard))
        self._footer = 0

    def _page_options(self) -> dict[str, int]:
        # only where frames are deduplicated: the other configs keep Parquet's default limit
        return {"dictionary_pagesize_limit": DICTIONARY_PAGE_LIMIT} if self.whole_houses else {}

    def _close_shard(self) -> None:
        if self._writer is not None and self._sink is not None:
            self._writer.close()
            self._sink.close()
        self._writer = self._sink = self._shard = None

    def close(self, root: Path) -> list[ShardInfo]:
        """Flush, close and give every shard its final `-of-<count>` name."""
        if self.pending_rows:
            self._emit(self.pending_rows)
        if self.dry:
            return [info for _, info in self.done]
        self._close_shard()
        count = len(self.done)
        shards = []
        for index, (tmp, info) in enumerate(self.done):
            final = tmp.with_name(shard_name(self.split, index, count))
            os.replace(tmp, final)
            info.path = final.relative_to(root).as_posix()
            shards.append(info)
        return shards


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


def write_config(spec: ConfigSpec, sources: list[Path], root: Path, params: PublishParams,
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
    flagged = view is not None and view.base == spec.name
    schema = config_schema(spec, view)
    plain = hf_schema(arrow_schema(spec.model))
    group_rows = params.image_rows_per_group if spec.frames else params.rows_per_group
    shard_bytes = int(params.shard_size_mb * 1024 * 1024)
    directory = root / "data" / spec.name
    writers: dict[str, SplitWriter] = {}
    for path, start, table in _batches(sources, spec.model, f"publish: {spec.name} (batches)"):
        _check_splits(path, start, table.column("split"))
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
                    writers[split] = SplitWriter(directory, split, schema, group_rows,
                                                 shard_bytes, whole_houses=spec.dedupe,
                                                 dry=dry)
                writers[split].append(part)
    result = ConfigResult(spec=spec, schema=schema, view=view)
    for split in SPLIT_ORDER:
        if split in writers:
            shards = writers[split].close(root)
            if dry:
                result.sizes[split] = shards[0]
            else:
                result.shards[split] = shards
    return result
