"""The DVC stages' entry points, one module each (`python -m stages.<name>`)."""

import sys

# `python -m stages.<name>`: sys.argv[0] is "-m" while this package is imported, before the
# stage's heavy imports; a Ctrl-C until run_stage starts is then one line (pipeline/interrupt.py)
if sys.argv[:1] == ["-m"]:
    from pipeline import interrupt  # noqa: F401 - importing it installs the handler
