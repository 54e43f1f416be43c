"""`divscene download`: byte-for-byte from HTTP, a directory and fsspec URLs, resume with Range,
verification and re-fetch, unsafe manifests, dropped connections."""

from __future__ import annotations

import json
import shutil
import socket
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler
from pathlib import Path
from urllib.parse import unquote, urlsplit

import pytest
from typer.testing import CliRunner

from pipeline.cli import app
from pipeline.download.errors import DownloadError
from pipeline.download.run import download, verify_tree
from tests.publish.test_publish import make_run, publish_run, small_params, tree_digest
from tests.support.http import serving


@dataclass
class Faults:
    """What the test server does wrong, per file path (counts run down as requests arrive)."""

    corrupt: dict[str, int] = field(default_factory=dict)  # serve a flipped byte
    drop: dict[str, int] = field(default_factory=dict)  # send half the body, then hang up
    ignore_range: bool = False
    log: list[tuple[str, str, str | None]] = field(default_factory=list)  # method, path, Range
    lock: threading.Lock = field(default_factory=threading.Lock)

    def take(self, table: dict[str, int], path: str) -> bool:
        with self.lock:
            if table.get(path, 0) > 0:
                table[path] -= 1
                return True
            return False

    def requests(self, path: str) -> list[str | None]:
        return [r for m, p, r in self.log if p == path and m == "GET"]


