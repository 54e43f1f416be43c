"""`divscene export llava DEST`: the LLaVA conversation file together with the frames its
`image` entries point at, as the DivScene release ships them (paths relative to DEST)."""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path

from pipeline.instruct.stream import JsonListWriter, llava_record
from pipeline.io import write_bytes
from pipeline.parquet import iter_records
from pipeline.publish.manifest import ManifestError, safe_relative_path
from schemas.sample import Sample

LLAVA_NAME = "llava.json"


class ExportError(ValueError):
    """The export cannot be written; the message names the sample, frame or path."""


@dataclass(frozen=True)
class ExportReport:
    samples: int
    frames: int


def _write_frame(dest: Path, rel: str, data: bytes) -> None:
    target = dest.joinpath(*safe_relative_path(rel).parts)
    current = dest
    for part in target.relative_to(dest).parts:  # never through a symlink out of DEST
        current = current / part
        if current.is_symlink():
            raise ExportError(f"{current}: is a symlink inside {dest}; refusing to write")
    write_bytes(target, data)


def export_llava(samples: Path, dest: Path) -> ExportReport:
    """DEST/llava.json and every frame it names, written once each from the samples' bytes."""
    if dest.exists() and not dest.is_dir():
        raise ExportError(f"{dest}: exists and is not a directory")
    dest.mkdir(parents=True, exist_ok=True)
    frames: dict[str, str] = {}  # path -> sha256 of the bytes written there
    n = 0
    with JsonListWriter(dest / LLAVA_NAME) as out:
        for sample in iter_records(samples, Sample):
            for image in sample.images:
                if image.path is None or image.bytes is None:
                    raise ExportError(f"sample {sample.sample_id}: a frame without path or bytes")
                digest = hashlib.sha256(image.bytes).hexdigest()
                seen = frames.get(image.path)
                if seen is None:
                    try:
                        _write_frame(dest, image.path, image.bytes)
                    except ManifestError as exc:
                        raise ExportError(f"sample {sample.sample_id}: {exc}") from None
                    frames[image.path] = digest
                elif seen != digest:
                    raise ExportError(f"sample {sample.sample_id}: frame {image.path} has "
                                      "different bytes than in an earlier sample")
            out.write(llava_record(sample))
            n += 1
    return ExportReport(samples=n, frames=len(frames))
