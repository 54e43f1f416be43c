"""DVC stage `postprocess`: MoveAhead downsampling (train) and conflict removal."""

from __future__ import annotations

from pipeline.config import Params
from pipeline.headline import write_stage_headline
from pipeline.paper import action_share_pct
from pipeline.parquet import RecordWriter, count_rows, iter_records
from pipeline.paths import METRICS_FILE, REJECTED_FILE, Artifacts
from pipeline.postprocess import Postprocessor
from pipeline.progress import track, write_metrics
from schemas.rejection import Rejection
from schemas.sample import Sample
from schemas.vocab import action_table
from stages.common import run_stage


def run(params: Params, artifacts: Artifacts) -> dict:
    source = artifacts.instruct_samples_file
    out_dir = artifacts.stage_dir("postprocess")
    processor = Postprocessor(params.postprocess.moveahead_keep)
    samples = track(iter_records(source, Sample), "postprocess: samples",
                    total=count_rows(source))
    with RecordWriter(artifacts.postprocess_samples_file, Sample) as kept, \
            RecordWriter(out_dir / REJECTED_FILE, Rejection) as rejected:
        for item in processor.process(samples):
            (rejected if isinstance(item, Rejection) else kept).write(item)
    metrics = {
        "samples_before": sum(processor.counts_before.values()),
        "samples_after": sum(processor.counts_after.values()),
        "moveahead_keep": params.postprocess.moveahead_keep,
        "moveahead_downsampled": processor.downsampled,
        "conflicts_removed": processor.conflicts,
        "actions_before": action_table(processor.counts_before),
        "actions_after": action_table(processor.counts_after),
        "actions_after_per_split": {split: action_table(counts) for split, counts
                                    in sorted(processor.counts_after_per_split.items())},
        "paper_share_pct": {"before": action_share_pct("before"),
                            "after": action_share_pct("after")},
    }
    metrics = write_metrics(out_dir / METRICS_FILE, metrics)
    write_stage_headline("postprocess", out_dir, metrics)
    return metrics


def main(argv: list[str] | None = None) -> int:
    return run_stage("postprocess", run, argv)


if __name__ == "__main__":
    raise SystemExit(main())
