"""DVC stage `eval`: the `eval.agents` (oracle and random by default) on every valid and test
episode, so that the dataset's solvability (oracle: 100%) and its floor (random, beside the
paper's Random row) stay current.

Writes artifacts/eval/<agent>/episodes.parquet (EvalEpisode) and metrics.json per agent. See
pipeline/evaluate/harness.py for the loop and pipeline/evaluate/metrics.py for the metrics.
"""

from __future__ import annotations

from pipeline.config import Params
from pipeline.evaluate.harness import EvalError, evaluate
from pipeline.grid import GridError
from pipeline.llm.base import LLMServiceError
from pipeline.parquet import RecordFileError
from pipeline.paths import Artifacts
from schemas.vocab import EVAL_SPLITS
from stages.common import StageError, run_stage


def run(params: Params, artifacts: Artifacts) -> dict:
    try:
        return evaluate(params, artifacts, params.eval.agents, EVAL_SPLITS)
    except (EvalError, RecordFileError, GridError, LLMServiceError) as exc:
        raise StageError(str(exc)) from None


def main(argv: list[str] | None = None) -> int:
    return run_stage("eval", run, argv)


if __name__ == "__main__":
    raise SystemExit(main())
