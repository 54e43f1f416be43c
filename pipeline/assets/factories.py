"""Infinigen's procedural indoor factories as a model source (`assets.sources`, kind infinigen).

Infinigen (PyPI `infinigen`, BSD-3-Clause, Princeton) pins numpy<2, trimesh<3.23 and bpy 4.2, so
it lives in a venv of its own (requirements-infinigen.txt, built once per machine by `make
infinigen`, in `infinigen_venv()`), and pipeline/assets/infinigen_generate.py runs in it as a
subprocess: given (factory, seed) it writes one raw GLB (colours baked to one texture). Raw
outputs are cached under <assets.cache_dir>/infinigen/<key>/, the key a hash of everything
that changes them (the generator script, the requirements, factory, seed, bake size, the numpy
loops it may use: `NUMPY_AVX512`), so a fresh clone pays generation once and a params change
generates only new pairs. Each raw model is then converted like the Sweet Home 3D ones
(convert.py) to the size range and front of its factory in prompts/assets/infinigen.yaml.
"""

from __future__ import annotations

import hashlib
import json
import os
import selectors
import shutil
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import numpy as np
import trimesh
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from pipeline.assets.convert import ConversionError, TargetBox, TriangleBudget, convert, glb_bytes
from pipeline.assets.views import check_views, hollow_detail, with_twins
from pipeline.config import AssetSource, AssetsParams, ExecutionParams, load_params
from pipeline.io import sha256_file
from pipeline.local_backend import resolve_workers
from pipeline.paths import PROMPTS_DIR, REPO_ROOT
from schemas.asset import AssetRecord
from schemas.rejection import Rejection

LIBRARY = "Infinigen"
LICENCE = "bsd-3-clause"
LICENCE_TEXT = ("BSD 3-Clause License, Copyright (c) 2023-2024 Princeton University "
                "(Infinigen, procedurally generated)")
CREATOR = "Princeton Vision & Learning Lab (Infinigen)"
TABLE_FILE = PROMPTS_DIR / "assets" / "infinigen.yaml"
REQUIREMENTS = REPO_ROOT / "requirements-infinigen.txt"
# sha256 of each raw model the committed build was made from, by cache key: Blender still gives a
# model other bytes now and then under load (BowlFactory seed 2 in a fresh clone beside CI), so a
# model that comes out other than recorded is generated again, up to GENERATION_TRIES times
RECORDED = REPO_ROOT / "infinigen-models.lock"
GENERATION_TRIES = 4
GENERATOR = Path(__file__).with_name("infinigen_generate.py")
VENV_ENV = "DIVSCENE_INFINIGEN_VENV"
READY_TIMEOUT_S = 600.0  # importing bpy and infinigen and reading the gin configs
SHEET = "infinigen_sheet.png"
# numpy 1.26's AVX-512 loops give other last bits than its AVX2 ones (BookStackFactory seeds 1
# and 2 came out other GLBs on an AVX-512 EPYC, and so every stage after assets): the generator's
# numpy keeps to AVX2 and below on every CPU (a feature the CPU lacks is ignored by numpy)
NUMPY_AVX512 = ("AVX512F AVX512CD AVX512_KNL AVX512_KNM AVX512_SKX AVX512_CLX AVX512_CNL "
                "AVX512_ICL")
FLAT_SIDE = 1e-3  # a model with a side this share of its largest is flat: a failed spawn
# A raw model still above this multiple of its budget could not be decimated in Blender (parts
# that are soups of faces); decimating the exported, UV-split mesh shatters it, so it is left out
OVER_BUDGET = 4
# The generator decimates each mesh to the triangle budget its conversion will allow (a welded
# mesh decimates well; the exported one is split into UV islands, and decimating that shatters it)


class FactoryEntry(BaseModel):
    """One factory of prompts/assets/infinigen.yaml."""

    model_config = ConfigDict(extra="forbid")

    name: str
    category: str
    tags: list[str] = Field(default_factory=list)
    placement: Literal["floor", "wall", "surface", "ceiling"]
    # [min, max] metres per side (width along x, the front's side; depth along z, front to back)
    width_m: tuple[float, float]
    depth_m: tuple[float, float]
    height_m: tuple[float, float]
    yaw_deg: Literal[0, 90, 180, 270] = 0  # about +y, turning the factory's front to +z
    note: str = ""


