"""LLMBackend over any OpenAI-compatible `/chat/completions` endpoint (OpenAI, vLLM, llama.cpp).

Failure policy, per request (each attempt is one HTTP request):
- 429, 5xx, connection errors, timeouts, dropped connections and malformed responses are retried
  up to `max_retries` times with exponential backoff (or the server's `Retry-After`), each wait
  at most `timeout_s`; a `Retry-After` longer than `timeout_s` ends the request's retries at
  once (99999 s would otherwise stall a batch for hours). A malformed
  body (bad JSON, no `choices[0].message.content`) is retried too: on a 200 it is usually a proxy
  or a truncated transfer, and the retries are bounded.
- Other 4xx are not retried.
- A request that still fails becomes a GenerationResult with `text=None` and a one-line `error`.

Batch policy: `generate` raises one LLMServiceError instead of returning failures when the
service is unusable: (a) a request cannot connect at all after its retries, or gets 401, 403 or
404 (no new requests are sent after that; those in flight finish); or (b) no request of the batch
succeeded (cache hits count as successes) and every request sent failed in the same way (same HTTP
status, or all timeouts) - except malformed responses, which stay per-item failures because the
server did answer. Successes are cached as they arrive, so a rerun after the error resumes.

The API key is read from the environment once, sent only in the Authorization header, and
replaced by *** in every error and log text and in every answer (a server that echoes it back);
it is never part of a cache key or cache file. A base_url holding credentials is refused.

Answers are bounded before anything parses them: the body is read in chunks and abandoned past
`response_bytes(max_tokens)` bytes or `timeout_s` seconds in total (httpx's timeout is per read,
so a server dripping bytes would never hit it); the content must hold at most
`CHARS_PER_TOKEN * max_tokens` characters and `max_tokens` words, and is normalised (Unicode
NFC, control characters and NUL out) before it is cached or returned. A body over a bound is a
malformed response.
"""

from __future__ import annotations

import json
import logging
import os
import threading
import time
import unicodedata
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, replace
from datetime import UTC, datetime
from email.utils import parsedate_to_datetime
from pathlib import Path
from typing import Any, cast
from urllib.parse import urlsplit

import httpx
import numpy as np

from pipeline.llm.base import GenerationRequest, GenerationResult, LLMServiceError
from pipeline.llm.cache import ResponseCache, cache_key, strip_credentials
from pipeline.llm.redact import redact, strip_escapes

log = logging.getLogger(__name__)

MAX_WAIT_S = 120.0  # upper bound on any single wait, whatever Retry-After or the backoff say
FATAL_STATUS = {401, 403, 404}
SNIPPET_CHARS = 200
# A token is a few characters; 16 is generous for any tokenizer and any script.
CHARS_PER_TOKEN = 16
JSON_OVERHEAD_BYTES = 16_384  # ids, usage, finish_reason, escapes around the content


def response_bytes(max_tokens: int) -> int:
    """The largest body read for a completion of `max_tokens` tokens (UTF-8, JSON-escaped)."""
    return JSON_OVERHEAD_BYTES + 4 * 2 * CHARS_PER_TOKEN * max_tokens


def normalise_text(text: str) -> str:
    """NFC, terminal escape sequences and every control character but newline and tab removed
    (NUL included)."""
    text = strip_escapes(unicodedata.normalize("NFC", text))
    return "".join(c for c in text if c in "\n\t" or unicodedata.category(c) != "Cc")


class _Overrun(Exception):
    """The body went past the byte or time bound while being read."""

    def __init__(self, failure: _Failure) -> None:
        self.failure = failure


@dataclass(frozen=True)
class _Failure:
    kind: str  # "http", "timeout", "connect", "transport", "malformed"
    detail: str
    status: int | None = None
    retry_after: float | None = None
    message: str = ""  # the final one-line error, set once retries are over

    @property
    def retryable(self) -> bool:
        if self.kind == "http":
            return self.status == 429 or (self.status or 0) >= 500
        return True

    @property
    def fatal(self) -> bool:
        return self.kind == "connect" or (self.kind == "http" and self.status in FATAL_STATUS)


