"""DVC stage `publish`: the run as a Hugging Face dataset repository under artifacts/publish."""

from __future__ import annotations

from pipeline.config import Params
from pipeline.frames import FrameError
from pipeline.parquet import RecordFileError
from pipeline.paths import Artifacts
from pipeline.progress import write_metrics
from pipeline.publish.build import METRICS_NAME, PLOTS_DIR, PublishError, publish_dataset
from pipeline.publish.shards import ShardError
from stages.common import StageError, run_stage


def run(params: Params, artifacts: Artifacts) -> dict:
    try:
        metrics = publish_dataset(params, artifacts.publish_sources(), artifacts.publish,
                                  artifacts.root / PLOTS_DIR)
    except (RecordFileError, ShardError, PublishError, FrameError) as exc:
        raise StageError(str(exc)) from None
    # Outside artifacts/publish: the directory is one DVC output and a metric cannot live in it.
    return write_metrics(artifacts.root / METRICS_NAME, metrics)


def main(argv: list[str] | None = None) -> int:
    return run_stage("publish", run, argv)


if __name__ == "__main__":
    raise SystemExit(main())
