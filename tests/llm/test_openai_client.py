"""OpenAIChatBackend against a real HTTP server on 127.0.0.1
(tests/support/fake_openai_server.py)."""

from __future__ import annotations

import logging
import socket
from collections.abc import Iterator
from pathlib import Path

import pytest

from pipeline.config import LLMParams
from pipeline.llm.base import GenerationRequest, GenerationResult, LLMServiceError
from pipeline.llm.cache import ResponseCache, cache_key, strip_credentials
from pipeline.llm.openai_client import OpenAIChatBackend
from tests.support.fake_openai_server import (
    FakeOpenAIServer,
    drop,
    last_user_text,
    ok,
    raw,
    running_server,
    sleep,
    status,
)

KEY_ENV = "DIVSCENE_TEST_LLM_KEY"
KEY = "sk-divscene-SECRET-7f3a9c1e"


@pytest.fixture
def server() -> Iterator[FakeOpenAIServer]:
    with running_server() as s:
        yield s


@pytest.fixture(autouse=True)
def _no_key(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv(KEY_ENV, raising=False)


def make(server_url: str, cache: Path, **overrides: object) -> OpenAIChatBackend:
    fields = {
        "backend": "openai",
        "base_url": server_url,
        "model": "fake-model",
        "temperature": 0.7,
        "max_tokens": 64,
        "api_key_env": KEY_ENV,
        "concurrency": 4,
        "timeout_s": 5.0,
        "max_retries": 2,
        "backoff_s": 0.0,
    }
    fields.update(overrides)
    return OpenAIChatBackend(LLMParams(**fields), cache_dir=cache)


def req(i: int, text: str | None = None) -> GenerationRequest:
    content = text if text is not None else f"item {i}"
    return GenerationRequest(f"r{i}", [{"role": "user", "content": content}], seed=100 + i)


def texts_sent(server: FakeOpenAIServer) -> list[str]:
    return [last_user_text(r.body) for r in server.requests]


def test_success_sends_the_openai_body(server, tmp_path, monkeypatch):
    monkeypatch.setenv(KEY_ENV, KEY)
    [result] = make(server.base_url, tmp_path).generate([req(0)])
    assert result == GenerationResult("r0", "echo: item 0", None, cached=False)
    [seen] = server.requests
    assert seen.path == "/v1/chat/completions"
    assert seen.body == {
        "model": "fake-model",
        "messages": [{"role": "user", "content": "item 0"}],
        "temperature": 0.7,
        "max_tokens": 64,
        "seed": 100,
    }
    assert seen.headers["Authorization"] == f"Bearer {KEY}"


def test_no_authorization_header_without_a_key(server, tmp_path):
    make(server.base_url, tmp_path).generate([req(0)])
    assert "Authorization" not in server.requests[0].headers


def test_image_parts_are_sent_unchanged(server, tmp_path):
    parts = [
        {"type": "text", "text": "what is ahead?"},
        {"type": "image_url", "image_url": {"url": "data:image/png;base64,iVBORw0KGgo="}},
    ]
    request = GenerationRequest("v0", [{"role": "user", "content": parts}], seed=7)
    [result] = make(server.base_url, tmp_path).generate([request])
    assert result.text == "echo: what is ahead?"
    assert server.requests[0].body["messages"][0]["content"] == parts


def test_429_then_success(server, tmp_path):
    server.push(status(429, retry_after="0"))
    [result] = make(server.base_url, tmp_path).generate([req(0)])
    assert result.text == "echo: item 0" and result.error is None
    assert len(server.requests) == 2


def test_retry_after_is_honoured_and_backoff_is_exponential_and_repeatable(server, tmp_path):
    def waits() -> list[float]:
        server.push(status(503), status(429, retry_after="7"), status(500))
        backend = make(  # timeout_s 10: a Retry-After of up to 10 s is waited for
            server.base_url, tmp_path / str(len(server.requests)), backoff_s=0.5, max_retries=3,
            timeout_s=10,
        )
        seen: list[float] = []
        backend._sleep = seen.append  # observe the waits without waiting
        [result] = backend.generate([req(0)])
        assert result.text == "echo: item 0"
        return seen

    first = waits()
    assert len(first) == 3
    assert 0.25 <= first[0] <= 0.5  # backoff_s * 2**0, jittered down to half
    assert first[1] == 7.0  # Retry-After wins over the backoff
    assert 1.0 <= first[2] <= 2.0  # backoff_s * 2**2 ... jittered: 0.5 * 4 * [0.5, 1)
    assert waits() == first  # jitter comes from the request's seed, not a global clock


def test_500_storm_raises_one_clear_error(server, tmp_path):
    server.responder = lambda body: status(500)
    backend = make(server.base_url, tmp_path, max_retries=3)
    with pytest.raises(LLMServiceError) as err:
        backend.generate([req(0)])
    assert f"HTTP 500 after 3 retries from {server.base_url}/chat/completions" in str(err.value)
    assert len(server.requests) == 1 + 3


def test_500_on_one_item_is_a_failed_result_not_an_exception(server, tmp_path):
    server.responder = lambda body: status(500) if "bad" in last_user_text(body) else "fine"
    results = make(server.base_url, tmp_path).generate([req(0), req(1, "bad"), req(2)])
    assert [r.text for r in results] == ["fine", None, "fine"]
    assert results[1].error.startswith(f"HTTP 500 after 2 retries from {server.base_url}")
    assert texts_sent(server).count("bad") == 1 + 2


def test_400_is_not_retried(server, tmp_path):
    server.responder = lambda body: status(400) if "bad" in last_user_text(body) else "fine"
    results = make(server.base_url, tmp_path).generate([req(0, "bad"), req(1)])
    assert results[0].error.startswith("HTTP 400 from ")
    assert texts_sent(server).count("bad") == 1


def test_timeout_is_retried_then_fails_that_item(server, tmp_path):
    server.responder = lambda body: sleep(3.0) if "slow" in last_user_text(body) else "fine"
    backend = make(server.base_url, tmp_path, timeout_s=0.2, max_retries=1)
    results = backend.generate([req(0, "slow"), req(1)])
    assert results[1].text == "fine"
    assert results[0].text is None
    assert results[0].error.startswith(f"timeout after 1 retry from {server.base_url}")
    assert texts_sent(server).count("slow") == 2


def test_every_request_timing_out_raises(server, tmp_path):
    server.responder = lambda body: sleep(3.0)
    backend = make(server.base_url, tmp_path, timeout_s=0.2, max_retries=0)
    with pytest.raises(LLMServiceError, match="all 2 requests failed: timeout"):
        backend.generate([req(0), req(1)])


def test_malformed_json_is_a_failed_result_after_bounded_retries(server, tmp_path):
    server.push(raw(b"{not json"), raw(b"{not json"))
    [result] = make(server.base_url, tmp_path, max_retries=1).generate([req(0)])
    assert result.text is None
    assert result.error.startswith("malformed response: not JSON")
    assert len(server.requests) == 2


@pytest.mark.parametrize(
    "body",
    [b'{"choices": []}', b'{"choices": [{"message": {"content": null}}]}', b"[1, 2]"],
)
def test_json_without_content_is_malformed(server, tmp_path, body):
    server.push(raw(body))
    [result] = make(server.base_url, tmp_path, max_retries=0).generate([req(0)])
    assert result.error.startswith("malformed response: ")
    assert "choices[0].message.content" in result.error


def test_malformed_then_ok_recovers(server, tmp_path):
    server.push(raw(b'{"id": "x"'))
    [result] = make(server.base_url, tmp_path).generate([req(0)])
    assert result.text == "echo: item 0"


def test_dropped_connection_is_retried(server, tmp_path):
    server.push(drop())
    [result] = make(server.base_url, tmp_path).generate([req(0)])
    assert result.text == "echo: item 0"
    assert len(server.requests) == 2


def test_cache_hit_sends_no_request(server, tmp_path):
    batch = [req(0), req(1), req(2)]
    first = make(server.base_url, tmp_path).generate(batch)
    assert len(server.requests) == 3 and not any(r.cached for r in first)
    second = make(server.base_url, tmp_path).generate(batch)  # a fresh backend, same cache dir
    assert len(server.requests) == 3
    assert [r.text for r in second] == [r.text for r in first]
    assert all(r.cached for r in second)
    files = sorted(p.relative_to(tmp_path) for p in tmp_path.rglob("*") if p.is_file())
    assert len(files) == 3
    assert all(len(f.parts) == 2 and f.parts[1].startswith(f.parts[0]) for f in files)
    assert all(f.suffix == ".json" and len(f.stem) == 64 for f in files)


def test_only_successes_are_cached(server, tmp_path):
    server.responder = lambda body: status(500) if "bad" in last_user_text(body) else "fine"
    make(server.base_url, tmp_path, max_retries=0).generate([req(0, "bad"), req(1)])
    assert len(server.requests) == 2
    again = make(server.base_url, tmp_path, max_retries=0).generate([req(0, "bad"), req(1)])
    assert texts_sent(server)[2:] == ["bad"]  # the failure is asked again, the success is not
    assert again[1].cached and not again[0].cached


def test_a_changed_setting_misses_the_cache(server, tmp_path):
    make(server.base_url, tmp_path).generate([req(0)])
    make(server.base_url, tmp_path, temperature=0.2).generate([req(0)])
    make(server.base_url, tmp_path, model="other-model").generate([req(0)])
    assert len(server.requests) == 3


def test_concurrency_overlaps_up_to_the_limit(server, tmp_path):
    # The first 4 answers wait until a 5th request is in flight, or 0.3 s: a serial client
    # leaves max_in_flight at 1, an unbounded one pushes it past 4.
    server.push(*[ok("held", hold_until_in_flight=5, hold_s=0.3)] * 4)
    server.responder = lambda body: last_user_text(body)
    results = make(server.base_url, tmp_path, concurrency=4).generate([req(i) for i in range(8)])
    assert [r.text for r in results].count("held") == 4
    assert all(r.text in ("held", f"item {i}") for i, r in enumerate(results))
    assert server.max_in_flight == 4


def test_results_come_back_in_request_order(server, tmp_path):
    # Earlier items answer later, so completion order is the reverse of request order.
    def responder(body: dict) -> object:
        i = int(last_user_text(body).split()[1])
        return ok(f"answer {i}", delay=0.02 * (6 - i))

    server.responder = responder
    results = make(server.base_url, tmp_path, concurrency=6).generate([req(i) for i in range(6)])
    assert [r.request_id for r in results] == [f"r{i}" for i in range(6)]
    assert [r.text for r in results] == [f"answer {i}" for i in range(6)]


def test_auth_error_is_not_retried_and_stops_the_batch(server, tmp_path):
    server.responder = lambda body: status(401, message="invalid api key")
    backend = make(server.base_url, tmp_path, concurrency=2)
    with pytest.raises(LLMServiceError) as err:
        backend.generate([req(i) for i in range(8)])
    message = str(err.value)
    assert message.startswith(f"HTTP 401 from {server.base_url}/chat/completions: invalid api key")
    assert f"${KEY_ENV}, which is not set" in message
    assert len(server.requests) <= 2  # one per worker, then nothing new is sent


def test_unknown_model_raises(server, tmp_path):
    server.responder = lambda body: status(404, message="model 'nope' does not exist")
    with pytest.raises(LLMServiceError, match=r"HTTP 404 .*check model 'nope'"):
        make(server.base_url, tmp_path, model="nope").generate([req(0), req(1)])


def test_server_down_raises(tmp_path):
    with socket.socket() as sock:  # bound, never listening: connections are refused
        sock.bind(("127.0.0.1", 0))
        url = f"http://127.0.0.1:{sock.getsockname()[1]}/v1"
        backend = make(url, tmp_path, max_retries=1)
        with pytest.raises(LLMServiceError, match=f"cannot connect after 1 retry to {url}"):
            backend.generate([req(0), req(1)])


def test_api_key_never_leaks(server, tmp_path, monkeypatch, caplog):
    monkeypatch.setenv(KEY_ENV, KEY)
    caplog.set_level(logging.DEBUG)

    def responder(body: dict) -> object:
        text = last_user_text(body)
        if "bad" in text:
            return status(500, message=f"upstream rejected key {KEY}")  # a server that echoes it
        return f"ok {text}"

    server.responder = responder
    backend = make(server.base_url, tmp_path, max_retries=1)
    results = backend.generate([req(0), req(1, "bad")])
    assert results[0].text == "ok item 0"
    server.responder = lambda body: status(401, message=f"key {KEY} revoked")
    with pytest.raises(LLMServiceError) as err:
        backend.generate([req(2)])

    assert server.requests[0].headers["Authorization"] == f"Bearer {KEY}"  # it was sent
    cache_files = [p for p in tmp_path.rglob("*") if p.is_file()]
    assert cache_files
    for path in cache_files:
        assert KEY not in path.read_text()
    assert "***" in results[1].error and KEY not in results[1].error
    assert KEY not in str(err.value)
    assert KEY not in caplog.text
    assert caplog.records  # logging was captured, so the check above means something
    assert KEY not in repr(backend)


def test_cache_key_ignores_credentials_and_follows_every_input():
    msgs = [{"role": "user", "content": "x"}]
    base = cache_key("http://127.0.0.1:8000/v1", "m", msgs, 1.4, 256, 1)
    assert cache_key("http://user:pw@127.0.0.1:8000/v1/", "m", msgs, 1.4, 256, 1) == base
    others = [
        cache_key("http://127.0.0.1:8001/v1", "m", msgs, 1.4, 256, 1),
        cache_key("http://127.0.0.1:8000/v1", "m2", msgs, 1.4, 256, 1),
        cache_key("http://127.0.0.1:8000/v1", "m", [{"role": "user", "content": "y"}], 1.4, 256, 1),
        cache_key("http://127.0.0.1:8000/v1", "m", msgs, 1.0, 256, 1),
        cache_key("http://127.0.0.1:8000/v1", "m", msgs, 1.4, 128, 1),
        cache_key("http://127.0.0.1:8000/v1", "m", msgs, 1.4, 256, 2),
    ]
    assert base not in others and len(set(others)) == len(others)
    assert strip_credentials("https://k:s@api.example.com/v1") == "https://api.example.com/v1"


def test_cache_writes_atomically_and_skips_damaged_entries(tmp_path):
    cache = ResponseCache(tmp_path)
    key = "ab" + "0" * 62
    cache.put(key, "m", "hello")
    assert cache.get(key) == "hello"
    assert [p.name for p in (tmp_path / "ab").iterdir()] == [f"{key}.json"]  # no temp left
    cache.path_for(key).write_text("{truncated")
    assert cache.get(key) is None


def test_bad_params_are_rejected_with_the_field_name(tmp_path):
    with pytest.raises(ValueError, match="base_url"):
        make("127.0.0.1:8000/v1", tmp_path)
    with pytest.raises(ValueError, match="messages are not JSON-serialisable"):
        backend = make("http://127.0.0.1:9/v1", tmp_path)
        bad = GenerationRequest("r0", [{"role": "user", "content": object()}], seed=1)
        backend.generate([bad])
