"""What every stage entry point shares: argument parsing, params, errors as one clear line.

Whatever stops a stage ends as one line on stderr, `<stage>: <what is wrong>`, naming the key,
file or row, and a non-zero exit: 2 for bad params or bad input files, 1 for the machine (a full
disk, a read-only folder, a failure of the code), 130 for Ctrl-C. A traceback is printed only
with `--debug` or `DIVSCENE_DEBUG=1` in the environment. Control characters (terminal escapes a
server may have sent) never reach the terminal.

A failed run leaves the last good outputs. `dvc repro` deletes a stage's outputs before its
command runs (none persists, so DVC's run-cache works), so when the stage fails (Ctrl-C
included) every output it declares in dvc.lock that is missing or was replaced during the run is
put back from the DVC cache, as `dvc checkout` would: the files dvc.lock still describes. A stage
run by hand on another `--artifacts` root is not restored (dvc.lock describes the default root).
"""

from __future__ import annotations

import argparse
import configparser
import errno
import json
import os
import shutil
import sys
import traceback
import unicodedata
from collections.abc import Callable
from pathlib import Path

import yaml

from pipeline import interrupt
from pipeline.config import DEFAULT_PARAMS, REPO_ROOT, Params, ParamsError, load_params
from pipeline.io import replace_dir, temp_path
from pipeline.llm.redact import strip_escapes
from pipeline.paths import Artifacts
from schemas.base import InputError

StageFn = Callable[[Params, Artifacts], dict]
DEBUG_ENV = "DIVSCENE_DEBUG"
EXIT_INPUT, EXIT_FAILED, EXIT_INTERRUPTED = 2, 1, 130


class StageError(RuntimeError):
    """A stage cannot do its job; the message says why, in one or a few lines."""


def debug_enabled(flag: bool = False) -> bool:
    return flag or os.environ.get(DEBUG_ENV, "") not in ("", "0")


def one_line(text: str) -> str:
    """`text` with control characters removed and whitespace collapsed: one printable line
    (several rules broken at once stay several lines, each cleaned)."""
    lines = []
    for line in strip_escapes(str(text)).splitlines() or [""]:
        clean = "".join(c for c in line if unicodedata.category(c) != "Cc" or c == "\t")
        lines.append(" ".join(clean.split()))
    return "\n".join(line for line in lines if line) or "(no message)"


def _os_error(exc: OSError) -> str:
    where = f"{exc.filename}: " if exc.filename else ""
    if exc.errno == errno.ENOSPC:
        return f"{where}no space left on the device; free some and rerun (the previous " \
               "outputs are kept, the partial ones removed)"
    if exc.errno == errno.EDQUOT:
        return f"{where}disk quota exceeded; free some space and rerun"
    if exc.errno == errno.EROFS:
        return f"{where}the file system is read-only; give a writable --artifacts"
    if exc.errno in (errno.EACCES, errno.EPERM):
        return f"{where}permission denied; make it writable or give another --artifacts"
    return f"{where}{exc.strerror or exc}"


def _origin(exc: BaseException) -> str:
    """Where in the project's code the error was raised: `file.py:line in function`."""
    frames = traceback.extract_tb(exc.__traceback__)
    root = str(Path(__file__).resolve().parent.parent)
    ours = [f for f in frames if f.filename.startswith(root)
            and "site-packages" not in f.filename] or frames
    if not ours:
        return "unknown place"
    f = ours[-1]
    return f"{os.path.relpath(f.filename, root)}:{f.lineno} in {f.name}"


def describe_failure(exc: BaseException) -> tuple[str, int]:
    """The one line (without the stage's name) and the exit code for an error."""
    if isinstance(exc, KeyboardInterrupt):
        return "interrupted (Ctrl-C); the previous outputs are kept", EXIT_INTERRUPTED
    if isinstance(exc, ParamsError | StageError | InputError):
        return str(exc), EXIT_INPUT
    if isinstance(exc, MemoryError):
        return "out of memory; lower the sizes in params (or execution.workers)", EXIT_FAILED
    if isinstance(exc, OSError):
        return _os_error(exc), EXIT_FAILED
    if isinstance(exc, UnicodeDecodeError):
        return f"not UTF-8 text where text was expected ({exc.reason} at byte {exc.start}; " \
               f"raised at {_origin(exc)})", EXIT_INPUT
    name = type(exc).__name__
    return (f"{name}: {exc} (raised at {_origin(exc)}; rerun with --debug or "
            f"{DEBUG_ENV}=1 for the traceback)"), EXIT_FAILED


def report_failure(name: str, exc: BaseException, debug: bool = False) -> int:
    """Print the failure as one line (and the traceback when debugging); the exit code."""
    if debug_enabled(debug):
        traceback.print_exception(exc, file=sys.stderr)
    message, code = describe_failure(exc)
    if not isinstance(exc, ParamsError):  # params: one line per broken key; else one line
        message = " ".join(message.split())
    print(f"{name}: {one_line(message)}", file=sys.stderr)
    return code


Snapshot = dict[str, tuple[int, int] | None]  # an output's path -> (inode, mtime) or missing


