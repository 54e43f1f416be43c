"""DVC stage `eval`: the `eval.agents` (oracle and random by default) on every valid and test
episode, so that the dataset's solvability (oracle: 100%) and its floor (random, beside the
paper's Random row) stay current.

Writes artifacts/eval/<agent>/episodes.parquet (EvalEpisode) and metrics.json per agent, the
headline (artifacts/eval/headline.json: `sr_<agent>` on test, the oracle's left to its metrics)
and the plot beside the paper's Random row (artifacts/eval/plots/sr.json and sr.png). See
pipeline/evaluate/harness.py for the loop and pipeline/evaluate/metrics.py for the metrics.
"""

from __future__ import annotations

from pipeline.config import Params
from pipeline.evaluate.harness import EvalError, evaluate
from pipeline.evaluate.plots import write_eval_plots
from pipeline.grid import GridError
from pipeline.headline import eval_headline, write_headline
from pipeline.llm.base import LLMServiceError
from pipeline.parquet import RecordFileError
from pipeline.paths import Artifacts
from schemas.vocab import EVAL_SPLITS
from stages.common import StageError, run_stage


def run(params: Params, artifacts: Artifacts) -> dict:
    inputs = artifacts.episode_inputs(params.sim)
    try:
        metrics = evaluate(params, inputs, params.eval.agents, EVAL_SPLITS, artifacts.eval)
    except (EvalError, RecordFileError, GridError, LLMServiceError) as exc:
        raise StageError(str(exc)) from None
    write_eval_plots(artifacts.eval / "plots", metrics)
    write_headline(artifacts.eval, eval_headline(metrics))
    return metrics


def main(argv: list[str] | None = None) -> int:
    return run_stage("eval", run, argv)


if __name__ == "__main__":
    raise SystemExit(main())
