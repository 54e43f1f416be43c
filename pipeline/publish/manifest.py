"""manifest.json: every published file with its size, sha256 and schema; shared with `download`."""

from __future__ import annotations

import hashlib
import json
import re
from pathlib import Path, PurePosixPath
from typing import Any

import yaml
from pydantic import BaseModel, ConfigDict, Field

from pipeline.config import REPO_ROOT, Params

MANIFEST_NAME = "manifest.json"
MANIFEST_VERSION = 1
PARTIAL_DIR = ".partial"
LOCK_NAME = ".download.lock"  # `divscene download` holds it on DEST for the whole run
# Sections that do not shape the published files are left out of the params hash: `execution`
# never changes outputs (a run with more workers publishes the same bytes) and `eval` runs after.
UNHASHED_SECTIONS = ("execution", "eval")

_DRIVE = re.compile(r"^[A-Za-z]:")


class ManifestError(ValueError):
    """A manifest is malformed or names a path that is not safe to write."""


class ManifestFile(BaseModel):
    model_config = ConfigDict(extra="ignore")

    path: str
    size: int = Field(ge=0)
    sha256: str = Field(pattern=r"^[0-9a-f]{64}$")
    rows: int | None = None
    config: str | None = None
    split: str | None = None
    # the other configs that read this file as the same split (published once for all of them)
    shared_with: list[str] | None = None
    schema_name: str | None = None
    schema_version: int | None = None


    @property
    def configs(self) -> list[str]:
        """Every config that reads this file: its own, then those it is shared with."""
        return ([self.config] if self.config else []) + list(self.shared_with or [])


class SourceChecksum(BaseModel):
    """Where the 3D models came from (the assets stage's sources.json)."""

    model_config = ConfigDict(extra="ignore")

    source: str  # the package file, .sh3f file or objathor folder
    kind: str
    sha256: str  # of the package or file ("" for an objathor folder: each model has its own)
    files: list[str]


class Manifest(BaseModel):
    model_config = ConfigDict(extra="ignore")

    manifest_version: int = MANIFEST_VERSION
    params_hash: str
    code_version: str
    files: list[ManifestFile]
    asset_sources: list[SourceChecksum] = Field(default_factory=list)


def safe_relative_path(path: str) -> PurePosixPath:
    """The path as a relative POSIX path inside the dataset root, or ManifestError (why not)."""
    reason = None
    if not path or "\x00" in path:
        reason = "empty or contains NUL"
    elif "\\" in path:
        reason = "contains a backslash"
    elif path.startswith("/"):
        reason = "is absolute"
    elif _DRIVE.match(path):
        reason = "starts with a drive letter"
    else:
        parts = path.split("/")
        if any(p in ("", ".", "..") for p in parts):
            reason = "has an empty, '.' or '..' component"
        elif parts[0] == PARTIAL_DIR or path in (MANIFEST_NAME, LOCK_NAME):
            reason = f"uses the reserved name {parts[0]!r}"
    if reason:
        raise ManifestError(f"manifest path {path!r} {reason}: refusing to write outside the root")
    return PurePosixPath(path)


def parse_manifest(data: bytes, origin: str) -> Manifest:
    """Parse and check a manifest: valid JSON, required fields, unique and safe paths."""
    try:
        manifest = Manifest.model_validate(json.loads(data))
    except json.JSONDecodeError as exc:
        raise ManifestError(f"{origin}: not JSON ({exc})") from None
    except ValueError as exc:
        first = exc.errors()[0] if hasattr(exc, "errors") else {"loc": (), "msg": str(exc)}
        where = ".".join(str(p) for p in first["loc"])
        raise ManifestError(f"{origin}: {where}: {first['msg']}") from None
    seen: set[str] = set()
    for entry in manifest.files:
        safe_relative_path(entry.path)
        if entry.path in seen:
            raise ManifestError(f"{origin}: path {entry.path!r} is listed twice")
        seen.add(entry.path)
    return manifest


def sha256_file(path: Path, chunk: int = 1 << 20) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        while block := f.read(chunk):
            digest.update(block)
    return digest.hexdigest()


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
