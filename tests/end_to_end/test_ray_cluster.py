"""`dvc repro` on a real Ray cluster whose worker nodes share no disk with the driver: a head
started with `ray start --head` holding no CPUs, worker nodes that cannot read the repository,
its artifacts, its caches or the asset library's sources (tests/support/ray_cluster.py), and a small
profile with a real (test-made) model library and texture catalogue. Every file under
artifacts/ equals the local backend's build; a worker node killed during episodes costs
nothing but time; an unreachable head is one line."""

from __future__ import annotations

import io
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
import yaml
from PIL import Image

from pipeline.config import REPO_ROOT
from pipeline.parquet import write_records
from pipeline.profile import deep_merge
from schemas.asset import TextureRecord
from schemas.house import HouseRow
from tests.assets.test_assets import make_sh3f
from tests.support.dvc_repo import BIN, dvc, isolated_env, make_repo
from tests.support.houses import real_houses
from tests.support.ray_cluster import Cluster, free_port

pytest.importorskip("ray", reason="the ray package is not installed")
# One Ray at a time on the machine: under `make test` this file and the local Ray backend's share
# a worker (tests/conftest.py).
pytestmark = pytest.mark.xdist_group("ray")

SMALL = {
    "describe": {"n_houses": 5},
    "layout": {"n_pictures": 1, "split": {"test_scene_types": 1, "valid_houses": 1}},
    "sim": {"width": 48, "height": 48},
    "grid": {"n_pictures": 1},
    "episodes": {"per_train_house": 2, "per_eval_house": 1, "n_pictures": 1},
    "eval": {"max_steps": 30},
}
# The stages that map per-item work (and what they need); instruct, postprocess and publish run
# in the driver alone whatever the backend.
STAGES = ["assets", "layout", "grid", "episodes", "eval"]
TEXTURES = ["beigeTile", "blackAndWhiteTiles", "darkBlueTile", "grass", "greyTile",
            "lightBlueTile", "marbleWall", "oldWoodenFloor", "pavingStone", "pebbles",
            "redTiles", "roughcast", "stone", "stoneTiles", "woodenFloor"]


def make_textures(folder: Path) -> Path:
    """A texture catalogue as the assets stage writes one: every texture the finishes name."""
    folder.mkdir(parents=True)
    records = []
    for k, tid in enumerate(TEXTURES):
        image = Image.new("RGB", (16, 16), (40 + 13 * k, 200 - 9 * k, 90))
        for x in range(0, 16, 4):
            image.paste((250, 250, 250), (x, x, x + 2, x + 2))
        buf = io.BytesIO()
        image.save(buf, format="PNG")
        (folder / f"{tid}.png").write_bytes(buf.getvalue())
        records.append(TextureRecord(
            texture_id=tid, library="test", source_id=f"test#{tid}", name=tid,
            category="Floor", width_m=0.5, height_m=0.5, licence="CC0-1.0",
            licence_text="CC0", creator="test", source_sha256="0" * 64,
            image_path=f"textures/{tid}.png"))
    write_records(folder / "textures.parquet", TextureRecord, records)
    return folder


def tree(repo: Path) -> dict[str, bytes]:
    return {p.relative_to(repo).as_posix(): p.read_bytes()
            for p in sorted((repo / "artifacts").rglob("*")) if p.is_file()}


def assert_same_trees(local: dict[str, bytes], on_ray: dict[str, bytes]) -> None:
    assert sorted(local) == sorted(on_ray)
    differ = [name for name in local if local[name] != on_ray[name]]
    assert not differ, differ


@pytest.fixture(scope="module")
def world(tmp_path_factory: pytest.TempPathFactory):
    """The sources (outside the repositories), the local build, and a running cluster whose
    worker nodes see none of the test's files."""
    if not (REPO_ROOT / ".git").exists():
        pytest.skip("needs the git checkout")
    tmp = tmp_path_factory.mktemp("cluster")
    env = isolated_env(tmp)
    libs = tmp / "sources" / "libs"
    libs.mkdir(parents=True)
    make_sh3f(libs / "TestLib.sh3f")
    textures = make_textures(tmp / "sources" / "textures")
    profile = deep_merge(SMALL, {
        "assets": {"sources": [{"kind": "sh3f", "path": str(libs)}]},
        "sim": {"textures_dir": str(textures)}})
    local = make_repo(tmp / "local", profile, env)
    dvc(["repro", "-q", *STAGES], local, env)
    cluster = Cluster(hidden=[tmp, REPO_ROOT / "artifacts", REPO_ROOT / ".cache"])
    try:
        cluster.start_head()
        cluster.add_worker()
    except Exception:
        cluster.stop()
        raise
    ray_profile = deep_merge(profile, {"execution": {"backend": "ray",
                                                     "ray_address": cluster.address}})
    yield tmp, env, local, ray_profile, cluster
    cluster.stop()


