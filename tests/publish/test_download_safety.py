"""`divscene download` when something else is in the way: a second run, a symlink in DEST, a
server that sends an HTML page, bytes that change after the transfer, a partial selection."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pyarrow.parquet as pq
import pytest
import yaml

from pipeline.download import fetch as dl
from pipeline.download.dest import dest_lock
from pipeline.download.errors import DownloadError
from pipeline.download.run import verify_tree
from tests.publish.test_download import dataset, fetch, largest_shard  # noqa: F401 - the fixture

HTML = b"<!DOCTYPE html>\n<html><head><title>Sign in</title></head><body>log in</body></html>\n"


def test_a_second_run_into_the_same_dest_fails_with_one_line(dataset: Path,  # noqa: F811
                                                             tmp_path: Path) -> None:
    dest = tmp_path / "dest"
    dest.mkdir()
    with dest_lock(dest):  # a first run holds DEST
        with pytest.raises(DownloadError) as info:
            fetch(str(dataset), dest)
    assert "another download into it is running" in str(info.value)
    assert "\n" not in str(info.value)
    assert not any(dest.rglob("*.parquet"))  # the second run wrote nothing
    fetch(str(dataset), dest)  # free again
    assert verify_tree(dest) == [] and not (dest / ".download.lock").exists()


def test_a_partial_dir_symlinked_outside_is_refused(dataset: Path,  # noqa: F811
                                                    tmp_path: Path) -> None:
    dest, outside = tmp_path / "dest", tmp_path / "outside"
    dest.mkdir()
    outside.mkdir()
    (dest / ".partial").symlink_to(outside)
    with pytest.raises(DownloadError, match=r"\.partial: is a symlink inside"):
        fetch(str(dataset), dest)
    assert not any(outside.iterdir())


def test_a_lock_file_symlink_is_refused(tmp_path: Path) -> None:
    dest = tmp_path / "dest"
    dest.mkdir()
    (dest / ".download.lock").symlink_to(tmp_path / "target")
    with pytest.raises(DownloadError, match="is a symlink"), dest_lock(dest):
        pass
    assert not (tmp_path / "target").exists()


def test_an_html_page_instead_of_a_shard_is_named_and_not_kept(dataset: Path,  # noqa: F811
                                                               tmp_path: Path) -> None:
    source = tmp_path / "source"
    shutil.copytree(dataset, source)
    shard = largest_shard(source)
    (source / shard).write_bytes(HTML)  # what a proxy's login page looks like
    dest = tmp_path / "dest"
    with pytest.raises(DownloadError) as info:
        fetch(str(source), dest, workers=1)
    assert f"{shard}: the source sent an HTML page" in str(info.value)
    assert not (dest / ".partial" / shard).exists() and not (dest / shard).exists()


def test_bytes_are_verified_from_the_file_before_the_rename(
        dataset: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:  # noqa: F811
    """Something changes the partial file after the transfer saw good bytes (another writer,
    a bad disk): the file under its final name must never hold those bytes."""
    shard = largest_shard(dataset)
    transfer = dl.Fetcher._transfer

    def then_corrupt(self, entry, partial):  # type: ignore[no-untyped-def]
        got = transfer(self, entry, partial)
        if entry.path == shard:
            data = bytearray(partial.read_bytes())
            data[len(data) // 2] ^= 0xFF
            partial.write_bytes(bytes(data))
        return got

    monkeypatch.setattr(dl.Fetcher, "_transfer", then_corrupt)
    dest = tmp_path / "dest"
    with pytest.raises(DownloadError, match=f"{shard}: does not match the manifest"):
        fetch(str(dataset), dest, workers=1)
    assert not (dest / shard).exists()


def test_a_partial_download_has_a_card_of_what_it_fetched(dataset: Path,  # noqa: F811
                                                          tmp_path: Path) -> None:
    datasets = pytest.importorskip("datasets")
    dest = tmp_path / "dest"
    fetch(str(dataset), dest, configs=["sft"])
    card = (dest / "README.md").read_text()
    meta = yaml.safe_load(card.split("---\n")[1])
    assert [c["config_name"] for c in meta["configs"]] == ["sft"]
    assert verify_tree(dest) == []  # the manifest written to DEST lists what is there
    listed = {f["path"] for f in json.loads((dest / "manifest.json").read_text())["files"]}
    # sft is a filtered view of sft_full's files (pipeline/publish/views.py): those come along
    assert all(not p.startswith("data/") or p.startswith("data/sft_full/") for p in listed)
    assert meta["configs"][0]["filters"] == [["in_sft", "==", True]]  # kept by the cut
    loaded = datasets.load_dataset(str(dest), "sft", cache_dir=str(tmp_path / "hf"))
    kept = pq.read_table(dataset.parent / "postprocess" / "samples.parquet",
                         columns=["sample_id", "split"]).to_pylist()
    assert set(loaded) == {"train", "validation", "test"}
    for split in loaded:  # sft's rows, not the sft_full rows its files hold
        assert loaded[split]["sample_id"] == [r["sample_id"] for r in kept
                                              if r["split"] == split]
        assert "in_sft" not in loaded[split].features
