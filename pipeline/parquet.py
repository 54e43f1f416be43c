"""Parquet I/O for records: streaming, atomic, zstd, bounded row groups, schema in metadata."""

from __future__ import annotations

import os
import shutil
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import Self, TypeVar

import pyarrow as pa
import pyarrow.parquet as pq

from pipeline.io import fresh_temp_dir, replace_dir, temp_path
from schemas.base import (
    SCHEMA_NAME_KEY,
    SCHEMA_VERSION_KEY,
    InputError,
    Record,
    arrow_schema,
)

R = TypeVar("R", bound=Record)

# Rows that carry frames are large: small row groups keep readers' memory low (HF convention).
IMAGE_ROWS_PER_GROUP = 100


class RecordFileError(InputError):
    """A Parquet file does not hold the records it should."""


class AtomicWriter:
    """A writer whose output appears on `close()` and is discarded by `abort()`: as a context
    manager it closes on success and aborts on an exception, or when closing fails (a disk
    that fills while the last rows and the footer are written)."""

    def close(self) -> None:
        raise NotImplementedError

    def abort(self) -> None:
        raise NotImplementedError

    def __enter__(self) -> Self:
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        if exc_type is not None:
            self.abort()
            return
        try:
            self.close()
        except BaseException:
            self.abort()
            raise


class RecordWriter(AtomicWriter):
    """Writes records of one model to a Parquet file, row group by row group.

    Rows go to a temporary file beside the target; `close()` renames it into place, so a killed
    writer never leaves a half file under the final name. Use it as a context manager: on an
    exception the temporary file is removed and the target is left as it was.
    """

    def __init__(
        self,
        path: Path | str,
        model: type[R],
        rows_per_group: int = 10_000,
        extra_metadata: dict[bytes, bytes] | None = None,
    ) -> None:
        self.path = Path(path)
        self.model = model
        self.rows_per_group = rows_per_group
        schema = arrow_schema(model)
        if extra_metadata:
            schema = schema.with_metadata({**schema.metadata, **extra_metadata})
        self.schema = schema
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.tmp_path = temp_path(self.path)
        self._writer = pq.ParquetWriter(
            self.tmp_path, self.schema, compression="zstd", write_statistics=True
        )
        self._buffer: list[dict] = []
        self.n_rows = 0

    def write(self, record: Record) -> None:
        if not isinstance(record, self.model):
            raise TypeError(f"{self.path.name}: expected {self.model.__name__}, got {record!r:.80}")
        self._buffer.append(record.model_dump())
        if len(self._buffer) >= self.rows_per_group:
            self._flush()

    def write_all(self, records: Iterable[Record]) -> None:
        for record in records:
            self.write(record)

    def _flush(self) -> None:
        if self._buffer:
            table = pa.Table.from_pylist(self._buffer, schema=self.schema)
            self._writer.write_table(table, row_group_size=self.rows_per_group)
            self.n_rows += len(self._buffer)
            self._buffer = []

    def close(self) -> None:
        self._flush()
        self._writer.close()
        os.replace(self.tmp_path, self.path)

    def abort(self) -> None:
        self._writer.close()
        self.tmp_path.unlink(missing_ok=True)



def write_records(
    path: Path | str, model: type[R], records: Iterable[R], rows_per_group: int = 10_000
) -> int:
    with RecordWriter(path, model, rows_per_group=rows_per_group) as writer:
        writer.write_all(records)
    return writer.n_rows


def check_schema(path: Path | str, model: type[Record]) -> pq.ParquetFile:
    """Open a record file, failing with a clear message when it holds another schema."""
    path = Path(path)
    if not path.exists():
        raise RecordFileError(f"{path}: missing (run the stage that writes it first)")
    try:
        # No pre-buffering: reading a large file batch by batch must not hold it in memory.
        pf = pq.ParquetFile(path, pre_buffer=False, buffer_size=1 << 20)
    except Exception as exc:  # pyarrow raises several kinds for a damaged file
        raise RecordFileError(f"{path}: not a readable Parquet file ({exc})") from None
    meta = pf.schema_arrow.metadata or {}
    name = meta.get(SCHEMA_NAME_KEY, b"").decode()
    version = meta.get(SCHEMA_VERSION_KEY, b"").decode()
    if name != model.SCHEMA_NAME or version != str(model.SCHEMA_VERSION):
        raise RecordFileError(
            f"{path}: holds schema {name or '?'} v{version or '?'}, "
            f"expected {model.SCHEMA_NAME} v{model.SCHEMA_VERSION}"
        )
    return pf


