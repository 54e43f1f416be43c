"""OfflineSampler: reads the testing input from text, answers in the two-step format, scene-aware,
with a small seeded share of malformed answers."""

from __future__ import annotations

from collections import Counter

import numpy as np
import pytest

from pipeline.config import LLMParams
from pipeline.describe.backend import make_backend
from pipeline.describe.offline import OfflineSampler, fix_article, indefinite_article, join_features
from pipeline.describe.parse import AnswerError, parse_answer
from pipeline.describe.prompt import build_messages, format_input, parse_input
from pipeline.describe.vocab import load_vocabulary
from pipeline.llm.base import GenerationRequest

VOCAB = load_vocabulary()


def request(scene: str, features: list[str], seed: int, rid: str = "r") -> GenerationRequest:
    exemplars = VOCAB.exemplars[:5]
    messages = build_messages(VOCAB.instruction, exemplars, format_input(scene, features))
    return GenerationRequest(rid, messages, seed)


def answer(scene: str, features: list[str], seed: int) -> str:
    result = OfflineSampler().generate([request(scene, features, seed)])[0]
    assert result.error is None
    return result.text


def random_requests(n: int) -> list[GenerationRequest]:
    rng = np.random.default_rng(7)
    out = []
    for i in range(n):
        scene = VOCAB.scene_types[int(rng.integers(81))].name
        k = int(rng.integers(1, 4))
        names = [VOCAB.attributes[int(j)].name for j in rng.choice(12, k, replace=False)]
        out.append(request(scene, names, seed=i, rid=f"r{i}"))
    return out


@pytest.mark.parametrize(
    ("word", "article"),
    [
        ("arcade", "an"),
        ("operating", "an"),
        ("bakery", "a"),
        ("unique", "a"),
        ("hour-long", "an"),
        ("TV", "a"),
        ("LED", "an"),
        ("1920s", "a"),
        ("18th-century", "an"),
        ("80s", "an"),
        ("Edwardian", "an"),
        ("European", "a"),
    ],
)
def test_indefinite_article(word: str, article: str) -> None:
    assert indefinite_article(word) == article


def test_fix_article_and_join() -> None:
    assert fix_article("a office with desks") == "an office with desks"
    assert fix_article("an bakery") == "a bakery"
    assert fix_article("the office") == "the office"
    assert join_features(["x"]) == "x"
    assert join_features(["x", "y"]) == "x and y"
    assert join_features(["x", "y", "z"]) == "x, y, and z"


def test_answers_parse_and_name_the_scene() -> None:
    requests = random_requests(600)
    results = OfflineSampler().generate(requests)
    assert [r.request_id for r in results] == [r.request_id for r in requests]
    reasons = Counter()
    for req, res in zip(requests, results, strict=True):
        assert res.error is None and res.text
        scene, names = _testing_input(req)
        try:
            parsed = parse_answer(res.text, names, scene)
        except AnswerError as err:
            reasons[err.reason] += 1
            continue
        reasons["ok"] += 1
        assert len(parsed.values) == len(names)
        assert scene.lower() in parsed.phrase.lower()
    # ~7% malformed in four kinds; each kind shows up in 600 answers
    assert 0.86 <= reasons["ok"] / 600 <= 0.97, reasons
    for kind in ("step1_unparsable", "step1_missing_value", "step2_missing", "step2_no_scene_type"):
        assert reasons[kind] > 0, reasons
    assert reasons["step1_missing_value"] > reasons["step2_no_scene_type"]


def _testing_input(req: GenerationRequest) -> tuple[str, list[str]]:
    scene, names = parse_input(req.messages[-1]["content"])
    return scene, list(names)


