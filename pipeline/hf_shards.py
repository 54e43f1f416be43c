"""Size-bounded Parquet shards in the Hugging Face layout: the writer of one split's files.

`<split>-<index:05d>-of-<count:05d>.parquet`, zstd, written in row groups of a fixed number of
rows; memory holds at most one row group. A shard is closed before the row group that would push
it past its size limit, estimated from the bytes written so far (the compression ratio seen on
earlier groups); a shard only exceeds the limit when it holds a single row group that is larger
on its own.

Rows with frames (`whole_houses`) get row groups of whole houses (whole episodes when one house is
longer than a group) and every column dictionary-encoded, the frames' bytes too, so each
distinct frame of a group is stored once (its dictionary page) and each row holds small indices
into it. Where a group ends depends only on the rows, never on how they were handed in (while a
group's rows stay under a quarter of a shard, which closes a group early), so the
episodes stage (which writes the steps as they come, house by house) and publish (which writes
its configs batch by batch) cut the same rows into the same groups (and shards, but where a
shard's estimate lands within bytes of its limit: the estimate uses the groups' in-memory
size, which depends on the batches rows came in by a few bytes): the steps files
episodes writes (`StepShardsWriter`) are the ones publish publishes (pipeline/publish/shards.py
`reuse_config` checks and links them).
"""

from __future__ import annotations

import io
import os
import re
import shutil
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import TypeVar

import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.parquet as pq

from pipeline.hf_features import hf_schema
from pipeline.io import fresh_temp_dir, replace_dir
from pipeline.parquet import AtomicWriter, RecordFileError, iter_records
from schemas.base import Record, arrow_schema
from schemas.vocab import SPLITS

R = TypeVar("R", bound=Record)

ESTIMATE_SLACK = 1.1  # headroom on the compression ratio seen so far
CHUNK_META_BYTES = 128  # a column chunk's footer entry, besides its path and statistics
MAX_STATISTICS_BYTES = 4096  # Parquet writers drop min/max values longer than this
# The largest dictionary page of a column chunk: far above a row group's distinct frames (a
# page's size is an int32 in Parquet), so a deduplicated group never falls back to plain pages.
DICTIONARY_PAGE_LIMIT = 1 << 30


@dataclass
class ShardInfo:
    path: str  # relative to the dataset root
    rows: int
    num_bytes: int  # in-memory Arrow bytes, as the Hub's `num_bytes`
    sha256: str = ""  # of the file, once written (the manifest's)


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
        self.groups: list[tuple[int, int]] = []  # (rows, in-memory bytes) of every group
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
        # a group is cut once a row past it is pending: a house that ends on the group's last
        # row is seen to end there whatever the tables appended, so the groups do not depend
        # on how the rows were handed in
        while self.pending_rows > self.group_rows:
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
        self.groups.append((group.num_rows, group.nbytes))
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

    def abort(self) -> None:
        """Close the open shard; its files are the caller's to remove."""
        self._close_shard()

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


# a split's shards (`shard_name`): the episodes stage's steps and publish's configs
_SPLIT_SHARD = re.compile(r"^(?P<split>[a-z]+)-(?P<index>\d{5})-of-(?P<count>\d{5})\.parquet$")


def split_shards(directory: Path | str) -> dict[str | None, list[Path]]:
    """A directory's shards per split, splits in `SPLITS` order, each split's in index order:
    `<split>-<index>-of-<count>.parquet` files (the steps), else `part-*.parquet` files (every
    split in one stream, key None). A split whose files are not exactly `0..count-1` of one
    count is one RecordFileError naming the directory."""
    directory = Path(directory)
    if not directory.is_dir():
        raise RecordFileError(f"{directory}: missing (run the stage that writes it first)")
    found: dict[str, list[tuple[int, int, Path]]] = {}
    for path in directory.glob("*.parquet"):
        match = _SPLIT_SHARD.match(path.name)
        if match and match["split"] in SPLITS:
            found.setdefault(match["split"], []).append(
                (int(match["index"]), int(match["count"]), path))
    if not found:
        parts = sorted(directory.glob("part-*.parquet"))
        return {None: parts} if parts else {}
    out: dict[str | None, list[Path]] = {}
    for split in SPLITS:
        files = sorted(found.get(split, []))
        if not files:
            continue
        count = files[0][1]
        if [(i, c) for i, c, _ in files] != [(i, count) for i in range(count)]:
            names = ", ".join(p.name for _, _, p in files)
            raise RecordFileError(f"{directory}: split {split}: shards {names} are not "
                                  f"0..{count - 1} of {count} (rerun the stage that writes it)")
        out[split] = [p for _, _, p in files]
    return out


