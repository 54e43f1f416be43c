"""Where a dataset is read from: an http(s):// URL (httpx, resumed with Range requests) or any
other fsspec URL or a local directory (resumed by seeking)."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import BinaryIO
from urllib.parse import quote

import httpx

from pipeline.download.errors import DownloadError, TransferFailed

CHUNK = 1 << 16


class HttpSource:
    def __init__(self, base: str, timeout_s: float) -> None:
        self.base = base.rstrip("/") + "/"
        self.client = httpx.Client(timeout=timeout_s, follow_redirects=True)

    def url(self, path: str) -> str:
        return self.base + quote(path)

    def read(self, path: str, limit: int) -> bytes:
        """The whole body, at most `limit` bytes (more is an error, read no further)."""
        url = self.url(path)
        chunks, size = [], 0
        try:
            with self.client.stream("GET", url) as response:
                if response.status_code != 200:
                    raise DownloadError(f"{url}: HTTP {response.status_code}")
                for chunk in response.iter_bytes():
                    size += len(chunk)
                    if size > limit:
                        raise DownloadError(f"{url}: larger than {limit:,} bytes; not a "
                                            "manifest this tool reads")
                    chunks.append(chunk)
        except httpx.HTTPError as exc:
            raise DownloadError(f"{url}: {exc}") from None
        return b"".join(chunks)

    @contextmanager
    def stream(self, path: str, offset: int) -> Iterator[tuple[int, Iterator[bytes]]]:
        """(offset the body starts at, chunks): the offset asked for, or 0 if Range was ignored."""
        url = self.url(path)
        # Raw bytes as they arrive (no decoding, no buffering): a break keeps what came through.
        headers = {"Accept-Encoding": "identity"}
        if offset:
            headers["Range"] = f"bytes={offset}-"
        try:
            with self.client.stream("GET", url, headers=headers) as response:
                start = self._start(response, url, offset)
                yield start, self._chunks(response)
        except httpx.TransportError as exc:
            raise TransferFailed(f"{type(exc).__name__}: {exc}") from None

    @staticmethod
    def _start(response: httpx.Response, url: str, offset: int) -> int:
        if response.status_code == 200:
            return 0
        if response.status_code == 206:
            expected = f"bytes {offset}-"
            if not response.headers.get("content-range", "").startswith(expected):
                raise DownloadError(f"{url}: asked for bytes {offset}- but got Content-Range "
                                    f"{response.headers.get('content-range')!r}")
            return offset
        raise DownloadError(f"{url}: HTTP {response.status_code}")

    @staticmethod
    def _chunks(response: httpx.Response) -> Iterator[bytes]:
        try:
            yield from response.iter_raw()
        except httpx.TransportError as exc:
            raise TransferFailed(f"{type(exc).__name__}: {exc}") from None

    def close(self) -> None:
        self.client.close()


class FsspecSource:
    def __init__(self, url: str) -> None:
        import fsspec

        if "://" not in url and not Path(url).is_dir():
            raise DownloadError(f"{url}: no such directory")
        self.fs, root = fsspec.core.url_to_fs(url)
        self.root = root.rstrip("/")
        self.display = url.rstrip("/")

    def _full(self, path: str) -> str:
        return f"{self.root}/{path}"

    def read(self, path: str, limit: int) -> bytes:
        try:
            with self.fs.open(self._full(path), "rb") as f:
                data = f.read(limit + 1)
        except FileNotFoundError:
            raise DownloadError(f"{self.display}/{path}: not found") from None
        except OSError as exc:
            raise DownloadError(f"{self.display}/{path}: {exc}") from None
        if len(data) > limit:
            raise DownloadError(f"{self.display}/{path}: larger than {limit:,} bytes; not a "
                                "manifest this tool reads")
        return data

    @contextmanager
    def stream(self, path: str, offset: int) -> Iterator[tuple[int, Iterator[bytes]]]:
        try:
            f = self.fs.open(self._full(path), "rb")
        except FileNotFoundError:
            raise DownloadError(f"{self.display}/{path}: not found") from None
        except OSError as exc:
            raise TransferFailed(str(exc)) from None
        with f:
            f.seek(offset)
            yield offset, self._chunks(f)

    @staticmethod
    def _chunks(f: BinaryIO) -> Iterator[bytes]:
        while True:
            try:
                block = f.read(CHUNK)
            except OSError as exc:
                raise TransferFailed(str(exc)) from None
            if not block:
                return
            yield block

    def close(self) -> None:
        pass


Source = HttpSource | FsspecSource


def open_source(source: str, timeout_s: float = 60.0) -> Source:
    if source.startswith(("http://", "https://")):
        return HttpSource(source, timeout_s)
    return FsspecSource(source)
