"""Infinigen's factories as a model source (pipeline/assets/factories.py): the table, the plan,
the cache key, fitting a model to its factory's sizes and front, the venv check and its one
line; and, where the Infinigen venv is built, real generation: same seed, same bytes, in
separate processes and whatever else a process made before, a time limit that kills and
replaces a worker."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import trimesh
import yaml
from PIL import Image
from trimesh.visual import TextureVisuals
from trimesh.visual.material import PBRMaterial

from pipeline.assets import factories as fac
from pipeline.assets.convert import TriangleBudget
from pipeline.config import REPO_ROOT, load_params
from pipeline.parquet import read_records
from schemas.asset import AssetRecord
from tests.support.tiny import make_params

VENV = fac.infinigen_venv()
BUDGET = TriangleBudget(2000, 200, 1.5)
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
    assert source.seeds >= 0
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
    plan = fac.plan_infinigen(["ChairFactory", slow], 3, 256, tmp_path, table, BUDGET)
    assert [j.asset_id for j in plan.jobs] == [f"infinigen.chair_{s:04d}" for s in (1, 2, 3)]
    assert [(r.item_id, r.reason) for r in plan.rejected] == [(f"infinigen.{slow}", "too_slow")]
    keys = {j.raw_dir.name for j in plan.jobs}
    assert len(keys) == 3  # seed is in the key
    fit = plan.jobs[0].fit
    assert fac.raw_key("ChairFactory", 1, 256, fit) != fac.raw_key("ChairFactory", 1, 128, fit)
    assert fac.raw_key("ChairFactory", 1, 256, fit) == plan.jobs[0].raw_dir.name
    smaller = fac.fit_of(table.factories["ChairFactory"], TriangleBudget(1000, 200, 1.5))
    assert fac.raw_key("ChairFactory", 1, 256, smaller) != plan.jobs[0].raw_dir.name
    with pytest.raises(fac.InfinigenError, match="'NoSuchFactory' is not in"):
        fac.plan_infinigen(["NoSuchFactory"], 1, 256, tmp_path, table, BUDGET)


def test_seeds_of_gives_a_factory_its_own_seed_count(tmp_path: Path) -> None:
    table = fac.load_table()
    plan = fac.plan_infinigen(["ChairFactory", "BookFactory"], 2, 256, tmp_path, table, BUDGET,
                              {"BookFactory": 5})
    assert [j.asset_id for j in plan.jobs] == [
        "infinigen.chair_0001", "infinigen.chair_0002",
        *(f"infinigen.book_{s:04d}" for s in range(1, 6))]
    with pytest.raises(fac.InfinigenError, match="seeds_of: NoSuchFactory not in"):
        fac.plan_infinigen(["ChairFactory"], 1, 256, tmp_path, table, BUDGET,
                           {"NoSuchFactory": 2})


def test_seeds_of_names_only_factories_the_source_asks_for() -> None:
    from pydantic import ValidationError

    from pipeline.config import AssetSource

    with pytest.raises(ValidationError, match="seeds_of: BookFactory not in factories"):
        AssetSource(kind="infinigen", factories=["ChairFactory"], seeds=2,
                    seeds_of={"BookFactory": 8})
    with pytest.raises(ValidationError, match="seeds are 0 or more"):
        AssetSource(kind="infinigen", factories=["ChairFactory"], seeds=2,
                    seeds_of={"ChairFactory": -1})
    assert AssetSource(kind="infinigen", seeds=2, seeds_of={"BookFactory": 8}).seeds_of == {
        "BookFactory": 8}


def _generator_module():
    import importlib.util

    spec = importlib.util.spec_from_file_location("infinigen_generate", fac.GENERATOR)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_snapping_absorbs_float_noise_and_keeps_crowded_vertices_apart() -> None:
    gen = _generator_module()
    rng = np.random.default_rng(0)
    co = rng.uniform(-0.5, 0.5, (2000, 3)).astype(np.float32)
    co[1] = co[0] + np.float32(3e-5)  # two distinct vertices 30 um apart
    noisy = co + rng.choice([-1, 0, 1], co.shape) * np.spacing(co)  # one ulp either way
    (a, left_a), (b, left_b) = gen.snapped(co), gen.snapped(noisy)
    assert np.array_equal(a, b) and left_a == left_b == 0
    assert not np.array_equal(a[0], a[1])  # not snapped onto one point
    assert np.abs(a - co).max() <= 2.0 ** -14 + 1e-9


def test_crowded_vertices_go_on_the_finest_grid_together_whatever_their_noise() -> None:
    """Two vertices 0.1 um apart share every grid's cell: both go on the finest one's cell, so
    the decimation's input carries none of their float noise (ToiletFactory seed 3 came out
    of it another way in one fresh build of four); at 2 um apart each keeps its own cell."""
    gen = _generator_module()
    co = np.float32([[0.1, 0.2, 0.3], [0.1, 0.2, 0.3 + 1e-7], [0.4, 0.5, 0.6]])
    out, crowded = gen.snapped(co)
    ulps = np.float32([[1, -1, 1], [-1, 1, 1], [0, 0, 0]])
    noisy, again = gen.snapped(co + np.spacing(co) * ulps)
    assert crowded == again == 2 and np.array_equal(out, noisy)
    assert np.array_equal(out[0], out[1])
    assert np.all(out[:2] / gen.SNAP_LEVELS[-1] == np.round(out[:2] / gen.SNAP_LEVELS[-1]))
    co[1, 2] = np.float32(0.3 + 2e-6)
    out, crowded = gen.snapped(co)
    assert crowded == 0 and not np.array_equal(out[0], out[1])


def test_vertices_at_one_position_are_told_apart_by_their_faces_in_any_order() -> None:
    """Two coincident vertices of two triangles: their neighbourhood sums differ, and are the
    same whatever order the faces come in."""
    gen = _generator_module()
    pos = np.float32([[0, 0, 0], [0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0]])
    loops = np.array([0, 2, 3, 1, 4, 5])
    around = gen.neighbourhood(pos, loops, np.array([3, 3]))
    assert not np.array_equal(around[0], around[1])
    swapped = gen.neighbourhood(pos, np.array([1, 4, 5, 0, 2, 3]), np.array([3, 3]))
    assert np.array_equal(around, swapped)


def test_the_decimated_mesh_on_a_grid_absorbs_the_noise_snapping_left() -> None:
    """A wine glass's stem-axis vertex, crowded so `snapped` leaves it, came out of the
    collapse 1 ulp apart in two fresh builds (-2.39279078e-04 / -2.39279063e-04): on the
    QUANTUM grid both are one value, as are values near an axis 1 ulp apart, and no value
    moves by more than half a cell."""
    gen = _generator_module()
    rng = np.random.default_rng(1)
    values = np.concatenate([rng.uniform(-1e-2, 1e-2, 3000),
                             [-2.39279078e-04, 2.79927353e-05]]).astype(np.float32)
    noisy = values + rng.choice([-1, 1], values.shape) * np.spacing(values)
    a, b = gen.on_grid(values), gen.on_grid(noisy)
    assert np.array_equal(a, b)
    assert gen.on_grid(np.float32([-2.39279063e-04]))[0] == a[-2]
    assert np.abs(a - values).max() <= gen.QUANTUM / 2
    assert np.array_equal(a / gen.QUANTUM, np.round(a / gen.QUANTUM))


def test_faces_start_at_their_lowest_vertex_whatever_corner_they_came_from() -> None:
    gen = _generator_module()
    rank = np.array([3, 0, 2, 1])
    quad = [(0, 1, 2, 3), (2, 3, 0, 1)]  # the same face from another first corner
    tables = []
    for corners in quad:
        loop_vert = np.array(corners)
        rotated, table = gen._corner_order(rank, loop_vert, np.array([0]), np.array([4]))
        tables.append(table.tolist())
        assert loop_vert[rotated].tolist() == [1, 2, 3, 0]
    assert tables[0] == tables[1] == [[0, 2, 1, 3]]


@pytest.mark.skipif(not hasattr(os, "sched_setaffinity"), reason="no CPU affinity here")
def test_a_generator_process_runs_on_one_cpu_with_its_own_flags() -> None:
    """Blender's threads racing gave a bottle other bytes now and then: each generator
    process is pinned to one CPU before it starts, and keeps its argv (-P -s), pid and fds."""
    cpus = fac.worker_cpus()
    probe = ("import os, sys; print(sorted(os.sched_getaffinity(0)), sys.flags.safe_path, "
             "sys.flags.no_user_site, sys.argv[1:])")
    argv = fac._pinned(cpus[-1], [sys.executable, "-P", "-s", "-c", probe, "it's"])
    out = subprocess.run(argv, capture_output=True, text=True, check=True).stdout.strip()
    assert out == f"[{cpus[-1]}] True 1 [\"it's\"]"
    assert fac._pinned(None, ["python", "x"]) == ["python", "x"]


@NEEDS_VENV
def test_the_generators_numpy_runs_no_avx512_loop(monkeypatch: pytest.MonkeyPatch) -> None:
    """numpy 1.26's AVX-512 loops gave two book stacks other bytes than its AVX2 ones: the
    generator's environment holds its numpy to AVX2 and below, whatever the CPU has (and a
    user's NPY_ENABLE_CPU_FEATURES, which numpy refuses beside it, is not passed on)."""
    monkeypatch.setenv("NPY_ENABLE_CPU_FEATURES", "AVX2")
    env = fac._child_env(0)
    assert "NPY_ENABLE_CPU_FEATURES" not in env
    probe = ("from numpy.core._multiarray_umath import __cpu_features__ as f, "
             "__cpu_dispatch__ as d; print(sorted(k for k in d if f[k] and 'AVX512' in k))")
    out = subprocess.run([str(VENV / "bin" / "python"), "-P", "-s", "-c", probe], env=env,
                         capture_output=True, text=True, check=True).stdout.strip()
    assert out == "[]"