def shard_paths(directory: Path | str) -> list[Path]:
    """Every shard of a directory, split after split (`split_shards`): the steps' files."""
    return [path for paths in split_shards(directory).values() for path in paths]


def iter_sharded_records(directory: Path | str, model: type[R], batch_size: int = 256
                         ) -> Iterator[R]:
    """Every record, split after split: the pipeline's order within each split."""
    for path in shard_paths(directory):
        yield from iter_records(path, model, batch_size=batch_size)


def iter_split_records(directory: Path | str, model: type[R], batch_size: int = 256
                       ) -> dict[str | None, Iterator[R]]:
    """One lazy stream of records per split (`split_shards`' keys), each in its files' order."""
    return {split: _chain_records(paths, model, batch_size)
            for split, paths in split_shards(directory).items()}


def _chain_records(paths: list[Path], model: type[R], batch_size: int) -> Iterator[R]:
    for path in paths:
        yield from iter_records(path, model, batch_size=batch_size)


class StepShardsWriter(AtomicWriter):
    """The episodes stage's steps, written as the files publish publishes for its `steps` config
    (`<directory>/<split>-<index:05d>-of-<count:05d>.parquet`): the published schema (nullable
    fields, the Hugging Face features in its metadata), one `SplitWriter` per split with row
    groups of whole houses. Records are taken in the pipeline's order (house, episode, step);
    each split's files keep that order. The files go to a temporary directory beside the target
    that replaces it as a whole on `close()`: a killed run leaves the previous steps."""

    def __init__(self, directory: Path | str, model: type[Record], rows_per_group: int,
                 shard_size_mb: float) -> None:
        self.directory = Path(directory)
        self.schema = hf_schema(arrow_schema(model))
        self.model = model
        self.rows_per_group = rows_per_group
        self.shard_bytes = int(shard_size_mb * 1024 * 1024)
        self.tmp_dir = fresh_temp_dir(self.directory)
        self.writers: dict[str, SplitWriter] = {}
        self.n_rows = 0

    def write_all(self, records: Iterable[Record]) -> None:
        """Records of the pipeline's order, routed to their split's writer."""
        by_split: dict[str, list[dict]] = {}
        for record in records:
            if not isinstance(record, self.model):
                raise TypeError(f"{self.directory.name}: expected {self.model.__name__}, "
                                f"got {record!r:.80}")
            by_split.setdefault(record.split, []).append(record.model_dump())
        for split, rows in by_split.items():
            if split not in SPLITS:
                raise ValueError(f"{self.directory.name}: split {split!r} is not one of "
                                 f"{', '.join(SPLITS)}")
            if split not in self.writers:
                self.writers[split] = SplitWriter(self.tmp_dir, split, self.schema,
                                                  self.rows_per_group, self.shard_bytes,
                                                  whole_houses=True)
            self.writers[split].append(pa.Table.from_pylist(rows, schema=self.schema))
            self.n_rows += len(rows)

    def close(self) -> None:
        for split in SPLITS:
            if split in self.writers:
                self.writers[split].close(self.tmp_dir)
        replace_dir(self.tmp_dir, self.directory)

    def abort(self) -> None:
        for writer in self.writers.values():
            writer.abort()
        shutil.rmtree(self.tmp_dir, ignore_errors=True)
