"""The one place a language-model backend is chosen from `describe.llm.backend`."""

from __future__ import annotations

from pathlib import Path

from pipeline.config import LLMParams
from pipeline.llm.base import LLMBackend


def make_backend(llm: LLMParams, cache_dir: Path | None = None) -> LLMBackend:
    """`offline`: the seeded OfflineSampler (not a model). `openai`: any OpenAI-compatible
    chat endpoint, its successful answers cached under `cache_dir` (default `llm.cache_dir`).
    Bad settings raise ValueError naming the key."""
    if llm.backend == "offline":
        from pipeline.describe.offline import OfflineSampler

        return OfflineSampler(llm)
    if llm.backend == "openai":
        from pipeline.llm.openai_client import OpenAIChatBackend

        return OpenAIChatBackend(llm, cache_dir)
    raise ValueError(f"llm.backend: unknown backend {llm.backend!r} (expected offline or openai)")
