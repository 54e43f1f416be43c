"""The describe stage: vocabulary files, answer parsing, prompts, the loop, the stage end to end
(offline sampler and an OpenAI-compatible server over real HTTP)."""

from __future__ import annotations

import re
import shutil
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pytest

from pipeline.config import Params
from pipeline.describe.generate import DescribeError, check_exemplars, generate_descriptions
from pipeline.describe.offline import OfflineSampler
from pipeline.describe.parse import (
    REASONS,
    AnswerError,
    names_scene_type,
    parse_answer,
)
from pipeline.describe.prompt import (
    SceneCycle,
    build_candidate,
    format_input,
    format_output,
    parse_input,
)
from pipeline.describe.vocab import DESCRIBE_PROMPTS, VocabularyError, load_vocabulary
from pipeline.llm.base import GenerationRequest, GenerationResult, LLMServiceError
from pipeline.parquet import read_records
from pipeline.paths import Artifacts
from schemas.description import Description, RejectedDescription
from stages import describe as stage
from stages.common import StageError
from tests.support.fake_openai_server import running_server, status
from tests.support.tiny import make_params

VOCAB = load_vocabulary()
PAPER_INSTRUCTION = (
    "Create a detailed and fluent description for a house based on the given scene type and "
    "features in two steps. Step 1: provide the value of each feature. Step 2: write a short "
    "phrase to describe the scene type with the values."
)


def describe_params(n_houses: int, **describe: object) -> Params:
    """Params with no spare descriptions unless a test asks (test_spares_for_layout does)."""
    return make_params(describe={"n_houses": n_houses, "spare_fraction": 0.0, **describe})


# --- vocabulary --------------------------------------------------------------------------------


def test_scene_types_as_in_the_paper() -> None:
    counts = {c: sum(s.category == c for s in VOCAB.scene_types) for c in VOCAB.categories}
    assert counts == {
        "store": 16,
        "home": 21,
        "public spaces": 9,
        "leisure": 14,
        "working place": 21,
    }
    names = [s.name for s in VOCAB.scene_types]
    assert names[:3] == ["bakery", "grocery store", "clothing store"]
    assert names[-3:] == ["call center", "reception area", "nursing station"]
    assert {"jewellery shop", "TV studio", "fast-food restaurant", "children room"} <= set(names)


def test_attributes_instruction_exemplars() -> None:
    assert [a.name for a in VOCAB.attributes] == [
        "Room Style", "Objects in the Room", "Number of Rooms", "Configurations",
        "Users of the Room", "Era", "Flooring", "Theme", "Lighting", "Window", "Room Size",
        "Wall Treatment",
    ]  # fmt: skip
    assert all(len(a.generic) >= 20 for a in VOCAB.attributes)
    for name in ("Objects in the Room", "Users of the Room", "Configurations"):
        spec = VOCAB.attribute(name)
        assert spec.by_scene or spec.by_category
    assert VOCAB.instruction == PAPER_INSTRUCTION
    first = VOCAB.exemplars[0]
    assert (
        first.input == 'The given house type is "arcade." The feature list is: '
        '"(1) Objects in the room."'
    )
    assert first.output == "Step 1: (1) a pool table\nStep 2: An arcade with a pool table"
    assert len(VOCAB.exemplars) >= 20


def _broken_copy(tmp_path: Path, name: str, old: str, new: str) -> Path:
    root = tmp_path / "describe"
    shutil.copytree(DESCRIBE_PROMPTS, root)
    path = root / name
    text = path.read_text()
    assert old in text
    path.write_text(text.replace(old, new, 1))
    return root


