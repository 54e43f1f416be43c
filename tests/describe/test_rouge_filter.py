"""The fast ROUGE-L filter must match the plain rouge-score loop exactly."""

from __future__ import annotations

import numpy as np
import pytest
from rouge_score import rouge_scorer

from pipeline.reference.rouge import greedy_filter_reference
from pipeline.text.rouge import RougeLFilter, Verdict, greedy_filter, lcs_length, rouge_f, tokenize

# Small vocabulary so that near-duplicates (and exact ties) are common.
SCENES = ("bakery", "bedroom", "office", "garage", "library", "Kitchen")
ADJECTIVES = ("rustic", "modern", "cozy", "small", "bright", "old")
FEATURES = (
    "brick walls", "wooden shelves", "a large window", "two ovens", "3 lamps", "a red rug",
    "tall plants", "a desk", "brick floors", "wooden chairs",
)
TEMPLATES = (
    "a {adj} {scene} with {f1} and {f2}",
    "A {adj} {scene}, with {f1}!",
    "{scene} with {f1}, {f2} and {f3}",
    "the {adj} {adj2} {scene}: {f1}; {f2}.",
    "{f1} and {f2} in a {scene}",
)
SCORER = rouge_scorer.RougeScorer(["rougeL"], use_stemmer=False)


def make_corpus(rng: np.random.Generator, n: int) -> list[str]:
    texts = []
    for _ in range(n):
        roll = rng.random()
        if roll < 0.05:
            texts.append(str(rng.choice(["", "   ", "!!!", "..."])))
        elif roll < 0.2:
            words = ADJECTIVES + SCENES + ("with", "and", "2", "the")
            size = int(rng.integers(1, 12))
            texts.append(" ".join(str(w) for w in rng.choice(words, size=size)))
        else:
            template = str(rng.choice(TEMPLATES))
            picks = rng.choice(FEATURES, size=3, replace=False)
            adjs = rng.choice(ADJECTIVES, size=2, replace=False)
            texts.append(template.format(
                adj=adjs[0], adj2=adjs[1], scene=rng.choice(SCENES),
                f1=picks[0], f2=picks[1], f3=picks[2],
            ))
    return texts


def reference_f(target: str, prediction: str) -> float:
    return SCORER.score(target=target, prediction=prediction)["rougeL"].fmeasure


@pytest.fixture(scope="module")
def corpus() -> list[str]:
    return make_corpus(np.random.default_rng(20240611), 240)


@pytest.mark.parametrize("threshold", [0.5, 0.7, 0.8, 0.95])
@pytest.mark.slow
def test_accepted_set_matches_reference(corpus: list[str], threshold: float) -> None:
    expected = greedy_filter_reference(corpus, threshold)
    assert greedy_filter(corpus, threshold) == expected
    assert 0 < sum(expected) < len(corpus)  # the corpus really exercises both outcomes


@pytest.mark.parametrize("threshold", [0.7, 0.8])
@pytest.mark.slow
def test_preaccepted_texts_are_respected(corpus: list[str], threshold: float) -> None:
    preaccepted = list(SCENES) + ["a rustic bakery with brick walls and wooden shelves", ""]
    expected = greedy_filter_reference(corpus, threshold, preaccepted)
    assert greedy_filter(corpus, threshold, preaccepted) == expected
    assert expected != greedy_filter(corpus, threshold)  # the pre-accepted texts mattered


def test_verdict_scores_match_reference_argmax() -> None:
    texts = make_corpus(np.random.default_rng(7), 160)
    rouge_filter = RougeLFilter(0.7)
    rouge_filter.add("bakery")
    rejected = 0
    for text in texts:
        accepted = rouge_filter.texts
        scores = [reference_f(other, text) for other in accepted]
        verdict = rouge_filter.consider(text)
        best = max(scores)
        assert verdict.max_score == best
        assert verdict.accepted == (best <= 0.7)
        if best == 0.0:
            assert verdict.nearest_index is None
        else:
            assert verdict.nearest_index == int(np.argmax(scores))
        rejected += not verdict.accepted
    assert rejected > 20


