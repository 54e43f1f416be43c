"""A real multi-node Ray cluster on this machine, started the way a user starts one (`ray start
--head`, then `ray start --address` per worker node), for tests/end_to_end/test_ray_cluster.py and
bench/bench_ray.py.

- The head holds no CPUs (`--num-cpus 0`), so every task runs on a worker node.
- Each worker node runs in its own mount namespace (`unshare -m`, as root) where the folders
  given in `hidden` are covered by empty tmpfs mounts: it cannot read the driver's checkout,
  artifacts or caches, as on a cluster whose machines share no disk. Where `unshare` is not
  allowed, the node runs from another working directory (`/`) and `isolation` says so.
- Ray 2.61's token authentication: a fresh token in RAY_AUTH_TOKEN for the head, the nodes and
  the driver (`env`), never written to ~/.ray.
- Everything runs under its own `--temp-dir` and on free ports, and is stopped by process group
  (the `--block` processes and their children), never with `ray stop`, which would stop every
  Ray on the machine.
"""

from __future__ import annotations

import os
import secrets
import shlex
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

BIN = Path(sys.executable).parent
OBJECT_STORE_BYTES = 300 * 2**20


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def unshare_works() -> bool:
    if os.geteuid() != 0 or shutil.which("unshare") is None:
        return False
    probe = tempfile.mkdtemp(prefix="unshare-probe-")
    try:
        done = subprocess.run(["unshare", "-m", "sh", "-c", f"mount -t tmpfs none {probe}"],
                              capture_output=True, timeout=30)
        return done.returncode == 0
    finally:
        os.rmdir(probe)


class Cluster:
    def __init__(self, hidden: list[Path]) -> None:
        self.temp = Path(tempfile.mkdtemp(prefix="rt", dir="/tmp"))  # sockets: short paths
        self.port = free_port()
        self.address = f"127.0.0.1:{self.port}"
        self.hidden = [p for p in hidden if p.exists()]
        self.isolation = "unshare" if unshare_works() else "cwd"
        self.env = {**os.environ, "RAY_AUTH_TOKEN": secrets.token_hex(32),
                    "PATH": f"{BIN}:{os.environ['PATH']}", "RAY_USAGE_STATS_ENABLED": "0"}
        self.env.pop("RAY_ADDRESS", None)
        self.head: subprocess.Popen | None = None
        self.workers: list[subprocess.Popen] = []

    def _start(self, args: list[str], name: str, wrap: bool) -> subprocess.Popen:
        command = [str(BIN / "ray"), "start", *args, "--temp-dir", str(self.temp),
                   "--object-store-memory", str(OBJECT_STORE_BYTES),
                   "--disable-usage-stats", "--block"]
        cwd = None
        if wrap and self.isolation == "unshare":
            mounts = " && ".join(f"mount -t tmpfs none {shlex.quote(str(p))}"
                                 for p in self.hidden)
            script = f"{mounts + ' && ' if mounts else ''}cd / && exec {shlex.join(command)}"
            command = ["unshare", "-m", "sh", "-c", script]
        elif wrap:
            cwd = "/"
        log = open(self.temp / f"{name}.log", "wb")  # noqa: SIM115 (the process keeps it)
        return subprocess.Popen(command, cwd=cwd, env=self.env, stdout=log,
                                stderr=subprocess.STDOUT, start_new_session=True)

    def start_head(self) -> None:
        self.head = self._start(["--head", "--port", str(self.port), "--node-ip-address",
                                 "127.0.0.1", "--num-cpus", "0", "--include-dashboard",
                                 "false"], "head", wrap=False)
        self._wait(lambda: self._nodes() >= 1, "the head")

    def add_worker(self, cpus: int = 1) -> subprocess.Popen:
        before = self._nodes()
        worker = self._start(["--address", self.address, "--num-cpus", str(cpus)],
                             f"worker{len(self.workers)}", wrap=True)
        self.workers.append(worker)
        self._wait(lambda: self._nodes() > before, f"worker node {len(self.workers)}")
        return worker

    def kill(self, process: subprocess.Popen) -> None:
        """The node and every process of it, at once (a machine that died)."""
        _signal_group(process, signal.SIGKILL)
        process.wait(timeout=30)

    def stop(self) -> None:
        for process in [*self.workers, self.head]:
            if process is not None and process.poll() is None:
                _signal_group(process, signal.SIGTERM)
        deadline = time.monotonic() + 15
        for process in [*self.workers, self.head]:
            if process is None:
                continue
            try:
                process.wait(timeout=max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                pass
            _signal_group(process, signal.SIGKILL)  # what SIGTERM left behind
        shutil.rmtree(self.temp, ignore_errors=True)

    def _nodes(self) -> int:
        """Alive nodes, as `ray status` would count them (0 while the head is not up)."""
        code = (f"import ray, logging; ray.init(address={self.address!r}, "
                "logging_level=logging.ERROR, log_to_driver=False); "
                "print(sum(n['Alive'] for n in ray.nodes()))")
        try:
            done = subprocess.run([sys.executable, "-c", code], env=self.env, timeout=60,
                                  capture_output=True, text=True, cwd="/")
        except subprocess.TimeoutExpired:
            return 0
        try:
            return int(done.stdout.strip().splitlines()[-1])
        except (ValueError, IndexError):
            return 0

    def _wait(self, ready, what: str, timeout: float = 120) -> None:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self._port_open() and ready():
                return
            time.sleep(1)
        logs = "\n".join(p.read_text(errors="replace")[-2000:] for p in self.temp.glob("*.log"))
        raise RuntimeError(f"{what} did not come up in {timeout:.0f} s:\n{logs}")

    def _port_open(self) -> bool:
        try:
            socket.create_connection(("127.0.0.1", self.port), timeout=1).close()
            return True
        except OSError:
            return False


def _signal_group(process: subprocess.Popen, sig: int) -> None:
    try:
        os.killpg(process.pid, sig)  # its own session: only this node's processes
    except ProcessLookupError:
        pass
