"""What `divscene show` draws, held to what it claims: house labels neither overlap nor leave the
picture, `show episode` and `show eval` count actions alike, the house GLB is the house JSON with
z negated (as docs/outputs.md says), `show frames` reads only the row groups holding the Done steps
it draws, and `divscene run` knows every DVC stage."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest
import trimesh
import yaml

from pipeline.cli import STAGES
from pipeline.config import REPO_ROOT
from pipeline.hf_shards import shard_paths
from pipeline.parquet import iter_records, read_one
from pipeline.pictures.episode import episode_title
from pipeline.pictures.evaluation import eval_captions
from pipeline.pictures.frames import done_steps
from pipeline.pictures.house import _Labels, _legend_columns, _legend_lines, draw_top_down
from pipeline.scene.house import house_glb
from schemas.episode import Episode
from schemas.house import HouseRow
from tests.support.houses import real_houses


def _overlap(a, b) -> bool:
    return not (a[2] <= b[0] or b[2] <= a[0] or a[3] <= b[1] or b[3] <= a[1])


@pytest.mark.parametrize("house", real_houses(3, "labels"), ids=lambda h: h.scene_type)
def test_house_labels_neither_overlap_nor_leave_the_picture(house) -> None:
    placed = _Labels()
    image = draw_top_down(house, placed)
    height, width = image.shape[:2]
    boxes = placed.boxes
    rooms = [f"{r.room_type} ({r.id})" for r in house.rooms]
    assert placed.texts[:len(rooms)] == rooms  # every room named, first
    assert len(boxes) == len(placed.texts) > len(rooms)
    for k, a in enumerate(boxes):
        assert 0 <= a[0] and a[2] <= width and 0 <= a[1] and a[3] <= height, (placed.texts[k], a)
        for j in range(k):
            assert not _overlap(a, boxes[j]), (placed.texts[k], placed.texts[j])
    if placed.legend:  # legend lines whole: wrapped, never cut
        _, _, col_px = _legend_columns(placed.legend, width)
        joined = " ".join(line.strip() for line in _legend_lines(placed.legend, col_px - 16))
        assert all(entry in joined for entry in placed.legend)


def test_the_legend_wraps_a_name_wider_than_the_picture() -> None:
    entry = "1: " + " ".join(["an extraordinarily long object name"] * 8)
    lines = _legend_lines([entry], 300)
    assert len(lines) > 1 and " ".join(s.strip() for s in lines) == entry


def test_show_episode_and_show_eval_count_actions_alike(tiny_run, tmp_path: Path) -> None:
    from pipeline.evaluate.harness import evaluate
    from schemas.eval import EvalEpisode

    inputs = tiny_run.artifacts.episode_inputs(tiny_run.params.sim)
    evaluate(tiny_run.params, inputs, ["oracle"], ["test"], out_root=tmp_path)
    result = next(iter_records(tmp_path / "oracle" / "episodes.parquet", EvalEpisode))
    episode = read_one(tiny_run.artifacts.episodes / "episodes.parquet", Episode, "episode_id",
                       result.episode_id, "episode")
    assert result.actions == episode.actions  # the oracle walks the shortest plan, Done included
    said = f"{episode.n_actions} actions (Done counted)"
    shortest, agent = eval_captions(episode, result)
    assert said in episode_title(episode) and said in shortest and said in agent


def test_the_glb_is_the_house_json_with_z_negated(tiny_run) -> None:
    row = next(iter_records(tiny_run.artifacts.houses / "houses.parquet", HouseRow))
    house = row.house()
    scene = trimesh.load(trimesh.util.wrap_as_stream(house_glb(house)), file_type="glb")
    for obj in house.objects[:5]:
        node = f"object:{obj.id}"
        geometry = scene.graph[node][1]
        bounds = scene.geometry[geometry].bounds
        centre = bounds.mean(axis=0)
        assert np.allclose(centre[[0, 2]], [obj.position.x, -obj.position.z], atol=0.05), obj.id
    readme = (REPO_ROOT / "docs" / "outputs.md").read_text()
    assert "**z is\nnegated**" in readme or "**z is negated**" in readme


def test_show_frames_reads_only_the_row_groups_of_its_done_steps(tiny_run, monkeypatch) -> None:
    steps_dir = tiny_run.artifacts.episodes / "steps"
    episodes = list(iter_records(tiny_run.artifacts.episodes / "episodes.parquet", Episode))
    wanted = {episodes[0].episode_id}
    holding = set()
    for shard in shard_paths(steps_dir):
        pf = pq.ParquetFile(shard)
        for group in range(pf.metadata.num_row_groups):
            rows = pf.read_row_group(group, columns=["episode_id", "action"]).to_pylist()
            if any(r["action"] == "Done" and r["episode_id"] in wanted for r in rows):
                holding.add((shard.name, group))
    full_reads = []
    original = pq.ParquetFile.read_row_group

    def counting(self, i, columns=None, **kw):
        if columns is None:  # frames and all
            full_reads.append(i)
        return original(self, i, columns=columns, **kw)

    monkeypatch.setattr(pq.ParquetFile, "read_row_group", counting)
    found = done_steps(tiny_run.artifacts, wanted)
    assert set(found) == wanted and all(s.action == "Done" for s in found.values())
    assert len(full_reads) == len(holding) < sum(
        pq.ParquetFile(p).metadata.num_row_groups for p in shard_paths(steps_dir))


def test_run_knows_every_dvc_stage(tmp_path: Path) -> None:
    stages = list(yaml.safe_load((REPO_ROOT / "dvc.yaml").read_text())["stages"])
    assert STAGES == stages
    (tmp_path / "params.yaml").write_text(yaml.safe_dump({"assets": {"library": "procedural"}}))
    done = subprocess.run([sys.executable, "-m", "pipeline.cli", "run", "assets", "--params",
                           "params.yaml", "--artifacts", "artifacts"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=300,
                          env={"PATH": str(Path(sys.executable).parent), "HOME": str(tmp_path),
                               "DIVSCENE_NO_PROGRESS": "1", "PYTHONPATH": str(REPO_ROOT)})
    assert done.returncode == 0, done.stderr[-2000:]
    assert (tmp_path / "artifacts" / "assets" / "index.parquet").is_file()
