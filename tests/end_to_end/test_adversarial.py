"""The adversarial table (issue 29), run as users run it: `python -m stages.<name>` and the
`divscene` CLI in fresh processes, against a copy of the tiny build, real HTTP servers on
127.0.0.1, a small tmpfs for a full and a read-only disk (root only; skipped otherwise).

Each family of case: one line on stderr naming the key, file or row, a non-zero exit and no
traceback; no key in any form in anything written; no wait beyond the documented bounds;
nothing wrong accepted silently; no temporaries of killed runs left behind.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from hashlib import sha256
from http.server import BaseHTTPRequestHandler
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.parquet as pq
import pytest
import yaml

from pipeline.config import REPO_ROOT, load_params
from pipeline.llm.redact import redact
from tests.support.fake_openai_server import raw, running_server, status
from tests.support.http import serving

pytestmark = pytest.mark.slow

KEY = "sk-adv3rsarial0KEYvalue1234567890abcdef"
# lines a run prints that are not the failure: pybullet's build date on import, the tiny
# build's notice that its procedural library has no textures, the LLM client's warning per
# failed request (each also a row of rejected.parquet)
NOTICES = ("pybullet build time", "sim.textures_dir:", "request desc-")


# --- running things as a user does --------------------------------------------------------


def _env(**extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k != "DIVSCENE_DEBUG"}
    return {**env, "DIVSCENE_NO_PROGRESS": "1", **extra}


def _as_a_terminal_job() -> None:
    """The child takes Ctrl-C as a terminal's foreground job does: a test run started in the
    background (`nohup make test &`) inherits SIGINT ignored, which exec keeps (POSIX), and
    the stage would rightly go on."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def stage(name: str, params: Path, artifacts: Path, timeout: float = 300,
          **env: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", f"stages.{name}", "--params", str(params),
                           "--artifacts", str(artifacts)], cwd=REPO_ROOT, capture_output=True,
                          text=True, timeout=timeout, env=_env(**env))


def cli(*args: str, timeout: float = 120, **env: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "pipeline.cli", *args], cwd=REPO_ROOT,
                          capture_output=True, text=True, timeout=timeout, env=_env(**env))


def one_line(done: subprocess.CompletedProcess, prefix: str, *needles: str,
             code: int | None = None) -> str:
    """The run failed with exactly one line `prefix...` holding every needle, no traceback."""
    assert done.returncode != 0, done.stderr
    if code is not None:
        assert done.returncode == code, (done.returncode, done.stderr)
    assert "Traceback" not in done.stderr, done.stderr
    lines = [line for line in done.stderr.strip().splitlines() if not line.startswith(NOTICES)]
    assert len(lines) == 1, done.stderr
    assert lines[0].startswith(prefix), lines[0]
    for needle in needles:
        assert needle in lines[0], (needle, lines[0])
    return lines[0]


def write_params(path: Path, overlay: dict, base: dict | None = None) -> Path:
    from pipeline.profile import deep_merge

    data = base if base is not None else yaml.safe_load((REPO_ROOT / "params.yaml").read_text())
    path.write_text(yaml.safe_dump(deep_merge(data, overlay), sort_keys=False))
    return path


# --- a private copy of the tiny build, damaged one file at a time -------------------------


@pytest.fixture(scope="module")
def tiny(tiny_run, tmp_path_factory) -> tuple[Path, Path]:  # noqa: ANN001
    """(params file, artifacts) of the session's tiny build, with publish run on it too."""
    import stages.publish

    root = tmp_path_factory.mktemp("adversarial")
    artifacts = root / "artifacts"
    subprocess.run(["cp", "-a", str(tiny_run.artifacts.root), str(artifacts)], check=True)
    params = root / "params.yaml"
    params.write_text(yaml.safe_dump(tiny_run.params.model_dump(mode="json"), sort_keys=False))
    from pipeline.paths import Artifacts

    stages.publish.run(tiny_run.params, Artifacts(artifacts))
    return params, artifacts