@pytest.mark.parametrize(
    ("name", "old", "new", "needle"),
    [
        ("scene_types.yaml", "bakery, ", "", "expected 81 scene types"),
        ("attributes.yaml", "      bakery: [", "      bakeryy: [", "bakeryy: not a known name"),
        ("attributes.yaml", "  - name: Era\n", "  - name: Era\n    colour: red\n", "unknown keys"),
        ("phrasings.yaml", '  - "a {scene} used by {users}"\n', '  - "a {scene} by {user}"\n',
         "templates"),
        ("exemplars.yaml", "    output: \"Step 1: (1) a pool table\\n", "    output: \"Step 1: ",
         "exemplars[0]"),
    ],
)  # fmt: skip
def test_bad_vocabulary_names_file_and_key(
    tmp_path: Path, name: str, old: str, new: str, needle: str
) -> None:
    root = _broken_copy(tmp_path, name, old, new)
    with pytest.raises(VocabularyError, match=re.escape(needle)) as info:
        check_exemplars(load_vocabulary(root), 5)
    assert name in str(info.value)


# --- parsing -----------------------------------------------------------------------------------

GOOD = "Step 1: (1) a pool table (2) warm ambient\nStep 2: An arcade with a pool table."
FEATURES = ["Objects in the Room", "Lighting"]


def test_parse_good() -> None:
    answer = parse_answer(GOOD, FEATURES, "arcade")
    assert answer.values == ("a pool table", "warm ambient")
    assert answer.phrase == "an arcade with a pool table"


@pytest.mark.parametrize(
    "text",
    [
        "Step 1:\n(1) a pool table\n(2) warm ambient\nStep 2: An arcade with a pool table",
        "step 1: (1) a pool table; (2) warm ambient.\nstep 2: An arcade with a pool table",
        '**Step 1:** (1) "a pool table" (2) \'warm ambient\'\n**Step 2:** "An arcade with a '
        'pool table."',
        "STEP 1 - (1) Objects in the Room: a pool table (2) Lighting: warm ambient\n"
        "STEP 2 - An arcade with a pool table",
        "Sure!\nStep 1: (1) a pool table, (2) warm ambient,\nStep 2:\n\nAn arcade with a pool table"
        "\nI hope this helps.",
        "Step 1: (1) a pool table (2) warm ambient Step 2: An arcade with a pool table",
    ],
)
def test_parse_tolerant_variants(text: str) -> None:
    answer = parse_answer(text, FEATURES, "arcade")
    assert answer.values == ("a pool table", "warm ambient")
    assert answer.phrase == "an arcade with a pool table"


def test_parenthesised_number_inside_a_value() -> None:
    text = "Step 1: (1) a room (3 m wide) (2) a desk (with drawers)\nStep 2: An office with a desk"
    assert parse_answer(text, ["Room Size", "Objects in the Room"], "office").values == (
        "a room (3 m wide)",
        "a desk (with drawers)",
    )


@pytest.mark.parametrize(
    ("text", "reason"),
    [
        ("An arcade with a pool table", "step1_unparsable"),
        ("Step 1: a pool table, warm ambient\nStep 2: An arcade", "step1_unparsable"),
        ("Step 1: (2) a pool table\nStep 2: An arcade", "step1_unparsable"),
        ("Step 1: (1) a (2) b (3) c\nStep 2: An arcade", "step1_unparsable"),
        ("Step 1: (1) a pool table\nStep 2: An arcade with a pool table", "step1_missing_value"),
        ("Step 1: (1) a pool table (2) \nStep 2: An arcade", "step1_missing_value"),
        ("Step 1: (1) a pool table (2) warm ambient", "step2_missing"),
        ("Step 1: (1) a pool table (2) warm ambient\nStep 2:  \n", "step2_missing"),
        ("Step 1: (1) a pool table (2) warm\nStep 2: A game hall", "step2_no_scene_type"),
    ],
)  # fmt: skip
def test_parse_reject_reasons(text: str, reason: str) -> None:
    with pytest.raises(AnswerError) as info:
        parse_answer(text, FEATURES, "arcade")
    assert info.value.reason == reason
    assert info.value.detail


def test_names_scene_type() -> None:
    assert names_scene_type("two Arcades side by side", "arcade")
    assert names_scene_type("a row of fast food restaurants", "fast-food restaurant")
    assert names_scene_type("a retro tv studio", "TV studio")
    assert names_scene_type("a bench press gym", "gym")
    assert not names_scene_type("a barber shop", "bar")
    assert not names_scene_type("a restaurant", "restaurant kitchen")
    assert not names_scene_type("a gymnasium", "gym")


