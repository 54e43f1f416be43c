"""OfflineSampler: the describe stage's default backend. It is a seeded sampler, NOT a language
model: it reads the testing input out of the last user message (scene type and numbered feature
list, from the text, as a model would have to), draws each feature's value from the pools in
prompts/describe/attributes.yaml (the scene type's pool, else its category's, else the generic
one) and writes the two-step answer with a Step 2 template from prompts/describe/phrasings.yaml.

It ignores the instruction and the exemplars. It stands in for a model so the whole pipeline runs
without one, and it answers the way models do: the format varies (values on separate lines,
feature names echoed, a trailing period, quotes), and a small seeded share of answers is
malformed so every reject path of the stage runs:

    ~3% a Step 1 value is missing          -> step1_missing_value
    ~2% no Step 2                          -> step2_missing
    ~1% Step 2 does not name the scene type -> step2_no_scene_type
    ~1% Step 1 values are not numbered     -> step1_unparsable

The pools are small (about 8 values per scene type for objects), so at DivScene scale the same
scene gets near-identical phrases and the ROUGE-L filter has real near-duplicates to remove.
Everything an answer contains is decided by the request's seed: the same request always gets the
same answer.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import Any

import numpy as np

from pipeline.describe.prompt import parse_input
from pipeline.describe.vocab import AttributeSpec, Vocabulary, load_vocabulary
from pipeline.llm.base import GenerationRequest, GenerationResult

# Malformed answers, by kind; drawn once per answer (their sum is the malformed share).
FAULT_RATES = {
    "missing_value": 0.03,
    "no_step2": 0.02,
    "no_scene_type": 0.01,
    "unnumbered": 0.01,
}
MODIFIER_RATE = 0.65  # a short size/era/style value goes before the scene type
MODIFIER_MAX_WORDS = 3
LINES_RATE = 0.25  # Step 1 values one per line
ECHO_RATE = 0.08  # "(1) Room Style: rustic"
PERIOD_RATE = 0.25  # "Step 2: A rustic bakery."
QUOTE_RATE = 0.05  # 'Step 2: "A rustic bakery"'

_AN_EXCEPTIONS = re.compile(r"(uni|use|usu|uti|ure|eu|one\b|once|ubiq)")
_SILENT_H = re.compile(r"(hour|honest|honou?r|heir)")
_AN_NUMBER = re.compile(r"(8|1[18](\D|$|\d\d(\D|$)))")
_AN_LETTERS = set("AEFHILMNORSX")


def indefinite_article(word: str) -> str:
    """'a' or 'an' before `word`, by its sound: an arcade, a unique, an hour, a TV, an LED."""
    if not word:
        return "a"
    if word.isupper() and len(word) <= 4 and word.isalpha():
        return "an" if word[0] in _AN_LETTERS else "a"
    w = word.lower()
    if w[0].isdigit():
        return "an" if _AN_NUMBER.match(w) else "a"
    if _AN_EXCEPTIONS.match(w):
        return "a"
    if _SILENT_H.match(w):
        return "an"
    return "an" if w[0] in "aeiou" else "a"


def fix_article(phrase: str) -> str:
    """The leading 'a' of a phrase replaced by 'an' where the next word needs it."""
    first, _, rest = phrase.partition(" ")
    if first.lower() not in ("a", "an") or not rest:
        return phrase
    return f"{indefinite_article(rest.split()[0])} {rest}"


def join_features(items: Sequence[str]) -> str:
    if len(items) <= 2:
        return " and ".join(items)
    return ", ".join(items[:-1]) + ", and " + items[-1]


def message_text(message: dict) -> str:
    content = message.get("content")
    if isinstance(content, str):
        return content
    if isinstance(content, list):
        return " ".join(p.get("text", "") for p in content if isinstance(p, dict))
    return ""


class OfflineSampler:
    """A seeded sampler that answers describe prompts in the two-step format (not an LLM)."""

    name = "offline"

    def __init__(self, params: Any = None, vocab: Vocabulary | None = None) -> None:
        self.model: str = getattr(params, "model", None) or "offline-sampler"
        self.vocab = vocab or load_vocabulary()

    def generate(self, requests: Sequence[GenerationRequest]) -> list[GenerationResult]:
        return [self._result(req) for req in requests]

    def _result(self, req: GenerationRequest) -> GenerationResult:
        users = [m for m in req.messages if m.get("role") == "user"]
        if not users:
            return GenerationResult(req.request_id, None, "offline sampler: no user message")
        try:
            scene, names = parse_input(message_text(users[-1]))
        except ValueError as exc:
            return GenerationResult(req.request_id, None, f"offline sampler: {exc}")
        specs = [self.vocab.attribute(n) for n in names]
        unknown = [n for n, s in zip(names, specs, strict=True) if s is None]
        if unknown:
            return GenerationResult(
                req.request_id, None, f"offline sampler: unknown features {unknown}"
            )
        rng = np.random.default_rng(req.seed)
        return GenerationResult(req.request_id, self.answer(rng, scene, specs), None)

    def answer(self, rng: np.random.Generator, scene: str, specs: Sequence[AttributeSpec]) -> str:
        """The two-step answer for a scene type and its requested features."""
        known = self.vocab.scene_by_name.get(scene)
        category = known.category if known else None
        values = [_pick(rng, spec.pool(scene, category)) for spec in specs]
        fault = _draw_fault(rng)
        subject = _pick(rng, self.vocab.stand_ins) if fault == "no_scene_type" else scene
        phrase = self.phrase(rng, subject, specs, values)
        step1 = _step1(rng, specs, values, fault)
        if fault == "no_step2":
            return step1
        return f"{step1}\nStep 2: {_style_phrase(rng, phrase)}"

    def phrase(
        self,
        rng: np.random.Generator,
        scene: str,
        specs: Sequence[AttributeSpec],
        values: Sequence[str],
    ) -> str:
        """A Step 2 phrase naming `scene` with every value, from a matching template."""
        mods: list[tuple[int, str]] = []
        users = ""
        features: list[str] = []
        for spec, value in zip(specs, values, strict=True):
            if spec.role == "users":
                users = value
            elif (
                spec.modifier
                and len(value.split()) <= MODIFIER_MAX_WORDS
                and rng.random() < MODIFIER_RATE
            ):
                mods.append((self.vocab.modifier_order.index(spec.name), value))
            else:
                features.append(fix_article(spec.as_feature(value)))
        slots = {"mods": bool(mods), "users": bool(users), "features": bool(features)}
        wanted = frozenset(name for name, used in slots.items() if used)
        templates = [t for t in self.vocab.templates if t.slots == wanted]
        template = templates[int(rng.integers(len(templates)))]
        text = template.text.format(
            scene=scene,
            mods=" ".join(v for _, v in sorted(mods)),
            users=users,
            features=join_features(features),
        )
        return fix_article(text)


def _pick(rng: np.random.Generator, pool: Sequence[str]) -> str:
    return pool[int(rng.integers(len(pool)))]


def _draw_fault(rng: np.random.Generator) -> str | None:
    u = rng.random()
    for kind, rate in FAULT_RATES.items():
        if u < rate:
            return kind
        u -= rate
    return None


def _step1(
    rng: np.random.Generator,
    specs: Sequence[AttributeSpec],
    values: Sequence[str],
    fault: str | None,
) -> str:
    echo = rng.random() < ECHO_RATE
    lines = rng.random() < LINES_RATE
    shown = [f"{s.name}: {v}" if echo else v for s, v in zip(specs, values, strict=True)]
    if fault == "unnumbered":
        return "Step 1: " + "; ".join(shown)
    items = [f"({i + 1}) {v}" for i, v in enumerate(shown)]
    if fault == "missing_value":
        items = items[:-1] if len(items) > 1 else ["(1)"]
    return "Step 1:" + ("\n" if lines else " ") + ("\n" if lines else " ").join(items)


def _style_phrase(rng: np.random.Generator, phrase: str) -> str:
    text = phrase[:1].upper() + phrase[1:]
    if rng.random() < PERIOD_RATE:
        text += "."
    if rng.random() < QUOTE_RATE:
        text = f'"{text}"'
    return text