def _book_stack_2(cache: Path) -> tuple[fac.InfinigenJob, int]:
    """BookStackFactory seed 2 as the default params plan it, and their bake size."""
    settings = load_params(REPO_ROOT / "params.yaml").assets
    (source,) = [s for s in settings.sources if s.kind == "infinigen"]
    budget = TriangleBudget(settings.max_triangles, settings.min_triangles,
                            settings.full_budget_side_m)
    (job,) = [j for j in fac.plan_infinigen(["BookStackFactory"], 2, source.bake_px, cache,
                                            fac.load_table(), budget).jobs if j.seed == 2]
    return job, source.bake_px


@pytest.mark.slow
@NEEDS_VENV
def test_a_book_stack_comes_out_the_recorded_bytes_on_this_cpu(tmp_path: Path) -> None:
    """The stage's own path (warm, pinned generator processes with the stage's environment)
    gives, at its first try, the raw model the committed build was made from, on whatever CPU
    this is (on an AVX-512 CPU numpy's AVX-512 loops gave it other bytes)."""
    job, bake_px = _book_stack_2(tmp_path / "cache")
    recorded = fac.load_recorded()[job.raw_dir.name]
    report = fac.generate([job], VENV, 1, 600, bake_px, tmp_path / "log.txt", recorded={})
    assert report.generated == 1, report.failed
    assert fac.sha256_file(job.raw_dir / "model.glb") == recorded