# --- prompts -----------------------------------------------------------------------------------


def test_input_round_trip() -> None:
    names = ("Number of Rooms", "Users of the Room", "Configurations")
    text = format_input("office", names)
    assert text == (
        'The given house type is "office." The feature list is: '
        '"(1) Number of Rooms (2) Users of the Room (3) Configurations."'
    )
    assert parse_input(text) == ("office", names)
    assert parse_input(VOCAB.exemplars[0].input) == ("arcade", ("Objects in the room",))
    assert format_output(["a pool table"], "an arcade with a pool table") == (
        VOCAB.exemplars[0].output
    )
    with pytest.raises(ValueError, match="numbered"):
        parse_input('The given house type is "spa." The feature list is: "(2) Era."')


@pytest.mark.parametrize("n_exemplars", [0, 1, 5, 20])
def test_prompt_has_n_exemplars_and_the_testing_input(n_exemplars: int) -> None:
    scene = VOCAB.scene_types[3]
    cand = build_candidate(7, scene, VOCAB, VOCAB.exemplars, 0, [0.4, 0.5, 0.1], n_exemplars)
    msgs = cand.request.messages
    assert cand.candidate_id == cand.request.request_id == "desc-000007"
    assert msgs[0] == {"role": "system", "content": VOCAB.instruction}
    assert [m["role"] for m in msgs[1:-1]] == ["user", "assistant"] * n_exemplars
    shown = [(msgs[i]["content"], msgs[i + 1]["content"]) for i in range(1, len(msgs) - 1, 2)]
    pool = {(e.input, e.output) for e in VOCAB.exemplars}
    assert len(set(shown)) == n_exemplars and set(shown) <= pool
    assert msgs[-1] == {"role": "user", "content": format_input(scene.name, cand.features)}
    assert 1 <= len(cand.features) <= 3 and len(set(cand.features)) == len(cand.features)


def test_candidates_are_seeded_by_id() -> None:
    scene = VOCAB.scene_types[0]
    args = (VOCAB, VOCAB.exemplars, 0, [0.4, 0.5, 0.1], 5)
    assert build_candidate(3, scene, *args) == build_candidate(3, scene, *args)
    assert build_candidate(3, scene, *args) != build_candidate(4, scene, *args)
    counts = np.bincount(
        [len(build_candidate(i, scene, *args).features) for i in range(600)], minlength=4
    )
    assert counts[0] == 0 and counts[2] > counts[1] > counts[3] > 0  # weights 0.4/0.5/0.1
    only_three = (VOCAB, VOCAB.exemplars, 0, [0, 0, 1], 5)
    assert all(len(build_candidate(i, scene, *only_three).features) == 3 for i in range(20))
    with pytest.raises(ValueError, match="n_exemplars"):
        build_candidate(0, scene, VOCAB, VOCAB.exemplars[:2], 0, [1, 1, 1], 3)


def test_scene_cycle_is_balanced() -> None:
    cycle = SceneCycle(VOCAB.scene_types, seed=0)
    first, second = [cycle[i] for i in range(81)], [cycle[i] for i in range(81, 162)]
    assert set(first) == set(second) == set(VOCAB.scene_types)
    assert first != second and first != list(VOCAB.scene_types)
    assert [cycle[i] for i in range(81)] == first


# --- the loop and the stage --------------------------------------------------------------------


def run_stage(params: Params, root: Path) -> tuple[list[Description], list[RejectedDescription]]:
    stage.run(params, Artifacts(root))
    out = Artifacts(root).descriptions
    return read_records(out / "accepted.parquet", Description), read_records(
        out / "rejected.parquet", RejectedDescription
    )


def files(root: Path) -> dict[str, bytes]:
    out = Artifacts(root).descriptions
    return {p.name: p.read_bytes() for p in sorted(out.iterdir())}