class FactoryTable(BaseModel):
    model_config = ConfigDict(extra="forbid")

    factories: dict[str, FactoryEntry]
    slow: dict[str, str] = Field(default_factory=dict)  # factory -> why it is left out
    # factory -> why its models differ from one process to the next (left out: same params,
    # same bytes on any machine)
    nondeterministic: dict[str, str] = Field(default_factory=dict)


class InfinigenError(RuntimeError):
    """The source cannot be used; the message says why in one line."""


def load_table(path: Path = TABLE_FILE) -> FactoryTable:
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
        return FactoryTable.model_validate(data)
    except (OSError, yaml.YAMLError) as exc:
        raise InfinigenError(f"{path}: not readable YAML: {exc}") from None
    except ValidationError as exc:
        first = exc.errors()[0]
        where = ".".join(str(p) for p in first["loc"])
        raise InfinigenError(f"{path}: {where}: {first['msg']}") from None


def requirements_sha(path: Path = REQUIREMENTS) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def infinigen_venv() -> Path:
    """$DIVSCENE_INFINIGEN_VENV, else ~/.cache/divscene/infinigen-<sha of the requirements>:
    one per machine and requirements, shared by every clone (like pip's cache)."""
    if os.environ.get(VENV_ENV):
        return Path(os.environ[VENV_ENV]).expanduser()
    return Path.home() / ".cache" / "divscene" / f"infinigen-{requirements_sha()[:16]}"


def venv_problem(venv: Path) -> str | None:
    """None when the venv is built (its stamp names these requirements), else why not."""
    stamp = venv / ".installed"
    if not (venv / "bin" / "python").exists() or not stamp.exists():
        return (f"no Infinigen venv at {venv} (`make infinigen` builds it; needs Python 3.11 and "
                f"PyPI)")
    if stamp.read_text().strip() != requirements_sha():
        return f"the Infinigen venv at {venv} was built from other requirements (`make infinigen`)"
    return None


@dataclass(frozen=True)
class InfinigenJob:
    """One (factory, seed) to generate and convert (picklable)."""

    asset_id: str
    factory: str
    seed: int
    entry: FactoryEntry
    raw_dir: Path  # <cache>/infinigen/<key>/: model.glb and meta.json when generated
    fit: dict  # fit_of: for the generator's decimation


@dataclass
class InfinigenPlan:
    jobs: list[InfinigenJob] = field(default_factory=list)  # generated: to convert
    rejected: list[Rejection] = field(default_factory=list)
    metrics: dict = field(default_factory=dict)
    sources: list[dict] = field(default_factory=list)  # sources.json rows


def _reject(item_id: str, reason: str, detail: str) -> Rejection:
    return Rejection(stage="assets", item_id=item_id, reason=reason, detail=detail)


def asset_id(factory: str, seed: int) -> str:
    base = factory.removesuffix("Factory")
    snake = "".join(f"_{c.lower()}" if c.isupper() else c for c in base).strip("_")
    return f"infinigen.{snake}_{seed:04d}"


def fit_of(entry: FactoryEntry, budget: TriangleBudget) -> dict:
    """What the generator needs to decimate to the conversion's budget (see its `budget`)."""
    return {"width": list(entry.width_m), "height": list(entry.height_m),
            "depth": list(entry.depth_m), "yaw": entry.yaw_deg, "max": budget.max_triangles,
            "min": budget.min_triangles, "full_side_m": budget.full_side_m}


def raw_key(factory: str, seed: int, bake_px: int, fit: dict) -> str:
    digest = hashlib.sha256()
    for part in (GENERATOR.read_bytes(), REQUIREMENTS.read_bytes(),
                 f"{factory}|{seed}|{bake_px}|{json.dumps(fit, sort_keys=True)}".encode(),
                 NUMPY_AVX512.encode()):  # a cache made with AVX-512 loops is made again
        digest.update(hashlib.sha256(part).digest())
    return digest.hexdigest()[:24]


