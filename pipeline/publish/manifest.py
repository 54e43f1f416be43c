"""The publish stage's manifest.json (format: pipeline/manifest.py): the params hash and code
version it records, and the listing of every published file."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

import yaml

from pipeline.config import REPO_ROOT, Params
from pipeline.io import sha256_file
from pipeline.manifest import MANIFEST_NAME, Manifest, ManifestFile, SourceChecksum

# Sections that do not shape the published files are left out of the params hash: `execution`
# never changes outputs (a run with more workers publishes the same bytes) and `eval` runs after.
UNHASHED_SECTIONS = ("execution", "eval")


def hashed_params(params: Params) -> dict:
    data = params.model_dump(mode="json")
    for section in UNHASHED_SECTIONS:
        data.pop(section, None)
    return data


def params_hash(params: Params) -> str:
    """sha256 of the canonical JSON (sorted keys, no spaces) of the params that shape outputs."""
    canonical = json.dumps(hashed_params(params), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(canonical.encode()).hexdigest()


# Files under a declared code directory that are not code: DVC ignores them too (.dvcignore).
_NOT_CODE_DIRS = {"__pycache__"}
_NOT_CODE_SUFFIXES = (".pyc", ".tmp")


def declared_code(stage: str, dvc_yaml: Path = REPO_ROOT / "dvc.yaml") -> list[Path]:
    """The source files `stage` declares as deps in dvc.yaml (directories walked), sorted;
    artifacts (the data it reads) left out."""
    spec = yaml.safe_load(dvc_yaml.read_text())["stages"][stage]
    files: set[Path] = set()
    for dep in spec.get("deps", []):
        if dep.startswith("artifacts/"):
            continue
        path = dvc_yaml.parent / dep
        if path.is_dir():
            files.update(p for p in path.rglob("*") if p.is_file()
                         and not _NOT_CODE_DIRS & set(p.relative_to(path).parts)
                         and not p.name.endswith(_NOT_CODE_SUFFIXES))
        elif path.is_file():
            files.add(path)
    return sorted(files)


def code_version(stage: str = "publish", dvc_yaml: Path = REPO_ROOT / "dvc.yaml") -> str:
    """`code-sha256:<hex>`: sha256 over the path and bytes of every code file the stage declares.

    Only declared code goes in, so the same checkout gives the same string in any clone (a
    `git describe --dirty` would change with the state of the worktree, which no stage declares,
    and break the lock's hash of the published files), and any change to it reruns the stage.
    """
    digest = hashlib.sha256()
    for path in declared_code(stage, dvc_yaml):
        rel = path.relative_to(dvc_yaml.parent).as_posix()
        digest.update(f"{rel}\0{sha256_file(path)}\n".encode())
    return f"code-sha256:{digest.hexdigest()}"


def build_manifest(root: Path, params_digest: str, version: str,
                   parquet_info: dict[str, dict[str, Any]],
                   asset_sources: list[dict[str, Any]] | None = None,
                   digests: dict[str, str] | None = None) -> Manifest:
    """List every file under root (but the manifest itself), sorted by path.

    `parquet_info` carries rows, config, split and schema for the shards, keyed by path;
    `digests` the sha256 of files already hashed (the shards, by the processes that wrote them).
    """
    known = digests or {}
    files = []
    paths = {p.relative_to(root).as_posix(): p for p in root.rglob("*") if p.is_file()}
    for rel, path in sorted(paths.items()):
        if rel == MANIFEST_NAME:
            continue
        files.append(ManifestFile(path=rel, size=path.stat().st_size,
                                  sha256=known.get(rel) or sha256_file(path),
                                  **parquet_info.get(rel, {})))
    sources = [SourceChecksum.model_validate(s) for s in asset_sources or []]
    return Manifest(params_hash=params_digest, code_version=version, files=files,
                    asset_sources=sources)