class OpenAIChatBackend:
    """Chat completions with bounded concurrency, retries and an on-disk cache."""

    name = "openai"

    def __init__(self, params: Any, cache_dir: Path | None = None) -> None:
        _check_params(params)
        self.model: str = params.model
        self._params = params
        self._base_url = params.base_url
        self._url = params.base_url.rstrip("/") + "/chat/completions"
        self._public_url = strip_credentials(self._url)
        self._key_env: str = params.api_key_env
        self._secret = os.environ.get(params.api_key_env) or None
        root = Path(cache_dir) if cache_dir is not None else Path(params.cache_dir)
        self._cache = ResponseCache(root)
        self._sleep = time.sleep  # replaced in tests to observe waits without waiting

    def __repr__(self) -> str:
        return f"OpenAIChatBackend(model={self.model!r}, url={self._public_url!r})"

    def generate(self, requests: Sequence[GenerationRequest]) -> list[GenerationResult]:
        results: list[GenerationResult | None] = [None] * len(requests)
        todo: list[tuple[int, str]] = []
        for i, req in enumerate(requests):
            key = self._key(req)
            text = self._cache.get(key)
            if text is None:
                todo.append((i, key))
            else:
                results[i] = GenerationResult(req.request_id, text, None, cached=True)
        if todo:
            outcomes = self._send_all([(requests[i], key) for i, key in todo])
            self._raise_if_unusable(outcomes, n_cached=len(requests) - len(todo))
            for (i, _), out in zip(todo, outcomes, strict=True):
                req = requests[i]
                if isinstance(out, str):
                    results[i] = GenerationResult(req.request_id, out, None)
                else:
                    results[i] = GenerationResult(req.request_id, None, out.message)
        return cast(list[GenerationResult], results)  # every slot is filled, or we raised

    def _key(self, req: GenerationRequest) -> str:
        p = self._params
        try:
            return cache_key(
                self._base_url, p.model, req.messages, p.temperature, p.max_tokens, req.seed
            )
        except ValueError as exc:
            raise ValueError(f"request {req.request_id!r}: {exc}") from exc

    def _send_all(self, work: list[tuple[GenerationRequest, str]]) -> list[str | _Failure | None]:
        p = self._params
        stop = threading.Event()
        n = p.concurrency
        limits = httpx.Limits(max_connections=n, max_keepalive_connections=n)
        headers = {"Authorization": f"Bearer {self._secret}"} if self._secret else {}
        with httpx.Client(timeout=httpx.Timeout(p.timeout_s), limits=limits, headers=headers) as c:
            with ThreadPoolExecutor(max_workers=min(p.concurrency, len(work))) as pool:
                return list(pool.map(lambda w: self._complete(c, w[0], w[1], stop), work))

    def _complete(
        self, client: httpx.Client, req: GenerationRequest, key: str, stop: threading.Event
    ) -> str | _Failure | None:
        """The completion text, a failure, or None when not sent because the batch stopped."""
        if stop.is_set():
            return None
        p = self._params
        body = {
            "model": p.model,
            "messages": req.messages,
            "temperature": p.temperature,
            "max_tokens": p.max_tokens,
            "seed": req.seed,
        }
        retries = 0
        while True:
            out = self._attempt(client, body)
            if isinstance(out, str):
                self._cache.put(key, p.model, out)
                return out
            if not out.retryable or retries >= p.max_retries:
                break
            if out.retry_after is not None and out.retry_after > self._max_wait():
                out = replace(out, detail=f"{out.detail} (the server asks to retry after "
                              f"{out.retry_after:g} s, more than timeout_s={p.timeout_s:g}; "
                              "not retried)")
                break
            delay = self._delay(req.seed, retries, out.retry_after)
            log.info(
                "request %s: %s; retry %d/%d in %.2fs",
                req.request_id,
                self._message(out, 0),
                retries + 1,
                p.max_retries,
                delay,
            )
            self._sleep(delay)
            retries += 1
        failed = replace(out, message=self._message(out, retries))
        if failed.fatal:
            stop.set()
        log.warning("request %s failed: %s", req.request_id, failed.message)
        return failed

    def _attempt(self, client: httpx.Client, body: dict) -> str | _Failure:
        try:
            with client.stream("POST", self._url, json=body) as resp:
                data = self._read_bounded(resp)
        except _Overrun as over:
            return over.failure
        except (httpx.ConnectError, httpx.ConnectTimeout) as exc:
            return _Failure("connect", _one_line(exc, self._redact))
        except httpx.TimeoutException:
            return _Failure("timeout", f"no response within timeout_s={self._params.timeout_s}")
        except httpx.TransportError as exc:
            return _Failure("transport", _one_line(exc, self._redact))
        if not resp.is_success:
            return _Failure(
                "http", self._http_detail(resp, data), resp.status_code, _retry_after(resp.headers)
            )
        content = _content(data, self._redact)
        if isinstance(content, _Failure):
            return content
        return self._bounded_content(self._redact(normalise_text(content)))

    def _read_bounded(self, resp: httpx.Response) -> bytes:
        limit = response_bytes(self._params.max_tokens)
        deadline = time.monotonic() + self._params.timeout_s
        chunks, size = [], 0
        for chunk in resp.iter_bytes():
            size += len(chunk)
            if size > limit:
                raise _Overrun(_Failure("malformed", f"body over {limit:,} bytes "
                                        f"(the bound for max_tokens={self._params.max_tokens})"))
            if time.monotonic() > deadline:
                raise _Overrun(_Failure("timeout", f"body not complete within "
                                        f"timeout_s={self._params.timeout_s}"))
            chunks.append(chunk)
        return b"".join(chunks)

    def _bounded_content(self, content: str) -> str | _Failure:
        n = self._params.max_tokens
        if len(content) > CHARS_PER_TOKEN * n or len(content.split()) > n:
            return _Failure("malformed", f"content of {len(content):,} characters and "
                            f"{len(content.split()):,} words is longer than max_tokens={n} allows")
        return content

    def _http_detail(self, resp: httpx.Response, data: bytes) -> str:
        detail = _error_text(data, resp.reason_phrase, self._redact)
        if resp.status_code in (401, 403):
            state = "set" if self._secret else "not set"
            detail += f" (check the API key in ${self._key_env}, which is {state})"
        elif resp.status_code == 404:
            detail += f" (check model {self.model!r} and base_url)"
        return detail

    def _message(self, f: _Failure, retries: int) -> str:
        return self._redact(_describe(f, retries, self._public_url))

    def _max_wait(self) -> float:
        """The longest single wait: timeout_s (and MAX_WAIT_S), so a request's retries wait
        at most max_retries x timeout_s in all, whatever the server's Retry-After says."""
        return min(float(self._params.timeout_s), MAX_WAIT_S)

    def _delay(self, seed: int, retries: int, retry_after: float | None) -> float:
        if retry_after is not None:
            return min(retry_after, self._max_wait())
        # Jitter from the request's own seed: requests spread out, and reruns wait the same.
        jitter = np.random.default_rng([seed % 2**64, retries]).uniform(0.5, 1.0)
        return min(self._params.backoff_s * 2**retries * jitter, self._max_wait())

    def _redact(self, text: str) -> str:
        return redact(text, self._secret)

    def _raise_if_unusable(self, outcomes: list[str | _Failure | None], n_cached: int) -> None:
        failures = [o for o in outcomes if isinstance(o, _Failure)]
        n_ok = sum(isinstance(o, str) for o in outcomes)
        fatal = next((f for f in failures if f.fatal), None)
        if fatal is not None:
            n_unsent = sum(o is None for o in outcomes)
            raise LLMServiceError(
                f"{fatal.message} [batch stopped: {n_ok} of {len(outcomes)} succeeded and are "
                f"cached, {n_unsent} not sent]"
            )
        if n_ok or n_cached or not failures or failures[0].kind == "malformed":
            return
        if len(failures) == 1:
            raise LLMServiceError(failures[0].message)
        if len({(f.kind, f.status) for f in failures}) == 1:
            raise LLMServiceError(f"all {len(failures)} requests failed: {failures[0].message}")


