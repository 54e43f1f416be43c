"""A scriptable OpenAI-compatible chat server on 127.0.0.1, for tests that talk real HTTP.

Each POST to `.../chat/completions` takes the next behaviour from the queue (`push`); when the
queue is empty, `responder(body)` decides: it returns a completion string or a Behaviour. Any
message content shape is accepted (strings, lists of text and image_url parts). Every request is
recorded, and the largest number of requests in flight at once is kept.

    with running_server() as server:
        server.push(status(429, retry_after="0"), ok("hello"))
        ... point a client at server.base_url ...
        assert len(server.requests) == 2
"""

from __future__ import annotations

import json
import socket
import threading
from collections import deque
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any


@dataclass(frozen=True)
class Behaviour:
    kind: str  # "ok", "status", "sleep", "raw", "drop"
    content: str = ""
    status: int = 200
    headers: dict[str, str] = field(default_factory=dict)
    body: bytes = b""
    seconds: float = 0.0  # "ok": delay before answering; "sleep": how long to stall
    # "ok": wait (at most hold_s) until this many requests have been in flight at the same time
    hold_until_in_flight: int = 0
    hold_s: float = 2.0


def ok(
    content: str, delay: float = 0.0, hold_until_in_flight: int = 0, hold_s: float = 2.0
) -> Behaviour:
    return Behaviour(
        "ok",
        content=content,
        seconds=delay,
        hold_until_in_flight=hold_until_in_flight,
        hold_s=hold_s,
    )


def status(code: int, retry_after: str | None = None, message: str = "") -> Behaviour:
    headers = {"Retry-After": retry_after} if retry_after is not None else {}
    text = message or f"fake error {code}"
    body = json.dumps({"error": {"message": text, "type": "fake", "code": code}}).encode()
    return Behaviour("status", status=code, headers=headers, body=body)


def sleep(seconds: float) -> Behaviour:
    """Stall this long before answering "late" (a client with a shorter timeout gives up)."""
    return Behaviour("sleep", content="late", seconds=seconds)


def raw(body: bytes, code: int = 200) -> Behaviour:
    """Answer with exactly these bytes as an application/json body (e.g. malformed JSON)."""
    return Behaviour("raw", status=code, body=body)


def drop() -> Behaviour:
    """Close the connection without sending any response."""
    return Behaviour("drop")


@dataclass(frozen=True)
class RecordedRequest:
    path: str
    headers: dict[str, str]
    body: Any  # the parsed JSON body, or None when it was not JSON


def last_user_text(body: dict) -> str:
    """The text of the last user message, whatever the content shape."""
    users = [m for m in body.get("messages", []) if m.get("role") == "user"]
    if not users:
        return ""
    content = users[-1].get("content", "")
    if isinstance(content, str):
        return content
    return " ".join(p.get("text", "") for p in content if p.get("type") == "text")


def echo_responder(body: dict) -> str:
    return "echo: " + last_user_text(body)


Responder = Callable[[dict], "str | Behaviour"]


