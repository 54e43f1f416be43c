"""Infinigen's factories as a model source (pipeline/assets/factories.py): the table, the plan,
the cache key, fitting a model to its factory's sizes and front, the venv check and its one
line; and, where the Infinigen venv is built, real generation: same seed, same bytes, in
separate processes and whatever else a process made before, a time limit that kills and
replaces a worker."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
import trimesh
from PIL import Image
from trimesh.visual import TextureVisuals
from trimesh.visual.material import PBRMaterial

from pipeline.assets import factories as fac
from pipeline.assets.convert import TriangleBudget
from pipeline.config import REPO_ROOT, load_params
from pipeline.paths import Artifacts
from schemas.asset import AssetRecord
from schemas.rejection import Rejection
from tests.conftest import make_params

VENV = fac.infinigen_venv()
NEEDS_VENV = pytest.mark.skipif(fac.venv_problem(VENV) is not None,
                                reason=f"{fac.venv_problem(VENV)}")


def test_the_table_is_valid_and_every_default_factory_is_in_it() -> None:
    table = fac.load_table()
    assert len(table.factories) >= 30
    for name, entry in table.factories.items():
        assert name.endswith("Factory")
        for lo, hi in (entry.width_m, entry.depth_m, entry.height_m):
            assert 0 < lo <= hi, name
    settings = load_params(REPO_ROOT / "params.yaml").assets
    (source,) = [s for s in settings.sources if s.kind == "infinigen"]
    assert source.seeds > 0
    for name in source.factories:
        assert name in table.factories and name not in table.slow, name


def test_a_bad_table_is_one_line_naming_the_key(tmp_path: Path) -> None:
    bad = tmp_path / "t.yaml"
    bad.write_text("factories:\n  ChairFactory:\n    name: chair\n    category: c\n"
                   "    placement: sky\n    width_m: [0.4, 0.6]\n    depth_m: [0.4, 0.6]\n"
                   "    height_m: [0.8, 1.0]\n")
    with pytest.raises(fac.InfinigenError) as err:
        fac.load_table(bad)
    assert "\n" not in str(err.value) and "ChairFactory.placement" in str(err.value)


def test_the_plan_names_ids_keys_and_counts_what_it_leaves_out(tmp_path: Path) -> None:
    table = fac.load_table()
    slow = next(iter(table.slow))
    plan = fac.plan_infinigen(["ChairFactory", slow], 3, 256, tmp_path, table)
    assert [j.asset_id for j in plan.jobs] == [f"infinigen.chair_{s:04d}" for s in (1, 2, 3)]
    assert [(r.item_id, r.reason) for r in plan.rejected] == [(f"infinigen.{slow}", "too_slow")]
    keys = {j.raw_dir.name for j in plan.jobs}
    assert len(keys) == 3  # seed is in the key
    assert fac.raw_key("ChairFactory", 1, 256) != fac.raw_key("ChairFactory", 1, 128)
    assert fac.raw_key("ChairFactory", 1, 256) == plan.jobs[0].raw_dir.name
    with pytest.raises(fac.InfinigenError, match="'NoSuchFactory' is not in"):
        fac.plan_infinigen(["NoSuchFactory"], 1, 256, tmp_path, table)


def test_a_model_is_fitted_to_its_factorys_range_and_turned_to_its_front() -> None:
    entry = fac.FactoryEntry(name="oven", category="Kitchen", placement="floor",
                             width_m=(0.55, 0.9), depth_m=(0.55, 0.65), height_m=(0.8, 0.95),
                             yaw_deg=90)
    box = fac.fitted_box([1.2, 0.9, 0.6], entry, 90)  # x 1.2 deep once turned, z 0.6 wide
    assert (box.width_m, box.height_m, box.depth_m) == (0.6, 0.9, 0.65)
    # +x goes to +z: the factory's front (+x) faces +z
    turned = np.asarray(box.rotation) @ np.array([1.0, 0.0, 0.0])
    assert np.allclose(turned, [0.0, 0.0, -1.0]) or np.allclose(turned, [0.0, 0.0, 1.0])


def _raw_glb(path: Path) -> None:
    """A raw model as the generator writes it: a 1 x 2 x 3 box with a baked texture."""
    mesh = trimesh.creation.box(extents=(1.0, 2.0, 3.0))
    image = Image.new("RGB", (8, 8), (200, 30, 30))
    uv = np.tile([[0.5, 0.5]], (len(mesh.vertices), 1))
    mesh.visual = TextureVisuals(uv=uv, material=PBRMaterial(baseColorTexture=image))
    path.parent.mkdir(parents=True)
    path.write_bytes(mesh.export(file_type="glb"))


def test_a_raw_model_converts_to_a_record_with_factory_and_seed(tmp_path: Path) -> None:
    table = fac.load_table()
    (job,) = fac.plan_infinigen(["ChairFactory"], 1, 256, tmp_path / "cache", table).jobs
    _raw_glb(job.raw_dir / "model.glb")
    record = fac.convert_infinigen(job, TriangleBudget(2000, 200, 1.5), 64, tmp_path)
    assert isinstance(record, AssetRecord)
    assert (record.library, record.licence, record.factory, record.seed) == (
        "Infinigen", "bsd-3-clause", "ChairFactory", 1)
    entry = table.factories["ChairFactory"]
    for side, (lo, hi) in (("width_m", entry.width_m), ("height_m", entry.height_m),
                           ("depth_m", entry.depth_m)):
        assert lo - 1e-3 <= getattr(record, side) <= hi + 1e-3, side
    model = trimesh.load(tmp_path / f"{job.asset_id}.glb", force="mesh")
    assert abs(model.bounds[0][1]) < 1e-6  # origin at the bottom
    again = fac.convert_infinigen(job, TriangleBudget(2000, 200, 1.5), 64, tmp_path / "b")
    assert isinstance(again, AssetRecord)


def test_a_missing_venv_is_one_line_and_its_models_are_counted(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture) -> None:
    monkeypatch.setenv(fac.VENV_ENV, str(tmp_path / "no-venv"))
    params = make_params({"assets": {"cache_dir": str(tmp_path / "cache"), "sources": [
        {"kind": "infinigen", "factories": ["ChairFactory", "CupFactory"], "seeds": 2}]}})
    cached = fac.plan_infinigen(["CupFactory"], 1, 256, tmp_path / "cache",
                                fac.load_table()).jobs[0]
    _raw_glb(cached.raw_dir / "model.glb")  # one model generated earlier: still used
    plan = fac.infinigen_jobs(params.assets, params.execution)
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "3 of 4 Infinigen models left out" in err[0]
    assert "make infinigen" in err[0]
    assert [j.asset_id for j in plan.jobs] == [cached.asset_id]
    assert sorted(r.item_id for r in plan.rejected if r.reason == "source_unavailable") == [
        "infinigen.chair_0001", "infinigen.chair_0002", "infinigen.cup_0002"]
    assert plan.metrics["left_out_by_reason"] == {"source_unavailable": 3}


def test_the_venv_is_named_by_the_requirements(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv(fac.VENV_ENV, raising=False)
    path = fac.infinigen_venv()
    assert path.name == f"infinigen-{fac.requirements_sha()[:16]}"
    text = fac.REQUIREMENTS.read_text()
    assert "infinigen==1.15.5" in text and "bpy==4.2.0" in text
    pins = [line for line in text.splitlines() if line and not line.startswith("#")]
    assert all("==" in p for p in pins)  # exact pins only


def test_the_generator_imports_nothing_of_the_project() -> None:
    import ast

    tree = ast.parse(fac.GENERATOR.read_text())
    names = {a.name.split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.Import)
             for a in n.names}
    names |= {n.module.split(".")[0] for n in ast.walk(tree)
              if isinstance(n, ast.ImportFrom) and n.module}
    assert not names & {"pipeline", "stages", "schemas", "yaml", "pydantic", "trimesh"}


# ----- real generation (the Infinigen venv) -------------------------------------------------


def _generate(jobs: list[tuple[str, int, Path]]) -> list[dict]:
    """The generator run as the stage runs it, in a fresh process."""
    read_fd, write_fd = os.pipe()
    lines = "".join(json.dumps({"factory": f, "seed": s, "out": str(o)}) + "\n"
                    for f, s, o in jobs)
    proc = subprocess.Popen([str(VENV / "bin" / "python"), "-I", str(fac.GENERATOR)],
                            stdin=subprocess.PIPE, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, pass_fds=(write_fd,),
                            env={**os.environ, "DIVSCENE_ANSWER_FD": str(write_fd)}, text=True)
    os.close(write_fd)
    proc.communicate(lines, timeout=900)
    with os.fdopen(read_fd) as fh:
        answers = [json.loads(line) for line in fh if line.strip()]
    return answers[1:]  # after {"ready": true}


@pytest.mark.slow
@NEEDS_VENV
def test_same_seed_same_bytes_in_separate_processes_whatever_came_before(tmp_path: Path) -> None:
    alone = _generate([("TableDiningFactory", 2, tmp_path / "a")])
    after = _generate([("CupFactory", 5, tmp_path / "cup"),
                       ("TableDiningFactory", 2, tmp_path / "b")])
    assert all(a["ok"] for a in alone + after), alone + after
    raw_a = (tmp_path / "a" / "model.glb").read_bytes()
    raw_b = (tmp_path / "b" / "model.glb").read_bytes()
    assert raw_a == raw_b
    other = _generate([("TableDiningFactory", 3, tmp_path / "c")])
    assert other[0]["ok"] and (tmp_path / "c" / "model.glb").read_bytes() != raw_a


@pytest.mark.slow
@NEEDS_VENV
def test_a_model_over_the_time_limit_is_a_rejection_and_the_next_still_made(
        tmp_path: Path) -> None:
    table = fac.load_table()
    plan = fac.plan_infinigen(["SofaFactory", "CupFactory"], 1, 64, tmp_path, table)
    slow, quick = plan.jobs
    report = fac.generate([slow], VENV, 1, 0.5, 64, tmp_path / "log")
    assert report.failed == {slow.asset_id: ("timeout", "SofaFactory seed 1: over 0.5 s")}
    assert not slow.raw_dir.exists() and not Path(str(slow.raw_dir) + ".tmp").exists()
    report = fac.generate([quick, slow], VENV, 1, 120, 64, tmp_path / "log")
    assert report.generated == 2 and not report.failed
    assert fac.generate([quick, slow], VENV, 2, 120, 64, tmp_path / "log").cached == 2


@pytest.mark.slow
@NEEDS_VENV
def test_the_stage_draws_factory_models(tmp_path: Path) -> None:
    from stages.assets import run

    params = make_params({"assets": {"cache_dir": str(tmp_path / "cache"), "sources": [
        {"kind": "infinigen", "factories": ["CupFactory", "BookStackFactory"], "seeds": 1}]},
        "execution": {"workers": 1}})
    metrics = run(params, Artifacts(tmp_path / "artifacts"))
    assert metrics["models_per_library"] == {"Infinigen": 2}
    out = tmp_path / "artifacts" / "assets"
    assert (out / "infinigen_sheet.png").is_file()
    first = sorted(p.read_bytes() for p in (out / "models").glob("*.glb"))
    shutil.rmtree(tmp_path / "artifacts")
    run(params, Artifacts(tmp_path / "artifacts"))  # from the cache: the same bytes
    assert sorted(p.read_bytes() for p in (out / "models").glob("*.glb")) == first
    assert isinstance(Rejection, type)
