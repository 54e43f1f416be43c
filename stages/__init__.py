"""The DVC stages' entry points, one module each (`python -m stages.<name>`)."""

from __future__ import annotations

import os
import signal
import sys


def _interrupted_while_starting(signum: int, frame: object) -> None:
    """Ctrl-C while a stage still imports its libraries: nothing is written yet; one line."""
    argv = getattr(sys, "orig_argv", [])
    name = argv[argv.index("-m") + 1].removeprefix("stages.") if "-m" in argv[:-1] else "stage"
    sys.stderr.write(f"{name}: interrupted (Ctrl-C) while starting; nothing was written\n")
    sys.stderr.flush()
    os._exit(130)


# `python -m stages.<name>`: sys.argv[0] is "-m" while the package is imported, before the
# stage's heavy imports; run_stage puts Python's own handler back once they are done.
if sys.argv[:1] == ["-m"] and signal.getsignal(signal.SIGINT) is signal.default_int_handler:
    signal.signal(signal.SIGINT, _interrupted_while_starting)