@pytest.mark.slow
@NEEDS_VENV
def test_a_model_other_than_recorded_is_made_again_then_kept_and_named(tmp_path: Path) -> None:
    """Blender still gives a model other bytes now and then under load: one that is not what
    infinigen-models.lock records is generated again, up to GENERATION_TRIES times, then kept
    and named; a model cached with other bytes is not taken as cached."""
    job, bake_px = _book_stack_2(tmp_path / "cache")
    wrong = {job.raw_dir.name: "0" * 64}
    report = fac.generate([job], VENV, 1, 600, bake_px, tmp_path / "log.txt", recorded=wrong)
    assert (report.generated, report.retried) == (1, fac.GENERATION_TRIES - 1)
    assert report.unrecorded == [job.asset_id] and not report.failed
    assert not fac.is_cached(job, wrong)
    assert fac.is_cached(job, fac.load_recorded()) and fac.is_cached(job, {})
    again = fac.generate([job], VENV, 1, 600, bake_px, tmp_path / "log.txt",
                         recorded=fac.load_recorded())
    assert (again.cached, again.generated, again.retried) == (1, 0, 0)


def test_the_recorded_models_are_read_and_a_bad_line_is_one_line(tmp_path: Path) -> None:
    recorded = fac.load_recorded()
    assert len(recorded) >= 150 and all(len(v) == 64 for v in recorded.values())
    bad = tmp_path / "infinigen-models.lock"
    bad.write_text("# header\nabc 123 ChairFactory:1\n")
    with pytest.raises(fac.InfinigenError, match=r"infinigen-models.lock: line 2: expected"):
        fac.load_recorded(bad)
    assert fac.load_recorded(tmp_path / "none") == {}


