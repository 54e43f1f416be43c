"""The files a --config/--split selection keeps, named for the selected configs only."""

from __future__ import annotations

from pipeline.download.errors import DownloadError
from pipeline.manifest import ManifestFile


def select(files: list[ManifestFile], configs: list[str] | None, splits: list[str] | None
           ) -> list[ManifestFile]:
    """The files a --config/--split selection keeps; files outside any config are always kept."""
    known_configs = sorted({c for f in files for c in f.configs})
    known_splits = sorted({f.split for f in files if f.split})
    wanted_splits = list(splits) if splits else None  # one spelling (schemas/vocab.py)
    for name, wanted, known in [("--config", configs, known_configs),
                                ("--split", wanted_splits, known_splits)]:
        for value in wanted or []:
            if value not in known:
                raise DownloadError(f"{name} {value!r}: not in the manifest "
                                    f"(it has: {', '.join(known) or 'none'})")
    kept = [f for f in files if f.config is None or (
        (not configs or set(f.configs) & set(configs))
        and (not wanted_splits or f.split in wanted_splits))]
    return [_for_configs(f, configs) for f in kept]


def _for_configs(entry: ManifestFile, configs: list[str] | None) -> ManifestFile:
    """A file shared by several configs, named for the selected ones only (the partial card
    and manifest then list only those)."""
    if not configs or not entry.shared_with:
        return entry
    names = [c for c in entry.configs if c in configs]
    return entry.model_copy(update={"config": names[0], "shared_with": names[1:] or None})
