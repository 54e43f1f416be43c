"""The shared runtime: params validation, record files, seeding, ordered execution."""

from __future__ import annotations

import functools
from pathlib import Path

import pyarrow.parquet as pq
import pytest
import yaml

from pipeline.config import DEFAULT_PARAMS, ExecutionParams, ParamsError, load_params, parse_params
from pipeline.execution import map_ordered
from pipeline.parquet import RecordFileError, RecordWriter, read_records, write_records
from pipeline.seeding import item_rng, item_seed
from schemas.base import SCHEMA_NAME_KEY, SCHEMA_VERSION_KEY, arrow_schema
from schemas.description import Attribute, Description
from schemas.episode import Step
from schemas.rejection import Rejection


def test_default_params_load() -> None:
    params = load_params(DEFAULT_PARAMS)
    assert params.describe.rouge_threshold == 0.8
    assert params.describe.attributes_weights == [0.4, 0.5, 0.1]


@pytest.mark.parametrize(
    ("data", "message"),
    [
        ({"describe": {"rouge_threshold": 1.7}},
         "describe.rouge_threshold: must be between 0 and 1, got 1.7"),
        ({"describe": {"n_houses": "ten"}}, "describe.n_houses: input should be a valid integer"),
        ({"describe": {"colour": 3}}, "describe.colour: unknown key"),
        ({"sim": {"renderer": "vulkan"}}, "sim.renderer: input should be 'tiny'"),
        ({"describe": {"attributes_weights": [1, 2]}}, "describe.attributes_weights: need three"),
    ],
)
def test_bad_params_give_one_clear_line(data: dict, message: str) -> None:
    with pytest.raises(ParamsError) as info:
        parse_params(data)
    text = str(info.value)
    assert text.startswith(message)
    assert "\n" not in text


def test_params_file_errors(tmp_path: Path) -> None:
    with pytest.raises(ParamsError, match="no such params file"):
        load_params(tmp_path / "missing.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("describe: [unclosed")
    with pytest.raises(ParamsError, match="not valid YAML"):
        load_params(bad)


def test_params_yaml_lists_every_section() -> None:
    data = yaml.safe_load(DEFAULT_PARAMS.read_text())
    assert set(data) == set(type(load_params()).model_fields)


def _description(i: int) -> Description:
    return Description(
        description_id=f"desc-{i:06d}", scene_type="bakery", category="store",
        attributes=[Attribute(name="Room Style", value="rustic")], text=f"a rustic bakery {i}",
        backend="offline", model="m", raw_output="Step 1: ...",
    )


def test_records_round_trip_with_schema_metadata(tmp_path: Path) -> None:
    path = tmp_path / "d.parquet"
    records = [_description(i) for i in range(25)]
    assert write_records(path, Description, records, rows_per_group=10) == 25
    assert read_records(path, Description) == records
    meta = pq.ParquetFile(path).schema_arrow.metadata
    assert meta[SCHEMA_NAME_KEY] == b"description" and meta[SCHEMA_VERSION_KEY] == b"1"
    assert pq.ParquetFile(path).metadata.num_row_groups == 3
    assert pq.ParquetFile(path).schema_arrow.equals(arrow_schema(Description),
                                                    check_metadata=False)


def test_identical_records_give_identical_bytes(tmp_path: Path) -> None:
    a, b = tmp_path / "a.parquet", tmp_path / "b.parquet"
    write_records(a, Description, [_description(i) for i in range(5)])
    write_records(b, Description, [_description(i) for i in range(5)])
    assert a.read_bytes() == b.read_bytes()


def test_failed_write_leaves_no_file(tmp_path: Path) -> None:
    path = tmp_path / "d.parquet"
    with pytest.raises(RuntimeError), RecordWriter(path, Description) as writer:
        writer.write(_description(0))
        raise RuntimeError("killed")
    assert not path.exists()
    assert list(tmp_path.iterdir()) == []


def test_reading_the_wrong_schema_names_the_file(tmp_path: Path) -> None:
    path = tmp_path / "d.parquet"
    write_records(path, Description, [_description(0)])
    with pytest.raises(RecordFileError, match="holds schema description v1, expected rejection"):
        read_records(path, Rejection)
    with pytest.raises(RecordFileError, match="missing"):
        read_records(tmp_path / "nope.parquet", Description)


def test_image_struct_is_huggingface_layout() -> None:
    image_type = arrow_schema(Step).field("image").type
    assert [f.name for f in image_type] == ["bytes", "path"]


def test_item_seeds_depend_on_id_not_order() -> None:
    assert item_seed(0, "layout", "house-1") == item_seed(0, "layout", "house-1")
    assert item_seed(0, "layout", "house-1") != item_seed(0, "layout", "house-2")
    assert item_seed(0, "layout", "house-1") != item_seed(1, "layout", "house-1")
    assert item_rng(3, "x").integers(1 << 30) == item_rng(3, "x").integers(1 << 30)


def _square_with_seed(run_seed: int, item: int) -> tuple[int, int]:
    return item, int(item_rng(run_seed, "test", item).integers(1_000_000))


@pytest.mark.slow
def test_pool_results_equal_single_worker() -> None:
    fn = functools.partial(_square_with_seed, 7)
    one = list(map_ordered(fn, range(40), ExecutionParams(workers=1)))
    two = list(map_ordered(fn, range(40), ExecutionParams(workers=2)))
    assert one == two
    assert [i for i, _ in one] == list(range(40))


def test_sharded_writer_replaces_directory_whole(tmp_path: Path) -> None:
    from pipeline.parquet import ShardedRecordWriter, iter_sharded_records, shard_paths

    target = tmp_path / "steps"
    with ShardedRecordWriter(target, Description, rows_per_shard=4) as writer:
        writer.write_all(_description(i) for i in range(10))
    assert [p.name for p in shard_paths(target)] == [
        "part-00000.parquet", "part-00001.parquet", "part-00002.parquet"]
    assert [d.description_id for d in iter_sharded_records(target, Description)] == [
        f"desc-{i:06d}" for i in range(10)]
    with pytest.raises(RuntimeError), ShardedRecordWriter(target, Description) as writer:
        writer.write(_description(99))
        raise RuntimeError("killed")
    assert len(list(iter_sharded_records(target, Description))) == 10
    assert sorted(p.name for p in tmp_path.iterdir()) == ["steps"]


def test_a_writer_whose_close_fails_leaves_no_temporary(tmp_path: Path, monkeypatch) -> None:  # noqa: ANN001
    """A disk that fills while a writer closes (its last rows, its footer, the rename) is an
    error like any other: the temporary goes, the last good output stays (the episodes
    stage's steps were left as `.steps.N.tmp` on a full disk)."""
    import errno

    import pipeline.parquet as parquet
    from pipeline.parquet import ShardedRecordWriter, iter_sharded_records

    target = tmp_path / "steps"
    with ShardedRecordWriter(target, Description, rows_per_shard=4) as writer:
        writer.write_all(_description(i) for i in range(6))

    def full(*_args: object) -> None:
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(parquet, "replace_dir", full)
    with pytest.raises(OSError, match="No space"), \
            ShardedRecordWriter(target, Description, rows_per_shard=4) as writer:
        writer.write_all(_description(i) for i in range(9))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["steps"]
    assert len(list(iter_sharded_records(target, Description))) == 6
    monkeypatch.setattr(parquet.os, "replace", full)
    with pytest.raises(OSError, match="No space"), \
            RecordWriter(tmp_path / "d.parquet", Description) as single:
        single.write(_description(0))
    assert sorted(p.name for p in tmp_path.iterdir()) == ["steps"]
