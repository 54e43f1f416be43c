"""The agents `divscene eval` runs: oracle, random, forward and any OpenAI-compatible VLM.

An agent starts one policy per episode and decides, for a batch of (policy, observation) pairs,
the next action of each: the harness steps all episodes of a house in lockstep, so a language
model gets one batch of concurrent requests per step instead of one request at a time.

A decision's action is None when the answer named no action ("unparsable"); the harness counts
it and spends the step as a no-op (see pipeline/evaluate/harness.py).
"""

from __future__ import annotations

import base64
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

import numpy as np

from pipeline.config import LLMParams, Params
from pipeline.llm.base import GenerationRequest
from pipeline.planning import DONE, LEFT, MOVE, RIGHT
from pipeline.registry import AGENT_NAMES, Registry
from pipeline.seeding import item_rng, item_seed
from schemas.base import Image
from schemas.episode import Episode, Pose
from schemas.sample import ContentPart

AgentMaker = Callable[[Params, Path | None], "Agent"]
AGENTS: Registry[AgentMaker] = Registry("agent", AGENT_NAMES)  # makers, registered below


class EvalError(ValueError):
    """An evaluation cannot run: bad settings or inputs that do not fit; names the key or file."""


@dataclass(frozen=True)
class Observation:
    step: int  # decisions taken so far in this episode
    pose: Pose
    last_action: str | None  # None at the start and after an unparsable answer
    last_success: bool  # whether last_action succeeded (a blocked MoveAhead did not)
    parts: list[ContentPart] | None = None  # the instruction, for agents that see
    images: list[Image] | None = None  # its frames, in the order of its image parts


@dataclass(frozen=True)
class Decision:
    action: str | None  # one of ACTIONS, or None when the answer named none
    answer: str | None = None  # the model's raw answer, for agents that have one


class Policy(Protocol):
    def act(self, obs: Observation) -> Decision: ...


class Agent(Protocol):
    name: str
    sees: bool  # needs the instruction text and frames in its observations

    def start(self, episode: Episode) -> Policy: ...

    def decide(self, batch: Sequence[tuple[Policy, Observation]]) -> list[Decision]: ...


class _OneByOne:
    """Agents whose policies decide alone, without a shared service."""

    name = ""
    sees = False

    def decide(self, batch: Sequence[tuple[Policy, Observation]]) -> list[Decision]:
        return [policy.act(obs) for policy, obs in batch]


# ---------------------------------------------------------------------------------------------
# Oracle, random, forward


class _Replay:
    def __init__(self, actions: Sequence[str]) -> None:
        self.actions = list(actions)

    def act(self, obs: Observation) -> Decision:
        return Decision(self.actions[obs.step] if obs.step < len(self.actions) else DONE)


class OracleAgent(_OneByOne):
    """Takes the episode's shortest-path actions (the planner's), Done included."""

    name = "oracle"

    def start(self, episode: Episode) -> Policy:
        return _Replay(episode.actions)


# The random agent's draw order (fixed: the same seed gives the same episodes).
UNIFORM_CHOICES = (MOVE, RIGHT, LEFT, DONE)


class _Uniform:
    def __init__(self, rng: np.random.Generator) -> None:
        self.rng = rng

    def act(self, obs: Observation) -> Decision:
        return Decision(UNIFORM_CHOICES[int(self.rng.integers(len(UNIFORM_CHOICES)))])


class RandomAgent(_OneByOne):
    """A uniform choice among the four actions at every step, seeded per episode."""

    name = "random"

    def __init__(self, seed: int) -> None:
        self.seed = seed

    def start(self, episode: Episode) -> Policy:
        return _Uniform(item_rng(self.seed, "eval", self.name, episode.episode_id))


class _Forward:
    def __init__(self, rng: np.random.Generator) -> None:
        self.rng = rng

    def act(self, obs: Observation) -> Decision:
        if obs.last_action == MOVE and not obs.last_success:
            return Decision(RIGHT if self.rng.integers(2) == 0 else LEFT)
        return Decision(MOVE)


class ForwardAgent(_OneByOne):
    """MoveAhead until blocked, then a turn to a seeded side; never says Done."""

    name = "forward"

    def __init__(self, seed: int) -> None:
        self.seed = seed

    def start(self, episode: Episode) -> Policy:
        return _Forward(item_rng(self.seed, "eval", self.name, episode.episode_id))


# ---------------------------------------------------------------------------------------------
# Answers to actions

_ACTION_WORDS = {
    "moveahead": MOVE,
    "rotateright": RIGHT,
    "rotateleft": LEFT,
    "done": DONE,
}
_ACTION_RE = re.compile(r"\b(move[\s_-]*ahead|rotate[\s_-]*right|rotate[\s_-]*left|done)\b",
                        re.IGNORECASE)