def test_scene_aware_values() -> None:
    objects = VOCAB.attribute("Objects in the Room")
    users = VOCAB.attribute("Users of the Room")
    theme = VOCAB.attribute("Theme")
    bakery_objects = set(objects.by_scene["bakery"])
    assert not bakery_objects & set(objects.by_scene["prison cell"])
    for seed in range(40):
        for scene, spec, pool in [
            ("bakery", objects, bakery_objects),
            ("operating room", users, set(users.by_scene["operating room"])),
            ("warehouse", theme, set(theme.by_category["working place"])),
        ]:
            text = answer(scene, [spec.name], seed)
            try:
                value = parse_answer(text, [spec.name], scene).values[0]
            except AnswerError:
                continue  # the malformed few
            assert value in pool, (scene, value)


def test_unknown_scene_type_uses_generic_pools() -> None:
    objects = VOCAB.attribute("Objects in the Room")
    values = set()
    for seed in range(30):
        try:
            values.add(
                parse_answer(
                    answer("moon base", [objects.name], seed), [objects.name], "moon base"
                ).values[0]
            )
        except AnswerError:
            pass
    assert values and values <= set(objects.generic)


def test_same_seed_same_answer_and_seeds_vary() -> None:
    names = ["Room Style", "Lighting"]
    assert answer("bakery", names, 3) == answer("bakery", names, 3)
    assert len({answer("bakery", names, s) for s in range(20)}) > 10


def test_reads_the_last_user_message_only() -> None:
    # Earlier turns are about an arcade; the answer is about the testing input's greenhouse.
    objects = VOCAB.attribute("Objects in the Room")
    pool = set(objects.by_scene["greenhouse"])
    parsed = 0
    for seed in range(20):
        text = answer("greenhouse", [objects.name], seed)
        try:
            value = parse_answer(text, [objects.name], "greenhouse").values[0]
        except AnswerError:
            continue
        parsed += 1
        assert value in pool and "arcade" not in text
    assert parsed >= 15


def test_content_as_parts() -> None:
    text = format_input("spa", ["Theme"])
    req = GenerationRequest("p", [{"role": "user", "content": [{"type": "text", "text": text}]}], 5)
    res = OfflineSampler().generate([req])[0]
    assert res.error is None and "Step 1" in res.text


@pytest.mark.parametrize(
    ("messages", "needle"),
    [
        ([{"role": "system", "content": "hi"}], "no user message"),
        ([{"role": "user", "content": "write a poem"}], "The given house type"),
        ([{"role": "user", "content": format_input("spa", ["Smell"])}], "unknown features"),
        (
            [{"role": "user", "content": 'The given house type is "spa." The feature list is: ""'}],
            "not numbered",
        ),
    ],
)
def test_unreadable_requests_fail_per_item(messages: list[dict], needle: str) -> None:
    res = OfflineSampler().generate([GenerationRequest("x", messages, 1)])[0]
    assert res.text is None and needle in res.error


def test_every_slot_combination_has_a_phrase() -> None:
    sampler = OfflineSampler()
    rng = np.random.default_rng(0)
    size, users, light = (
        VOCAB.attribute(n) for n in ("Room Size", "Users of the Room", "Lighting")
    )
    values = {size.name: "compact", users.name: "local residents", light.name: "warm ambient"}
    for subset in (
        [size],
        [users],
        [light],
        [size, users],
        [size, light],
        [users, light],
        [size, users, light],
    ):
        for _ in range(10):
            phrase = sampler.phrase(rng, "office", subset, [values[s.name] for s in subset])
            first, second = phrase.split()[:2]
            assert first == indefinite_article(second), phrase
            assert "office" in phrase and "{" not in phrase
            assert all(values[s.name] in phrase for s in subset), phrase
            if light in subset:
                assert "warm ambient lighting" in phrase


def test_factory() -> None:
    backend = make_backend(LLMParams())
    assert isinstance(backend, OfflineSampler)
    assert backend.name == "offline" and backend.model == "offline-sampler"
    openai = make_backend(LLMParams(backend="openai", model="m"), None)
    assert openai.name == "openai" and openai.model == "m"
    with pytest.raises(ValueError, match="base_url"):
        make_backend(LLMParams(backend="openai", base_url="nope"))
