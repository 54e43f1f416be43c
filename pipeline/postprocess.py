"""Post-processing of instruction samples (paper, appendix B "Data Postprocessing").

MoveAhead downsampling, train split only, exactly as the DivScene release
(`reformat_data/utils.py`, its `move_count % sample_rate != 1` test): the MoveAheads of an
episode are counted from 1 and number k is kept when `k % rate == 1`, with
rate = round(1 / keep) (halves round up). For keep = 0.25 (rate 4) that is the 1st, 5th, 9th,
... MoveAhead; rate 1 (keep above 2/3) keeps every MoveAhead, keep = 0 none. No randomness.
Valid and test keep everything.

Conflict removal, within a house: samples with the same input (the same text and frames, by
`input_hash`) but a different response are conflicts; the first in dataset order (episode, then
step) is kept, the others are dropped and recorded with the id of the sample they conflicted with.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field

from schemas.rejection import Rejection
from schemas.sample import Sample
from schemas.vocab import MOVE_AHEAD, TRAIN


def sample_rate(keep: float) -> int | None:
    """The release's integer sample rate for a keep share: round(1 / keep), None for keep 0."""
    if keep <= 0.0:
        return None
    return max(1, math.floor(1.0 / keep + 0.5))


def keep_moveahead(k: int, keep: float) -> bool:
    """Whether MoveAhead number k of an episode (counted from 1) is kept."""
    if k < 1:
        raise ValueError(f"keep_moveahead: MoveAheads are counted from 1, got {k}")
    rate = sample_rate(keep)
    if rate is None:
        return False
    return rate == 1 or k % rate == 1


def response_text(sample: Sample) -> str:
    return "".join(p.text or "" for m in sample.messages if m.role == "assistant"
                   for p in m.content)


@dataclass
class Postprocessor:
    moveahead_keep: float
    counts_before: dict[str, int] = field(default_factory=dict)
    counts_after: dict[str, int] = field(default_factory=dict)
    counts_after_per_split: dict[str, dict[str, int]] = field(default_factory=dict)
    downsampled: int = 0
    conflicts: int = 0
    _moveaheads: dict[str, int] = field(default_factory=dict)
    _seen: dict[tuple[str, str], tuple[str, str]] = field(default_factory=dict)
    _house: str | None = None

    def process(self, samples: Iterable[Sample]) -> Iterator[Sample | Rejection]:
        """Samples in dataset order in; kept samples and rejections out, in order.
        Memory holds one house's input hashes at a time (samples come grouped by house)."""
        for sample in samples:
            if sample.house_id != self._house:
                self._house = sample.house_id
                self._seen = {}
            self.counts_before[sample.action] = self.counts_before.get(sample.action, 0) + 1
            if not self._keep_by_downsampling(sample):
                self.downsampled += 1
                continue
            rejection = self._conflict(sample)
            if rejection is not None:
                self.conflicts += 1
                yield rejection
                continue
            self.counts_after[sample.action] = self.counts_after.get(sample.action, 0) + 1
            split = self.counts_after_per_split.setdefault(sample.split, {})
            split[sample.action] = split.get(sample.action, 0) + 1
            yield sample

    def _keep_by_downsampling(self, sample: Sample) -> bool:
        if sample.split != TRAIN or sample.action != MOVE_AHEAD:
            return True
        k = self._moveaheads.get(sample.episode_id, 0) + 1
        self._moveaheads[sample.episode_id] = k
        return keep_moveahead(k, self.moveahead_keep)

    def _conflict(self, sample: Sample) -> Rejection | None:
        key = (sample.house_id, sample.input_hash)
        answer = response_text(sample)
        first = self._seen.get(key)
        if first is None:
            self._seen[key] = (sample.sample_id, answer)
            return None
        if first[1] == answer:
            return None
        return Rejection(
            stage="postprocess", item_id=sample.sample_id, house_id=sample.house_id,
            reason="conflict",
            detail=f"same input as {first[0]} but the response differs "
                   f"({sample.action} here)",
            related_id=first[0],
        )