def _handler(root: Path, faults: Faults) -> type[BaseHTTPRequestHandler]:
    class Handler(BaseHTTPRequestHandler):
        protocol_version = "HTTP/1.1"

        def log_message(self, *args: object) -> None:  # keep test output clean
            pass

        def do_HEAD(self) -> None:  # noqa: N802 - http.server's naming
            self._serve(body=False)

        def do_GET(self) -> None:  # noqa: N802
            self._serve(body=True)

        def _serve(self, body: bool) -> None:
            rel = unquote(urlsplit(self.path).path).lstrip("/")
            with faults.lock:
                faults.log.append((self.command, rel, self.headers.get("Range")))
            path = (root / rel).resolve()
            if not path.is_relative_to(root.resolve()) or not path.is_file():
                self._send(404, b"not found", {}, body)
                return
            data = path.read_bytes()
            if body and faults.take(faults.corrupt, rel):
                data = data[:-1] + bytes([data[-1] ^ 0xFF])
            start, status, headers = 0, 200, {"Accept-Ranges": "bytes"}
            wanted = self.headers.get("Range")
            if wanted and not faults.ignore_range:
                start = int(wanted.removeprefix("bytes=").split("-")[0])
                if start >= len(data):
                    self._send(416, b"", {"Content-Range": f"bytes */{len(data)}"}, body)
                    return
                status = 206
                headers["Content-Range"] = f"bytes {start}-{len(data) - 1}/{len(data)}"
            payload = data[start:]
            if body and faults.take(faults.drop, rel):
                self._send_headers(status, len(payload), headers)
                self.wfile.write(payload[: len(payload) // 2])
                self.wfile.flush()
                self.close_connection = True
                self.connection.shutdown(socket.SHUT_RDWR)
                return
            self._send(status, payload, headers, body)

        def _send_headers(self, status: int, length: int, headers: dict[str, str]) -> None:
            self.send_response(status)
            for key, value in headers.items():
                self.send_header(key, value)
            self.send_header("Content-Length", str(length))
            self.end_headers()

        def _send(self, status: int, payload: bytes, headers: dict[str, str], body: bool) -> None:
            self._send_headers(status, len(payload), headers)
            if body:
                self.wfile.write(payload)

    return Handler


@contextmanager
def serve_directory(root: Path, faults: Faults | None = None) -> Iterator[str]:
    """Serve `root` over HTTP (with Range) on 127.0.0.1 at a free port; yields the base URL."""
    faults = faults if faults is not None else Faults()
    with serving(_handler(root, faults)) as url:
        yield url


@pytest.fixture(scope="module")
def dataset(tmp_path_factory: pytest.TempPathFactory) -> Path:
    artifacts = make_run(tmp_path_factory.mktemp("run"))
    publish_run(small_params(), artifacts)
    return artifacts.publish


def largest_shard(root: Path) -> str:
    files = sorted(root.rglob("*.parquet"), key=lambda p: (-p.stat().st_size, p.as_posix()))
    return files[0].relative_to(root).as_posix()


def fetch(source: str, dest: Path, **kwargs: object) -> object:
    return download(source, dest, show_progress=False, **kwargs)


def test_http_download_reproduces_the_tree(dataset: Path, tmp_path: Path) -> None:
    faults = Faults()
    with serve_directory(dataset, faults) as url:
        report = fetch(url, tmp_path / "dest", workers=4)
    dest = tmp_path / "dest"
    assert tree_digest(dest) == tree_digest(dataset)
    assert verify_tree(dest) == []
    assert not (dest / ".partial").exists()
    n_files = len(json.loads((dataset / "manifest.json").read_text())["files"])
    assert (report.files, report.fetched, report.skipped) == (n_files, n_files, 0)
    with serve_directory(dataset, faults) as url:  # again: everything is already there
        again = fetch(url, dest)
    assert (again.fetched, again.skipped, again.bytes) == (0, n_files, 0)


def test_directory_and_fsspec_url_sources(dataset: Path, tmp_path: Path) -> None:
    fetch(str(dataset), tmp_path / "from-dir", workers=2)
    assert tree_digest(tmp_path / "from-dir") == tree_digest(dataset)
    fetch(dataset.as_uri(), tmp_path / "from-url")
    assert tree_digest(tmp_path / "from-url") == tree_digest(dataset)


def test_config_and_split_selection_from_the_cli(dataset: Path, tmp_path: Path) -> None:
    dest = tmp_path / "dest"
    result = CliRunner().invoke(app, ["download", str(dataset), str(dest), "--config", "steps",
                                      "--split", "validation", "--workers", "2"])
    assert result.exit_code == 0, result.output
    data = sorted(p.relative_to(dest).as_posix() for p in dest.rglob("*.parquet"))
    assert data and all(p.startswith("data/steps/validation-") for p in data)
    assert (dest / "README.md").is_file() and (dest / "images").is_dir()
    bad = CliRunner().invoke(app, ["download", str(dataset), str(dest), "--config", "nope"])
    assert bad.exit_code == 1 and "--config 'nope': not in the manifest" in bad.output


def test_truncated_download_is_resumed_with_range(dataset: Path, tmp_path: Path) -> None:
    shard = largest_shard(dataset)
    faults = Faults(drop={shard: 1})
    with serve_directory(dataset, faults) as url:
        fetch(url, tmp_path / "dest")
    assert tree_digest(tmp_path / "dest") == tree_digest(dataset)
    ranges = faults.requests(shard)
    size = (dataset / shard).stat().st_size
    assert ranges == [None, f"bytes={size // 2}-"]  # the second request resumes at the break


def test_partial_file_from_an_earlier_run_is_resumed(dataset: Path, tmp_path: Path) -> None:
    shard = largest_shard(dataset)
    dest = tmp_path / "dest"
    partial = dest / ".partial" / shard
    partial.parent.mkdir(parents=True)
    partial.write_bytes((dataset / shard).read_bytes()[:1000])
    faults = Faults()
    with serve_directory(dataset, faults) as url:
        fetch(url, dest)
    assert faults.requests(shard) == ["bytes=1000-"]
    assert tree_digest(dest) == tree_digest(dataset)


def test_server_ignoring_range_restarts_the_file(dataset: Path, tmp_path: Path) -> None:
    shard = largest_shard(dataset)
    dest = tmp_path / "dest"
    (dest / ".partial" / shard).parent.mkdir(parents=True)
    (dest / ".partial" / shard).write_bytes(b"stale bytes that are not the file")
    with serve_directory(dataset, Faults(ignore_range=True)) as url:
        fetch(url, dest)
    assert tree_digest(dest) == tree_digest(dataset)


def test_corrupted_shard_is_refetched_once_then_fails(dataset: Path, tmp_path: Path) -> None:
    shard = largest_shard(dataset)
    once = Faults(corrupt={shard: 1})
    with serve_directory(dataset, once) as url:
        fetch(url, tmp_path / "healed")
    assert len(once.requests(shard)) == 2
    assert tree_digest(tmp_path / "healed") == tree_digest(dataset)

    always = Faults(corrupt={shard: 99})
    dest = tmp_path / "dest"
    with serve_directory(dataset, always) as url, pytest.raises(DownloadError) as err:
        fetch(url, dest)
    assert shard in str(err.value) and "after a fresh re-fetch" in str(err.value)
    assert always.requests(shard) == [None, None]  # the re-fetch starts from scratch
    assert not (dest / shard).exists() and not (dest / ".partial" / shard).exists()
    assert not (dest / "manifest.json").exists()  # an unverified tree has no manifest


def test_dropped_connections_fail_loudly_and_resume_later(dataset: Path, tmp_path: Path) -> None:
    shard = largest_shard(dataset)
    dest = tmp_path / "dest"
    with serve_directory(dataset, Faults(drop={shard: 99})) as url, \
            pytest.raises(DownloadError) as err:
        fetch(url, dest, retries=2)
    message = str(err.value)
    assert message.startswith(shard) and "transfer failed 3 times" in message
    assert not (dest / shard).exists()  # never a partial file under the final name
    kept = (dest / ".partial" / shard).stat().st_size
    assert 0 < kept < (dataset / shard).stat().st_size
    faults = Faults()
    with serve_directory(dataset, faults) as url:
        fetch(url, dest)
    assert faults.requests(shard) == [f"bytes={kept}-"]
    assert tree_digest(dest) == tree_digest(dataset)


@pytest.mark.parametrize("bad", ["../outside.txt", "data/../../outside.txt", "/etc/passwd",
                                 "C:/outside.txt", "data\\..\\outside.txt", ".partial/x", ""])
def test_manifest_paths_outside_dest_are_refused(tmp_path: Path, bad: str) -> None:
    source = tmp_path / "source"
    source.mkdir()
    (source / "ok.txt").write_text("fine\n")
    entry = {"path": bad, "size": 4, "sha256": "0" * 64}
    ok = {"path": "ok.txt", "size": 5,
          "sha256": "b7a2d4b7b9cd4bb2c6a8a3dbbbaf3ad1b8b9ed2b1bd3a8d0a9a3e3f8f4e8f1aa"}
    (source / "manifest.json").write_text(json.dumps(
        {"params_hash": "x", "code_version": "y", "files": [ok, entry]}))
    dest = tmp_path / "dest"
    with pytest.raises(DownloadError, match="refusing"):
        fetch(str(source), dest)
    assert not dest.exists()
    assert not (tmp_path / "outside.txt").exists()


def test_symlink_escaping_dest_is_refused(dataset: Path, tmp_path: Path) -> None:
    dest = tmp_path / "dest"
    dest.mkdir()
    (tmp_path / "elsewhere").mkdir()
    (dest / "data").symlink_to(tmp_path / "elsewhere")
    with pytest.raises(DownloadError, match="resolves outside"):
        fetch(str(dataset), dest)
    assert not any((tmp_path / "elsewhere").iterdir())


def test_missing_or_broken_manifest(tmp_path: Path) -> None:
    (tmp_path / "empty").mkdir()
    with pytest.raises(DownloadError, match="manifest.json: not found"):
        fetch(str(tmp_path / "empty"), tmp_path / "dest")
    (tmp_path / "empty" / "manifest.json").write_text('{"files": [{"path": "a"}]}')
    with pytest.raises(DownloadError, match="manifest.json: params_hash"):
        fetch(str(tmp_path / "empty"), tmp_path / "dest")
    with pytest.raises(DownloadError, match="no such directory"):
        fetch(str(tmp_path / "nowhere"), tmp_path / "dest")
    with serve_directory(tmp_path / "empty") as url, \
            pytest.raises(DownloadError, match="HTTP 404"):
        fetch(url + "/sub", tmp_path / "dest")


def test_tampered_tree_fails_verification(dataset: Path, tmp_path: Path) -> None:
    dest = tmp_path / "dest"
    shutil.copytree(dataset, dest)
    shard = largest_shard(dest)
    data = bytearray((dest / shard).read_bytes())
    data[100] ^= 0xFF
    (dest / shard).write_bytes(bytes(data))
    assert verify_tree(dest) == [f"{shard}: size or sha256 differs from the manifest"]
    fetch(str(dataset), dest)  # a download over it repairs the file
    assert verify_tree(dest) == []
