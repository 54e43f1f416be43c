"""One spelling of the splits everywhere a user types or reads one (schemas/vocab.py): the rows,
the CLI's --split, the published file names, the LLaVA files and the card say `validation`;
any other name is refused with one line naming the three, never taken silently."""

from __future__ import annotations

import json
from pathlib import Path

import pyarrow.parquet as pq
import pytest

from pipeline.config import SplitParams
from pipeline.layout.splits import assign_splits
from schemas.vocab import SPLITS, SplitNameError, check_split
from tests.end_to_end.test_robust import _cli, _one_line


def test_the_one_spelling_is_hugging_faces() -> None:
    assert SPLITS == ("train", "validation", "test")
    assert [check_split(s) for s in SPLITS] == list(SPLITS)
    for wrong in ("valid", "val", "Validation", "dev", "eval"):
        with pytest.raises(SplitNameError, match="the splits are train, validation, test"):
            check_split(wrong)
    with pytest.raises(SplitNameError, match="did you mean 'validation'"):
        check_split("valid")


def test_layout_writes_the_same_spelling() -> None:
    houses = [(f"house-{k:06d}", f"type{k % 9}") for k in range(40)]
    split = assign_splits(houses, SplitParams(test_scene_types=3, valid_houses=2), 0)
    assert set(split.values()) == set(SPLITS)


@pytest.mark.parametrize("args", [
    ["eval", "--agent", "random", "--split", "valid"],
    ["show", "frames", "--split", "valid"],
    ["download", "nowhere", "dest", "--split", "valid"],
    ["export", "llava", "dest", "--split", "valid"],
])
def test_every_split_option_refuses_another_spelling(args: list[str], tmp_path: Path) -> None:
    done = _cli([*args, "--artifacts", str(tmp_path)] if args[0] != "download" else args,
                tmp_path)
    _one_line(done, "--split: unknown split 'valid' (did you mean 'validation'?)",
              "the splits are train, validation, test")
    assert done.returncode == 2


def test_the_tiny_builds_rows_and_files_say_validation(tiny_run) -> None:
    artifacts = tiny_run.artifacts
    for path in (artifacts.houses / "houses.parquet", artifacts.episodes / "episodes.parquet",
                 artifacts.instruct / "samples.parquet",
                 artifacts.postprocess / "samples.parquet"):
        values = set(pq.read_table(path, columns=["split"]).column("split").to_pylist())
        assert values == set(SPLITS), (path, values)
    for split in SPLITS:
        records = json.loads((artifacts.instruct / "llava" / f"{split}.json").read_text())
        assert records and {r["split"] for r in records} == {split}
    assert tiny_run.metrics["instruct"]["samples_per_split"].keys() == set(SPLITS)


def test_export_llava_keeps_the_splits_apart(tiny_run, tmp_path: Path) -> None:
    """`divscene export llava` as a user runs it: one file per split, no house in two, every
    record naming its split and every frame it names written."""
    root = tiny_run.artifacts.root
    done = _cli(["export", "llava", str(tmp_path / "all"), "--artifacts", str(root)], tmp_path)
    assert done.returncode == 0, done.stderr
    houses = {}
    for split in SPLITS:
        records = json.loads((tmp_path / "all" / f"{split}.json").read_text())
        assert records and all(r["split"] == split for r in records)
        assert all((tmp_path / "all" / p).is_file() for r in records for p in r["image"])
        houses[split] = {r["id"].rsplit("-ep", 1)[0] for r in records}
        assert f"{split}.json: {len(records)} samples" in done.stdout
    assert not houses["train"] & (houses["validation"] | houses["test"])
    assert not houses["validation"] & houses["test"]
    assert not (tmp_path / "all" / "llava.json").exists()
    done = _cli(["export", "llava", str(tmp_path / "test"), "--artifacts", str(root),
                 "--split", "test"], tmp_path)
    assert done.returncode == 0, done.stderr
    assert sorted(p.name for p in (tmp_path / "test").glob("*.json")) == ["test.json"]


def test_instruct_removes_the_one_file_llava_export_of_earlier_builds(tiny_run, tmp_path) -> None:
    import shutil

    import stages.instruct
    from pipeline.paths import Artifacts

    root = tmp_path / "artifacts"
    for sub in ("episodes", "grid"):
        shutil.copytree(tiny_run.artifacts.root / sub, root / sub)
    (root / "instruct").mkdir()
    (root / "instruct" / "llava.json").write_text("[]")  # every split in one file, as before
    stages.instruct.run(tiny_run.params, Artifacts(root))
    assert not (root / "instruct" / "llava.json").exists()
    assert sorted(p.name for p in (root / "instruct" / "llava").iterdir()) == [
        "test.json", "train.json", "validation.json"]
