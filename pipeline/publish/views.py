"""A config published as a filtered view of another config's files.

`sft`'s rows are `sft_full`'s rows with the samples post-processing dropped left out
(`pipeline/postprocess.py` only keeps or drops samples, never changes one), in the same order. So
`sft` needs no files of its own: `sft_full`'s shards carry one more boolean column, `in_sft`, true
on the rows `sft` keeps, and the card's `configs` entry of `sft` names `sft_full`'s files with
`filters: [[in_sft, ==, true]]`, both configs with `columns` listing the published columns, so
neither shows the flag (`datasets`' Parquet builder takes both keys from the card). The frames of
`sft` are then stored once, in `sft_full`'s files.

Whether a view is exact is checked on the record files before anything is written, by streaming
both in their order: the view's rows must be the base's rows whose `sample_id` the view holds,
equal value for value and in the same order. When they are not, there is no view, and the config
is published as its own files, as before.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq

from pipeline.parquet import check_schema
from schemas.base import Record

BATCH_ROWS = 1024
KEY = "sample_id"


@dataclass(frozen=True)
class View:
    """`config`'s rows are the rows of `base` whose `column` is true."""

    config: str
    base: str
    column: str
    ids: pa.Array  # the view's keys (`sample_id`), for the base's writer to flag its rows

    @property
    def filters(self) -> list[list[object]]:
        """The card's `filters`: one conjunction of one predicate, as YAML can hold it (lists,
        no tuples). pyarrow's `filters_to_expression` reads a list whose first item's first
        item is a column name as one conjunction (AND), so this is `in_sft == true`."""
        return [[self.column, "==", True]]

    @cached_property
    def keys(self) -> frozenset[str]:
        return frozenset(self.ids.to_pylist())

    def flags(self, table: pa.Table) -> pa.Array:
        """The column the base's rows carry: true where the view keeps the row."""
        return contains(self.keys, table.column(KEY))


def contains(keys: frozenset[str], column: pa.ChunkedArray | pa.Array) -> pa.Array:
    """Whether each value is one of `keys`: a set lookup a row (pyarrow's `is_in` builds its
    hash table of all the keys again on every call, 45 ms for 230,000 keys)."""
    return pa.array([value in keys for value in column.to_pylist()], type=pa.bool_())


def view_column(config: str) -> str:
    return f"in_{config}"


def _rows(path: Path, model: type[Record]) -> Iterator[pa.Table]:
    parquet_file = check_schema(path, model)
    for batch in parquet_file.iter_batches(batch_size=BATCH_ROWS, use_threads=False):
        yield pa.Table.from_batches([batch])


class _Cursor:
    """The view's rows in order, handed out `n` at a time across its batches."""

    def __init__(self, batches: Iterator[pa.Table]) -> None:
        self.batches = batches
        self.pending: list[pa.Table] = []
        self.pending_rows = 0

    def take(self, n: int) -> pa.Table | None:
        while self.pending_rows < n:
            batch = next(self.batches, None)
            if batch is None:
                return None
            self.pending.append(batch)
            self.pending_rows += batch.num_rows
        table = pa.concat_tables(self.pending)
        head, rest = table.slice(0, n), table.slice(n)
        self.pending = [rest] if rest.num_rows else []
        self.pending_rows = rest.num_rows
        return head

    def exhausted(self) -> bool:
        return self.pending_rows == 0 and next(self.batches, None) is None


def plan_view(config: str, view_path: Path, base: str, base_path: Path,
              model: type[Record]) -> View | None:
    """The view of `config` on `base`'s rows if `config`'s record file holds exactly `base`'s
    rows of its keys, in order and equal, else None (then `config` gets its own files)."""
    check_schema(view_path, model)
    ids = pq.read_table(view_path, columns=[KEY]).column(KEY).combine_chunks()
    keys = frozenset(ids.to_pylist())
    if len(keys) != len(ids):
        return None
    cursor = _Cursor(_rows(view_path, model))
    for batch in _rows(base_path, model):
        kept = batch.filter(contains(keys, batch.column(KEY)))
        if not kept.num_rows:
            continue
        theirs = cursor.take(kept.num_rows)
        if theirs is None or not theirs.combine_chunks().equals(kept.combine_chunks()):
            return None
    if not cursor.exhausted():
        return None
    return View(config=config, base=base, column=view_column(config), ids=ids)