def locked_outs(name: str, repo: Path = REPO_ROOT) -> list[dict]:
    """The stage's outputs as dvc.lock records them (path, md5, ...); none without a lock."""
    try:
        lock = yaml.safe_load((repo / "dvc.lock").read_text()) or {}
        return list(lock["stages"][name].get("outs", []))
    except (OSError, KeyError, TypeError, yaml.YAMLError):
        return []


def _state(path: Path) -> tuple[int, int] | None:
    try:
        st = path.lstat()
    except OSError:
        return None
    return st.st_ino, st.st_mtime_ns


def snapshot(outs: list[dict], repo: Path = REPO_ROOT) -> Snapshot:
    return {o["path"]: _state(repo / o["path"]) for o in outs}


def _cache_settings(repo: Path) -> tuple[Path, list[str]]:
    """DVC's cache directory and link types, from .dvc/config and .dvc/config.local."""
    config = configparser.ConfigParser()
    config.read([repo / ".dvc" / "config", repo / ".dvc" / "config.local"])
    section = config["cache"] if config.has_section("cache") else {}
    directory = repo / ".dvc" / section.get("dir", "cache").strip("'\"")
    types = [t.strip() for t in section.get("type", "copy").strip("'\"").split(",")]
    return directory, types


def _object(cache: Path, out: dict, md5: str) -> Path:
    """A cache object: DVC 3's `files/md5/ab/cdef...`, or 2.x's `ab/cdef...`."""
    base = cache / "files" / "md5" if out.get("hash") == "md5" else cache
    return base / md5[:2] / md5[2:]


def _place(src: Path, dst: Path, types: list[str]) -> None:
    """`src` (a cache object) at `dst`, linked as DVC's cache.type links, else copied."""
    if not src.is_file():
        raise FileNotFoundError(f"no cache object {src}")
    dst.parent.mkdir(parents=True, exist_ok=True)
    for kind in types:
        try:
            if kind == "hardlink":
                os.link(src, dst)
            elif kind == "symlink":
                os.symlink(src, dst)
            else:
                continue
            return
        except OSError:
            continue
    shutil.copyfile(src, dst)


def _restore_out(out: dict, repo: Path, cache: Path, types: list[str]) -> None:
    target = repo / out["path"]
    tmp = temp_path(target)
    if tmp.is_dir():
        shutil.rmtree(tmp)
    tmp.unlink(missing_ok=True)
    if out["md5"].endswith(".dir"):
        entries = json.loads(_object(cache, out, out["md5"]).read_text())
        tmp.mkdir(parents=True)
        for entry in entries:
            _place(_object(cache, out, entry["md5"]), tmp / entry["relpath"], types)
        replace_dir(tmp, target)
    else:
        _place(_object(cache, out, out["md5"]), tmp, types)
        if target.is_dir():
            shutil.rmtree(target)
        os.replace(tmp, target)


def restore_outputs(name: str, before: Snapshot, repo: Path = REPO_ROOT) -> list[str]:
    """Every output of dvc.lock that is missing or changed since `before`, put back from the
    DVC cache; the lines saying which could not be (their objects are not in the cache)."""
    cache, types = _cache_settings(repo)
    problems = []
    for out in locked_outs(name, repo):
        path = out.get("path")
        if path not in before or not out.get("md5"):
            continue
        now = _state(repo / path)
        if now is not None and now == before[path]:
            continue
        if before[path] is None and not _object(cache, out, out["md5"]).is_file():
            continue  # not there before the run nor in the cache (never built or pulled here)
        try:
            _restore_out(out, repo, cache, types)
        except (OSError, ValueError) as exc:
            problems.append(f"{path}: not restored from the DVC cache ({exc}); run "
                            f"`dvc checkout {path}` (or `dvc pull`)")
    return problems


def _guarded_outputs(name: str, artifacts: Path) -> Snapshot:
    """The outputs to restore on failure: dvc.lock's, when the stage writes the default root."""
    if artifacts.resolve() != Artifacts().root.resolve():
        return {}
    return snapshot(locked_outs(name))


def run_stage(name: str, fn: StageFn, argv: list[str] | None = None) -> int:
    """Parse --params/--artifacts, load and validate params, run the stage, report errors."""
    parser = argparse.ArgumentParser(prog=f"stages.{name}")
    parser.add_argument("--params", type=Path, default=DEFAULT_PARAMS)
    parser.add_argument("--artifacts", type=Path, default=Artifacts().root)
    parser.add_argument("--debug", action="store_true",
                        help=f"print the traceback of a failure (or set {DEBUG_ENV}=1)")
    args = parser.parse_args(argv)
    interrupt.started()  # the stage's imports are done: Ctrl-C is KeyboardInterrupt again
    before = _guarded_outputs(name, args.artifacts)
    try:
        params = load_params(args.params)
        fn(params, Artifacts(args.artifacts))
    except (Exception, KeyboardInterrupt) as exc:  # noqa: BLE001 - every failure is one line
        code = report_failure(name, exc, args.debug)
        for problem in restore_outputs(name, before) if before else []:
            print(f"{name}: {one_line(problem)}", file=sys.stderr)
        return code
    return 0