def _check_params(params: Any) -> None:
    parts = urlsplit(params.base_url)
    if parts.scheme not in ("http", "https") or not parts.hostname:
        raise ValueError(f"llm.base_url must be an http(s) URL with a host: {params.base_url!r}")
    if parts.username is not None or parts.password is not None:
        raise ValueError("llm.base_url must not hold credentials (user:key@); the key comes "
                         "from the environment variable named by llm.api_key_env")
    if not params.model:
        raise ValueError("llm.model must not be empty")
    if params.concurrency < 1:
        raise ValueError(f"llm.concurrency must be >= 1, got {params.concurrency}")
    if params.max_retries < 0:
        raise ValueError(f"llm.max_retries must be >= 0, got {params.max_retries}")


def _describe(f: _Failure, retries: int, url: str) -> str:
    after = "" if retries == 0 else f" after {retries} retr{'y' if retries == 1 else 'ies'}"
    if f.kind == "http":
        return f"HTTP {f.status}{after} from {url}: {f.detail}"
    if f.kind == "timeout":
        return f"timeout{after} from {url}: {f.detail}"
    if f.kind == "connect":
        return f"cannot connect{after} to {url}: {f.detail}"
    if f.kind == "transport":
        return f"connection error{after} from {url}: {f.detail}"
    return f"malformed response: {f.detail} ({url}{after})"


