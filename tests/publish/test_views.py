"""sft as a filtered view of sft_full's files (pipeline/publish/views.py): when the view is exact,
what readers that take the card and readers that do not get, over a local directory and a real
HTTP server; and when it is not, sft in files of its own."""

from __future__ import annotations

import json
from pathlib import Path

import pyarrow.parquet as pq
import pytest

from pipeline.parquet import read_records, write_records
from pipeline.paths import Artifacts
from pipeline.publish.views import plan_view
from schemas.sample import Sample
from tests.publish.test_download import fetch, serve_directory
from tests.publish.test_publish import (
    card_configs,
    make_run,
    publish_run,
    shard_files,
    small_params,
)


@pytest.fixture(scope="module")
def published(tmp_path_factory: pytest.TempPathFactory) -> Artifacts:
    artifacts = make_run(tmp_path_factory.mktemp("run"))
    publish_run(small_params(), artifacts)
    return artifacts


@pytest.fixture()
def hf_home(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.setenv("HF_HOME", str(tmp_path / "hf"))
    monkeypatch.setenv("HF_HUB_OFFLINE", "1")
    import datasets

    datasets.disable_progress_bars()
    return tmp_path / "hf-cache"


def _ids(artifacts: Artifacts, stage: str, split: str | None = None) -> list[str]:
    records = read_records(getattr(artifacts, stage) / "samples.parquet", Sample)
    return [s.sample_id for s in records if split is None or s.split == split]


# --- the plan: a view only when it is exact -----------------------------------------------------

def _samples(tmp_path: Path) -> list[Sample]:
    artifacts = make_run(tmp_path / "run")
    return read_records(artifacts.instruct / "samples.parquet", Sample)


def _plan(tmp_path: Path, base: list[Sample], view: list[Sample]) -> object:
    write_records(tmp_path / "base.parquet", Sample, base, rows_per_group=3)
    write_records(tmp_path / "view.parquet", Sample, view, rows_per_group=5)
    return plan_view("sft", tmp_path / "view.parquet", "sft_full", tmp_path / "base.parquet",
                     Sample)


def test_a_view_is_planned_only_when_its_rows_are_the_bases_in_order(tmp_path: Path) -> None:
    base = _samples(tmp_path)
    kept = base[::3]
    view = _plan(tmp_path, base, kept)
    assert view is not None and view.column == "in_sft"
    assert view.ids.to_pylist() == [s.sample_id for s in kept]
    assert _plan(tmp_path, base, base) is not None  # every row: still a view
    assert _plan(tmp_path, base, kept[::-1]) is None  # another order
    changed = [kept[0].model_copy(update={"input_hash": "other"}), *kept[1:]]
    assert _plan(tmp_path, base, changed) is None  # a row that differs
    assert _plan(tmp_path, base[1:], kept) is None  # a row the base does not hold
    assert _plan(tmp_path, base, [*kept, kept[-1]]) is None  # a row twice


def test_without_an_exact_view_sft_keeps_its_own_files(tmp_path: Path,
                                                       hf_home: Path) -> None:
    import datasets

    artifacts = make_run(tmp_path / "run")
    kept = read_records(artifacts.postprocess / "samples.parquet", Sample)
    first = next(k for k, s in enumerate(kept) if s.split == "train")
    kept[first] = kept[first].model_copy(update={"input_hash": "not sft_full's"})
    write_records(artifacts.postprocess / "samples.parquet", Sample, kept)
    publish_run(small_params(), artifacts)
    root = artifacts.publish
    assert list((root / "data/sft").glob("train-*.parquet"))
    for path in root.glob("data/*/*.parquet"):
        assert "in_sft" not in pq.read_schema(path).names, path
    entries = card_configs(root)
    assert not {"columns", "filters"} & (set(entries["sft"]) | set(entries["sft_full"]))
    loaded = datasets.load_dataset(str(root), "sft", split="train", cache_dir=str(hf_home))
    assert loaded["sample_id"] == [s.sample_id for s in kept if s.split == "train"]
    assert loaded["input_hash"][0] == "not sft_full's"


# --- readers --------------------------------------------------------------------------------

def test_readers_without_the_card_see_the_flag_and_every_row(published: Artifacts) -> None:
    """pyarrow, polars and DuckDB read files, not the card: sft_full's files give them
    sft_full's rows and the `in_sft` column; `in_sft` selects sft's rows."""
    import duckdb
    import polars as pl

    files = [str(p) for p in shard_files(published, "sft_full")]
    assert all("/data/sft_full/" in f for f in files)
    table = pq.read_table(files[0])
    assert table.schema.names[-1] == "in_sft"
    frame = pl.read_parquet(files)
    assert "in_sft" in frame.columns
    assert sorted(frame["sample_id"].to_list()) == sorted(_ids(published, "instruct"))
    assert sorted(frame.filter(pl.col("in_sft"))["sample_id"].to_list()) == sorted(
        _ids(published, "postprocess"))
    listed = ", ".join(f"'{f}'" for f in files)
    rows = duckdb.sql(f"SELECT sample_id FROM read_parquet([{listed}]) WHERE in_sft").fetchall()
    assert sorted(r[0] for r in rows) == sorted(_ids(published, "postprocess"))
    flagged = pq.read_table(files[0], filters=card_configs(published.publish)["sft"]["filters"])
    assert flagged.column("in_sft").to_pylist() == [True] * flagged.num_rows


def _urls(url: str, root: Path, config: str) -> dict[str, list[str]]:
    """A config's files per split as URLs, from the manifest (HTTP has no globs)."""
    manifest = json.loads((root / "manifest.json").read_text())
    files: dict[str, list[str]] = {}
    for f in manifest["files"]:
        if config in [f.get("config"), *f.get("shared_with", [])]:
            files.setdefault(f["split"], []).append(f"{url}/{f['path']}")
    return files


def test_over_http_the_cards_columns_and_filters_give_sft(
        published: Artifacts, tmp_path: Path, hf_home: Path,
        monkeypatch: pytest.MonkeyPatch) -> None:
    """From a real HTTP server on 127.0.0.1: `datasets` with the card's `columns` and
    `filters` reads sft's rows from sft_full's files (streaming: range requests, predicate
    pushdown), and `divscene download --config sft` fetches those files and a card that still
    filters them."""
    import datasets

    # the packaged Parquet builder needs no Hub; the server is the only host reached
    monkeypatch.setattr(datasets.config, "HF_HUB_OFFLINE", False)
    root = published.publish
    entry = card_configs(root)["sft"]
    with serve_directory(root) as url:
        files = _urls(url, root, "sft")
        assert set(files) == {"train", "validation", "test"}
        assert all("/data/sft_full/" in u for urls in files.values() for u in urls)
        for streaming in (True, False):
            loaded = datasets.load_dataset(
                "parquet", data_files=files, columns=entry["columns"],
                filters=entry["filters"], streaming=streaming, cache_dir=str(hf_home))
            for split in ("train", "validation", "test"):
                rows = list(loaded[split])
                assert [r["sample_id"] for r in rows] == _ids(published, "postprocess", split)
                assert "in_sft" not in rows[0]
                assert all(im is not None for r in rows for im in r["images"])
        fetch(url, tmp_path / "dest", configs=["sft"])
    dest = tmp_path / "dest"
    assert card_configs(dest)["sft"]["filters"] == entry["filters"]
    for split in ("train", "validation", "test"):
        got = datasets.load_dataset(str(dest), "sft", split=split, cache_dir=str(hf_home))
        assert got["sample_id"] == _ids(published, "postprocess", split)
        assert "in_sft" not in got.features
