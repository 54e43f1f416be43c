"""What every stage entry point shares: argument parsing, params, errors as one clear line.

Whatever stops a stage ends as one line on stderr, `<stage>: <what is wrong>`, naming the key,
file or row, and a non-zero exit: 2 for bad params or bad input files, 1 for the machine (a full
disk, a read-only folder, a failure of the code), 130 for Ctrl-C. A traceback is printed only
with `--debug` or `DIVSCENE_DEBUG=1` in the environment. Control characters (terminal escapes a
server may have sent) never reach the terminal.
"""

from __future__ import annotations

import argparse
import errno
import os
import sys
import traceback
import unicodedata
from collections.abc import Callable
from pathlib import Path

from pipeline import interrupt
from pipeline.config import DEFAULT_PARAMS, Params, ParamsError, load_params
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


def run_stage(name: str, fn: StageFn, argv: list[str] | None = None) -> int:
    """Parse --params/--artifacts, load and validate params, run the stage, report errors."""
    parser = argparse.ArgumentParser(prog=f"stages.{name}")
    parser.add_argument("--params", type=Path, default=DEFAULT_PARAMS)
    parser.add_argument("--artifacts", type=Path, default=Artifacts().root)
    parser.add_argument("--debug", action="store_true",
                        help=f"print the traceback of a failure (or set {DEBUG_ENV}=1)")
    args = parser.parse_args(argv)
    interrupt.started()  # the stage's imports are done: Ctrl-C is KeyboardInterrupt again
    try:
        params = load_params(args.params)
        fn(params, Artifacts(args.artifacts))
    except (Exception, KeyboardInterrupt) as exc:  # noqa: BLE001 - every failure is one line
        return report_failure(name, exc, args.debug)
    return 0