def parse_action(answer: str | None) -> str | None:
    """The action the answer's last non-empty line names, or None.

    Tolerant of numbering, labels, case, spacing and markup ("3) MoveAhead", "Action:
    rotate left", "**Done**."); a last line that names two different actions, or none, is
    unparsable (earlier lines are reasoning and mention actions in passing).
    """
    if not answer:
        return None
    lines = [line for line in answer.strip().splitlines() if line.strip()]
    if not lines:
        return None
    found = {_ACTION_WORDS[re.sub(r"[\s_-]", "", m).lower()]
             for m in _ACTION_RE.findall(lines[-1])}
    return found.pop() if len(found) == 1 else None


# ---------------------------------------------------------------------------------------------
# An OpenAI-compatible vision-language model


def image_url(image: Image) -> str:
    """A frame as an inline data URL (PNG or JPEG by its magic bytes)."""
    if not image.bytes:
        raise ValueError("image_url: the frame has no bytes")
    mime = "image/jpeg" if image.bytes[:3] == b"\xff\xd8\xff" else "image/png"
    return f"data:{mime};base64,{base64.b64encode(image.bytes).decode('ascii')}"


def chat_messages(parts: Sequence[ContentPart], images: Sequence[Image]) -> list[dict]:
    """The instruction as one OpenAI user message, each frame inline where its part stands."""
    n_image_parts = sum(p.type == "image" for p in parts)
    if n_image_parts != len(images):
        raise ValueError(f"chat_messages: {n_image_parts} image parts but {len(images)} frames")
    frames = iter(images)
    content: list[dict] = []
    for part in parts:
        if part.type == "text":
            content.append({"type": "text", "text": part.text or ""})
        else:
            content.append({"type": "image_url", "image_url": {"url": image_url(next(frames))}})
    return [{"role": "user", "content": content}]


class _Asked:
    def __init__(self, episode_id: str) -> None:
        self.episode_id = episode_id

    def act(self, obs: Observation) -> Decision:
        raise RuntimeError("the openai agent decides in batches (OpenAIAgent.decide)")


class OpenAIAgent:
    """Asks an OpenAI-compatible chat server for each step's answer and parses its last line.

    A request that fails after the backend's retries gives an unparsable decision (its error as
    the answer); a server that cannot be used at all raises LLMServiceError.
    """

    name = "openai"
    sees = True

    def __init__(self, llm: LLMParams, seed: int, cache_dir: Path | None = None) -> None:
        if llm.backend != "openai":
            raise EvalError(f"eval.llm.backend: the openai agent needs 'openai', "
                            f"got {llm.backend!r}")
        from pipeline.llm.openai_client import OpenAIChatBackend

        try:
            self.backend = OpenAIChatBackend(llm, cache_dir)
        except ValueError as exc:
            raise EvalError(str(exc).replace("llm.", "eval.llm.", 1)) from None
        self.seed = seed

    def start(self, episode: Episode) -> Policy:
        return _Asked(episode.episode_id)

    def decide(self, batch: Sequence[tuple[Policy, Observation]]) -> list[Decision]:
        requests = []
        for policy, obs in batch:
            if not isinstance(policy, _Asked) or obs.parts is None or obs.images is None:
                raise TypeError("OpenAIAgent.decide: needs its own policies and seeing "
                                "observations")
            requests.append(GenerationRequest(
                request_id=f"{policy.episode_id}-s{obs.step:03d}",
                messages=chat_messages(obs.parts, obs.images),
                seed=item_seed(self.seed, "eval", self.name, policy.episode_id, obs.step),
            ))
        results = self.backend.generate(requests)
        decisions = []
        for result in results:
            if result.text is None:
                decisions.append(Decision(None, f"[request failed] {result.error}"))
            else:
                decisions.append(Decision(parse_action(result.text), result.text))
        return decisions


AGENTS.register("oracle")(lambda params, cache_dir: OracleAgent())
AGENTS.register("random")(lambda params, cache_dir: RandomAgent(params.seed))
AGENTS.register("forward")(lambda params, cache_dir: ForwardAgent(params.seed))
AGENTS.register("openai")(
    lambda params, cache_dir: OpenAIAgent(params.eval.llm, params.seed, cache_dir))


def make_agent(name: str, params: Params, cache_dir: Path | None = None) -> Agent:
    """The agent called `name`, configured from params (`seed`, `eval.llm`)."""
    if name not in AGENTS:
        raise EvalError(f"unknown agent {name!r}; choose one of {', '.join(AGENTS.names)}")
    return AGENTS.get(name)(params, cache_dir)
