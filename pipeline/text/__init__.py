"""Text utilities shared by the description stages."""

from pipeline.text.rouge import (
    RougeLFilter,
    Verdict,
    greedy_filter,
    lcs_length,
    rouge_f,
    tokenize,
)

__all__ = [
    "RougeLFilter",
    "Verdict",
    "greedy_filter",
    "lcs_length",
    "rouge_f",
    "tokenize",
]