def test_a_factory_measured_nondeterministic_is_left_out_with_its_reason(tmp_path: Path) -> None:
    table = fac.load_table()
    assert "MicrowaveFactory" in table.nondeterministic
    plan = fac.plan_infinigen(["MicrowaveFactory", "CupFactory"], 2, 256, tmp_path, table,
                              BUDGET)
    assert [j.asset_id for j in plan.jobs] == ["infinigen.cup_0001", "infinigen.cup_0002"]
    assert [(r.item_id, r.reason) for r in plan.rejected] == [
        ("infinigen.MicrowaveFactory", "nondeterministic")]
    assert "Mesh Boolean" in plan.rejected[0].detail


def test_a_model_is_fitted_to_its_factorys_range_and_turned_to_its_front() -> None:
    entry = fac.FactoryEntry(name="oven", category="Kitchen", placement="floor",
                             width_m=(0.55, 0.9), depth_m=(0.55, 0.65), height_m=(0.8, 0.95),
                             yaw_deg=90)
    box = fac.fitted_box([1.2, 0.9, 0.6], entry, 90)  # x 1.2 deep once turned, z 0.6 wide
    assert (box.width_m, box.height_m, box.depth_m) == (0.6, 0.9, 0.65)
    # +x goes to +z: the factory's front (+x) faces +z
    turned = np.asarray(box.rotation) @ np.array([1.0, 0.0, 0.0])
    assert np.allclose(turned, [0.0, 0.0, -1.0]) or np.allclose(turned, [0.0, 0.0, 1.0])


def _raw_glb(path: Path, inside_out: bool = False) -> None:
    """A raw model as the generator writes it: a 1 x 2 x 3 box with a baked texture (its faces
    pointing inwards with `inside_out`)."""
    mesh = trimesh.creation.box(extents=(1.0, 2.0, 3.0))
    if inside_out:
        mesh.invert()
    image = Image.new("RGB", (8, 8), (200, 30, 30))
    uv = np.tile([[0.5, 0.5]], (len(mesh.vertices), 1))
    mesh.visual = TextureVisuals(uv=uv, material=PBRMaterial(baseColorTexture=image))
    path.parent.mkdir(parents=True)
    path.write_bytes(mesh.export(file_type="glb"))


def test_a_raw_model_converts_to_a_record_with_factory_and_seed(tmp_path: Path) -> None:
    table = fac.load_table()
    (job,) = fac.plan_infinigen(["ChairFactory"], 1, 256, tmp_path / "cache", table, BUDGET).jobs
    _raw_glb(job.raw_dir / "model.glb")
    record = fac.convert_infinigen(job, BUDGET, 64, tmp_path)
    assert isinstance(record, AssetRecord)
    assert (record.library, record.licence, record.factory, record.seed) == (
        "Infinigen", "bsd-3-clause", "ChairFactory", 1)
    entry = table.factories["ChairFactory"]
    for side, (lo, hi) in (("width_m", entry.width_m), ("height_m", entry.height_m),
                           ("depth_m", entry.depth_m)):
        assert lo - 1e-3 <= getattr(record, side) <= hi + 1e-3, side
    model = trimesh.load(tmp_path / f"{job.asset_id}.glb", force="mesh")
    assert abs(model.bounds[0][1]) < 1e-6  # origin at the bottom
    (tmp_path / "b").mkdir()
    again = fac.convert_infinigen(job, BUDGET, 64, tmp_path / "b")
    assert again == record
    assert ((tmp_path / "b" / f"{job.asset_id}.glb").read_bytes()
            == (tmp_path / f"{job.asset_id}.glb").read_bytes())


def test_an_infinigen_model_drawn_hollow_is_mended(tmp_path: Path) -> None:
    """The assets stage's view check (pipeline/assets/views.py) sees Infinigen's models too: an
    inside-out one gets twins for the faces the camera sees from behind, and is kept."""
    table = fac.load_table()
    (job,) = fac.plan_infinigen(["ChairFactory"], 1, 256, tmp_path / "cache", table, BUDGET).jobs
    _raw_glb(job.raw_dir / "model.glb", inside_out=True)
    record = fac.convert_infinigen(job, BUDGET, 64, tmp_path)
    assert isinstance(record, AssetRecord) and record.two_sided_faces > 0
    model = trimesh.load(tmp_path / f"{job.asset_id}.glb", force="mesh", process=False)
    assert len(model.faces) == record.triangles
    from pipeline.assets.views import check_views

    assert check_views(model.vertices, model.faces).back_share == 0.0


