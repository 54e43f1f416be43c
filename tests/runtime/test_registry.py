"""The pluggable parts are named once (pipeline/registry.py): params validation takes its names
from there, every name has an implementation, and no other name can be registered."""

from __future__ import annotations

import ast
from pathlib import Path
from typing import get_args

import pytest

from pipeline.config import (
    REPO_ROOT,
    EvalParams,
    ExecutionParams,
    LLMParams,
    ParamsError,
    SimParams,
)
from pipeline.describe.backend import BACKENDS, make_backend
from pipeline.evaluate.agents import AGENTS, EvalError, make_agent
from pipeline.execution import BACKENDS as EXECUTION_BACKENDS
from pipeline.registry import (
    AGENT_NAMES,
    EXECUTION_BACKEND_NAMES,
    LLM_BACKEND_NAMES,
    RENDERER_NAMES,
    RENDERERS,
    Registry,
)
from tests.support.tiny import make_params


def _literal_names(annotation: object) -> tuple[str, ...]:
    """The strings of a Literal, or of the Literal inside list[...]."""
    args = get_args(annotation)
    if args and all(isinstance(a, str) for a in args):
        return args
    return _literal_names(args[0])


def test_params_take_their_choices_from_the_registry():
    assert _literal_names(EvalParams.model_fields["agents"].annotation) == AGENT_NAMES
    assert _literal_names(LLMParams.model_fields["backend"].annotation) == LLM_BACKEND_NAMES
    assert _literal_names(SimParams.model_fields["renderer"].annotation) == RENDERER_NAMES
    backend = ExecutionParams.model_fields["backend"].annotation
    assert _literal_names(backend) == EXECUTION_BACKEND_NAMES == tuple(EXECUTION_BACKENDS)
    with pytest.raises(ParamsError, match="sim.renderer"):
        make_params({"sim": {"renderer": "vulkan"}})


def test_every_name_has_its_implementation():
    assert list(AGENTS) == list(AGENT_NAMES)
    assert list(BACKENDS) == list(LLM_BACKEND_NAMES)
    assert set(RENDERERS) == set(RENDERER_NAMES)
    params = make_params({})
    for name in ("oracle", "random", "forward"):
        assert make_agent(name, params).name == name
    assert make_backend(LLMParams()).name == "offline"


def test_an_unknown_name_is_refused_naming_the_choices():
    with pytest.raises(EvalError, match="unknown agent 'walker'; choose one of oracle, random"):
        make_agent("walker", make_params({}))
    with pytest.raises(ValueError, match="not one of pipeline/registry.py's names"):
        Registry("agent", AGENT_NAMES).register("walker")
    with pytest.raises(ValueError, match="unknown agent 'oracle'"):
        Registry("agent", AGENT_NAMES).get("oracle")  # named, but nothing registered


def test_draws_textures_follows_the_renderer_and_shading():
    assert make_params({}).sim.draws_textures
    assert not make_params({"sim": {"shading": "flat"}}).sim.draws_textures
    assert not make_params({"sim": {"renderer": "tiny"}}).sim.draws_textures
    assert [n for n, r in RENDERERS.items() if not r.pybullet] == ["raster"]


def _string_compares(path: Path, names: set[str]) -> list[str]:
    """`x == "name"` / `x != "name"` of a registered name in a module: an if-chain the registry
    replaces."""
    found = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Compare) and any(isinstance(op, ast.Eq | ast.NotEq)
                                                 for op in node.ops):
            for side in (node.left, *node.comparators):
                if isinstance(side, ast.Constant) and side.value in names:
                    found.append(f"{path.relative_to(REPO_ROOT)}:{node.lineno}")
    return found


def test_no_if_chain_on_a_registered_name():
    """The choosers look names up (the openai agent's check that eval.llm is an openai server
    is a requirement, not a choice, so agents.py is checked for the other agents' names)."""
    pipeline = REPO_ROOT / "pipeline"
    checked = {
        pipeline / "describe" / "backend.py": set(LLM_BACKEND_NAMES),
        pipeline / "evaluate" / "agents.py": set(AGENT_NAMES) - {"openai"},
        pipeline / "sim" / "world.py": set(RENDERER_NAMES),
        pipeline / "sim" / "camera.py": set(RENDERER_NAMES),
        pipeline / "publish" / "build.py": set(RENDERER_NAMES),
    }
    found = [hit for module, names in checked.items() for hit in _string_compares(module, names)]
    assert not found, f"string compares of registered names: {found}"