@pytest.fixture
def build(tiny, tmp_path) -> tuple[Path, Path]:  # noqa: ANN001
    """A copy of the tiny build as hard links: writers replace files, so damage goes through
    `_own` first (a fresh inode), never into the shared bytes."""
    params, artifacts = tiny
    target = tmp_path / "artifacts"
    subprocess.run(["cp", "-al", str(artifacts), str(target)], check=True)
    return params, target


def _own(path: Path) -> bytes:
    data = path.read_bytes()
    path.unlink()
    return data


def truncate(path: Path, keep: int) -> None:
    path.write_bytes(_own(path)[:keep])


def edit_column(path: Path, column: str, fn: Callable[[list], list]) -> None:
    table = pq.read_table(path)
    _own(path)
    field = table.schema.field(column)
    values = pa.array(fn(table.column(column).to_pylist()), field.type)
    pq.write_table(table.set_column(table.schema.get_field_index(column), field, values), path)


def _scaled(value: Any, k: float) -> Any:
    if isinstance(value, dict):
        return {a: v * k if a in ("x", "z") and isinstance(v, int | float) else _scaled(v, k)
                for a, v in value.items()}
    if isinstance(value, list):
        return [_scaled(v, k) for v in value]
    return value


def _rooms_times(k: float) -> Callable[[list], list]:
    def edit(houses: list[str]) -> list[str]:
        first = json.loads(houses[0])
        first["rooms"] = _scaled(first["rooms"], k)
        return [json.dumps(first), *houses[1:]]
    return edit


def _first_steps_part(a: Path) -> Path:
    return sorted((a / "episodes" / "steps").glob("train-00000-of-*.parquet"))[0]


def _not_a_png(a: Path) -> None:
    part = _first_steps_part(a)
    table = pq.read_table(part)
    _own(part)
    images = table.column("image").combine_chunks()
    data = images.field("bytes").to_pylist()
    data[1] = b"GIF89a" + data[1][6:]
    struct = pa.StructArray.from_arrays(
        [pa.array(data, f.type) if f.name == "bytes" else images.field(f.name)
         for f in images.type], fields=list(images.type))
    index = table.schema.get_field_index("image")
    pq.write_table(table.set_column(index, table.schema.field(index), struct), part)


def _zero_cells(a: Path) -> None:
    grids = a / "grid" / "grids.parquet"
    for column in ("cells_i", "cells_j", "room_of_cell"):
        edit_column(grids, column, lambda c: [[] for _ in c])
    edit_column(grids, "n_reachable", lambda c: [0 for _ in c])


