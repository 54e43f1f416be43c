"""Greedy ROUGE-L near-duplicate filter, exact against rouge-score but pruned.

A candidate is rejected when its ROUGE-L F-measure against any accepted text is strictly greater
than the threshold, where the F-measure is `rouge_score.rouge_scorer.RougeScorer(['rougeL'],
use_stemmer=False).score(target=accepted, prediction=candidate)['rougeL'].fmeasure`.

Speed comes from two facts: LCS(a, b) <= |a ∩ b| (multiset token overlap), and
F = 2 * LCS / (len_a + len_b). An inverted index over (token, occurrence number) features gives
the overlap with every accepted text in one `np.bincount`; exact LCS (bit-parallel) runs only on
pairs whose bound could still matter, in descending bound order, stopping once the bound falls
below the best exact score found.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np
from rouge_score import tokenizers

# Pruning compares real-valued bounds 2*overlap/(m+n) with rouge-score's float results; the
# margin keeps every pair whose float could sit a rounding error above its real value.
_BOUND_MARGIN = 1e-9

_TOKENIZER = tokenizers.DefaultTokenizer(use_stemmer=False)


@dataclass(frozen=True)
class Verdict:
    """Outcome of `RougeLFilter.consider`.

    `max_score` is the exact maximum ROUGE-L F against all texts accepted before this one (0.0 if
    there are none); `nearest_index` is the lowest accepted index reaching it, or None when
    `max_score` is 0.0 (no accepted text shares a token).
    """

    accepted: bool
    nearest_index: int | None
    max_score: float


def tokenize(text: str) -> list[str]:
    """Tokens exactly as rouge-score's default tokenizer (no stemming) produces them."""
    if not isinstance(text, str):
        raise TypeError(f"text must be a str, got {type(text).__name__}: {text!r}")
    return _TOKENIZER.tokenize(text)


def rouge_f(lcs: int, target_len: int, prediction_len: int) -> float:
    """ROUGE-L F from an LCS length, with the same float operations as rouge-score."""
    if lcs == 0:
        return 0.0
    precision = lcs / prediction_len
    recall = lcs / target_len
    return 2 * precision * recall / (precision + recall)


def _match_masks(tokens: Sequence[int]) -> dict[int, int]:
    masks: dict[int, int] = {}
    for position, token in enumerate(tokens):
        masks[token] = masks.get(token, 0) | (1 << position)
    return masks


def _lcs_from_masks(masks: dict[int, int], length: int, other: Sequence[int]) -> int:
    # Bit-parallel LCS (Allison-Dix / Hyyro): the zero bits of v count the LCS so far.
    full = (1 << length) - 1
    v = full
    for token in other:
        u = v & masks.get(token, 0)
        if u:
            v = ((v + u) | (v - u)) & full
    return length - v.bit_count()


def lcs_length(a: Sequence[int], b: Sequence[int]) -> int:
    """Length of the longest common subsequence of two token sequences."""
    return _lcs_from_masks(_match_masks(a), len(a), b)


class _IntArray:
    """Append-only int32 array with amortised doubling."""

    __slots__ = ("data", "size")

    def __init__(self) -> None:
        self.data = np.empty(8, dtype=np.int32)
        self.size = 0

    def append(self, value: int) -> None:
        if self.size == len(self.data):
            grown = np.empty(2 * len(self.data), dtype=np.int32)
            grown[: self.size] = self.data
            self.data = grown
        self.data[self.size] = value
        self.size += 1

    def view(self) -> np.ndarray:
        return self.data[: self.size]


def _features(tokens: Sequence[int]) -> list[tuple[int, int]]:
    # (token, k) for k = 1..count: the multiset overlap of two texts is the size of the
    # intersection of their feature sets, so plain posting counts give it without weights.
    return [(token, k) for token, count in Counter(tokens).items() for k in range(1, count + 1)]


def _check_threshold(threshold: float) -> float:
    if isinstance(threshold, bool) or not isinstance(threshold, int | float):
        raise TypeError(f"threshold must be a number, got {type(threshold).__name__}")
    value = float(threshold)
    if not math.isfinite(value) or not 0.0 <= value <= 1.0:
        raise ValueError(f"threshold must be in [0, 1], got {threshold!r}")
    return value


