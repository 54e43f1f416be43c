"""What reaches a Ray worker that shares no disk with the driver (pipeline/ray_files.py): the
packed bytes depend only on the files' content, a worker's copy holds the same files, and a
task's paths are moved onto that copy in partials, dataclasses, tuples and paths."""

from __future__ import annotations

import os
from dataclasses import dataclass
from functools import partial
from pathlib import Path

from pipeline import ray_files
from pipeline.paths import RunAssets
from pipeline.ray_files import Shipped, digest_of, materialise, pack, relocate


def _library(root: Path) -> Path:
    (root / "models").mkdir(parents=True)
    (root / "index.parquet").write_bytes(b"index")
    (root / "models" / "a.glb").write_bytes(b"model a")
    return root


def test_the_same_files_pack_to_the_same_bytes_whatever_their_times(tmp_path: Path) -> None:
    a, b = _library(tmp_path / "a"), _library(tmp_path / "b")
    os.utime(b / "models" / "a.glb", (1, 1))
    os.chmod(b / "index.parquet", 0o600)
    assert pack(a) == pack(b)
    (b / "models" / "a.glb").write_bytes(b"model A")
    assert pack(a) != pack(b)


def test_a_worker_copy_holds_the_files_and_is_made_once(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setattr(ray_files, "local_root", lambda: tmp_path / "node")
    data = pack(_library(tmp_path / "lib"))
    fetched = []

    def get(ref: str) -> bytes:
        fetched.append(ref)
        return data

    shipped = Shipped(str(tmp_path / "lib"), digest_of(data), "ref")
    copy = Path(materialise(shipped, get))
    assert (copy / "models" / "a.glb").read_bytes() == b"model a"
    assert (copy / "index.parquet").read_bytes() == b"index"
    assert materialise(shipped, get) == str(copy) and fetched == ["ref"]
    assert not [p for p in copy.parent.iterdir() if p.name.endswith(".tmp")]
    one = tmp_path / "TestLib.sh3f"
    one.write_bytes(b"zip")
    single = Shipped(str(one), digest_of(pack(one)), "ref2", is_file=True)
    got = Path(materialise(single, lambda _: pack(one)))
    assert got.name == "TestLib.sh3f" and got.read_bytes() == b"zip"
    absent = Path(materialise(Shipped(str(tmp_path / "none"), "", None), get))
    assert not absent.exists()


@dataclass(frozen=True)
class Job:
    archive: Path
    name: str


def work(item: object, assets: RunAssets, assets_dir: str, jobs: tuple) -> None:
    return None


def test_relocate_moves_every_path_under_a_shipped_one() -> None:
    fn = partial(work, assets=RunAssets("/drv/artifacts/assets", "/drv/tex"),
                 assets_dir="/drv/artifacts/assets",
                 jobs=(Job(Path("/drv/artifacts/assets/models/x.glb"), "/drv/artifacts/assetsX"),))
    where = {"/drv/artifacts/assets": "/node/abc", "/drv/tex": "/node/def"}
    moved = relocate(fn, where)
    assert moved.func is work
    assert moved.keywords["assets"] == RunAssets("/node/abc", "/node/def")
    assert moved.keywords["assets_dir"] == "/node/abc"
    job = moved.keywords["jobs"][0]
    assert job.archive == Path("/node/abc/models/x.glb")
    assert job.name == "/drv/artifacts/assetsX"  # a sibling's name is not under the path
    assert relocate(fn, {}) is fn
