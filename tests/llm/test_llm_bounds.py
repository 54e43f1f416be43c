"""LLM answers bounded before parsing, normalised, redacted of the key, and a run that stops
after a bounded number of useless answers: against the fake OpenAI server on 127.0.0.1."""

from __future__ import annotations

import json
import socket
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from pipeline.config import LLMParams
from pipeline.describe.generate import DescribeError, generate_descriptions
from pipeline.llm.base import GenerationRequest, LLMServiceError
from pipeline.llm.openai_client import OpenAIChatBackend, response_bytes
from tests.support.fake_openai_server import completion, ok, raw, running_server
from tests.support.tiny import make_params

KEY_ENV = "DIVSCENE_TEST_BOUNDS_KEY"
KEY = "sk-divscene-ECHOED-51c0ffee"


def backend(url: str, cache: Path, **overrides: object) -> OpenAIChatBackend:
    fields = {"backend": "openai", "base_url": url, "model": "fake", "max_tokens": 64,
              "api_key_env": KEY_ENV, "timeout_s": 2.0, "max_retries": 1, "backoff_s": 0.0,
              **overrides}
    return OpenAIChatBackend(LLMParams(**fields), cache_dir=cache)


def one(b: OpenAIChatBackend, text: str = "hi"):
    return b.generate([GenerationRequest("r0", [{"role": "user", "content": text}], 7)])[0]


def test_a_huge_answer_is_refused_unread(tmp_path: Path) -> None:
    huge = completion("x" * 5_000_000, "fake")  # 5 MB on one line
    with running_server() as server:
        server.push(raw(huge), raw(huge))
        started = time.monotonic()
        res = one(backend(server.base_url, tmp_path))
        took = time.monotonic() - started
    assert res.text is None and f"body over {response_bytes(64):,} bytes" in res.error
    assert took < 5


def test_an_answer_longer_than_max_tokens_is_refused(tmp_path: Path) -> None:
    with running_server() as server:
        server.push(ok("word " * 65), ok("word " * 65))
        res = one(backend(server.base_url, tmp_path))
    assert res.text is None and "longer than max_tokens=64 allows" in res.error


def test_a_dripping_server_is_cut_at_timeout_s(tmp_path: Path) -> None:
    """Headers, then a byte every 0.2 s: no single read times out, the whole answer must."""
    with _dripping_server() as url:
        started = time.monotonic()
        with pytest.raises(LLMServiceError, match="not complete within timeout_s=1.0"):
            one(backend(url, tmp_path, timeout_s=1.0, max_retries=0))  # a lone request: the
        took = time.monotonic() - started                               # service is unusable
    assert took < 3


def test_control_characters_and_nul_are_removed(tmp_path: Path) -> None:
    with running_server() as server:
        server.push(ok("Step 1: (1) red\x00\x07\x1b[31m\r\nStep 2: a cafe\u0301\x7f"))
        res = one(backend(server.base_url, tmp_path))
    # the escape sequence goes as a whole, not only its ESC (no "[31m" left behind)
    assert res.text == "Step 1: (1) red\nStep 2: a caf\u00e9"


def test_an_echoed_key_is_redacted_before_the_cache(tmp_path: Path,
                                                     monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv(KEY_ENV, KEY)
    with running_server() as server:
        server.push(ok(f"Step 1: (1) your key is {KEY}\nStep 2: a bar"))
        res = one(backend(server.base_url, tmp_path / "cache"))
        assert server.requests[0].headers["Authorization"] == f"Bearer {KEY}"
    assert KEY not in res.text and "***" in res.text
    stored = "".join(p.read_text() for p in (tmp_path / "cache").rglob("*.json"))
    assert stored and KEY not in stored


def test_credentials_in_the_url_are_refused(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="must not hold credentials") as info:
        backend("http://user:sk-in-url@127.0.0.1:9/v1", tmp_path)
    assert "sk-in-url" not in str(info.value)


def test_a_server_that_only_sends_garbage_stops_the_run(tmp_path: Path) -> None:
    with running_server(lambda body: "I cannot help with that.") as server:
        llm = {"backend": "openai", "base_url": server.base_url, "model": "fake",
               "cache_dir": str(tmp_path), "max_retries": 0, "max_consecutive_failures": 5}
        params = make_params({"describe": {"n_houses": 200, "batch_size": 8,
                                                     "spare_fraction": 0.0, "llm": llm}})
        with pytest.raises(DescribeError) as info:
            generate_descriptions(params, OpenAIChatBackend(params.describe.llm, tmp_path))
        sent = len(server.requests)
    message = str(info.value)
    assert message.startswith("describe.llm.max_consecutive_failures: 5 answers in a row failed")
    assert "\n" not in message
    assert sent == 8  # one batch, not max_candidates (4,000)


class _Drip(threading.Thread):
    def __init__(self, sock: socket.socket) -> None:
        super().__init__(daemon=True)
        self.sock, self.stop = sock, threading.Event()

    def run(self) -> None:
        self.sock.settimeout(0.2)
        while not self.stop.is_set():
            try:
                conn, _ = self.sock.accept()
            except TimeoutError:
                continue
            threading.Thread(target=self._serve, args=(conn,), daemon=True).start()

    def _serve(self, conn: socket.socket) -> None:
        body = completion("Step 1: (1) red\nStep 2: a bar", "fake")
        with conn:
            conn.recv(65536)
            conn.sendall(b"HTTP/1.1 200 OK\r\nContent-Type: application/json\r\n"
                         + f"Content-Length: {len(body)}\r\n\r\n".encode())
            for i in range(len(body)):
                if self.stop.is_set():
                    return
                try:
                    conn.sendall(body[i:i + 1])
                except OSError:
                    return
                time.sleep(0.2)


def _dripping_server():
    from contextlib import contextmanager

    @contextmanager
    def serve() -> Iterator[str]:
        sock = socket.socket()
        sock.bind(("127.0.0.1", 0))
        sock.listen()
        drip = _Drip(sock)
        drip.start()
        try:
            yield f"http://127.0.0.1:{sock.getsockname()[1]}/v1"
        finally:
            drip.stop.set()
            drip.join()
            sock.close()

    return serve()


def test_completion_helper_is_json() -> None:
    assert json.loads(completion("a", "m"))["choices"][0]["message"]["content"] == "a"