def iter_records(path: Path | str, model: type[R], batch_size: int | None = None
                 ) -> Iterator[R]:
    """Stream records back, validated against the model, `batch_size` rows decoded at a time
    (default: the model's ROWS_PER_READ); a bad row names its file and index."""
    pf = check_schema(path, model)
    batch_size = batch_size or model.ROWS_PER_READ
    index = 0
    for batch in _batches(path, pf, batch_size):
        for row in batch.to_pylist():
            try:
                yield model.model_validate(row)
            except Exception as exc:
                raise RecordFileError(f"{path}: row {index}: {exc}") from None
            index += 1


def _batches(path: Path | str, pf: pq.ParquetFile, batch_size: int) -> Iterator[pa.RecordBatch]:
    """The file's batches; damaged bytes past the footer (a cut or overwritten row group) are
    one RecordFileError naming the file and the first row not read."""
    batches = pf.iter_batches(batch_size=batch_size, use_threads=False)
    done = 0
    while True:
        try:
            batch = next(batches)
        except StopIteration:
            return
        except (pa.ArrowException, OSError) as exc:
            raise RecordFileError(f"{path}: unreadable from row {done} on ({exc})") from None
        done += batch.num_rows
        yield batch


def read_records(path: Path | str, model: type[R]) -> list[R]:
    return list(iter_records(path, model))


def find_one(path: Path | str, model: type[R], key: str, value: str) -> R | None:
    """The first record whose column `key` equals `value` (read with a filter, so only the
    matching row groups are decoded), or None."""
    check_schema(path, model)
    rows = pq.read_table(path, filters=[(key, "=", value)]).to_pylist()
    return model.model_validate(rows[0]) if rows else None


def read_one(path: Path | str, model: type[R], key: str, value: str, what: str | None = None
             ) -> R:
    """The record whose `key` is `value`; a missing one is one line naming the file and the id
    (`what` names the thing, the column by default)."""
    record = find_one(path, model, key, value)
    if record is None:
        raise RecordFileError(f"{path}: no {what or key} {value!r}")
    return record


def count_rows(path: Path | str) -> int:
    path = Path(path)
    if not path.exists():
        raise RecordFileError(f"{path}: missing (run the stage that writes it first)")
    try:
        return pq.ParquetFile(path).metadata.num_rows
    except (pa.ArrowException, OSError) as exc:
        raise RecordFileError(f"{path}: not a readable Parquet file ({exc})") from None


class ShardedRecordWriter(AtomicWriter):
    """Writes records into a directory of shards `part-00000.parquet`, ... .

    The shards go to a temporary directory beside the target, which replaces the target as a
    whole on `close()`: a killed writer leaves the previous directory (or none), never a mix.
    """

    def __init__(self, directory: Path | str, model: type[R], rows_per_shard: int = 2000,
                 rows_per_group: int = 100) -> None:
        self.directory = Path(directory)
        self.model = model
        self.rows_per_shard = rows_per_shard
        self.rows_per_group = rows_per_group
        self.tmp_dir = fresh_temp_dir(self.directory)
        self._writer: RecordWriter | None = None
        self.n_shards = 0
        self.n_rows = 0

    def write(self, record: Record) -> None:
        if self._writer is None:
            path = self.tmp_dir / f"part-{self.n_shards:05d}.parquet"
            self._writer = RecordWriter(path, self.model, rows_per_group=self.rows_per_group)
            self.n_shards += 1
        self._writer.write(record)
        self.n_rows += 1
        if self.n_rows % self.rows_per_shard == 0:
            self._writer.close()
            self._writer = None

    def write_all(self, records: Iterable[Record]) -> None:
        for record in records:
            self.write(record)

    def close(self) -> None:
        if self._writer is not None:
            self._writer.close()
            self._writer = None
        replace_dir(self.tmp_dir, self.directory)

    def abort(self) -> None:
        if self._writer is not None:
            self._writer.abort()
        shutil.rmtree(self.tmp_dir, ignore_errors=True)


def shard_paths(directory: Path | str) -> list[Path]:
    directory = Path(directory)
    if not directory.is_dir():
        raise RecordFileError(f"{directory}: missing (run the stage that writes it first)")
    return sorted(directory.glob("part-*.parquet"))


def iter_sharded_records(directory: Path | str, model: type[R], batch_size: int = 256
                         ) -> Iterator[R]:
    for path in shard_paths(directory):
        yield from iter_records(path, model, batch_size=batch_size)
