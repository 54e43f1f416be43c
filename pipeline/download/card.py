"""A download of some configs only: the card's front matter cut to the configs and splits
fetched, and a manifest of exactly the files in DEST."""

from __future__ import annotations

from pathlib import Path

import yaml

from pipeline.download.errors import DownloadError, printable
from pipeline.io import sha256_file, write_bytes, write_json
from pipeline.manifest import MANIFEST_NAME, Manifest, ManifestFile

CARD_NAME = "README.md"


def _card_for(card: str, files: list[ManifestFile]) -> str:
    """The card with its front matter's `configs` (and `dataset_info`) cut to what was fetched."""
    if not card.startswith("---\n") or "\n---\n" not in card[4:]:
        return card
    head, body = card[4:].split("\n---\n", 1)
    try:
        meta = yaml.safe_load(head) or {}
    except yaml.YAMLError as exc:
        raise DownloadError(f"{CARD_NAME}: its front matter is not YAML "
                            f"({printable(str(exc))[:200]})") from None
    _check_card(meta)
    fetched = {(c, f.split) for f in files for c in f.configs}
    kept = []
    for entry in meta.get("configs", []):
        data_files = [d for d in entry.get("data_files", [])
                      if (entry.get("config_name"), d.get("split")) in fetched]
        if data_files:
            kept.append({**entry, "data_files": data_files})
    meta["configs"] = kept
    if isinstance(meta.get("dataset_info"), list):
        names = {e["config_name"] for e in kept}
        meta["dataset_info"] = [d for d in meta["dataset_info"] if d.get("config_name") in names]
        for info in meta["dataset_info"]:
            if isinstance(info.get("splits"), list):
                info["splits"] = [s for s in info["splits"]
                                  if (info["config_name"], s.get("name")) in fetched]
    header = yaml.safe_dump(meta, sort_keys=False, allow_unicode=True, width=1000)
    return f"---\n{header}---\n{body}"


def _check_card(meta: object) -> None:
    """The front matter's shape the cut relies on, else one line naming what is wrong."""
    if not isinstance(meta, dict):
        raise DownloadError(f"{CARD_NAME}: its front matter is not a mapping")
    configs = meta.get("configs", [])
    if not isinstance(configs, list):
        raise DownloadError(f"{CARD_NAME}: front matter `configs` must be a list, got "
                            f"{type(configs).__name__}")
    for i, entry in enumerate(configs):
        if not isinstance(entry, dict) or not isinstance(entry.get("data_files", []), list) \
                or not all(isinstance(d, dict) for d in entry.get("data_files", [])):
            raise DownloadError(f"{CARD_NAME}: front matter configs[{i}] must be a mapping "
                                "with a list `data_files` of mappings")
    info = meta.get("dataset_info")
    if isinstance(info, list) and not all(isinstance(d, dict) for d in info):
        raise DownloadError(f"{CARD_NAME}: front matter dataset_info must be a list of mappings")


def write_partial_manifest(dest: Path, manifest: Manifest, files: list[ManifestFile]) -> None:
    """A card naming only the fetched configs and a manifest of exactly the files in DEST."""
    entries = []
    for entry in files:
        if entry.path == CARD_NAME and (dest / CARD_NAME).is_file():
            card = _card_for((dest / CARD_NAME).read_text(encoding="utf-8"), files)
            write_bytes(dest / CARD_NAME, card.encode("utf-8"), fsync=True)
            path = dest / CARD_NAME
            entry = entry.model_copy(update={"size": path.stat().st_size,
                                             "sha256": sha256_file(path)})
        entries.append(entry)
    subset = manifest.model_copy(update={"files": entries})
    write_json(dest / MANIFEST_NAME, subset.model_dump(mode="json", exclude_none=True))
