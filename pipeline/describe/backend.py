"""The one place a language-model backend is chosen from an `llm.backend` param: each backend
of pipeline/registry.py's LLM_BACKEND_NAMES registers its maker here."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from pipeline.config import LLMParams
from pipeline.llm.base import LLMBackend
from pipeline.registry import LLM_BACKEND_NAMES, Registry

BackendMaker = Callable[[LLMParams, Path | None], LLMBackend]
BACKENDS: Registry[BackendMaker] = Registry("llm.backend", LLM_BACKEND_NAMES)


@BACKENDS.register("offline")
def _offline(llm: LLMParams, cache_dir: Path | None) -> LLMBackend:
    """The seeded OfflineSampler (not a model)."""
    from pipeline.describe.offline import OfflineSampler

    return OfflineSampler(llm)


@BACKENDS.register("openai")
def _openai(llm: LLMParams, cache_dir: Path | None) -> LLMBackend:
    """Any OpenAI-compatible chat endpoint, its successful answers cached under `cache_dir`
    (default `llm.cache_dir`)."""
    from pipeline.llm.openai_client import OpenAIChatBackend

    return OpenAIChatBackend(llm, cache_dir)


def make_backend(llm: LLMParams, cache_dir: Path | None = None) -> LLMBackend:
    """The backend `llm.backend` names (see BACKENDS). Bad settings raise ValueError naming
    the key."""
    if llm.backend not in BACKENDS:
        raise ValueError(f"llm.backend: unknown backend {llm.backend!r} (expected "
                         f"{' or '.join(BACKENDS.names)})")
    return BACKENDS.get(llm.backend)(llm, cache_dir)