def test_a_missing_venv_is_one_line_and_its_models_are_counted(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture) -> None:
    monkeypatch.setenv(fac.VENV_ENV, str(tmp_path / "no-venv"))
    params = make_params({"assets": {"cache_dir": str(tmp_path / "cache"), "sources": [
        {"kind": "infinigen", "factories": ["ChairFactory", "CupFactory"], "seeds": 2}]}})
    cached = fac.plan_infinigen(["CupFactory"], 1, 256, tmp_path / "cache",
                                fac.load_table(), BUDGET).jobs[0]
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


def _generate(jobs: list[tuple]) -> list[dict]:
    """The generator run as the stage runs it, in a fresh process; jobs (factory, seed, out)
    or (factory, seed, out, fit)."""
    read_fd, write_fd = os.pipe()
    lines = "".join(json.dumps({"factory": j[0], "seed": j[1], "out": str(j[2]),
                                **({"fit": j[3]} if len(j) > 3 else {})}) + "\n"
                    for j in jobs)
    proc = subprocess.Popen([str(VENV / "bin" / "python"), "-P", "-s", str(fac.GENERATOR)],
                            stdin=subprocess.PIPE, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, pass_fds=(write_fd,),
                            env={**os.environ, "DIVSCENE_ANSWER_FD": str(write_fd),
                                 "PYTHONHASHSEED": "0"}, text=True)
    os.close(write_fd)
    proc.communicate(lines, timeout=900)
    with os.fdopen(read_fd) as fh:
        answers = [json.loads(line) for line in fh if line.strip()]
    return answers[1:]  # after {"ready": true}


def _job_lines(jobs: list[fac.InfinigenJob], out: Path) -> list[tuple[str, int, Path, dict]]:
    return [(j.factory, j.seed, out / j.asset_id, j.fit) for j in jobs]


@pytest.mark.slow
@NEEDS_VENV
def test_same_seed_same_bytes_in_separate_processes_whatever_came_before(tmp_path: Path) -> None:
    """Blender gives a model's faces (and some vertices' last float bits) in another order
    from one spawn to the next; the generator's canonical mesh makes the raw GLB and so the
    converted one byte-identical in separate processes, whatever the process made before;
    another seed differs."""
    table = fac.load_table()
    jobs = fac.plan_infinigen(["ChairFactory", "BottleFactory"], 1, 256, tmp_path / "cache",
                              table, BUDGET).jobs
    (cup,) = fac.plan_infinigen(["CupFactory"], 1, 256, tmp_path / "cache", table, BUDGET).jobs
    (other,) = [j for j in fac.plan_infinigen(["ChairFactory"], 2, 256, tmp_path / "cache",
                                              table, BUDGET).jobs if j.seed == 2]
    alone = _generate(_job_lines(jobs, tmp_path / "a"))
    after = _generate(_job_lines([cup, *reversed(jobs), other], tmp_path / "b"))
    assert all(a["ok"] for a in alone + after), alone + after
    for job in jobs:
        raw_a = (tmp_path / "a" / job.asset_id / "model.glb").read_bytes()
        raw_b = (tmp_path / "b" / job.asset_id / "model.glb").read_bytes()
        assert raw_a == raw_b, job.asset_id
        converted = []
        for run in "ab":
            (tmp_path / f"conv_{run}").mkdir(exist_ok=True)
            at = fac.InfinigenJob(job.asset_id, job.factory, job.seed, job.entry,
                                  tmp_path / run / job.asset_id, job.fit)
            fac.convert_infinigen(at, BUDGET, 256, tmp_path / f"conv_{run}")
            converted.append((tmp_path / f"conv_{run}" / f"{job.asset_id}.glb").read_bytes())
        assert converted[0] == converted[1], job.asset_id
    chair_2 = (tmp_path / "b" / other.asset_id / "model.glb").read_bytes()
    assert chair_2 != (tmp_path / "a" / jobs[0].asset_id / "model.glb").read_bytes()


@pytest.mark.slow
@NEEDS_VENV
def test_a_model_over_the_time_limit_is_a_rejection_and_the_next_still_made(
        tmp_path: Path) -> None:
    table = fac.load_table()
    plan = fac.plan_infinigen(["SofaFactory", "CupFactory"], 1, 64, tmp_path, table, BUDGET)
    slow, quick = plan.jobs
    report = fac.generate([slow], VENV, 1, 0.5, 64, tmp_path / "log")
    assert report.failed == {slow.asset_id: ("timeout", "SofaFactory seed 1: over 0.5 s")}
    assert not slow.raw_dir.exists() and not Path(str(slow.raw_dir) + ".tmp").exists()
    report = fac.generate([quick, slow], VENV, 1, 120, 64, tmp_path / "log")
    assert report.generated == 2 and not report.failed
    assert fac.generate([quick, slow], VENV, 2, 120, 64, tmp_path / "log").cached == 2


