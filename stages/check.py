"""DVC stage `check`: params.yaml validated as a whole before any stage touches its outputs.

It declares the whole of params.yaml, so any change there (`execution`, an unknown section, a
key no stage reads) reruns it, and every other stage depends on its receipt, so a broken rule
stops `dvc repro` here with one line per key, before DVC removes any output. The receipt's
bytes never change, so a valid edit reruns only the stages that declare the keys it touched.
"""

from __future__ import annotations

from pipeline.config import Params
from pipeline.io import write_text
from pipeline.paths import Artifacts
from stages.common import run_stage

RECEIPT = "check/params.ok"
RECEIPT_TEXT = "params.yaml: every section and every rule of pipeline/config.py holds\n"


def run(params: Params, artifacts: Artifacts) -> dict:
    # run_stage has loaded and validated params.yaml; reaching here means it is valid
    write_text(artifacts.root / RECEIPT, RECEIPT_TEXT)
    return {}


def main(argv: list[str] | None = None) -> int:
    return run_stage("check", run, argv)


if __name__ == "__main__":
    raise SystemExit(main())