def test_bit_parallel_lcs_matches_rouge_dp() -> None:
    rng = np.random.default_rng(3)
    for _ in range(500):
        a = rng.integers(0, 4, size=int(rng.integers(0, 30))).tolist()
        b = rng.integers(0, 4, size=int(rng.integers(0, 30))).tolist()
        expected = rouge_scorer._lcs_table(a, b)[-1][-1] if a and b else 0
        assert lcs_length(a, b) == expected
        assert lcs_length(b, a) == expected


def test_boundary_scores_follow_reference_floats() -> None:
    # Thresholds sitting exactly on achievable scores: decisions hinge on the last float bit.
    for m in range(1, 11):
        for n in range(1, 11):
            target = " ".join(f"t{i}" for i in range(n))
            for lcs in range(1, min(m, n) + 1):
                shared = [f"t{i}" for i in range(lcs)]
                prediction = " ".join(shared + [f"p{i}" for i in range(m - lcs)])
                exact = reference_f(target, prediction)
                assert rouge_f(lcs, n, m) == exact
                for threshold in (exact, 2 * lcs / (m + n), np.nextafter(exact, 0.0)):
                    rouge_filter = RougeLFilter(float(threshold))
                    rouge_filter.add(target)
                    verdict = rouge_filter.consider(prediction)
                    assert verdict.accepted == (exact <= threshold)
                    assert verdict.max_score == exact


def test_threshold_is_strict() -> None:
    rouge_filter = RougeLFilter(0.75)
    rouge_filter.add("a b c d")
    assert rouge_filter.consider("a b c e") == Verdict(True, 0, 0.75)
    assert rouge_filter.consider("a b c d") == Verdict(False, 0, 1.0)


def test_identical_texts_and_threshold_one() -> None:
    strict = RougeLFilter(0.95)
    strict.add("The cozy library.")
    assert strict.consider("the COZY library") == Verdict(False, 0, 1.0)
    lenient = RougeLFilter(1.0)
    lenient.add("the cozy library")
    assert lenient.consider("the cozy library") == Verdict(True, 0, 1.0)
    assert len(lenient) == 2


def test_empty_texts_never_clash() -> None:
    rouge_filter = RougeLFilter(0.0)
    assert rouge_filter.consider("") == Verdict(True, None, 0.0)
    assert rouge_filter.consider("?!") == Verdict(True, None, 0.0)
    assert rouge_filter.consider("office") == Verdict(True, None, 0.0)
    assert rouge_filter.consider("small office") == Verdict(False, 2, 2 / 3)
    assert rouge_filter.texts == ("", "?!", "office")


def test_add_forces_duplicates_and_returns_indices() -> None:
    rouge_filter = RougeLFilter(0.8)
    assert [rouge_filter.add(t) for t in ("garage", "garage", "old garage")] == [0, 1, 2]
    assert len(rouge_filter) == 3
    assert rouge_filter.consider("Garage!") == Verdict(False, 0, 1.0)
    assert len(rouge_filter) == 3


def test_tokenizer_is_rouge_scores() -> None:
    expected = ["a", "rustic", "bakery", "with", "2", "ovens"]
    assert tokenize("A Rustic-Bakery, with 2 ovens!") == expected


@pytest.mark.parametrize("threshold", [-0.1, 1.5, float("nan"), float("inf")])
def test_bad_threshold_is_rejected(threshold: float) -> None:
    with pytest.raises(ValueError, match="threshold"):
        RougeLFilter(threshold)


def test_bad_text_names_the_row() -> None:
    with pytest.raises(TypeError, match=r"texts\[1\]"):
        greedy_filter(["ok", None], 0.8)  # type: ignore[list-item]
    with pytest.raises(TypeError, match=r"preaccepted\[0\]"):
        greedy_filter_reference(["ok"], 0.8, [3])  # type: ignore[list-item]
    with pytest.raises(TypeError, match="threshold"):
        RougeLFilter("0.8")  # type: ignore[arg-type]