# (case, stage, damage, needles of the one line)
DAMAGED_INPUTS: list[tuple[str, str, Callable[[Path], None], tuple[str, ...]]] = [
    ("truncated asset index", "layout",
     lambda a: truncate(a / "assets" / "index.parquet", 300), ("index.parquet", "not a readable")),
    ("duplicate description_id", "layout",
     lambda a: edit_column(a / "descriptions" / "accepted.parquet", "description_id",
                           lambda c: [c[0], c[0], *c[2:]]),
     ("accepted.parquet", "row 1", "repeats")),
    ("broken house_json", "grid",
     lambda a: edit_column(a / "houses" / "houses.parquet", "house_json",
                           lambda c: [c[0], c[1][: len(c[1]) // 2], *c[2:]]),
     ("houses.parquet", "house-000001", "house_json")),
    ("coordinates x1e7", "grid",
     lambda a: edit_column(a / "houses" / "houses.parquet", "house_json", _rooms_times(1e7)),
     ("houses.parquet", "house-000000", "10000 m")),
    ("NaN geometry (grid)", "grid",
     lambda a: edit_column(a / "houses" / "houses.parquet", "house_json",
                           _rooms_times(float("nan"))), ("house-000000", "finite")),
    ("NaN geometry (episodes: not drawn with its old grid)", "episodes",
     lambda a: edit_column(a / "houses" / "houses.parquet", "house_json",
                           _rooms_times(float("nan"))), ("house-000000", "finite")),
    ("truncated steps part", "instruct",
     lambda a: truncate(_first_steps_part(a), 5000), ("train-00000-of-", "not a readable")),
    ("steps part damaged inside", "instruct",
     lambda a: _first_steps_part(a).write_bytes(
         (lambda d: d[:4] + b"\0" * (len(d) // 2) + d[4 + len(d) // 2:])(
             _own(_first_steps_part(a)))), ("train-00000-of-", "unreadable")),
    ("wrong-schema episodes", "instruct",
     lambda a: (_own(a / "episodes" / "episodes.parquet"),
                shutil.copy(a / "grid" / "grids.parquet", a / "episodes" / "episodes.parquet")),
     ("episodes.parquet", "holds schema grid")),
    ("truncated samples", "postprocess",
     lambda a: truncate(a / "instruct" / "samples.parquet", 2000),
     ("samples.parquet", "not a readable")),
    ("missing samples", "postprocess",
     lambda a: (a / "instruct" / "samples.parquet").unlink(), ("samples.parquet", "missing")),
    ("zero-cell grid", "eval", _zero_cells, ("grids.parquet", "no reachable cell")),
    ("frames that are not PNG", "publish", _not_a_png, ("step 1", "not a PNG")),
]


@pytest.mark.parametrize(("case", "name", "damage", "needles"), DAMAGED_INPUTS,
                         ids=[c[0] for c in DAMAGED_INPUTS])
def test_a_damaged_input_stops_its_stage_with_one_line(build, case, name, damage, needles):  # noqa: ANN001
    params, artifacts = build
    damage(artifacts)
    done = stage(name, params, artifacts)
    one_line(done, f"{name}: ", *needles, code=2)


def test_debug_switch_prints_the_traceback(build) -> None:  # noqa: ANN001
    params, artifacts = build
    truncate(artifacts / "instruct" / "samples.parquet", 2000)
    done = stage("postprocess", params, artifacts, DIVSCENE_DEBUG="1")
    assert done.returncode == 2 and "Traceback" in done.stderr
    assert done.stderr.strip().splitlines()[-1].startswith("postprocess: ")


# --- the machine: Ctrl-C, a full disk, a read-only folder ----------------------------------


def test_ctrl_c_in_a_stage_is_one_line_and_exit_130(build, tmp_path) -> None:  # noqa: ANN001
    params, artifacts = build
    two = write_params(tmp_path / "p2.yaml", {"execution": {"workers": 2}},
                       yaml.safe_load(params.read_text()))
    before = (artifacts / "episodes" / "episodes.parquet").read_bytes()
    for importing in (True, False):  # while importing, then in the middle of the work
        proc = subprocess.Popen([sys.executable, "-m", "stages.episodes", "--params", str(two),
                                 "--artifacts", str(artifacts)], cwd=REPO_ROOT, env=_env(),
                                stderr=subprocess.PIPE, text=True, start_new_session=True,
                                preexec_fn=_as_a_terminal_job)
        steps_tmp = artifacts / "episodes" / f".steps.{proc.pid}.tmp"  # its steps writer's
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and proc.poll() is None \
                and not (_importing_the_stage(proc.pid) if importing else steps_tmp.exists()):
            time.sleep(0.02)
        if proc.poll() is not None:
            pytest.skip("the tiny episodes stage finished before the interrupt")
        os.killpg(proc.pid, signal.SIGINT)  # as a terminal does: the whole process group
        sent = time.monotonic()
        _, err = proc.communicate(timeout=60)
        assert time.monotonic() - sent < 30
        done = subprocess.CompletedProcess(proc.args, proc.returncode, "", err)
        one_line(done, "episodes: ", "interrupted (Ctrl-C)", code=130)
    assert (artifacts / "episodes" / "episodes.parquet").read_bytes() == before


def _importing_the_stage(pid: int) -> bool:
    """Python has started (site imported: a Ctrl-C before that is the interpreter's own fatal
    error, before any project code) and loads the stage's libraries (pydantic's core, which
    pipeline/config.py imports first)."""
    try:
        return "pydantic_core" in Path(f"/proc/{pid}/maps").read_text()
    except OSError:
        return False


@contextmanager
def small_tmpfs(path: Path, size: str) -> Iterator[Path]:
    if os.geteuid() != 0:
        pytest.skip("mounting a tmpfs needs root")
    path.mkdir(parents=True, exist_ok=True)
    done = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(path)],
                          capture_output=True, text=True)
    if done.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {done.stderr.strip()}")
    try:
        yield path
    finally:
        subprocess.run(["umount", "-l", str(path)], check=False)


def _inputs_of_episodes(artifacts: Path, into: Path) -> None:
    for name in ("descriptions", "assets", "houses", "grid"):
        shutil.copytree(artifacts / name, into / name)


def test_a_full_disk_is_one_line_and_leaves_no_temporary(build, tmp_path) -> None:  # noqa: ANN001
    params, artifacts = build
    used = sum(f.stat().st_size for n in ("descriptions", "assets", "houses", "grid")
               for f in (artifacts / n).rglob("*") if f.is_file())
    with small_tmpfs(tmp_path / "full", f"{used // 1024 + 300}k") as disk:
        _inputs_of_episodes(artifacts, disk)
        done = stage("episodes", params, disk)
        one_line(done, "episodes: ", "no space left", code=1)
        left = [p.name for p in disk.rglob(".*.tmp")]
        assert not left, left


def test_a_read_only_output_folder_is_one_line(build, tmp_path) -> None:  # noqa: ANN001
    params, artifacts = build
    with small_tmpfs(tmp_path / "ro", "20m") as disk:
        for name in ("descriptions", "assets", "houses"):
            shutil.copytree(artifacts / name, disk / name)
        subprocess.run(["mount", "-o", "remount,ro", str(disk)], check=True)
        done = stage("grid", params, disk)
        one_line(done, "grid: ", str(disk / "grid"), "read-only", code=1)


# --- params: bad files and values, as `check` (DVC's first stage) sees them ------------------


BOMB = "a: &a [" + ",".join(['"lol"'] * 9) + "]\n" + "".join(
    f"{c}: &{c} [{','.join([f'*{p}'] * 9)}]\n" for p, c in zip("abcdefgh", "bcdefghi", strict=True))

BAD_PARAMS_FILES: list[tuple[str, Callable[[Path], Path], tuple[str, ...]]] = [
    ("YAML bomb", lambda d: _text(d, BOMB), ("expands to more than", "YAML bomb")),
    ("alias to itself", lambda d: _text(d, "a: &x [*x]\n"), ("refers to itself",)),
    ("duplicate top-level key", lambda d: _text(d, "seed: 1\nseed: 2\n"),
     ("seed: duplicate key (lines 1 and 2)",)),
    ("duplicate nested key", lambda d: _text(d, "describe:\n  n_houses: 5\n  n_houses: 6\n"),
     ("describe.n_houses: duplicate key",)),
    ("a Latin-1 byte", lambda d: _bytes(d, b"seed: 1 # caf\xe9\n"), ("not UTF-8", "0xe9")),
    ("a directory", lambda d: (d / "dir.yaml").mkdir() or d / "dir.yaml", ("is a directory",)),
    ("an endless file", lambda d: _bytes(d, b"# " + b"x" * (2 << 20) + b"\n"), ("larger than",)),
    ("nested 100,000 deep", lambda d: _text(d, "a: " + "[" * 100_000 + "]" * 100_000 + "\n"),
     ("nested too deeply",)),
    ("a FIFO (would block)", lambda d: os.mkfifo(d / "p.yaml") or d / "p.yaml",
     ("not a regular file",)),
    ("NaN attribute weights", lambda d: _over(d, {"describe": {"attributes_weights":
                                                               [float("nan"), 0.5, 0.1]}}),
     ("describe.attributes_weights.0", "finite")),
    ("NaN sun_direction", lambda d: _over(d, {"sim": {"sun_direction": [float("nan"), 1, 1]}}),
     ("sim.sun_direction.0", "finite")),
    ("infinite step", lambda d: _over(d, {"sim": {"step_m": float("inf")}}), ("sim.step_m",)),
    ("grid.cell_size_m: 0.001", lambda d: _over(d, {"grid": {"cell_size_m": 0.001}}),
     ("grid.cell_size_m", "4,000,000", "use at least")),
]


def _text(d: Path, text: str) -> Path:
    (d / "p.yaml").write_text(text)
    return d / "p.yaml"


def _bytes(d: Path, data: bytes) -> Path:
    (d / "p.yaml").write_bytes(data)
    return d / "p.yaml"


def _over(d: Path, overlay: dict) -> Path:
    return write_params(d / "p.yaml", overlay)


@pytest.mark.parametrize(("case", "make", "needles"), BAD_PARAMS_FILES,
                         ids=[c[0] for c in BAD_PARAMS_FILES])
def test_a_bad_params_file_is_one_line_from_check(tmp_path, case, make, needles) -> None:  # noqa: ANN001
    path = make(tmp_path)
    start = time.monotonic()
    done = stage("check", path, tmp_path / "artifacts", timeout=60)
    assert time.monotonic() - start < 60
    one_line(done, "check: ", *needles, code=2)
    assert not (tmp_path / "artifacts" / "check").exists()


def test_a_partial_eval_llm_section_keeps_its_own_defaults(tmp_path) -> None:  # noqa: ANN001
    path = _text(tmp_path, "eval:\n  llm:\n    base_url: http://127.0.0.1:9/v1\n")
    llm = load_params(path).eval.llm
    assert (llm.backend, llm.model, llm.temperature, llm.max_tokens) == \
        ("openai", "gpt-4o", 0.0, 512)
    assert llm.base_url == "http://127.0.0.1:9/v1"


# --- leaks: a key in any part of a URL-like param --------------------------------------------

URL_LEAKS = [
    ("describe.llm.base_url", f"http://127.0.0.1:8000/v1?api_key={KEY}"),
    ("describe.llm.base_url", f"http://127.0.0.1:8000/v1/{KEY}/chat"),
    ("eval.llm.base_url", f"http://127.0.0.1:8000/v1#token={KEY}"),
    ("layout.llm.base_url", f"http://user:{KEY}@127.0.0.1:8000/v1"),
    ("layout.llm.base_url", "http://127.0.0.1:8000/v1?key=abcdef123456"),
    ("eval.llm.base_url", "http://127.0.0.1:8000/v1;token=abcdef123456"),
    ("execution.ray_address", f"ray://admin:{KEY}@10.0.0.1:10001"),
    ("execution.ray_address", "admin:hunter2@10.0.0.1:6379"),
    ("execution.ray_address", f"ray://10.0.0.1:10001?token={KEY}"),
]


def _nested(dotted: str, value: str) -> dict:
    out: dict = {}
    node = out
    *head, last = dotted.split(".")
    for part in head:
        node = node.setdefault(part, {})
    node[last] = value
    return out


@pytest.mark.parametrize(("key", "url"), URL_LEAKS)
def test_a_key_in_any_part_of_a_url_param_is_refused_by_check(tmp_path, key, url) -> None:  # noqa: ANN001
    path = write_params(tmp_path / "p.yaml", _nested(key, url))
    done = stage("check", path, tmp_path / "artifacts", timeout=60)
    line = one_line(done, "check: ", f"{key}: must not hold", code=2)
    secret = url.split("=")[-1].split("@")[0].split(":")[-1].split("/")[0]
    assert secret not in line


# --- leaks through what a server sends back --------------------------------------------------


def test_every_form_of_the_key_is_redacted() -> None:
    import base64
    from urllib.parse import quote

    forms = [KEY, KEY.upper(), quote(KEY, safe=""), json.dumps(KEY)[1:-1],
             base64.b64encode(KEY.encode()).decode(), KEY.encode().hex(), KEY[:20], KEY[-16:],
             KEY[5:30], f"{KEY[:19]}\n{KEY[19:]}"]
    for form in forms:
        out = redact(f"before {form} after", KEY)
        assert out.startswith("before ") and out.endswith(" after") and "***" in out, (form, out)
        for i in range(len(KEY) - 11):
            assert KEY[i:i + 12].lower() not in out.lower(), (form, out)


def _describe_params(tmp_path: Path, base_url: str, **llm: Any) -> Path:
    """84 houses: 81 bare scene types, then 3 descriptions the server is asked for."""
    overlay = {"describe": {"n_houses": 84, "spare_fraction": 0.0, "batch_size": 8, "llm": {
        "backend": "openai", "base_url": base_url, "model": "m", "max_retries": 0,
        "cache_dir": str(tmp_path / "llm"), "max_consecutive_failures": 4, **llm}}}
    return write_params(tmp_path / "p.yaml", overlay)


def _no_key_anywhere(done: subprocess.CompletedProcess, root: Path) -> None:
    pieces = [KEY[i:i + 12] for i in range(len(KEY) - 11)]
    texts = [done.stdout, done.stderr]
    texts += [p.read_bytes().decode("latin-1") for p in root.rglob("*") if p.is_file()]
    for text in texts:
        for piece in pieces:
            assert piece not in text, (piece, text[:300])


def test_a_key_at_the_snippet_cut_never_reaches_stderr_or_a_file(tmp_path) -> None:  # noqa: ANN001
    # the server's error message puts the key across the 200th character, where the snippet is
    # cut: truncated first, its first 19 characters would survive any redaction of the whole key
    message = "x" * 180 + " " + KEY + " tail"
    with running_server(lambda body: status(500, message=message)) as server:
        params = _describe_params(tmp_path, server.base_url)
        done = stage("describe", params, tmp_path / "artifacts", timeout=120,
                     OPENAI_API_KEY=KEY)
    one_line(done, "describe: ", "HTTP 500", code=2)
    _no_key_anywhere(done, tmp_path)


def test_terminal_escapes_from_a_server_are_not_printed_or_stored(tmp_path) -> None:  # noqa: ANN001
    evil = "<\x1b[2J\x1b]0;owned\x07\x1b[31mred\x1b[0m \x9b6n>".encode()  # not JSON
    with running_server(lambda body_: raw(evil)) as server:
        params = _describe_params(tmp_path, server.base_url)
        done = stage("describe", params, tmp_path / "artifacts", timeout=120)
    assert done.returncode != 0
    texts = [done.stderr] + [p.read_text("utf-8", "replace")
                             for p in (tmp_path / "artifacts").rglob("*.json")]
    for path in (tmp_path / "artifacts").rglob("*.parquet"):
        texts.append(json.dumps(pq.read_table(path).to_pylist(), default=str))
    for text in texts:
        assert "\x1b" not in text and "\x9b" not in text and "\\u001b" not in text, text[:300]


def test_retry_after_beyond_timeout_is_not_waited_for(tmp_path) -> None:  # noqa: ANN001
    with running_server(lambda body: status(429, retry_after="99999")) as server:
        params = _describe_params(tmp_path, server.base_url, max_retries=5, timeout_s=5)
        start = time.monotonic()
        done = stage("describe", params, tmp_path / "artifacts", timeout=120)
        took = time.monotonic() - start
    one_line(done, "describe: ", "HTTP 429", "99999", code=2)
    assert took < 60, took  # at defaults it slept 120 s a retry


# --- downloads: an endless manifest, Ctrl-C, a card of the wrong shape ----------------------


class _Hostile(BaseHTTPRequestHandler):
    """Serves `files` (path -> bytes); the manifest endless when `endless`; file bodies in
    `drip` bytes every 0.1 s when `drip`; Range honoured."""

    protocol_version = "HTTP/1.1"
    files: dict[str, bytes] = {}
    endless = False
    drip = 0

    def log_message(self, *args: object) -> None:
        pass

    def do_GET(self) -> None:  # noqa: N802 - http.server's naming
        path = self.path.lstrip("/")
        try:
            if path == "manifest.json" and self.endless:
                self._endless()
                return
            data = self.files.get(path)
            if data is None:
                self.send_response(404)
                self.send_header("Content-Length", "0")
                self.end_headers()
                return
            start = int(self.headers.get("Range", "bytes=0-")[6:].split("-")[0])
            self.send_response(206 if start else 200)
            if start:
                self.send_header("Content-Range", f"bytes {start}-{len(data) - 1}/{len(data)}")
            self.send_header("Content-Length", str(len(data) - start))
            self.end_headers()
            self._body(data[start:], path != "manifest.json")
        except (BrokenPipeError, ConnectionResetError):
            pass

    def _endless(self) -> None:
        self.send_response(200)
        self.send_header("Transfer-Encoding", "chunked")
        self.end_headers()
        block = b"[" * 65536
        while True:
            self.wfile.write(b"%x\r\n%s\r\n" % (len(block), block))

    def _body(self, data: bytes, slow: bool) -> None:
        step = self.drip if slow and self.drip else len(data) or 1
        for i in range(0, len(data), step):
            self.wfile.write(data[i:i + step])
            self.wfile.flush()
            if slow and self.drip:
                time.sleep(0.1)


@contextmanager
def hostile_server(files: dict[str, bytes], endless: bool = False, drip: int = 0
                   ) -> Iterator[str]:
    handler = type("H", (_Hostile,), {"files": files, "endless": endless, "drip": drip})
    with serving(handler) as url:
        yield url


def _dataset(n: int, size: int, card: str | None = None, configs: tuple[str, ...] = ("steps",)
             ) -> dict[str, bytes]:
    files = {f"data/{c}/train-{i:05d}-of-{n:05d}.parquet": os.urandom(size)
             for c in configs for i in range(n)}
    if card is not None:
        files["README.md"] = card.encode()
    entries = [{"path": p, "size": len(b), "sha256": sha256(b).hexdigest(),
                "config": p.split("/")[1] if p.startswith("data/") else None,
                "split": "train" if p.startswith("data/") else None} for p, b in files.items()]
    manifest = {"params_hash": "x", "code_version": "y", "files": entries}
    return {**files, "manifest.json": json.dumps(manifest).encode()}


def test_an_endless_manifest_stops_with_one_line(tmp_path) -> None:  # noqa: ANN001
    with hostile_server({}, endless=True) as url:
        start = time.monotonic()
        done = cli("download", url, str(tmp_path / "dest"), timeout=120)
    assert time.monotonic() - start < 120
    one_line(done, "download: ", "manifest.json", "larger than", code=1)


def test_ctrl_c_stops_a_download_in_seconds_and_the_rerun_resumes(tmp_path) -> None:  # noqa: ANN001
    files = _dataset(3, 2 << 20)  # 3 files of 2 MiB, dripped at 64 KiB / 0.1 s: ~10 s each
    dest = tmp_path / "dest"
    with hostile_server(files, drip=65536) as url:
        proc = subprocess.Popen([sys.executable, "-m", "pipeline.cli", "download", url,
                                 str(dest)], cwd=REPO_ROOT, env=_env(), text=True,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                start_new_session=True, preexec_fn=_as_a_terminal_job)
        partial = dest / ".partial"
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and not any(
                f.stat().st_size > 0 for f in partial.rglob("*.parquet")):
            time.sleep(0.2)
        os.killpg(proc.pid, signal.SIGINT)
        sent = time.monotonic()
        out, err = proc.communicate(timeout=60)
        stopped_in = time.monotonic() - sent
    assert stopped_in < 5, stopped_in
    done = subprocess.CompletedProcess(proc.args, proc.returncode, out, err)
    one_line(done, "download: ", "interrupted (Ctrl-C)", ".partial", "resume", code=130)
    kept = {f.relative_to(partial).as_posix(): f.stat().st_size
            for f in partial.rglob("*.parquet")}
    assert any(kept.values()) and all(size < 2 << 20 for size in kept.values()), kept
    assert not (dest / ".download.lock").exists()
    with hostile_server(files) as url:  # the rerun, at full speed, resumes and verifies
        again = cli("download", url, str(dest))
    assert again.returncode == 0, again.stderr
    for path, data in files.items():
        if path != "manifest.json":
            assert (dest / path).read_bytes() == data


def test_a_card_whose_configs_is_not_a_list_is_one_line(tmp_path) -> None:  # noqa: ANN001
    card = "---\nconfigs: steps\n---\n# a card\n"
    with hostile_server(_dataset(1, 1000, card, ("steps", "sft"))) as url:
        done = cli("download", url, str(tmp_path / "dest"), "--config", "steps")
    one_line(done, "download: ", "README.md", "configs", "must be a list", code=1)


def test_eval_out_an_existing_file_is_one_line(tiny, tmp_path) -> None:  # noqa: ANN001
    params, artifacts = tiny
    (tmp_path / "out").write_text("a file")
    done = cli("eval", "--agent", "random", "--episodes", "1", "--params", str(params),
               "--artifacts", str(artifacts), "--out", str(tmp_path / "out"))
    one_line(done, "eval: ", str(tmp_path / "out"), "not a directory", code=2)


# --- left behind: the temporaries of killed runs ---------------------------------------------


def _dead_pid() -> int:
    proc = subprocess.Popen([sys.executable, "-c", "pass"])
    proc.wait()
    return proc.pid


def test_a_killed_publish_leaves_nothing_the_next_run_keeps(build) -> None:  # noqa: ANN001
    params, artifacts = build
    dead = _dead_pid()
    stale = [artifacts / f".publish.{dead}.tmp", artifacts / f".publish.old.{dead}.tmp"]
    for path in stale:
        (path / "data").mkdir(parents=True)
        (path / "data" / "part.parquet").write_bytes(b"partial shard")
    alive = artifacts / f".publish.{os.getpid()}.tmp"  # a live writer's: left alone
    alive.mkdir()
    done = stage("publish", params, artifacts)
    assert done.returncode == 0, done.stderr
    assert not any(p.exists() for p in stale)
    assert alive.exists()


def test_stale_steps_temporaries_are_removed_by_the_next_writer(tmp_path) -> None:  # noqa: ANN001
    from pipeline.parquet import ShardedRecordWriter
    from schemas.rejection import Rejection

    steps = tmp_path / "episodes" / "steps"
    dead = _dead_pid()
    stale = steps.with_name(f".steps.{dead}.tmp")
    stale.mkdir(parents=True)
    (stale / "part-00000.parquet").write_bytes(b"x" * 1000)
    other = steps.with_name(f".stepsX.{dead}.tmp")  # another output's: not this writer's
    other.mkdir()
    with ShardedRecordWriter(steps, Rejection) as writer:
        writer.write(Rejection(stage="s", item_id="i", reason="r", detail="d"))
    assert not stale.exists() and other.exists()
    assert (steps / "part-00000.parquet").is_file()


@pytest.mark.parametrize("source", [
    "http://admin:sk-abcdefgh12345678@127.0.0.1:9/ds",
    "http://127.0.0.1:9/ds?api_key=sk-abcdefgh12345678",
    "http://127.0.0.1:9/ds?token=abcdefgh12345678",
])
def test_a_download_source_typed_with_a_key_is_masked_in_its_error_line(tmp_path: Path,
                                                                         source: str) -> None:
    """Nothing refuses a key typed into a download URL before it is used (the server may want
    it), but the one line that echoes the URL must not print it."""
    done = cli("download", source, str(tmp_path / "dest"), timeout=60)
    line = one_line(done, "download:", "***")
    assert "abcdefgh12345678" not in done.stderr + done.stdout, line