def _run_stage(params: dict, artifacts: Path) -> subprocess.CompletedProcess:
    path = artifacts.with_suffix(".yaml")
    path.write_text(yaml.safe_dump(params, sort_keys=False))
    return subprocess.run([sys.executable, "-m", "stages.assets", "--params", str(path),
                           "--artifacts", str(artifacts)], cwd=REPO_ROOT, capture_output=True,
                          text=True, check=False)


@pytest.mark.slow
@NEEDS_VENV
def test_the_stage_draws_factory_models_the_same_bytes_on_1_and_2_workers(
        tmp_path: Path) -> None:
    """As `dvc repro` runs it, twice from an empty cache (as a fresh clone or another machine
    would): on 1 and on 2 workers the models are generated again and come out the same bytes;
    a third run finds them cached."""
    params = yaml.safe_load((REPO_ROOT / "params.yaml").read_text())
    params["assets"].update(cache_dir=str(tmp_path / "cache"), sources=[
        {"kind": "infinigen", "factories": ["BottleFactory", "ChairFactory"], "seeds": 1}])
    params["execution"]["workers"] = 1
    first = _run_stage(params, tmp_path / "one")
    assert first.returncode == 0, first.stderr
    assert "generating 2 Infinigen models (0 cached)" in first.stderr
    index = read_records(tmp_path / "one" / "assets" / "index.parquet", AssetRecord)
    assert [(r.factory, r.seed, r.library) for r in index] == [
        ("BottleFactory", 1, "Infinigen"), ("ChairFactory", 1, "Infinigen")]
    assert (tmp_path / "one" / "assets" / "infinigen_sheet.png").is_file()
    params["execution"]["workers"] = 2
    params["assets"]["cache_dir"] = str(tmp_path / "other_cache")
    second = _run_stage(params, tmp_path / "two")
    assert second.returncode == 0, second.stderr
    assert "generating 2 Infinigen models (0 cached)" in second.stderr
    third = _run_stage(params, tmp_path / "three")
    assert third.returncode == 0 and "generating" not in third.stderr  # all cached
    for name in ("index.parquet", "infinigen_sheet.png", "metrics.json"):
        assert ((tmp_path / "one" / "assets" / name).read_bytes()
                == (tmp_path / "two" / "assets" / name).read_bytes()), name
    models = sorted(p.name for p in (tmp_path / "one" / "assets" / "models").iterdir())
    assert models == ["infinigen.bottle_0001.glb", "infinigen.chair_0001.glb"]
    for name in models:
        assert ((tmp_path / "one" / "assets" / "models" / name).read_bytes()
                == (tmp_path / "two" / "assets" / "models" / name).read_bytes()), name


def test_a_flat_or_undecimated_raw_model_is_rejected_with_its_reason(tmp_path: Path) -> None:
    table = fac.load_table()
    flat, dense = fac.plan_infinigen(["ChairFactory"], 2, 256, tmp_path, table, BUDGET).jobs
    flat.raw_dir.mkdir(parents=True)
    square = trimesh.Trimesh([[0, 0, 0], [1, 0, 0], [1, 0, 1], [0, 0, 1]], [[0, 2, 1], [0, 3, 2]])
    flat.raw_dir.joinpath("model.glb").write_bytes(square.export(file_type="glb"))
    dense.raw_dir.mkdir(parents=True)
    sphere = trimesh.creation.icosphere(subdivisions=6)  # 81,920 triangles
    dense.raw_dir.joinpath("model.glb").write_bytes(sphere.export(file_type="glb"))
    got = [fac.convert_infinigen(j, BUDGET, 64, tmp_path) for j in (flat, dense)]
    assert [(r.item_id, r.reason) for r in got] == [(flat.asset_id, "degenerate"),
                                                     (dense.asset_id, "over_budget")]
    assert "81920 triangles" in got[1].detail


def test_a_venv_that_cannot_be_built_is_one_line(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                 capsys: pytest.CaptureFixture) -> None:
    monkeypatch.setenv(fac.VENV_ENV, str(tmp_path / "venv"))
    monkeypatch.setattr(fac.shutil, "which", lambda name: None)
    monkeypatch.setattr(fac.sys, "version_info", (3, 12, 0))
    assert fac.main(["build"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["make infinigen: Infinigen needs Python 3.11 (python3.11 is not on PATH); "
                   "the assets stage will build from the other libraries"]