class FakeOpenAIServer:
    def __init__(self, responder: Responder = echo_responder) -> None:
        self.responder = responder
        self.requests: list[RecordedRequest] = []
        self.max_in_flight = 0
        self._queue: deque[Behaviour] = deque()
        self._in_flight = 0
        self._cond = threading.Condition()
        self._stopping = threading.Event()
        self._httpd = ThreadingHTTPServer(("127.0.0.1", 0), _make_handler(self))
        self._thread = threading.Thread(
            target=self._httpd.serve_forever, kwargs={"poll_interval": 0.05}, daemon=True
        )

    @property
    def base_url(self) -> str:
        host, port = self._httpd.server_address[:2]
        return f"http://{host}:{port}/v1"

    def push(self, *behaviours: Behaviour) -> None:
        with self._cond:
            self._queue.extend(behaviours)

    def start(self) -> None:
        self._thread.start()

    def stop(self) -> None:
        self._stopping.set()  # wakes stalled handlers so they finish at once
        with self._cond:
            self._cond.notify_all()
        self._httpd.shutdown()
        self._httpd.server_close()
        self._thread.join(timeout=5)

    def _enter(self, body: Any, path: str, headers: dict[str, str]) -> Behaviour:
        with self._cond:
            self.requests.append(RecordedRequest(path, headers, body))
            self._in_flight += 1
            self.max_in_flight = max(self.max_in_flight, self._in_flight)
            self._cond.notify_all()
            queued = self._queue.popleft() if self._queue else None
        if queued is not None:
            return queued
        if not isinstance(body, dict):
            return status(400, message="request body is not a JSON object")
        answer = self.responder(body)
        return answer if isinstance(answer, Behaviour) else ok(answer)

    def _leave(self) -> None:
        with self._cond:
            self._in_flight -= 1

    def _hold(self, n: int, timeout: float) -> None:
        with self._cond:
            self._cond.wait_for(
                lambda: self.max_in_flight >= n or self._stopping.is_set(), timeout=timeout
            )

    def _wait(self, seconds: float) -> None:
        self._stopping.wait(seconds)


def completion(content: str, model: str) -> bytes:
    return json.dumps(
        {
            "id": "chatcmpl-fake",
            "object": "chat.completion",
            "model": model,
            "choices": [
                {
                    "index": 0,
                    "message": {"role": "assistant", "content": content},
                    "finish_reason": "stop",
                }
            ],
            "usage": {"prompt_tokens": 1, "completion_tokens": 1, "total_tokens": 2},
        }
    ).encode()


def _make_handler(server: FakeOpenAIServer) -> type[BaseHTTPRequestHandler]:
    class Handler(BaseHTTPRequestHandler):
        protocol_version = "HTTP/1.1"
        timeout = 5  # idle keep-alive connections end, so no thread outlives a test for long

        def setup(self) -> None:
            super().setup()
            # Headers and body go out in two writes: without this, Nagle's algorithm and the
            # client's delayed ACK add ~40 ms to every response.
            self.connection.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)

        def log_message(self, format: str, *args: Any) -> None:
            pass

        def do_POST(self) -> None:
            raw_body = self.rfile.read(int(self.headers.get("Content-Length", 0)))
            if not self.path.rstrip("/").endswith("/chat/completions"):
                self._send(404, status(404, message=f"no route {self.path}").body)
                return
            try:
                body = json.loads(raw_body)
            except ValueError:
                body = None
            behaviour = server._enter(body, self.path, dict(self.headers.items()))
            try:
                self._act(behaviour, body if isinstance(body, dict) else {})
            finally:
                server._leave()

        def _act(self, b: Behaviour, body: dict) -> None:
            model = str(body.get("model", "fake"))
            if b.kind == "ok":
                if b.hold_until_in_flight:
                    server._hold(b.hold_until_in_flight, b.hold_s)
                server._wait(b.seconds)
                self._send(200, completion(b.content, model))
            elif b.kind == "sleep":
                server._wait(b.seconds)
                self._send(200, completion(b.content, model))
            elif b.kind in ("status", "raw"):
                self._send(b.status, b.body, b.headers)
            elif b.kind == "drop":
                self.close_connection = True
            else:
                raise ValueError(f"unknown fake behaviour {b.kind!r}")

        def _send(self, code: int, payload: bytes, headers: dict[str, str] | None = None) -> None:
            try:
                self.send_response(code)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(payload)))
                for name, value in (headers or {}).items():
                    self.send_header(name, value)
                self.end_headers()
                self.wfile.write(payload)
            except (BrokenPipeError, ConnectionResetError):
                self.close_connection = True  # the client gave up (timeout): nothing to answer

    return Handler


@contextmanager
def running_server(responder: Responder = echo_responder) -> Iterator[FakeOpenAIServer]:
    server = FakeOpenAIServer(responder)
    server.start()
    try:
        yield server
    finally:
        server.stop()
