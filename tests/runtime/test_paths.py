"""One place resolves the paths a run reads under its artifacts root (pipeline/paths.py): the
asset library and `sim.textures_dir` come from the run's root, never from the working
directory, so a build under `--artifacts elsewhere` never draws another build's textures."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from pipeline.config import REPO_ROOT, ParamsError, SimParams
from pipeline.paths import Artifacts, RunAssets
from pipeline.sim.camera import Camera, textured_look
from pipeline.sim.world import World
from schemas.episode import Pose
from tests.grid.test_grid import furnished_objects, two_room_house
from tests.sim.test_textured import catalogue_dir  # noqa: F401 (a fixture)
from tests.support.tiny import make_params


def test_params_paths_resolve_under_the_runs_root(tmp_path):
    run = Artifacts(tmp_path / "elsewhere")
    assert run.run_assets(SimParams()) == RunAssets(
        library=str(tmp_path / "elsewhere" / "assets"),
        textures=str(tmp_path / "elsewhere" / "assets" / "textures"))
    absolute = SimParams(textures_dir=str(tmp_path / "mine"))
    assert run.run_assets(absolute).textures == str(tmp_path / "mine")
    assert run.run_assets(SimParams(textures_dir=None)).textures is None


def test_a_textures_dir_relative_to_the_working_directory_is_one_line():
    with pytest.raises(ParamsError) as caught:
        make_params(sim={"textures_dir": "assets/textures"})
    assert str(caught.value) == ("sim.textures_dir: must be null, an absolute path or one under "
                                 "artifacts/ (the run's artifacts root), got 'assets/textures'")


def test_a_world_without_a_run_reads_the_repositorys_root_not_the_cwd(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with World(two_room_house(furnished_objects()), SimParams()) as world:
        assert world.assets == Artifacts(REPO_ROOT / "artifacts").run_assets(SimParams())


def test_each_run_draws_its_own_roots_textures(tmp_path, catalogue_dir):  # noqa: F811
    with_textures, without = Artifacts(tmp_path / "a"), Artifacts(tmp_path / "b")
    shutil.copytree(catalogue_dir, with_textures.assets / "textures")
    house, sim, pose = two_room_house(furnished_objects()), SimParams(), Pose(x=5.5, z=2.5,
                                                                              rotation=0)
    frames = {}
    for run in (with_textures, without):
        with World(house, sim, assets=run.run_assets(sim)) as world:
            drawn = textured_look(world).catalogue
            assert (drawn is not None) == (run is with_textures)
            frames[run.root.name] = Camera(world).render(pose, True).rgb
    assert not np.array_equal(frames["a"], frames["b"])
    assert not Path(without.root).exists()  # read from, never written to
