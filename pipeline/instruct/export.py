"""`divscene export llava DEST`: the LLaVA conversation files, one per split as the DivScene
release ships them (`train.json`, `validation.json`, `test.json`), together with the frames their
`image` entries point at (paths relative to DEST). The samples refer to their frames; the bytes
come from the episodes' steps."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from pipeline.frames import FrameError, StepFrames
from pipeline.instruct.stream import SplitJsonWriter, llava_record
from pipeline.io import write_bytes
from pipeline.manifest import ManifestError, safe_relative_path
from pipeline.parquet import count_rows, iter_records
from pipeline.progress import track
from schemas.sample import Sample
from schemas.vocab import SPLITS


class ExportError(ValueError):
    """The export cannot be written; the message names the sample, frame or path."""


@dataclass(frozen=True)
class ExportReport:
    samples: int
    frames: int
    per_split: dict[str, int]  # samples in each split's file, in SPLITS order
    paths: dict[str, Path]  # each split's file


def _write_frame(dest: Path, rel: str, data: bytes) -> None:
    target = dest.joinpath(*safe_relative_path(rel).parts)
    current = dest
    for part in target.relative_to(dest).parts:  # never through a symlink out of DEST
        current = current / part
        if current.is_symlink():
            raise ExportError(f"{current}: is a symlink inside {dest}; refusing to write")
    write_bytes(target, data)


def export_llava(samples: Path, steps: Path, dest: Path, splits: tuple[str, ...] = SPLITS
                 ) -> ExportReport:
    """DEST/<split>.json for each of `splits` (the samples of the others are skipped) and every
    frame they name, written once each: the samples' references resolved against the episodes'
    steps (`steps`, the shards' directory), both read in order."""
    if dest.exists() and not dest.is_dir():
        raise ExportError(f"{dest}: exists and is not a directory")
    frames = StepFrames(steps)
    dest.mkdir(parents=True, exist_ok=True)
    written: dict[str, str] = {}  # path -> the episode whose frame was written there
    n = 0
    with SplitJsonWriter(dest, splits) as out:
        for sample in track(iter_records(samples, Sample), "export llava: samples",
                            total=count_rows(samples)):
            if sample.split not in out.paths:
                continue
            for image in sample.images:
                try:
                    data = frames.frame(sample.sample_id, sample.episode_id, image.path,
                                        sample.split)
                except FrameError as exc:
                    raise ExportError(str(exc)) from None
                seen = written.get(image.path)
                if seen == sample.episode_id:
                    continue
                if seen is not None:
                    raise ExportError(f"sample {sample.sample_id}: frame {image.path} names "
                                      f"frames of two episodes, {seen} and {sample.episode_id}")
                try:
                    _write_frame(dest, image.path, data)
                except ManifestError as exc:
                    raise ExportError(f"sample {sample.sample_id}: {exc}") from None
                written[image.path] = sample.episode_id
            out.write(sample.split, llava_record(sample))
            n += 1
    return ExportReport(samples=n, frames=len(written), per_split=dict(out.counts),
                        paths=dict(out.paths))
