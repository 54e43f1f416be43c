"""Ctrl-C while `divscene` or a stage is still importing its libraries: one line and exit 130,
not a traceback from deep inside an import (or a KeyboardInterrupt a library's import guard
swallows). Imported first by pipeline/cli.py, and by stages/__init__.py under `python -m
stages.<name>`; importing it installs the handler. A command puts Python's own handler back
once its imports are done (the CLI's `one_line_errors`, a stage's `run_stage`) and then turns
Ctrl-C into its own one line."""

from __future__ import annotations

import os
import signal
import sys
import threading


def _program() -> str:
    """`grid` for `python -m stages.grid`, else `divscene`."""
    argv = getattr(sys, "orig_argv", [])
    module = argv[argv.index("-m") + 1] if "-m" in argv[:-1] else ""
    return module.removeprefix("stages.") if module.startswith("stages.") else "divscene"


def _interrupted_while_starting(signum: int, frame: object) -> None:
    sys.stderr.write(f"{_program()}: interrupted (Ctrl-C) while starting; nothing was done\n")
    sys.stderr.flush()
    os._exit(130)


def while_starting() -> None:
    """Install the starting handler, when Python's default one is in place (main thread)."""
    if threading.current_thread() is threading.main_thread() \
            and signal.getsignal(signal.SIGINT) is signal.default_int_handler:
        signal.signal(signal.SIGINT, _interrupted_while_starting)


def started() -> None:
    """Python's own handler again (KeyboardInterrupt), once the imports are done."""
    if threading.current_thread() is threading.main_thread() \
            and signal.getsignal(signal.SIGINT) is _interrupted_while_starting:
        signal.signal(signal.SIGINT, signal.default_int_handler)


while_starting()
