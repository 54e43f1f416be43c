"""The plain O(n^2) ROUGE-L filter over rouge-score itself: the ground truth
pipeline/text/rouge.py's filter is tested and benchmarked against."""

from __future__ import annotations

from collections.abc import Iterable

from rouge_score import rouge_scorer

from pipeline.text.rouge import _check_threshold, _checked_text


def greedy_filter_reference(
    texts: Iterable[str], threshold: float, preaccepted: Iterable[str] = ()
) -> list[bool]:
    """The plain O(n^2) loop over rouge-score itself; the ground truth for tests and benchmarks."""
    threshold = _check_threshold(threshold)
    scorer = rouge_scorer.RougeScorer(["rougeL"], use_stemmer=False)
    accepted = [_checked_text(text, "preaccepted", row) for row, text in enumerate(preaccepted)]
    kept = []
    for row, text in enumerate(texts):
        _checked_text(text, "texts", row)
        clash = any(
            scorer.score(target=other, prediction=text)["rougeL"].fmeasure > threshold
            for other in accepted
        )
        kept.append(not clash)
        if not clash:
            accepted.append(text)
    return kept