class RougeLFilter:
    """Greedy near-duplicate filter: accept a text unless some accepted text has F > threshold."""

    def __init__(self, threshold: float) -> None:
        self.threshold = _check_threshold(threshold)
        self._texts: list[str] = []
        self._tokens: list[tuple[int, ...]] = []
        self._lengths = _IntArray()
        self._postings: dict[tuple[int, int], _IntArray] = {}
        self._vocab: dict[str, int] = {}

    def __len__(self) -> int:
        return len(self._texts)

    @property
    def texts(self) -> tuple[str, ...]:
        """Accepted texts in acceptance order (indices match `Verdict.nearest_index`)."""
        return tuple(self._texts)

    def add(self, text: str) -> int:
        """Accept `text` unconditionally; returns its index in the accepted list."""
        return self._insert(text, self._encode(text))

    def consider(self, text: str) -> Verdict:
        """Judge `text` against the accepted texts and accept it unless it is a near-duplicate."""
        tokens = self._encode(text)
        verdict = self._judge(tokens)
        if verdict.accepted:
            self._insert(text, tokens)
        return verdict

    def _encode(self, text: str) -> tuple[int, ...]:
        vocab = self._vocab
        return tuple(vocab.setdefault(token, len(vocab)) for token in tokenize(text))

    def _insert(self, text: str, tokens: tuple[int, ...]) -> int:
        index = len(self._texts)
        self._texts.append(text)
        self._tokens.append(tokens)
        self._lengths.append(len(tokens))
        for feature in _features(tokens):
            posting = self._postings.get(feature)
            if posting is None:
                posting = self._postings[feature] = _IntArray()
            posting.append(index)
        return index

    def _overlaps(self, tokens: tuple[int, ...]) -> np.ndarray | None:
        postings = [self._postings.get(feature) for feature in _features(tokens)]
        arrays = [posting.view() for posting in postings if posting is not None]
        if not arrays:
            return None
        return np.bincount(np.concatenate(arrays), minlength=len(self._texts))

    def _judge(self, tokens: tuple[int, ...]) -> Verdict:
        overlap = self._overlaps(tokens) if tokens else None
        if overlap is None:
            return Verdict(accepted=True, nearest_index=None, max_score=0.0)
        m = len(tokens)
        bounds = 2.0 * overlap / (m + self._lengths.view())
        masks = _match_masks(tokens)
        # Pairs that could clash first: enough for the decision and for the max when rejected.
        high = bounds > self.threshold - _BOUND_MARGIN
        high &= overlap > 0  # only matters for threshold 0
        ids = np.flatnonzero(high)
        best, best_index = self._scan(ids, bounds[ids], masks, m, 0.0, None)
        if best > self.threshold:
            return Verdict(accepted=False, nearest_index=best_index, max_score=best)
        low = (bounds >= best - _BOUND_MARGIN) & (overlap > 0) & ~high
        ids = np.flatnonzero(low)
        best, best_index = self._scan(ids, bounds[ids], masks, m, best, best_index)
        return Verdict(accepted=True, nearest_index=best_index, max_score=best)

    def _scan(
        self,
        ids: np.ndarray,
        bounds: np.ndarray,
        masks: dict[int, int],
        m: int,
        best: float,
        best_index: int | None,
    ) -> tuple[float, int | None]:
        if len(ids) == 0:
            return best, best_index
        # Scoring the top-bound pair first usually leaves only a handful of pairs to sort.
        top = int(np.argmax(bounds))
        best, best_index = self._better(int(ids[top]), masks, m, best, best_index)
        hopeful = bounds >= best - _BOUND_MARGIN
        ids, bounds = ids[hopeful], bounds[hopeful]
        order = np.argsort(-bounds, kind="stable")
        for bound, index in zip(bounds[order].tolist(), ids[order].tolist(), strict=True):
            # Equal real values can round differently, so keep going while the bound ties.
            if bound < best - _BOUND_MARGIN:
                break
            best, best_index = self._better(index, masks, m, best, best_index)
        return best, best_index

    def _better(
        self, index: int, masks: dict[int, int], m: int, best: float, best_index: int | None
    ) -> tuple[float, int | None]:
        other = self._tokens[index]
        score = rouge_f(_lcs_from_masks(masks, m, other), len(other), m)
        if score > best or (score == best and best_index is not None and index < best_index):
            return score, index
        return best, best_index


def greedy_filter(
    texts: Iterable[str], threshold: float, preaccepted: Iterable[str] = ()
) -> list[bool]:
    """Fast greedy filter: for each text, whether it is kept (same result as the reference)."""
    rouge_filter = RougeLFilter(threshold)
    for row, text in enumerate(preaccepted):
        rouge_filter.add(_checked_text(text, "preaccepted", row))
    return [
        rouge_filter.consider(_checked_text(text, "texts", row)).accepted
        for row, text in enumerate(texts)
    ]


def _checked_text(text: object, field: str, row: int) -> str:
    if not isinstance(text, str):
        raise TypeError(f"{field}[{row}] must be a str, got {type(text).__name__}: {text!r}")
    return text