def _no_disk_of_the_driver(cluster: Cluster, paths: list[Path]) -> list[bool]:
    """What a task on the cluster sees of these paths."""
    code = ("import os, ray, logging, sys; ray.init(address=sys.argv[1], "
            "logging_level=logging.ERROR, log_to_driver=False)\n"
            "f = ray.remote(lambda ps: [os.path.exists(p) for p in ps])\n"
            "print(ray.get(f.remote(sys.argv[2:])))")
    done = subprocess.run([sys.executable, "-c", code, cluster.address, *map(str, paths)],
                          env=cluster.env, capture_output=True, text=True, timeout=120, cwd="/")
    assert done.returncode == 0, done.stderr[-2000:]
    return eval(done.stdout.strip().splitlines()[-1])  # a list of booleans


@pytest.fixture(scope="module")
def on_ray(world) -> tuple[Path, dict[str, str]]:
    """The same profile's `dvc repro` with backend ray on the cluster."""
    tmp, env, _, ray_profile, cluster = world
    repo = make_repo(tmp / "on-ray", ray_profile, env)
    if cluster.isolation == "unshare":  # the worker node cannot read any of the driver's files
        seen = _no_disk_of_the_driver(cluster, [repo / "params.yaml", tmp / "sources",
                                                tmp / "local"])
        assert seen == [False, False, False]
    env = {**env, "RAY_AUTH_TOKEN": cluster.env["RAY_AUTH_TOKEN"]}
    dvc(["repro", "-q", *STAGES], repo, env)
    return repo, env


@pytest.mark.slow
def test_dvc_repro_on_a_cluster_that_shares_no_disk_writes_the_local_bytes(world, on_ray
                                                                           ) -> None:
    local, (repo, _) = world[2], on_ray
    assert_same_trees(tree(local), tree(repo))
    assert list((repo / "artifacts/assets/models").glob("*.glb"))  # a real library shipped
    assert (repo / "artifacts/eval/oracle/episodes.parquet").is_file()


@pytest.mark.slow
def test_a_worker_node_killed_during_episodes_changes_no_byte(world, on_ray) -> None:
    """Two worker nodes; one is killed (its whole process group, at once) once the episodes
    stage has finished a house: its tasks run again on the other, and every byte is the
    same."""
    local, cluster, (repo, env) = world[2], world[4], on_ray
    env = {**env, "DIVSCENE_CHECKPOINT_SECONDS": "0"}
    spare = cluster.add_worker()  # where the killed node's tasks go
    victim = cluster.workers[0]
    checkpoints = repo / ".cache/checkpoints/episodes"
    stage = subprocess.Popen([str(BIN / "dvc"), "repro", "-q", "--force", "--single-item",
                              "episodes"], cwd=repo, env=env, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
    killed_mid_stage = threading.Event()

    def kill_once_a_house_is_done() -> None:
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline and stage.poll() is None:
            if list(checkpoints.glob("*/*.ckpt")):
                cluster.kill(victim)
                killed_mid_stage.set()
                return
            time.sleep(0.1)

    killer = threading.Thread(target=kill_once_a_house_is_done)
    killer.start()
    _, err = stage.communicate(timeout=600)
    killer.join()
    assert stage.returncode == 0, err[-3000:]
    assert killed_mid_stage.is_set(), "the stage ended before a house was done"
    assert victim.poll() is not None and spare.poll() is None
    assert_same_trees(tree(local), tree(repo))


def test_an_unreachable_head_is_one_line(tmp_path: Path) -> None:
    """No cluster at the address: the stage says so at once, in one line, and exits non-zero."""
    params = tmp_path / "params.yaml"
    data = yaml.safe_load((REPO_ROOT / "params.yaml").read_text())
    data["execution"] = {"workers": 1, "backend": "ray",
                         "ray_address": f"127.0.0.1:{free_port()}"}
    params.write_text(yaml.safe_dump(data, sort_keys=False))
    artifacts = tmp_path / "artifacts"
    (artifacts / "houses").mkdir(parents=True)
    write_records(artifacts / "houses/houses.parquet", HouseRow,
                  [HouseRow.from_house(h) for h in real_houses(1, "unreachable")])
    started = time.monotonic()
    done = subprocess.run([sys.executable, "-m", "stages.grid", "--params", str(params),
                           "--artifacts", str(artifacts)], cwd=REPO_ROOT, capture_output=True,
                          text=True, timeout=120)
    assert time.monotonic() - started < 60
    assert done.returncode == 2, done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("grid: execution.ray_address: no Ray head"), \
        done.stderr
