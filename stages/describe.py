"""Stage `describe`: house descriptions (scene type + 1-3 attribute values + a short phrase).

Writes artifacts/descriptions/accepted.parquet (Description), rejected.parquet
(RejectedDescription, with reason codes) and metrics.json. See pipeline/describe/generate.py.
"""

from __future__ import annotations

from pathlib import Path

from pipeline.config import REPO_ROOT, Params
from pipeline.describe.backend import make_backend
from pipeline.describe.generate import DescribeError, generate_descriptions
from pipeline.describe.vocab import VocabularyError
from pipeline.llm.base import LLMServiceError
from pipeline.parquet import write_records
from pipeline.paths import METRICS_FILE, REJECTED_FILE, Artifacts
from pipeline.progress import write_metrics
from schemas.description import Description, RejectedDescription
from stages.common import StageError, run_stage


def llm_cache_dir(params: Params) -> Path:
    """`describe.llm.cache_dir`, relative paths taken from the repository root."""
    path = Path(params.describe.llm.cache_dir).expanduser()
    return path if path.is_absolute() else REPO_ROOT / path


def run(params: Params, artifacts: Artifacts) -> dict:
    try:
        backend = make_backend(params.describe.llm, llm_cache_dir(params))
    except ValueError as exc:
        raise StageError(f"describe.llm: {exc}") from None
    try:
        result = generate_descriptions(params, backend)
    except (DescribeError, VocabularyError) as exc:
        raise StageError(str(exc)) from None
    except LLMServiceError as exc:
        raise StageError(f"the {backend.name} backend is unusable: {exc}") from None
    out = artifacts.descriptions
    write_records(artifacts.accepted_file, Description, result.accepted)
    write_records(out / REJECTED_FILE, RejectedDescription, result.rejected)
    return write_metrics(out / METRICS_FILE, result.metrics)


def main(argv: list[str] | None = None) -> int:
    return run_stage("describe", run, argv)


if __name__ == "__main__":
    raise SystemExit(main())