def test_stage_end_to_end(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("DIVSCENE_NO_PROGRESS", "1")
    params = describe_params(300)
    accepted, rejected = run_stage(params, tmp_path / "a")
    assert len(accepted) == 300
    bare = accepted[:81]
    assert [d.text for d in bare] == [s.name for s in VOCAB.scene_types]
    assert [d.description_id for d in bare] == [f"desc-{i:06d}" for i in range(81)]
    assert all(d.backend == "seed" and d.attributes == [] for d in bare)
    generated = accepted[81:]
    assert all(d.backend == "offline" and 1 <= len(d.attributes) <= 3 for d in generated)
    assert all(names_scene_type(d.text, d.scene_type) for d in generated)
    assert {d.scene_type for d in generated} == {s.name for s in VOCAB.scene_types}
    assert all(
        d.category == VOCAB.scene_by_name[d.scene_type].category for d in accepted + rejected
    )
    # every candidate is accounted for, in id order
    ids = sorted(d.description_id for d in accepted + rejected)
    assert ids == [f"desc-{i:06d}" for i in range(len(ids))]
    assert {r.reason for r in rejected} == set(REASONS) - {"llm_error"}
    accepted_ids = {d.description_id for d in accepted}
    for r in rejected:
        if r.reason == "near_duplicate":
            assert r.nearest_id in accepted_ids and r.nearest_id < r.description_id
            assert r.max_rouge > params.describe.rouge_threshold
        else:
            assert r.nearest_id is None and r.max_rouge is None
    metrics = stage.run(params, Artifacts(tmp_path / "b"))
    assert metrics["accepted"] == 300 and metrics["rejected"] == len(rejected)
    assert metrics["candidates"] == len(ids)
    assert sum(metrics["rejected_by_reason"].values()) == len(rejected)
    assert metrics["scene_types_covered"] == 81
    assert sum(metrics["accepted_per_category"].values()) == 300
    assert metrics["attributes_per_description"]["0"] == 81
    assert 0 < metrics["mean_rouge_max"] < params.describe.rouge_threshold
    assert files(tmp_path / "a") == files(tmp_path / "b")
    # execution settings never change outputs
    one = params.model_copy(
        update={"execution": params.execution.model_copy(update={"workers": 1})}
    )
    stage.run(one, Artifacts(tmp_path / "c"))
    assert files(tmp_path / "c") == files(tmp_path / "a")


def test_fewer_houses_than_scene_types_asks_no_model() -> None:
    class NoCalls:
        name, model = "none", "none"

        def generate(self, requests: Sequence[GenerationRequest]) -> list[GenerationResult]:
            raise AssertionError("no model call expected")

    result = generate_descriptions(describe_params(10), NoCalls())
    assert [d.text for d in result.accepted] == [s.name for s in VOCAB.scene_types[:10]]
    assert result.rejected == [] and result.metrics["candidates_generated"] == 0


class FlakyBackend:
    """The offline sampler, but every fifth request fails."""

    name, model = "flaky", "flaky-1"

    def __init__(self) -> None:
        self.inner = OfflineSampler()
        self.batches: list[int] = []

    def generate(self, requests: Sequence[GenerationRequest]) -> list[GenerationResult]:
        self.batches.append(len(requests))
        out = self.inner.generate(requests)
        return [
            GenerationResult(r.request_id, None, "HTTP 400: bad") if int(r.request_id[5:]) % 5
            == 0 else r for r in out
        ]  # fmt: skip


def test_llm_errors_are_rejected_and_batches_never_overshoot() -> None:
    backend = FlakyBackend()
    result = generate_descriptions(describe_params(140, batch_size=16), backend)
    assert len(result.accepted) == 140
    errors = [r for r in result.rejected if r.reason == "llm_error"]
    assert errors and all(r.detail == "HTTP 400: bad" and r.raw_output == "" for r in errors)
    assert all(len(r.attributes) >= 1 and r.attributes[0].value == "" for r in errors)
    assert max(backend.batches) == 16
    assert sum(backend.batches) == result.metrics["candidates_generated"]
    assert result.metrics["backend"] == "flaky" and result.accepted[-1].model == "flaky-1"


def test_batch_results_do_not_depend_on_batch_backend_order() -> None:
    # A batch's exemplars come from before the batch: answering in a different internal order
    # (as a concurrent backend would) gives the same records.
    class Reversed(OfflineSampler):
        def generate(self, requests):  # type: ignore[override]
            return list(reversed(super().generate(list(reversed(requests)))))

    a = generate_descriptions(describe_params(130, batch_size=8), OfflineSampler())
    b = generate_descriptions(describe_params(130, batch_size=8), Reversed())
    assert a.accepted == b.accepted and a.rejected == b.rejected


def test_exhausted_candidates_fail_with_counts(tmp_path: Path) -> None:
    class Rambler(OfflineSampler):
        def generate(self, requests):  # type: ignore[override]
            return [GenerationResult(r.request_id, "I love houses!", None) for r in requests]

    with pytest.raises(DescribeError, match=r"max_candidates=120 .* step1_unparsable 39"):
        generate_descriptions(describe_params(100, max_candidates=120,  # not stopped earlier
                                          llm={"max_consecutive_failures": 1000}), Rambler())


def test_backend_contract_and_service_errors(tmp_path: Path, monkeypatch) -> None:
    class Shuffled(OfflineSampler):
        def generate(self, requests):  # type: ignore[override]
            return list(reversed(super().generate(requests)))

    with pytest.raises(DescribeError, match="request order"):
        generate_descriptions(describe_params(90), Shuffled())

    class Down(OfflineSampler):
        name = "down"

        def generate(self, requests):  # type: ignore[override]
            raise LLMServiceError("cannot connect to http://127.0.0.1:9/v1")

    monkeypatch.setattr(stage, "make_backend", lambda llm, cache: Down())
    with pytest.raises(StageError, match="down backend is unusable: cannot connect"):
        stage.run(describe_params(90), Artifacts(tmp_path))
    assert not (Artifacts(tmp_path).descriptions / "accepted.parquet").exists()


def test_stage_with_openai_backend_over_http(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setenv("DIVSCENE_NO_PROGRESS", "1")
    sampler = OfflineSampler()

    def responder(body: dict):
        if body["seed"] % 7 == 0:
            return status(400, message="content policy")
        req = GenerationRequest("x", body["messages"], body["seed"])
        return sampler.generate([req])[0].text

    with running_server(responder) as server:
        llm = {
            "backend": "openai",
            "base_url": server.base_url,
            "model": "fake-gpt",
            "cache_dir": str(tmp_path / "cache"),
            "max_retries": 0,
            "concurrency": 4,
        }
        params = describe_params(130, batch_size=16, llm=llm)
        accepted, rejected = run_stage(params, tmp_path / "a")
        n_requests = len(server.requests)
        first = files(tmp_path / "a")
        # the same run again: answers from the cache, identical bytes; only failures are re-sent
        run_stage(params, tmp_path / "b")
        resent = server.requests[n_requests:]
    assert len(accepted) == 130 and accepted[81].backend == "openai"
    assert accepted[81].model == "fake-gpt"
    assert n_requests == len(accepted) + len(rejected) - 81
    body = server.requests[0].body
    assert body["model"] == "fake-gpt" and body["messages"][0]["content"] == VOCAB.instruction
    assert len(body["messages"]) == 2 + 2 * params.describe.n_exemplars
    assert files(tmp_path / "b") == first
    n_errors = sum(r.reason == "llm_error" for r in rejected)
    assert len(resent) == n_errors
    assert n_errors > 0 and all(r.body["seed"] % 7 == 0 for r in resent)
    for r in rejected:
        if r.reason == "llm_error":
            assert "HTTP 400" in r.detail and "content policy" in r.detail


def test_spares_for_layout(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("DIVSCENE_NO_PROGRESS", "1")
    accepted, _ = run_stage(describe_params(120, spare_fraction=0.05), tmp_path / "a")
    assert len(accepted) == 120 + 6
    bare_only, _ = run_stage(describe_params(50, spare_fraction=0.05), tmp_path / "b")
    assert len(bare_only) == 50  # only bare scene types: nothing to spare
