"""What the benchmarks share: the machine, a subprocess measured for wall time, CPU time and
peak memory of its whole process tree, params written for a run, and output digests.

Memory: the pool's workers are children of multiprocessing's forkserver, which the stage
process never waits for, so neither `wait4` nor `RUSAGE_CHILDREN` sees them. The tree is
sampled instead (psutil): each process's own high-water mark (VmHWM, exact while the process is
alive at a sample) and the sum of the tree's current RSS (a peak shorter than the sampling
interval can be missed).
"""

from __future__ import annotations

import hashlib
import os
import platform
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import psutil
import yaml

from pipeline.config import REPO_ROOT, Params

MB = 2**20
SAMPLE_INTERVAL_S = 0.05


def machine_info() -> dict:
    """uname -m, cores, CPU model (/proc/cpuinfo), total memory, Python."""
    model = platform.processor() or platform.machine()
    cpuinfo = Path("/proc/cpuinfo")
    if cpuinfo.exists():
        for line in cpuinfo.read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    return {
        "machine": platform.machine(),
        "cpus": os.cpu_count() or 1,
        "cpu_model": model,
        "memory_gb": round(psutil.virtual_memory().total / 2**30, 1),
        "python": platform.python_version(),
        "system": f"{platform.system()} {platform.release()}",
    }


def machine_line(info: dict) -> str:
    return (f"{info['machine']}, {info['cpus']} cores ({info['cpu_model']}), "
            f"{info['memory_gb']} GB RAM, Python {info['python']}")


@dataclass(frozen=True)
class Measurement:
    wall_s: float
    cpu_s: float  # user + system of every process of the tree, as last sampled
    peak_process_mb: float  # the largest single process's high-water mark
    peak_main_mb: float  # the stage process's own high-water mark (the pool's parent)
    peak_tree_mb: float  # the largest sampled sum of the tree's resident memory
    processes: int  # distinct processes seen


class CommandError(RuntimeError):
    """A measured command exited with an error; the message carries its stderr's tail."""


def _high_water_mb(proc: psutil.Process) -> float:
    """VmHWM from /proc/<pid>/status (peak RSS of that process so far)."""
    for line in Path(f"/proc/{proc.pid}/status").read_text().splitlines():
        if line.startswith("VmHWM:"):
            return int(line.split()[1]) / 1024
    return proc.memory_info().rss / MB


class _TreeSampler:
    def __init__(self, pid: int) -> None:
        self.root = psutil.Process(pid)
        self.hwm: dict[int, float] = {}
        self.cpu: dict[int, float] = {}
        self.peak_tree_mb = 0.0

    def sample(self) -> None:
        try:
            procs = [self.root, *self.root.children(recursive=True)]
        except psutil.Error:
            return
        total = 0.0
        for proc in procs:
            try:
                with proc.oneshot():
                    rss = proc.memory_info().rss / MB
                    times = proc.cpu_times()
                    hwm = _high_water_mb(proc)
            except (psutil.Error, OSError):
                continue
            total += rss
            self.hwm[proc.pid] = max(self.hwm.get(proc.pid, 0.0), hwm)
            self.cpu[proc.pid] = times.user + times.system
        self.peak_tree_mb = max(self.peak_tree_mb, total)


def run_measured(argv: list[str], env: dict[str, str] | None = None,
                 cwd: Path = REPO_ROOT) -> Measurement:
    """Run argv to completion, sampling its process tree; raise CommandError if it fails."""
    full_env = {**os.environ, "DIVSCENE_NO_PROGRESS": "1", **(env or {})}
    start = time.perf_counter()
    proc = subprocess.Popen(argv, cwd=cwd, env=full_env, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    sampler = _TreeSampler(proc.pid)
    while proc.poll() is None:
        sampler.sample()
        time.sleep(SAMPLE_INTERVAL_S)
    wall = time.perf_counter() - start
    _, stderr = proc.communicate()
    if proc.returncode != 0:
        tail = "\n".join(stderr.strip().splitlines()[-15:])
        raise CommandError(f"{' '.join(argv)} exited with {proc.returncode}:\n{tail}")
    return Measurement(
        wall_s=wall, cpu_s=sum(sampler.cpu.values()),
        peak_process_mb=max(sampler.hwm.values(), default=0.0),
        peak_main_mb=sampler.hwm.get(proc.pid, 0.0),
        peak_tree_mb=sampler.peak_tree_mb, processes=len(sampler.hwm),
    )


def stage_command(stage: str, params_path: Path, artifacts_root: Path) -> list[str]:
    """The stage's own entry point, as dvc.yaml runs it, on another params file and root."""
    return [sys.executable, "-m", f"stages.{stage}", "--params", str(params_path),
            "--artifacts", str(artifacts_root)]


def write_params(path: Path, params: Params) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(yaml.safe_dump(params.model_dump(mode="json"), sort_keys=False))
    return path


def flat_params(data: dict, prefix: str = "") -> dict[str, object]:
    """{'a': {'b': 1}} -> {'a.b': 1}."""
    out: dict[str, object] = {}
    for key, value in data.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            out.update(flat_params(value, f"{name}."))
        else:
            out[name] = value
    return out


def params_diff(a: Params, b: Params) -> dict[str, tuple[object, object]]:
    """Dotted keys whose values differ: key -> (a's value, b's value)."""
    fa, fb = flat_params(a.model_dump(mode="json")), flat_params(b.model_dump(mode="json"))
    return {k: (fa.get(k), fb.get(k)) for k in sorted(fa.keys() | fb.keys())
            if fa.get(k) != fb.get(k)}


def tree_digests(root: Path, exclude: tuple[str, ...] = ()) -> dict[str, str]:
    """Relative path -> sha256 of every file under root (paths starting with `exclude` left
    out)."""
    out = {}
    for path in sorted(root.rglob("*")):
        rel = path.relative_to(root).as_posix()
        if path.is_file() and not rel.startswith(exclude):
            out[rel] = hashlib.sha256(path.read_bytes()).hexdigest()
    return out


def tree_bytes(root: Path, linked_from: Path | None = None) -> int:
    """The bytes of the files under root; with `linked_from`, files that are links to one
    under that directory (publish's steps, which are the episodes stage's files) are not
    counted: they take no disk of their own."""
    others = set()
    if linked_from is not None and linked_from.is_dir():
        others = {(p.stat().st_dev, p.stat().st_ino) for p in linked_from.rglob("*")
                  if p.is_file()}
    return sum(p.stat().st_size for p in root.rglob("*")
               if p.is_file() and (p.stat().st_dev, p.stat().st_ino) not in others)