def plan_infinigen(factories: list[str], seeds: int, bake_px: int, cache: Path,
                   table: FactoryTable, budget: TriangleBudget,
                   seeds_of: dict[str, int] | None = None) -> InfinigenPlan:
    """Every (factory, seed) asked for, seeds 1..seeds (1..seeds_of[name] for a factory it
    names), factories in the order given (all of the table's when empty); the slow and the
    nondeterministic factories come back as rejections, unknown names as an error."""
    seeds_of = seeds_of or {}
    unknown = sorted(set(seeds_of) - set(table.factories))
    if unknown:
        raise InfinigenError(f"assets.sources: infinigen seeds_of: {', '.join(unknown)} not in "
                             f"{TABLE_FILE.relative_to(REPO_ROOT)}")
    plan = InfinigenPlan()
    for name in factories or list(table.factories):
        if name in table.slow:
            plan.rejected.append(_reject(f"infinigen.{name}", "too_slow", table.slow[name]))
            continue
        if name in table.nondeterministic:
            plan.rejected.append(_reject(f"infinigen.{name}", "nondeterministic",
                                         table.nondeterministic[name]))
            continue
        entry = table.factories.get(name)
        if entry is None:
            raise InfinigenError(f"assets.sources: infinigen factory {name!r} is not in "
                                 f"{TABLE_FILE.relative_to(REPO_ROOT)}")
        fit = fit_of(entry, budget)
        for seed in range(1, seeds_of.get(name, seeds) + 1):
            key = raw_key(name, seed, bake_px, fit)
            plan.jobs.append(InfinigenJob(asset_id(name, seed), name, seed, entry,
                                          cache / "infinigen" / key, fit))
    return plan


def plan_source(source: AssetSource, cache: Path, table: FactoryTable,
                budget: TriangleBudget) -> InfinigenPlan:
    """`plan_infinigen` of one `kind: infinigen` source of params."""
    return plan_infinigen(source.factories, source.seeds, source.bake_px, cache, table, budget,
                          source.seeds_of)


# ----- generation (the Infinigen venv's processes) ------------------------------------------


@dataclass
class GenerationReport:
    generated: int = 0
    cached: int = 0
    seconds: list[float] = field(default_factory=list)
    failed: dict[str, tuple[str, str]] = field(default_factory=dict)  # asset id -> reason, why
    retried: int = 0  # generations made again because the bytes were not the recorded ones
    unrecorded: list[str] = field(default_factory=list)  # kept other than recorded after tries


class _Worker:
    """One warm generator process: jobs on its stdin, one answer a line on a pipe of its own
    (DIVSCENE_ANSWER_FD); its stdout and stderr go to the log."""

    def __init__(self, venv: Path, bake_px: int, log: Path, cpu: int | None = None) -> None:
        read_fd, write_fd = os.pipe()
        self.log = log.open("ab")
        self.proc = subprocess.Popen(
            _pinned(cpu, [str(venv / "bin" / "python"), "-P", "-s", str(GENERATOR),
                          "--bake-px", str(bake_px)]),
            stdin=subprocess.PIPE, stdout=self.log, stderr=subprocess.STDOUT,
            pass_fds=(write_fd,), env=_child_env(write_fd), text=True, cwd=REPO_ROOT)
        os.close(write_fd)
        self.answers = os.fdopen(read_fd, "r")
        self.selector = selectors.DefaultSelector()
        self.selector.register(self.answers, selectors.EVENT_READ)

    def answer(self, timeout: float) -> dict | None:
        """The next answer line, or None when the process died or took longer than timeout."""
        deadline = time.monotonic() + timeout
        while (left := deadline - time.monotonic()) > 0:
            if not self.selector.select(min(left, 1.0)):
                if self.proc.poll() is not None:
                    return None
                continue
            line = self.answers.readline()
            return json.loads(line) if line.strip() else None
        return None

    def send(self, job: InfinigenJob) -> None:
        self.proc.stdin.write(json.dumps({"factory": job.factory, "seed": job.seed,
                                          "out": str(job.raw_dir) + ".tmp",
                                          "fit": job.fit}) + "\n")
        self.proc.stdin.flush()

    def close(self, kill: bool = False) -> None:
        try:
            if not kill and self.proc.poll() is None:
                self.proc.stdin.close()
                self.proc.wait(timeout=30)
        except (OSError, subprocess.TimeoutExpired):
            pass
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()
        self.selector.close()
        self.answers.close()
        self.log.close()


