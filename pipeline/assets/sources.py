"""Where the model libraries come from: Debian packages fetched once into a cache (sha256
pinned), folders of `.sh3f` files, or an objathor directory.

A Debian package is fetched with `apt-get download` (no install, no root; it needs the apt
lists, which `apt-get update` refreshes when run as root) and unpacked with `dpkg-deb -x`.
"""

from __future__ import annotations

import os
import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

from pipeline.config import AssetSource
from pipeline.io import sha256_file

HOW_TO_FETCH = (
    "download the Sweet Home 3D furniture libraries (.sh3f files) from sweethome3d.com and set "
    "assets.sources to [{kind: sh3f, path: <their folder>}], or set assets.library: procedural"
)


class SourceError(RuntimeError):
    """A library cannot be had; the message says which and what to do, in one line."""


@dataclass(frozen=True)
class LibraryFile:
    """One file that holds models or textures, and the checksum of what it came from."""

    kind: str  # "sh3f" (a furniture zip), "jar" (Sweet Home 3D's default catalogue), "objathor"
    path: Path
    source_sha256: str  # of the .deb it was unpacked from, or of the file itself
    origin: str  # what a user would recognise: the package or the file


def deb_name(package: str, version: str) -> str:
    """apt-get download's file name (an epoch's colon is written %3a)."""
    return f"{package}_{version.replace(':', '%3a')}_all.deb"


def fetch_deb(source: AssetSource, cache: Path) -> Path:
    """The package's .deb in the cache, fetched if missing; its sha256 checked every time."""
    cache.mkdir(parents=True, exist_ok=True)
    deb = cache / deb_name(source.package, source.version)
    if not deb.exists():
        _apt_download(source.package, source.version, cache)
        if not deb.exists():
            raise SourceError(f"apt-get download of {source.package}={source.version} wrote no "
                              f"{deb.name}; {HOW_TO_FETCH}")
    actual = sha256_file(deb)
    if actual != source.sha256:
        raise SourceError(f"{deb}: sha256 {actual} does not match the pinned {source.sha256} "
                          f"(assets.sources, {source.package}); delete the file to fetch it again")
    return deb


def _apt_download(package: str, version: str, cache: Path) -> None:
    if shutil.which("apt-get") is None:
        raise SourceError(f"cannot fetch the Debian package {package}: no apt-get on this "
                          f"machine; {HOW_TO_FETCH}")
    spec = f"{package}={version}"
    if _run(["apt-get", "download", spec], cache) == 0:
        return
    if hasattr(os, "geteuid") and os.geteuid() == 0:  # the lists may be missing or stale
        _run(["apt-get", "update", "-qq"], cache)
        if _run(["apt-get", "download", spec], cache) == 0:
            return
    raise SourceError(f"apt-get download {spec} failed (as root, `apt-get update` refreshes the "
                      f"package lists); {HOW_TO_FETCH}")


def _run(cmd: list[str], cwd: Path) -> int:
    return subprocess.run(cmd, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                          check=False).returncode


def unpack_deb(deb: Path, sha256: str) -> Path:
    """The .deb's files under <cache>/<deb stem>/, unpacked once (a stamp names the sha)."""
    target = deb.with_suffix("")
    stamp = target / ".unpacked"
    if stamp.exists() and stamp.read_text() == sha256:
        return target
    if shutil.which("dpkg-deb") is None:
        raise SourceError(f"cannot unpack {deb}: no dpkg-deb on this machine; {HOW_TO_FETCH}")
    tmp = target.with_name(target.name + ".tmp")
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir(parents=True)
    result = subprocess.run(["dpkg-deb", "-x", str(deb), str(tmp)], capture_output=True,
                            text=True, check=False)
    if result.returncode != 0:
        shutil.rmtree(tmp, ignore_errors=True)
        raise SourceError(f"dpkg-deb -x {deb} failed: {result.stderr.strip().splitlines()[-1:]}")
    (tmp / ".unpacked").write_text(sha256)
    shutil.rmtree(target, ignore_errors=True)
    os.replace(tmp, target)
    return target


def library_files(sources: list[AssetSource], cache: Path) -> list[LibraryFile]:
    """Every library file the sources provide, in a stable order."""
    files: list[LibraryFile] = []
    for source in sources:
        if source.kind == "debian":
            deb = fetch_deb(source, cache)
            root = unpack_deb(deb, source.sha256)
            files.extend(_sweethome3d_files(root, source.sha256, deb.name))
        elif source.kind == "sh3f":
            files.extend(_sh3f_folder(Path(source.path).expanduser()))
        elif source.kind == "infinigen":  # generated, not fetched: pipeline/assets/factories.py
            continue
        else:
            path = Path(source.path).expanduser()
            if not (path / "annotations.json.gz").is_file():
                raise SourceError(f"assets.sources: {path} is not an objathor directory (no "
                                  f"annotations.json.gz)")
            files.append(LibraryFile("objathor", path, "", str(path)))
    return files


def _sweethome3d_files(root: Path, sha: str, origin: str) -> list[LibraryFile]:
    found = sorted(root.rglob("*.sh3f")) + sorted(root.rglob("sweethome3d.jar"))
    return [LibraryFile("jar" if p.suffix == ".jar" else "sh3f", p, sha, origin) for p in found]


def _sh3f_folder(folder: Path) -> list[LibraryFile]:
    if not folder.is_dir():
        raise SourceError(f"assets.sources: {folder} is not a folder; {HOW_TO_FETCH}")
    found = sorted(folder.glob("*.sh3f"))
    if not found:
        raise SourceError(f"assets.sources: no .sh3f file in {folder}; {HOW_TO_FETCH}")
    return [LibraryFile("sh3f", p, sha256_file(p), p.name) for p in found]