def _text(body: bytes) -> str:
    return body.decode("utf-8", errors="replace")


def _content(body: bytes, clean: Callable[[str], str]) -> str | _Failure:
    try:
        data = json.loads(body)
    except ValueError as exc:
        return _Failure("malformed", f"not JSON ({_one_line(exc)}): {_snippet(_text(body), clean)}")
    try:
        content = data["choices"][0]["message"]["content"]
    except (KeyError, IndexError, TypeError):
        return _Failure("malformed",
                        f"no choices[0].message.content in {_snippet(_text(body), clean)}")
    if not isinstance(content, str):
        return _Failure(
            "malformed", f"choices[0].message.content is {type(content).__name__}, not a string"
        )
    return content


def _error_text(body: bytes, reason: str, clean: Callable[[str], str]) -> str:
    """The server's own error message when it sent the OpenAI error shape, else the body;
    redacted by `clean` before it is cut to a snippet, so no cut can split a key."""
    try:
        message = json.loads(body)["error"]["message"]
        if isinstance(message, str):
            return _snippet(message, clean)
    except (ValueError, KeyError, TypeError):
        pass
    return _snippet(_text(body), clean) or _snippet(reason, clean)


def _retry_after(headers: httpx.Headers) -> float | None:
    """Seconds from a Retry-After header (delta-seconds or an HTTP date), None when absent."""
    value = headers.get("retry-after")
    if value is None:
        return None
    try:
        return max(0.0, float(value))
    except ValueError:
        pass
    try:
        when = parsedate_to_datetime(value)
    except (TypeError, ValueError):
        return None
    if when.tzinfo is None:
        when = when.replace(tzinfo=UTC)
    return max(0.0, (when - datetime.now(UTC)).total_seconds())


def _snippet(text: str, clean: Callable[[str], str] = lambda t: t) -> str:
    """One line of at most SNIPPET_CHARS: control characters (terminal escapes) removed and
    `clean` (the key's redaction) applied to the whole text first, then cut."""
    flat = " ".join(clean(normalise_text(text)).split())
    return flat if len(flat) <= SNIPPET_CHARS else flat[:SNIPPET_CHARS] + "..."


def _one_line(exc: BaseException, clean: Callable[[str], str] = lambda t: t) -> str:
    return _snippet(str(exc), clean) or type(exc).__name__