def worker_cpus() -> list[int]:
    """The CPUs this process may run on, in order (all of them where affinity is unknown)."""
    try:
        return sorted(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return list(range(os.cpu_count() or 1))


def _pinned(cpu: int | None, argv: list[str]) -> list[str]:
    """argv run on one CPU: Blender's threaded geometry evaluation gives a model other bytes
    now and then when its threads race (BottleFactory seed 2: 246 or 247 faces after the
    decimation in fresh processes under load; pinned, the same bytes every time), so each
    generator process sets its affinity to one CPU and then becomes the generator (exec: the
    same pid, pipes and environment; the pin is set before Blender starts any thread)."""
    if cpu is None or not hasattr(os, "sched_setaffinity"):
        return argv
    launcher = (f"import os; os.sched_setaffinity(0, {{{int(cpu)}}}); "
                f"os.execv({argv[0]!r}, {argv!r})")
    return [argv[0], "-c", launcher]


def _child_env(fd: int) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("PYTHON", "VIRTUAL_ENV", "NPY_ENABLE_CPU_FEATURES"))}
    env["DIVSCENE_ANSWER_FD"] = str(fd)
    env["PYTHONHASHSEED"] = "0"  # infinigen iterates sets of strings
    env["NPY_DISABLE_CPU_FEATURES"] = NUMPY_AVX512
    env.setdefault("OMP_NUM_THREADS", "1")
    return env


