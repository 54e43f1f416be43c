"""The describe loop: house descriptions by in-context prompting, filtered as in the paper
(appendix app:house_des_post).

- The first 81 candidates (desc-000000 ... desc-000080) are the bare scene types in the paper's
  order: text = the scene type, no attributes, backend "seed", always accepted and force-added to
  the ROUGE-L filter, so every type is covered. With `describe.n_houses` < 81 only the first
  n_houses types are made and no model is asked.
- Then batches of generated candidates (see pipeline/describe/prompt.py for the prompt and the
  balanced scene-type cycle). A batch holds at most `describe.batch_size` candidates and never
  more than the accepted descriptions still needed, so every generated candidate is judged and
  none is wasted. Its exemplars come from outputs accepted before the batch, so results do not
  depend on how the backend runs the batch.
- Answers are parsed and filtered in candidate order; every candidate ends accepted or in the
  rejected list with a reason code. Only generated outputs (not the bare types) become exemplars.
- The run stops when n_houses descriptions plus ceil(n_houses x `describe.spare_fraction`)
  spares are accepted (the layout stage uses spares in place of houses it cannot make valid);
  it fails with counts by reason when `describe.max_candidates` (0: 20 x that number; the bare
  types count) is used up first.

Metrics: counts (accepted, bare and generated; candidates; rejected by reason), acceptance_rate
and mean_rouge_max over generated candidates only (mean_rouge_max: each accepted output's highest
ROUGE-L F against those accepted before it), coverage of the 81 types, accepted per category,
the distribution of attributes per accepted description, backend and model.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

from pipeline.config import DescribeParams, Params
from pipeline.describe.parse import LLM_ERROR, NEAR_DUPLICATE, REASONS, AnswerError, parse_answer
from pipeline.describe.prompt import (
    Candidate,
    SceneCycle,
    build_candidate,
    candidate_id,
    format_input,
    format_output,
    parse_input,
)
from pipeline.describe.vocab import Exemplar, Vocabulary, VocabularyError, load_vocabulary
from pipeline.llm.base import GenerationResult, LLMBackend
from pipeline.progress import track
from pipeline.text.rouge import RougeLFilter
from schemas.description import Attribute, Description, RejectedDescription

SEED_BACKEND = "seed"


def descriptions_wanted(d: DescribeParams, n_scene_types: int) -> int:
    """n_houses plus the spares the layout stage uses in place of houses it cannot make valid
    (none when only bare scene types are made)."""
    if d.n_houses <= n_scene_types:
        return d.n_houses
    return d.n_houses + math.ceil(d.n_houses * d.spare_fraction)


class DescribeError(RuntimeError):
    """The loop cannot finish: candidates exhausted, or a backend broke its contract."""


@dataclass
class DescribeResult:
    accepted: list[Description]
    rejected: list[RejectedDescription]
    metrics: dict


def check_exemplars(vocab: Vocabulary, n_exemplars: int) -> None:
    """Every seed exemplar must be a valid input and an answer the parser accepts."""
    where = vocab.root / "exemplars.yaml"
    if n_exemplars > len(vocab.exemplars):
        raise VocabularyError(
            f"{where}: describe.n_exemplars={n_exemplars} needs at least that many seed "
            f"exemplars, there are {len(vocab.exemplars)}"
        )
    for i, ex in enumerate(vocab.exemplars):
        try:
            scene, features = parse_input(ex.input)
            unknown = [f for f in features if vocab.attribute(f) is None]
            if scene not in vocab.scene_by_name or unknown:
                raise ValueError(f"unknown scene type {scene!r} or features {unknown}")
            parse_answer(ex.output, features, scene)
        except (ValueError, AnswerError) as exc:
            raise VocabularyError(f"{where}: exemplars[{i}]: {exc}") from None


class _Run:
    """The state of one describe run: accepted and rejected so far, the filter, the pool."""

    def __init__(self, params: Params, backend: LLMBackend, vocab: Vocabulary) -> None:
        d = params.describe
        self.params = params
        self.backend = backend
        self.vocab = vocab
        self.accepted: list[Description] = []
        self.rejected: list[RejectedDescription] = []
        self.filter = RougeLFilter(d.rouge_threshold)
        self.accepted_ids: list[str] = []  # parallel to the filter's accepted texts
        self.pool: list[Exemplar] = list(vocab.exemplars)
        self.rouge_max: list[float] = []  # of each accepted generated output
        self.cycle = SceneCycle(vocab.scene_types, params.seed)
        self.n_bare = min(len(vocab.scene_types), d.n_houses)
        self.wanted = descriptions_wanted(d, len(vocab.scene_types))
        self.limit = d.max_candidates or 20 * self.wanted
        self.n_candidates = 0
        self.failures_in_a_row: list[str] = []  # details of the answers failed since the last good

    def steps(self) -> Iterator[str]:
        """Makes and judges candidates; yields each candidate id once it is judged."""
        for index, scene in enumerate(self.vocab.scene_types[: self.n_bare]):
            self._accept_bare(index, scene.name, scene.category)
            yield candidate_id(index)
        d = self.params.describe
        while len(self.accepted) < self.wanted:
            room = self.limit - self.n_candidates
            if room <= 0:
                raise DescribeError(self._exhausted_message())
            size = min(d.batch_size, self.wanted - len(self.accepted), room)
            batch = self._batch(size)
            results = self.backend.generate([c.request for c in batch])
            _check_results(batch, results, self.backend)
            for cand, res in zip(batch, results, strict=True):
                self._judge(cand, res)
                self._stop_after_failures_in_a_row(cand.candidate_id)
                yield cand.candidate_id

    def _stop_after_failures_in_a_row(self, judged: str) -> None:
        """A server that answers but never usefully (errors, garbage) ends the run after
        `describe.llm.max_consecutive_failures` answers in a row, not after max_candidates."""
        last = self.rejected[-1] if self.rejected else None
        # a near duplicate is a good answer, only too close to another
        if last is None or last.description_id != judged or last.reason == NEAR_DUPLICATE:
            self.failures_in_a_row.clear()
            return
        self.failures_in_a_row.append(f"{last.reason}: {last.detail}")
        limit = self.params.describe.llm.max_consecutive_failures
        if len(self.failures_in_a_row) >= limit:
            raise DescribeError(
                f"describe.llm.max_consecutive_failures: {limit} answers in a row failed, the "
                f"last: {' '.join(self.failures_in_a_row[-1].split())[:300]}")

    def _accept_bare(self, index: int, scene: str, category: str) -> None:
        cid = candidate_id(index)
        self.filter.add(scene)
        self.accepted_ids.append(cid)
        self.accepted.append(
            Description(
                description_id=cid,
                scene_type=scene,
                category=category,
                attributes=[],
                text=scene,
                backend=SEED_BACKEND,
                model="",
                raw_output="",
            )
        )
        self.n_candidates += 1

    def _batch(self, size: int) -> list[Candidate]:
        d = self.params.describe
        pool = tuple(self.pool)
        batch = []
        for j in range(size):
            index = self.n_candidates + j
            scene = self.cycle[index - self.n_bare]
            batch.append(
                build_candidate(
                    index,
                    scene,
                    self.vocab,
                    pool,
                    self.params.seed,
                    d.attributes_weights,
                    d.n_exemplars,
                )
            )
        self.n_candidates += size
        return batch

    def _judge(self, cand: Candidate, res: GenerationResult) -> None:
        base = {
            "description_id": cand.candidate_id,
            "scene_type": cand.scene.name,
            "category": cand.scene.category,
            "backend": self.backend.name,
            "model": self.backend.model,
        }
        if res.text is None:
            self._reject(base, cand.features, (), "", "", LLM_ERROR, res.error or "no text")
            return
        try:
            answer = parse_answer(res.text, cand.features, cand.scene.name)
        except AnswerError as err:
            self._reject(
                base, cand.features, err.values, err.phrase, res.text, err.reason, err.detail
            )
            return
        verdict = self.filter.consider(answer.phrase)
        if not verdict.accepted:
            nearest = self.accepted_ids[verdict.nearest_index]
            detail = (
                f"ROUGE-L F {verdict.max_score:.4f} > {self.filter.threshold:g} against {nearest}"
            )
            self._reject(
                base,
                cand.features,
                answer.values,
                answer.phrase,
                res.text,
                NEAR_DUPLICATE,
                detail,
                nearest,
                verdict.max_score,
            )
            return
        self.accepted_ids.append(cand.candidate_id)
        self.rouge_max.append(verdict.max_score)
        self.accepted.append(
            Description(
                **base,
                attributes=_attributes(cand.features, answer.values),
                text=answer.phrase,
                raw_output=res.text,
            )
        )
        self.pool.append(
            Exemplar(
                format_input(cand.scene.name, cand.features),
                format_output(answer.values, answer.phrase),
            )
        )

    def _reject(
        self,
        base: dict,
        features: Sequence[str],
        values: Sequence[str],
        phrase: str,
        raw: str,
        reason: str,
        detail: str,
        nearest_id: str | None = None,
        max_rouge: float | None = None,
    ) -> None:
        self.rejected.append(
            RejectedDescription(
                **base,
                attributes=_attributes(features, values),
                text=phrase,
                raw_output=raw,
                reason=reason,
                detail=detail,
                nearest_id=nearest_id,
                max_rouge=max_rouge,
            )
        )

    def _exhausted_message(self) -> str:
        counts = Counter(r.reason for r in self.rejected)
        by_reason = ", ".join(f"{r} {counts[r]}" for r in REASONS if counts[r]) or "none"
        return (
            f"describe.max_candidates={self.limit} used up with {len(self.accepted)} of "
            f"{self.wanted} descriptions accepted; rejected by reason: "
            f"{by_reason} (raise describe.max_candidates or describe.rouge_threshold, or check "
            f"the backend's answers)"
        )

    def metrics(self) -> dict:
        generated = [a for a in self.accepted if a.backend != SEED_BACKEND]
        n_generated = self.n_candidates - self.n_bare
        counts = Counter(r.reason for r in self.rejected)
        per_category = Counter(a.category for a in self.accepted)
        n_attrs = Counter(len(a.attributes) for a in self.accepted)
        return {
            "accepted": len(self.accepted),
            "accepted_bare": self.n_bare,
            "accepted_generated": len(generated),
            "candidates": self.n_candidates,
            "candidates_generated": n_generated,
            "rejected": len(self.rejected),
            "rejected_by_reason": {r: counts[r] for r in REASONS},
            "acceptance_rate": round(len(generated) / n_generated, 4) if n_generated else None,
            "scene_types_covered": len({a.scene_type for a in self.accepted}),
            "scene_types_total": len(self.vocab.scene_types),
            "accepted_per_category": {c: per_category[c] for c in self.vocab.categories},
            "attributes_per_description": {str(k): n_attrs[k] for k in range(4)},
            "mean_rouge_max": (
                round(sum(self.rouge_max) / len(self.rouge_max), 4) if self.rouge_max else None
            ),
            "rouge_threshold": self.params.describe.rouge_threshold,
            "backend": self.backend.name,
            "model": self.backend.model,
        }


def _attributes(features: Sequence[str], values: Sequence[str]) -> list[Attribute]:
    padded = list(values) + [""] * (len(features) - len(values))
    return [Attribute(name=f, value=v) for f, v in zip(features, padded, strict=False)]


def _check_results(
    batch: Sequence[Candidate], results: Sequence[GenerationResult], backend: LLMBackend
) -> None:
    if len(results) != len(batch):
        raise DescribeError(
            f"backend {backend.name} returned {len(results)} results for {len(batch)} requests"
        )
    for cand, res in zip(batch, results, strict=True):
        if res.request_id != cand.candidate_id:
            raise DescribeError(
                f"backend {backend.name} returned result {res.request_id!r} where "
                f"{cand.candidate_id!r} was expected (results must come in request order)"
            )


def _accepted(run: _Run) -> Iterator[int]:
    """Runs the candidates' steps; yields once per description accepted (the bar's known total
    is the descriptions wanted; how many candidates that takes is not known ahead)."""
    seen = 0
    for _ in run.steps():
        while seen < len(run.accepted):
            seen += 1
            yield seen


def generate_descriptions(
    params: Params, backend: LLMBackend, vocab: Vocabulary | None = None
) -> DescribeResult:
    """Accepted and rejected descriptions and the run's metrics, deterministic for `params`."""
    vocab = vocab or load_vocabulary()
    check_exemplars(vocab, params.describe.n_exemplars)
    run = _Run(params, backend, vocab)
    for _ in track(_accepted(run), "describe: descriptions accepted", total=run.wanted):
        pass
    return DescribeResult(run.accepted, run.rejected, run.metrics())
