"""manifest.json's format: every published file with its size, sha256 and schema, and the paths
safe to write from one. Written by the publish stage (pipeline/publish/manifest.py builds it), read
by `divscene download` and the LLaVA export."""

from __future__ import annotations

import json
import re
from pathlib import PurePosixPath

from pydantic import BaseModel, ConfigDict, Field

MANIFEST_NAME = "manifest.json"
MANIFEST_VERSION = 1
PARTIAL_DIR = ".partial"
LOCK_NAME = ".download.lock"  # `divscene download` holds it on DEST for the whole run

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