def generate(jobs: list[InfinigenJob], venv: Path, workers: int, timeout_s: float,
             bake_px: int, log: Path, progress: Callable[[str], None] | None = None,
             recorded: dict[str, str] | None = None) -> GenerationReport:
    """Generate every job whose raw model is not cached, in `workers` warm processes; a model
    taking longer than timeout_s (its process is killed and a new one started) or failing is
    reported, not raised. A model whose bytes are not the ones `recorded` for its key (default:
    RECORDED) is generated again, up to GENERATION_TRIES times, then kept and reported."""
    recorded = load_recorded() if recorded is None else recorded
    report = GenerationReport()
    todo = [j for j in jobs if not is_cached(j, recorded)]
    report.cached = len(jobs) - len(todo)
    if not todo:
        return report
    log.parent.mkdir(parents=True, exist_ok=True)
    queue = list(reversed(todo))
    lock = threading.Lock()

    def take() -> InfinigenJob | None:
        with lock:
            return queue.pop() if queue else None

    cpus = worker_cpus()

    def run(index: int) -> None:
        worker: _Worker | None = None
        while (job := take()) is not None:
            if worker is None:
                worker = _start(venv, bake_px, log, cpus[index % len(cpus)])
                if worker is None:
                    with lock:
                        report.failed[job.asset_id] = ("generator_failed",
                                                       f"the generator did not start (see {log})")
                    continue
            worker = _tries(worker, job, timeout_s, report, lock, recorded.get(job.raw_dir.name),
                            lambda: _start(venv, bake_px, log, cpus[index % len(cpus)]))
            if progress:
                progress(job.asset_id)
        if worker is not None:
            worker.close()

    threads = [threading.Thread(target=run, args=(i,), daemon=True)
               for i in range(max(1, workers))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return report


def _start(venv: Path, bake_px: int, log: Path, cpu: int | None = None) -> _Worker | None:
    """A warm worker on `cpu`, or None when it did not say it was ready in READY_TIMEOUT_S."""
    worker = _Worker(venv, bake_px, log, cpu)
    ready = worker.answer(READY_TIMEOUT_S)
    if not ready or not ready.get("ready"):
        worker.close(kill=True)
        return None
    return worker


def is_cached(job: InfinigenJob, recorded: dict[str, str]) -> bool:
    """Whether the job's raw model is cached with the recorded bytes (any, where none are
    recorded): a model cached with other bytes is generated again."""
    model = job.raw_dir / "model.glb"
    if not model.is_file():
        return False
    sha256 = recorded.get(job.raw_dir.name)
    return sha256 is None or sha256_file(model) == sha256


def _tries(worker: _Worker, job: InfinigenJob, timeout_s: float, report: GenerationReport,
           lock: threading.Lock, sha256: str | None, restart: Callable[[], _Worker | None]
           ) -> _Worker | None:
    """`_one`, made again while its bytes are not the recorded `sha256` (none: once), each
    time in a new process: a warm process that made other bytes made them again (ToiletFactory
    seed 4, four times in one process under load; in a new one, the recorded bytes)."""
    model = job.raw_dir / "model.glb"
    for attempt in range(GENERATION_TRIES):
        if attempt:
            if worker is not None:
                worker.close()
            worker = restart()
            if worker is None:
                break
        worker = _one(worker, job, timeout_s, report, lock)
        if attempt:  # a model made again is one model; a try that failed leaves the one before
            with lock:
                report.retried += 1
                if report.failed.pop(job.asset_id, None) is None:
                    report.generated -= 1
        if sha256 is None or not model.is_file() or sha256_file(model) == sha256:
            return worker
    with lock:
        report.unrecorded.append(job.asset_id)
    return worker


def _one(worker: _Worker, job: InfinigenJob, timeout_s: float, report: GenerationReport,
         lock: threading.Lock) -> _Worker | None:
    """Send one job, wait for it; the worker to go on with (None: it was killed)."""
    tmp = Path(str(job.raw_dir) + ".tmp")
    _remove_tree(tmp)
    worker.send(job)
    answer = worker.answer(timeout_s)
    if answer is None:
        dead = worker.proc.poll() is not None
        worker.close(kill=True)
        _remove_tree(tmp)
        with lock:
            report.failed[job.asset_id] = (
                "generator_failed" if dead else "timeout",
                f"{job.factory} seed {job.seed}: " + (
                    "the generator process died" if dead else f"over {timeout_s:g} s"))
        return None
    if answer.get("ok") and (tmp / "model.glb").is_file():
        _remove_tree(job.raw_dir)
        os.replace(tmp, job.raw_dir)
        with lock:
            report.generated += 1
            report.seconds.append(float(answer.get("seconds", 0.0)))
    else:
        _remove_tree(tmp)
        with lock:
            report.failed[job.asset_id] = ("generator_failed", f"{job.factory} seed {job.seed}: "
                                           f"{answer.get('error', 'no model written')}")
    return worker


def _remove_tree(path: Path) -> None:
    if path.is_dir():
        for child in path.iterdir():
            child.unlink()
        path.rmdir()


# ----- the stage's view ---------------------------------------------------------------------


def infinigen_jobs(settings: AssetsParams, execution: ExecutionParams) -> InfinigenPlan:
    """The models of the `kind: infinigen` sources whose raw GLB is cached, generating the
    missing ones first; what cannot be had is rejected with its reason. Without the venv the
    cached models still convert and one line says what was left out."""
    plan = InfinigenPlan()
    sources = [s for s in settings.sources if s.kind == "infinigen"]
    if not sources:
        return plan
    table = load_table()
    cache = Path(settings.cache_dir).expanduser()
    budget = budget_of(settings)
    for source in sources:
        part = plan_source(source, cache, table, budget)
        plan.rejected.extend(part.rejected)
        report = _generated(part.jobs, source, execution, cache, plan)
        missing = {j.asset_id for j in part.jobs if not (j.raw_dir / "model.glb").is_file()}
        for job in part.jobs:
            if job.asset_id in report.failed:
                reason, why = report.failed[job.asset_id]
                plan.rejected.append(_reject(job.asset_id, reason, why))
            elif job.asset_id not in missing:
                plan.jobs.append(job)
        plan.metrics = _metrics(part.jobs, report, plan.metrics)
    plan.sources = [{"source": f"PyPI infinigen ({REQUIREMENTS.name})", "kind": "infinigen",
                     "sha256": requirements_sha(), "files": [REQUIREMENTS.name]}]
    return plan


def _generated(jobs: list[InfinigenJob], source: AssetSource, execution: ExecutionParams,
               cache: Path, plan: InfinigenPlan) -> GenerationReport:
    recorded = load_recorded()
    todo = [j for j in jobs if not is_cached(j, recorded)]
    if not todo:
        return GenerationReport(cached=len(jobs))
    venv = infinigen_venv()
    problem = venv_problem(venv)
    if problem is not None:  # a model cached with other bytes than recorded stays as it is
        missing = [j for j in todo if not (j.raw_dir / "model.glb").is_file()]
        print(f"assets: {len(missing)} of {len(jobs)} Infinigen models left out: {problem}",
              file=sys.stderr, flush=True)
        report = GenerationReport(cached=len(jobs) - len(missing))
        report.failed = {j.asset_id: ("source_unavailable", problem) for j in missing}
        return report
    workers = min(resolve_workers(execution.workers), len(todo))
    print(f"assets: generating {len(todo)} Infinigen models ({len(jobs) - len(todo)} cached) "
          f"in {workers} processes", file=sys.stderr, flush=True)
    done = [0]

    def progress(_: str) -> None:
        done[0] += 1
        if done[0] % 20 == 0 or done[0] == len(todo):
            print(f"assets: Infinigen {done[0]}/{len(todo)}", file=sys.stderr, flush=True)

    report = generate(todo, venv, workers, source.timeout_s, source.bake_px,
                      cache / "infinigen" / "generate.log", progress, recorded)
    if report.retried:
        print(f"assets: Infinigen made {report.retried} generations again: other bytes than "
              f"{RECORDED.name} records", file=sys.stderr, flush=True)
    if report.unrecorded:
        print(f"assets: {len(report.unrecorded)} Infinigen models kept with other bytes than "
              f"{RECORDED.name} records after {GENERATION_TRIES} tries (this build will not "
              f"reproduce the committed dvc.lock): {', '.join(report.unrecorded)}",
              file=sys.stderr, flush=True)
    return report


def _metrics(jobs: list[InfinigenJob], report: GenerationReport, before: dict) -> dict:
    """What this run generated (seconds are timings: not deterministic, so they stay out of
    metrics.json and go to the log line only)."""
    reasons = dict(before.get("left_out_by_reason", {}))
    for reason, _ in report.failed.values():
        reasons[reason] = reasons.get(reason, 0) + 1
    reasons = dict(sorted(reasons.items()))
    if report.seconds:
        secs = sorted(report.seconds)
        print(f"assets: Infinigen generated {report.generated} models, median "
              f"{secs[len(secs) // 2]:.2f} s, total {sum(secs):.0f} s of model time",
              file=sys.stderr, flush=True)
    return {"requested": before.get("requested", 0) + len(jobs),
            "left_out_by_reason": dict(sorted(reasons.items()))}


def infinigen_sheet(records: list[AssetRecord], assets_dir: Path, n: int = 60) -> Path:
    """assets_dir/infinigen_sheet.png: up to n Infinigen models, the factories taken in turn."""
    from pipeline.assets.sheet import write_sheet
    from pipeline.scene.assets import load_model

    by_factory: dict[str, list[AssetRecord]] = {}
    for record in records:
        if record.library == LIBRARY:
            by_factory.setdefault(record.factory or "", []).append(record)
    chosen: list[AssetRecord] = []
    depth = 0
    while len(chosen) < n and any(len(v) > depth for v in by_factory.values()):
        chosen.extend(v[depth] for v in by_factory.values() if len(v) > depth)
        depth += 1
    chosen = sorted(chosen[:n], key=lambda r: r.asset_id)
    models = [(r.asset_id.removeprefix("infinigen."), load_model(assets_dir, r.asset_id))
              for r in chosen]
    return write_sheet(models, assets_dir / SHEET)


# ----- conversion (the project's venv, the stage's workers) ---------------------------------


def yaw_matrix(deg: int) -> list[list[float]]:
    c, s = {0: (1, 0), 90: (0, 1), 180: (-1, 0), 270: (0, -1)}[deg]
    return [[float(c), 0.0, float(s)], [0.0, 1.0, 0.0], [float(-s), 0.0, float(c)]]


def fitted_box(extents: Iterable[float], entry: FactoryEntry, yaw_deg: int) -> TargetBox:
    """The factory's own size (turned by yaw), each side clamped into the table's range."""
    x, y, z = (float(v) for v in extents)
    if yaw_deg in (90, 270):
        x, z = z, x
    width = float(np.clip(x, *entry.width_m))
    height = float(np.clip(y, *entry.height_m))
    depth = float(np.clip(z, *entry.depth_m))
    return TargetBox(width, height, depth, yaw_matrix(yaw_deg) if yaw_deg else None)


def load_raw(path: Path) -> trimesh.Trimesh:
    try:
        mesh = trimesh.load(path, file_type="glb", force="mesh", process=False)
    except Exception as exc:  # trimesh raises many kinds on a bad file
        raise ConversionError("unreadable", f"{path}: {type(exc).__name__}: {exc}") from None
    if not isinstance(mesh, trimesh.Trimesh) or not len(mesh.faces):
        raise ConversionError("degenerate", f"{path}: no triangles")
    return mesh


def convert_infinigen(job: InfinigenJob, budget: TriangleBudget, texture_px: int,
                      models_dir: Path) -> AssetRecord | Rejection:
    """One generated model to a GLB in the library's conventions, with its index row."""
    raw = job.raw_dir / "model.glb"
    try:
        mesh = load_raw(raw)
        source_triangles = _source_faces(job.raw_dir, len(mesh.faces))
        extents = mesh.extents
        if extents.min() < FLAT_SIDE * extents.max():
            raise ConversionError("degenerate", f"flat: size {np.round(extents, 4).tolist()}")
        box = fitted_box(extents, job.entry, job.entry.yaw_deg)
        allowed = budget.of(box)
        if len(mesh.faces) > OVER_BUDGET * allowed:
            raise ConversionError("over_budget", f"{len(mesh.faces)} triangles after Blender's "
                                  f"decimation, over {OVER_BUDGET} x its budget of {allowed}")
        out, n_textures = convert([mesh], box, allowed, texture_px)
    except ConversionError as exc:
        return _reject(job.asset_id, exc.reason, f"{job.factory} seed {job.seed}: {exc}")
    out, twins = with_twins(out, job.entry.placement)
    views = check_views(out.vertices, out.faces, job.entry.placement)
    if not views.ok:  # pipeline/assets/views.py: as the Sweet Home 3D models
        return _reject(job.asset_id, "seen_from_behind",
                       hollow_detail(views, f"{job.factory} seed {job.seed}"))
    (models_dir / f"{job.asset_id}.glb").write_bytes(glb_bytes(out))
    width, height, depth = (round(float(v), 4) for v in out.extents)
    entry = job.entry
    return AssetRecord(
        asset_id=job.asset_id, library=LIBRARY, source_id=f"{job.factory}:{job.seed}",
        name=entry.name, category=entry.category, tags=list(entry.tags),
        width_m=width, depth_m=depth, height_m=height, elevation_m=0.0, door_or_window=False,
        placement=entry.placement, licence=LICENCE, licence_text=LICENCE_TEXT, creator=CREATOR,
        source_sha256=sha256_file(raw), source_triangles=source_triangles,
        triangles=len(out.faces), textures=n_textures, model_path=f"models/{job.asset_id}.glb",
        factory=job.factory, seed=job.seed, two_sided_faces=twins)


def _source_faces(raw_dir: Path, default: int) -> int:
    """The factory's own triangles before the generator decimated them (meta.json)."""
    try:
        return int(json.loads((raw_dir / "meta.json").read_text())["source_faces"])
    except (OSError, ValueError, KeyError, TypeError):
        return default


def build_venv(venv: Path) -> str:
    """Create the venv from requirements-infinigen.txt unless it is there already; the line to
    print. Raises InfinigenError (one line) when it cannot be built."""
    if venv_problem(venv) is None:
        return f"Infinigen venv: {venv} (built)"
    python = _python311()
    start = time.monotonic()
    shutil.rmtree(venv, ignore_errors=True)  # a half-built one has no stamp
    venv.parent.mkdir(parents=True, exist_ok=True)
    steps = [[python, "-m", "venv", str(venv)],
             [str(venv / "bin" / "python"), "-m", "pip", "install", "--quiet",
              "--disable-pip-version-check", "--no-deps", "--only-binary=:all:",
              "-r", str(REQUIREMENTS)]]
    for cmd in steps:
        result = subprocess.run(cmd, capture_output=True, text=True, check=False)
        if result.returncode != 0:
            last = (result.stderr.strip().splitlines() or ["no output"])[-1]
            raise InfinigenError(f"{' '.join(cmd[:4])} ... failed: {last}")
    check = subprocess.run([str(venv / "bin" / "python"), "-c", "import bpy, infinigen"],
                           capture_output=True, text=True, check=False)
    if check.returncode != 0:
        last = (check.stderr.strip().splitlines() or ["no output"])[-1]
        raise InfinigenError(f"the new Infinigen venv cannot import bpy and infinigen: {last}")
    (venv / ".installed").write_text(requirements_sha() + "\n")
    return f"Infinigen venv: built {venv} in {time.monotonic() - start:.0f} s"


def _python311() -> str:
    if sys.version_info[:2] == (3, 11):
        return sys.executable
    found = shutil.which("python3.11")
    if found is None:
        raise InfinigenError("Infinigen needs Python 3.11 (python3.11 is not on PATH)")
    return found


def budget_of(settings: AssetsParams) -> TriangleBudget:
    return TriangleBudget(settings.max_triangles, settings.min_triangles,
                          settings.full_budget_side_m)


def _recorded_lines(path: Path) -> dict[str, str]:
    """Cache key -> its line of `path`, each line checked ('<key> <sha256> <factory>:<seed>')."""
    lines = {}
    for number, line in enumerate(path.read_text().splitlines() if path.is_file() else [], 1):
        if not line.strip() or line.startswith("#"):
            continue
        parts = line.split()
        if len(parts) != 3 or len(parts[1]) != 64:
            raise InfinigenError(f"{path.name}: line {number}: expected '<key> <sha256> "
                                 f"<factory>:<seed>', got {line.strip()!r}")
        lines[parts[0]] = line.strip()
    return lines


def load_recorded(path: Path = RECORDED) -> dict[str, str]:
    """Cache key -> sha256 of the raw model the committed build was made from (none: {})."""
    return {key: line.split()[1] for key, line in _recorded_lines(path).items()}


def record(params_path: Path = REPO_ROOT / "params.yaml", path: Path = RECORDED) -> int:
    """Write `path` from the cached raw models of params' Infinigen sources (entries of other
    keys kept): after a deliberate change of the generator, its requirements or the params,
    once the build is the one to commit. The number of models recorded."""
    settings = load_params(params_path).assets
    lines = _recorded_lines(path)
    cache = Path(settings.cache_dir).expanduser()
    if not cache.is_absolute():
        cache = REPO_ROOT / cache
    count = 0
    for source in (s for s in settings.sources if s.kind == "infinigen"):
        for job in plan_source(source, cache, load_table(), budget_of(settings)).jobs:
            model = job.raw_dir / "model.glb"
            if model.is_file():
                lines[job.raw_dir.name] = (f"{job.raw_dir.name} {sha256_file(model)} "
                                           f"{job.factory}:{job.seed}")
                count += 1
    body = sorted(lines.values(), key=lambda ln: ln.split()[2])
    path.write_text("# sha256 of each raw Infinigen model the committed build was made from, by "
                    "cache key\n# (pipeline/assets/factories.py; written by `python -m "
                    "pipeline.assets.factories record`)\n" + "\n".join(body) + "\n")
    return count


def main(argv: list[str] | None = None) -> int:
    """`python -m pipeline.assets.factories venv|build|record`: the venv's path, build it (the
    Makefile's `infinigen` target; a venv that cannot be built is one line and exit 1), or
    record the cached raw models' sha256 (`record`)."""
    args = sys.argv[1:] if argv is None else argv
    if args == ["record"]:
        print(f"recorded {record()} models in {RECORDED.name}")
        return 0
    if args == ["venv"]:
        print(infinigen_venv())
        return 0
    if args == ["build"]:
        try:
            print(build_venv(infinigen_venv()), flush=True)
        except InfinigenError as exc:
            print(f"make infinigen: {exc}; the assets stage will build from the other "
                  f"libraries", file=sys.stderr)
            return 1
        return 0
    print("usage: python -m pipeline.assets.factories venv|build|record", file=sys.stderr)
    return 2


if __name__ == "__main__":
    raise SystemExit(main())
