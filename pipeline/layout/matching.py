"""Match catalogue objects (prompts/objects/) to library models (artifacts/assets/) by text, size
and placement, and fit a matched model to an object's drawn size.

Text: an IDF-weighted token overlap. The catalogue type is the query: its head noun (the last
word, or the word before "of") weighs most, words that only say where or how a thing is (room
and scene words, materials, colours, styles) weigh little. A model's name counts fully, its tags
less, its category least. The text score is mostly recall of the query's weight, partly
precision on the model's name, halved when the head noun is missing: a "desk phone" needs a
phone. Both sides go through the same phrases, synonyms and plain-English singulars
(prompts/layout/asset_match.yaml).

Size: a model can be scaled uniformly as far as it likes, but its proportions only within
`max_stretch` per pair of axes; the size factor falls with the distortion the catalogue's size
ranges need beyond that and with scaling far from the model's real size.

Placement: door and window models only go into openings; a floor, wall or surface object prefers
models of its own placement.

Fallbacks: a type without a good match of its own is matched without the place its name starts
with, then as its head noun alone by plain models only (`fallback_queries`, `plain`; the
vocabulary's `fallback_unless` keeps the heads whose plain models look wrong).

Variety: a type has good matches (`good_matches`: near the best one's score, with every word of
the type the best one has), each display name its own few of them (`name_looks`: rendezvous
hashing of the name and the model), and each object wears one of its name's by its seed
(`Matcher.choose`), so many objects of one type do not all wear one model.

The table is computed once per run from the catalogue and the index, and depends on nothing
else: same inputs, same table.
"""

from __future__ import annotations

import functools
import hashlib
import math
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import yaml

from pipeline.config import MatchParams
from pipeline.paths import PROMPTS_DIR
from pipeline.scene.library import AXES, ModelLibrary, open_library, turned_dims
from schemas.asset import AssetRecord
from schemas.catalogue import CatalogueObject, SizeRangeCm

if TYPE_CHECKING:
    from pipeline.layout.body import Body
    from pipeline.scene.catalogue import Catalogue
    from schemas.house import House

VOCAB_FILE = PROMPTS_DIR / "layout" / "asset_match.yaml"
HEAD_WEIGHT = 3.0
MODIFIER_WEIGHT = 0.3
FIELD_WEIGHTS = {"name": 1.0, "tags": 0.7, "category": 0.4}
RECALL_SHARE = 0.75  # of the text score; the rest is precision on the model's name
NO_HEAD_FACTOR = 0.5
CONFLICT_FACTOR = 0.5  # both sides qualify the head with words the other lacks: a magazine
# rack is not a clothes rack
MIN_SIDE_M = 0.005  # sizes are compared down to half a centimetre
THIN_M = 0.05  # sides this thin on both sides (a rug's height, a picture's depth) scale freely
NATIVE_SCALE_SLACK = math.log(1.5)  # scaling a model this far from its real size costs nothing
DISTORTION_COST = 0.5  # per unit of log distortion within the stretch bound
EXCESS_COST = 3.0  # per unit of log distortion beyond the stretch bound
SCALE_COST = 1.0  # per unit of log scale beyond the slack
MAX_GOOD = 32  # good matches kept per type
# catalogue placement kind -> model placement -> factor (missing: 0, never)
PLACEMENT_FACTORS: dict[str, dict[str, float]] = {
    "floor": {"floor": 1.0, "surface": 0.8, "wall": 0.6},
    "wall": {"wall": 1.0, "floor": 0.7, "surface": 0.7, "ceiling": 0.5},
    "on_surface": {"surface": 1.0, "floor": 0.9, "wall": 0.6},
}


@dataclass(frozen=True)
class Match:
    asset_id: str
    library: str
    name: str  # the model's name, for people reading the table
    score: float
    text: float
    size: float  # the size factor
    placement: float  # the placement factor
    dims_m: tuple[float, float, float]  # the model's width, height, depth, turned by `axes`
    axes: str = AXES  # the model turned before scaling (pipeline/scene/library.py turned)
    # the query's words (not the modifiers) the model's name or tags have
    hits: frozenset[str] = frozenset()


# ----- words -----------------------------------------------------------------------------


@dataclass(frozen=True)
class Vocabulary:
    phrases: tuple[tuple[tuple[str, ...], tuple[str, ...]], ...]  # longest first
    synonyms: dict[str, str]
    stopwords: frozenset[str]
    tag_noise: frozenset[str]
    modifiers: frozenset[str]
    generic_tags: frozenset[str] = frozenset()
    # asset id -> what the model is, where its library's name says less ("Keyboard": a
    # synthesizer's)
    model_names: dict[str, str] = field(default_factory=dict)
    # head nouns whose models may be turned to the catalogue's pose: any way (a book lies or
    # stands), or only about the vertical (a stapler has no front)
    any_pose: frozenset[str] = frozenset()
    any_yaw: frozenset[str] = frozenset()
    # head noun -> the words of a type that keep it from falling back to its head noun
    # (`fallback_queries`; "*": never)
    fallback_unless: dict[str, frozenset[str]] = field(default_factory=dict)
    # Infinigen factories whose models may be turned any way, whatever the head noun (a closed
    # book lies or stands, where the libraries' open book does not)
    any_pose_factories: frozenset[str] = frozenset()

    def with_modifiers(self, words: Iterable[str]) -> Vocabulary:
        extra = {self.canonical(w) for w in words}
        return Vocabulary(self.phrases, self.synonyms, self.stopwords, self.tag_noise,
                          self.modifiers | extra, self.generic_tags, self.model_names,
                          self.any_pose, self.any_yaw, self.fallback_unless,
                          self.any_pose_factories)

    def poses(self, head: str | None, factory: str | None = None) -> tuple[str, ...]:
        """The axes a model of this head noun (from this factory) may be drawn with, the
        library's own first."""
        if head in self.any_pose or (factory is not None and factory in self.any_pose_factories):
            return (AXES, "zyx", "xzy", "yxz", "yzx", "zxy")
        if head in self.any_yaw:
            return (AXES, "zyx")
        return (AXES,)

    def model_name(self, model: AssetRecord) -> str:
        return self.model_names.get(model.asset_id, model.name)

    def canonical(self, word: str) -> str:
        word = singular(word)
        return self.synonyms.get(word, word)

    def tokens(self, text: str) -> list[str]:
        """Lower-case words, singular, phrases joined, synonyms mapped, stopwords and numbers
        dropped; in order."""
        words = [singular(w) for w in re.findall(r"[a-z0-9]+", text.lower())]
        out: list[str] = []
        i = 0
        while i < len(words):
            for phrase, token in self.phrases:
                if tuple(words[i:i + len(phrase)]) == phrase:
                    out.extend(token)
                    i += len(phrase)
                    break
            else:
                w = self.synonyms.get(words[i], words[i])
                if w not in self.stopwords and not w.isdigit():
                    out.append(w)
                i += 1
        return out

    def head(self, text: str) -> str | None:
        """The head noun: the last word before a preposition ("drum of oil", "laptop on
        table", "vase with rose"), else the last word; phrases count as one word."""
        words = re.findall(r"[a-z0-9]+", text.lower())
        cut = next((i for i, w in enumerate(words) if i > 0 and w in PREPOSITIONS), None)
        if cut is not None:
            whole = self.tokens(text)
            before = self.tokens(" ".join(words[:cut]))
            # a phrase across the preposition ("chest of drawers") is one head
            if before and not (len(whole) < len(before) + 1 and whole[-1] not in before):
                return before[-1]
        toks = self.tokens(text)
        return toks[-1] if toks else None


PREPOSITIONS = frozenset({"of", "on", "with", "for", "in", "at", "from"})
_IRREGULAR = {"clothes": "clothes", "shelves": "shelf", "knives": "knife", "leaves": "leaf",
              "people": "person", "children": "child", "women": "woman", "men": "man",
              "feet": "foot", "teeth": "tooth", "mice": "mouse", "geese": "goose", "dice": "die"}
_KEEP_S = ("ss", "us", "is", "ous", "ics")


def singular(word: str) -> str:
    """A plain-English singular, good enough for furniture names."""
    if word in _IRREGULAR:
        return _IRREGULAR[word]
    if len(word) <= 3 or word.endswith(_KEEP_S) or not word.endswith("s"):
        return word
    if word.endswith("ies") and len(word) > 4:
        return word[:-3] + "y"
    if word.endswith(("ches", "shes", "xes", "sses", "zes")):
        return word[:-2]
    return word[:-1]


@functools.cache
def load_vocabulary(path: Path = VOCAB_FILE) -> Vocabulary:
    data = yaml.safe_load(path.read_text(encoding="utf-8")) or {}
    for key in ("phrases", "synonyms", "stopwords", "tag_noise", "modifiers"):
        if key not in data:
            raise ValueError(f"{path}: missing key {key!r}")
    for key in ("stopwords", "tag_noise", "modifiers", "generic_tags", "any_pose", "any_yaw",
                "any_pose_factories"):
        odd = [w for w in data.get(key, []) if not isinstance(w, str)]
        if odd:  # YAML reads a bare on/off/yes/no as a boolean
            raise ValueError(f"{path}: {key}: quote {odd}: not words")
    fallbacks = data.get("fallback_unless", {}) or {}
    if not all(isinstance(k, str) and isinstance(v, list) and all(isinstance(w, str) for w in v)
               for k, v in fallbacks.items()):
        raise ValueError(f"{path}: fallback_unless: head noun -> a list of words (quoted)")
    names = data.get("model_names", {}) or {}
    if not all(isinstance(k, str) and isinstance(v, str) for k, v in names.items()):
        raise ValueError(f"{path}: model_names: asset id -> name, both strings")
    words = re.compile(r"[a-z0-9]+")
    synonyms = {singular(k): singular(str(v)) for k, v in data["synonyms"].items()}
    phrases = sorted(((tuple(singular(w) for w in words.findall(k.lower())),
                       tuple(singular(w) for w in words.findall(str(v).lower())))
                      for k, v in data["phrases"].items()), key=lambda p: (-len(p[0]), p))
    return Vocabulary(phrases=tuple(phrases), synonyms=synonyms,
                      stopwords=frozenset(data["stopwords"]),
                      tag_noise=frozenset(t.lower() for t in data["tag_noise"]),
                      modifiers=frozenset(singular(w) for w in data["modifiers"]),
                      generic_tags=frozenset(singular(w) for w in data.get("generic_tags", [])),
                      model_names=dict(names),
                      any_pose=frozenset(singular(w) for w in data.get("any_pose", [])),
                      any_yaw=frozenset(singular(w) for w in data.get("any_yaw", [])),
                      any_pose_factories=frozenset(data.get("any_pose_factories", [])),
                      fallback_unless={singular(k): frozenset(singular(w) for w in v)
                                      for k, v in fallbacks.items()})


# ----- the text index --------------------------------------------------------------------


@dataclass(frozen=True)
class _Doc:
    name: frozenset[str]
    name_tokens: tuple[str, ...]
    tags: frozenset[str]
    category: frozenset[str]
    # the words of its one-word tags: a tag that says what kind of thing it is ("Clothes" on
    # a "Rack"); a tag of several words names what else the model may be ("water bottle",
    # "wine bottle" on Infinigen's bottle), which does not qualify it
    kinds: frozenset[str] = frozenset()


class TextIndex:
    """Model texts as token sets, with document frequencies over names and tags."""

    def __init__(self, models: Sequence[AssetRecord], vocab: Vocabulary) -> None:
        self.vocab = vocab
        self.docs = []
        for m in models:
            name = tuple(vocab.tokens(vocab.model_name(m)))
            own = [vocab.tokens(tag) for tag in m.tags
                   if tag.strip().lower() not in vocab.tag_noise]
            tags = frozenset(t for words in own for t in words)
            kinds = frozenset(words[0] for words in own if len(words) == 1)
            self.docs.append(_Doc(frozenset(name), name, tags,
                                  frozenset(vocab.tokens(m.category)), kinds))
        df: dict[str, int] = {}
        self.postings: dict[str, set[int]] = {}
        for i, d in enumerate(self.docs):
            for t in d.name | d.tags:
                df[t] = df.get(t, 0) + 1
            for t in d.name | d.tags | d.category:
                self.postings.setdefault(t, set()).add(i)
        self.name_words = frozenset(t for d in self.docs for t in d.name)
        self.position = {m.asset_id: i for i, m in enumerate(models)}
        n = max(len(self.docs), 1)
        self._idf = {t: math.log(1 + n / (c + 0.5)) for t, c in df.items()}
        self._idf_unknown = math.log(1 + n / 0.5)

    def idf(self, token: str) -> float:
        return self._idf.get(token, self._idf_unknown)

    def query_weights(self, text: str) -> tuple[dict[str, float], str | None]:
        toks = self.vocab.tokens(text)
        head = self.vocab.head(text)
        weights: dict[str, float] = {}
        for t in toks:
            role = HEAD_WEIGHT if t == head else (
                MODIFIER_WEIGHT if t in self.vocab.modifiers else 1.0)
            weights[t] = max(weights.get(t, 0.0), role * self.idf(t))
        return weights, head

    def companions(self, text: str) -> frozenset[str]:
        """Things a type says come with it ("kitchen island with stools"): the words after
        "with" that name models of their own. A model without them scores half; parts no
        model is named after (a lamp's shade, a cup's lid) do not count."""
        words = re.findall(r"[a-z0-9]+", text.lower())
        if "with" not in words[1:]:
            return frozenset()
        after = " ".join(words[words.index("with", 1) + 1:])
        return frozenset(t for t in self.vocab.tokens(after) if t in self.name_words)

    def score(self, weights: dict[str, float], head: str | None, i: int,
              companions: frozenset[str] = frozenset()) -> float:
        """Text score of model i for a query, in [0, 1]."""
        if not weights:
            return 0.0
        doc = self.docs[i]
        got = 0.0
        for t, w in weights.items():
            got += w * max((FIELD_WEIGHTS[f] for f, toks in
                            (("name", doc.name), ("tags", doc.tags), ("category", doc.category))
                            if t in toks), default=0.0)
        recall = got / sum(weights.values())
        name_w = [self.idf(t) * (MODIFIER_WEIGHT if t in self.vocab.modifiers else 1.0)
                  for t in doc.name_tokens]
        hit_w = [w for t, w in zip(doc.name_tokens, name_w, strict=True) if t in weights]
        precision = sum(hit_w) / sum(name_w) if name_w else 0.0
        text = RECALL_SHARE * recall + (1 - RECALL_SHARE) * precision
        if head is not None and head not in doc.name and head not in doc.tags:
            text *= NO_HEAD_FACTOR
        if self._conflict(weights, head, doc):
            text *= CONFLICT_FACTOR
        if any(t not in doc.name and t not in doc.tags for t in companions):
            text *= NO_HEAD_FACTOR
        return text

    def _conflict(self, weights: dict[str, float], head: str | None, doc: _Doc) -> bool:
        mods = self.vocab.modifiers
        # a tag that says what kind of thing it is ("Clothes" on a "Rack") qualifies it too
        kinds = [t for t in sorted(doc.kinds) if t not in self.vocab.generic_tags]
        doc_extra = [t for t in (*doc.name_tokens, *kinds) if t not in weights and t not in mods]
        query_extra = [t for t in weights if t != head and t not in mods
                       and t not in doc.name and t not in doc.tags]
        return bool(doc_extra) and bool(query_extra)


# ----- size and placement -----------------------------------------------------------------


def _log_range(lo: float, hi: float, m: float) -> tuple[float, float]:
    return math.log(max(lo, MIN_SIDE_M) / max(m, MIN_SIDE_M)), \
        math.log(max(hi, MIN_SIDE_M) / max(m, MIN_SIDE_M))


def size_factor(size_cm: SizeRangeCm, dims_m: tuple[float, float, float],
                max_stretch: float) -> float:
    """How well a model of these dimensions can be scaled into the catalogue's size ranges:
    1 for the right proportions at about the real size, falling with the distortion needed
    and with scaling far from the model's own size. A side thin on both the model and the
    catalogue (a rug's height, a picture's depth) does not count; a side thin on one of them
    only does (a lying book's 2 cm would have to become a standing book's 28)."""
    ranges = [r for r in (size_cm.width, size_cm.height, size_cm.depth)]
    intervals = [_log_range(lo / 100, hi / 100, m) for (lo, hi), m in zip(ranges, dims_m,
                                                                           strict=True)]
    stiff = [iv for (lo, _), m, iv in zip(ranges, dims_m, intervals, strict=True)
             if lo / 100 >= THIN_M or m >= THIN_M]
    use = stiff or intervals
    top_lo = max(a for a, _ in use)
    low_hi = min(b for _, b in use)
    distortion = max(0.0, top_lo - low_hi)
    if distortion > 0:
        scale = (top_lo + low_hi) / 2
    else:  # any uniform scale in [top_lo, low_hi] fits: the one nearest the real size
        scale = min(max(0.0, top_lo), low_hi)
    excess = max(0.0, distortion - math.log(max_stretch))
    far = max(0.0, abs(scale) - NATIVE_SCALE_SLACK)
    return math.exp(-DISTORTION_COST * distortion - EXCESS_COST * excess - SCALE_COST * far)


def placement_kind(placement: str) -> str:
    return "floor" if placement.startswith("floor") else placement


def placement_factor(entry: CatalogueObject, model: AssetRecord) -> float:
    if model.door_or_window or model.placement == "opening":
        return 0.0
    return PLACEMENT_FACTORS[placement_kind(entry.placement)].get(model.placement, 0.0)


def fit_size(dims_m: tuple[float, float, float], target: tuple[float, float, float],
             max_stretch: float) -> tuple[float, float, float]:
    """The size a model takes for an object drawn at `target`: inside the target box on every
    side, the model's proportions changed by at most `max_stretch` between any two sides that
    are not thin (those take the target's)."""
    logs = [math.log(t / m) for t, m in zip(target, dims_m, strict=True)]
    stiff = [i for i in range(3) if target[i] >= THIN_M and dims_m[i] >= THIN_M]
    if stiff:
        floor = min(logs[i] for i in stiff)
        cap = floor + math.log(max_stretch)
        for i in stiff:
            logs[i] = min(logs[i], cap)
    return tuple(round(m * math.exp(s), 5) for m, s in zip(dims_m, logs, strict=True))  # type: ignore[return-value]


def stretch_of(dims_m: tuple[float, float, float], size: tuple[float, float, float]) -> float:
    """The largest ratio between the per-side scales of two non-thin sides."""
    scales = [s / m for s, m in zip(size, dims_m, strict=True) if s >= THIN_M and m >= THIN_M]
    return max(scales) / min(scales) if len(scales) > 1 else 1.0


# ----- the table ------------------------------------------------------------------------


def rank(entry: CatalogueObject, models: Sequence[AssetRecord], index: TextIndex,
         max_stretch: float) -> list[Match]:
    """Every model with a positive score for one catalogue object, best first (ties by id)."""
    weights, head = index.query_weights(entry.type)
    companions = index.companions(entry.type)
    out = []
    candidates = set().union(*(index.postings.get(t, set()) for t in weights))
    for i in sorted(candidates):
        m = models[i]
        pf = placement_factor(entry, m)
        if pf == 0.0:
            continue
        text = index.score(weights, head, i, companions)
        if text == 0.0:
            continue
        own = (m.width_m, m.height_m, m.depth_m)
        poses = index.vocab.poses(head, m.factory)
        # the pose that fits best; the library's own on a tie
        sf, axes = max(((size_factor(entry.size_cm, turned_dims(own, a), max_stretch), -k, a)
                        for k, a in enumerate(poses)))[::2]
        doc = index.docs[i]
        hits = frozenset(t for t in weights if t not in index.vocab.modifiers
                         and (t in doc.name or t in doc.tags))
        out.append(Match(m.asset_id, m.library, m.name, round(text * sf * pf, 6),
                         round(text, 6), round(sf, 6), pf, turned_dims(own, axes), axes,
                         hits))
    out.sort(key=lambda x: (-x.score, x.asset_id))
    return out


def text_index(models: Sequence[AssetRecord], context_words: Iterable[str],
               vocab: Vocabulary | None = None) -> tuple[list[AssetRecord], TextIndex]:
    """The models in asset order and their text index."""
    base = vocab or load_vocabulary()
    usable = sorted(models, key=lambda m: m.asset_id)
    # a place word that also names models ("clothes" of a clothing store) still says what
    # a thing is: only the others weigh little
    named = {t for m in usable for t in base.tokens(base.model_name(m))}
    vocab = base.with_modifiers(
        t for w in context_words for t in re.findall(r"[a-z0-9]+", w.lower())
        if base.canonical(t) not in named)
    return usable, TextIndex(usable, vocab)


def good_matches(ranked: Sequence[Match], threshold: float,
                 variety: float = 1.0) -> tuple[Match, ...]:
    """The good matches of a ranked list: every model scoring at least `threshold` and at
    least `variety` times the best one's score (1: the best alone, one look per type) that
    has every word of the query the best one has (modifiers aside: where a "Baby bottle"
    matches, a plain "Bottle" does not draw the baby bottle), best first, at most MAX_GOOD."""
    if not ranked or ranked[0].score < threshold:
        return ()
    if variety >= 1.0:
        return (ranked[0],)
    floor = max(threshold, ranked[0].score * variety)
    words = ranked[0].hits
    return tuple(m for m in ranked if m.score >= floor - 1e-12 and words <= m.hits)[:MAX_GOOD]


def fallback_queries(type_: str, vocab: Vocabulary,
                     places: Iterable[str] = ()) -> list[tuple[str, bool]]:
    """What a type without a good match of its own is matched as next, in order, each with
    whether only plain models may draw it (`plain`):
    - without the place its name starts with ("storage room fire extinguisher": a fire
      extinguisher; `places`: the scene and room type names), by the same rules;
    - its head noun alone ("apple crate": a crate), by plain models only, unless the type
      has a preposition.
    Neither when its head is in the vocabulary's `fallback_unless` with "*" or with a word the
    type has (a "sports trophy cup" is no cup a library draws)."""
    out: list[tuple[str, bool]] = []
    low = " ".join(re.findall(r"[a-z0-9'-]+", type_.lower()))
    for place in sorted({p.lower() for p in places}, key=lambda p: (-len(p), p)):
        rest = low[len(place):].strip()
        if low.startswith(place + " ") and vocab.tokens(rest):
            out.append((rest, False))
            break
    head = vocab.head(type_)
    unless = vocab.fallback_unless.get(head or "", frozenset())
    if head is None or "*" in unless or unless & set(vocab.tokens(type_)):
        return []  # the head's models do not draw what these words name, by any route
    words = re.findall(r"[a-z0-9]+", type_.lower())
    # a type with a preposition ("mug with pens", "island with stools") says more than its
    # head: it keeps the place rule only
    if vocab.tokens(type_) != [head] and not PREPOSITIONS & set(words[1:]):
        out.append((head, True))
    return out


def plain(match: Match, type_: str, index: TextIndex) -> bool:
    """The model says nothing the type does not: every word of its name and of its one-word
    kind tags is one of the type's, a modifier or a generic tag (a "Crate" for an "apple
    crate", not a "Clothes rack" for a "dvd wall rack")."""
    vocab = index.vocab
    words = set(vocab.tokens(type_))
    doc = index.docs[index.position[match.asset_id]]
    said = set(doc.name_tokens) | {t for t in doc.kinds if t not in vocab.generic_tags}
    return all(t in words or t in vocab.modifiers for t in said)


def entry_matches(entry: CatalogueObject, usable: Sequence[AssetRecord], index: TextIndex,
                  threshold: float, max_stretch: float, variety: float = 1.0,
                  places: Iterable[str] = ()) -> tuple[tuple[Match, ...], str | None]:
    """A catalogue object's good matches (`good_matches`), and the query that found them when
    it is not the type itself (`fallback_queries`; None: the type's own)."""
    good = good_matches(rank(entry, usable, index, max_stretch), threshold, variety)
    if good:
        return good, None
    for query, only_plain in fallback_queries(entry.type, index.vocab, places):
        ranked = rank(entry.model_copy(update={"type": query}), usable, index, max_stretch)
        if only_plain:
            ranked = [m for m in ranked if plain(m, entry.type, index)]
        good = good_matches(ranked, threshold, variety)
        if good:
            return good, query
    return (), None


def candidate_table(entries: Iterable[CatalogueObject], models: Sequence[AssetRecord],
                    context_words: Iterable[str], threshold: float, max_stretch: float,
                    variety: float = 1.0, vocab: Vocabulary | None = None,
                    places: Iterable[str] = (), fallbacks: dict[str, str] | None = None,
                    ) -> dict[str, tuple[Match, ...]]:
    """Catalogue type -> its good matches (`good_matches`), best first; () for none; a type
    without good matches of its own takes those of its fallbacks (`fallback_queries`), and
    `fallbacks` (if given) gets type -> the query that found them.
    `context_words`: words that say where a thing is (room and scene type names)."""
    usable, index = text_index(models, context_words, vocab)
    places = tuple(places)
    table: dict[str, tuple[Match, ...]] = {}
    for entry in sorted(entries, key=lambda e: e.type):
        if entry.type in table:
            continue
        table[entry.type], query = entry_matches(entry, usable, index, threshold,
                                                 max_stretch, variety, places)
        if query is not None and fallbacks is not None:
            fallbacks[entry.type] = query
    return table


def match_table(entries: Iterable[CatalogueObject], models: Sequence[AssetRecord],
                context_words: Iterable[str], threshold: float, max_stretch: float,
                vocab: Vocabulary | None = None) -> dict[str, Match | None]:
    """Catalogue type -> its best model when that scores at least `threshold`, else None.
    `context_words`: words that say where a thing is (room and scene type names)."""
    good = candidate_table(entries, models, context_words, threshold, max_stretch, 1.0, vocab)
    return {t: (ms[0] if ms else None) for t, ms in good.items()}


def name_looks(name: str, good: Sequence[Match], per_name: int) -> tuple[Match, ...]:
    """A display name's own share of a type's good matches: the `per_name` models whose hash
    with the name ranks highest (rendezvous hashing). Each name gets its own subset, spread
    evenly over the good models whatever other names there are (no run-wide table, so any
    house, on any worker, draws it alike), and more good models mean fewer names sharing one."""
    if len(good) <= per_name:
        return tuple(good)
    ranked = sorted(good, key=lambda m: (-_name_hash(name, m.asset_id), m.asset_id))
    return tuple(ranked[:per_name])


def _name_hash(name: str, asset_id: str) -> int:
    digest = hashlib.blake2b(f"{name}\0{asset_id}".encode(), digest_size=8).digest()
    return int.from_bytes(digest, "big")


# ----- what layout uses --------------------------------------------------------------------


@dataclass
class Matcher:
    """The run's match table and the library its models come from."""

    table: dict[str, Match | None]
    library: ModelLibrary | None
    max_stretch: float
    openings: bool = False  # doors and windows get library models
    # objects outside the catalogue (the layout planner's, layout.planner: llm) are matched
    # when first seen, by the same score and threshold
    threshold: float = float("inf")  # none (the library is off)
    context: tuple[str, ...] = ()
    # catalogue type -> its good matches, best first (layout.match.variety); a type missing
    # here has only its best (`table`)
    good: dict[str, tuple[Match, ...]] = field(default_factory=dict)
    variety: float = 1.0
    models_per_name: int = 1  # of the good matches, how many one display name draws
    places: tuple[str, ...] = ()  # scene and room type names (`fallback_queries`)
    # catalogue type -> the fallback query its good matches came from (`fallback_queries`)
    fallbacks: dict[str, str] = field(default_factory=dict)
    small_models_per_name: int = 1  # the same for a type on surfaces (`_is_small` in select)
    _open: dict[str, tuple[Match, ...]] = field(default_factory=dict, repr=False)
    _index: tuple[list[AssetRecord], TextIndex] | None = field(default=None, repr=False)
    _looks: dict[tuple[str, str], tuple[Match, ...]] = field(default_factory=dict, repr=False)

    def match(self, entry: CatalogueObject) -> Match | None:
        """The type's best match, or None (what the selection and the statistics ask)."""
        good = self.candidates(entry)
        return good[0] if good else None

    def candidates(self, entry: CatalogueObject) -> tuple[Match, ...]:
        """The type's good matches, best first (none: ())."""
        if entry.type in self.good:
            return self.good[entry.type]
        if entry.type in self.table or self.library is None or not self.library.models:
            best = self.table.get(entry.type)
            return (best,) if best is not None else ()
        key = entry.model_dump_json()
        if key not in self._open:
            if self._index is None:
                self._index = text_index(self.library.models, self.context)
            self._open[key] = entry_matches(entry, self._index[0], self._index[1],
                                            self.threshold, self.max_stretch, self.variety,
                                            self.places)[0]
        return self._open[key]

    def looks(self, entry: CatalogueObject, name: str) -> tuple[Match, ...]:
        """The good matches an object of this type and display name may wear (`name_looks`)."""
        key = (entry.model_dump_json() if entry.type not in self.good else entry.type, name)
        if key not in self._looks:
            per = self.small_models_per_name if entry.placement == "on_surface" else \
                self.models_per_name
            self._looks[key] = name_looks(name, self.candidates(entry), per)
        return self._looks[key]

    def choose(self, entry: CatalogueObject, name: str, seed: int) -> Match | None:
        """The model one object wears: one of its name's looks, by the object's seed."""
        looks = self.looks(entry, name)
        return looks[seed % len(looks)] if looks else None


def context_words(catalogue: Catalogue) -> list[str]:
    """Words of the scene and room type names that are not the head noun of any catalogue
    type: a "bedroom floor lamp" is a floor lamp, but "closet" in "walk-in closet" stays a
    closet."""
    vocab = load_vocabulary()
    heads = {vocab.head(o.type) for s in catalogue.scene_types()
             for o in catalogue.scene(s).objects}
    names = set(catalogue.scene_types())
    names |= {r for s in catalogue.scene_types() for r in catalogue.scene(s).rooms}
    words = {w for n in names for w in re.findall(r"[a-z0-9]+", n.lower())}
    return sorted(w for w in words if vocab.canonical(w) not in heads)


def build_matcher(library: ModelLibrary | None, catalogue: Catalogue,
                  params: MatchParams) -> Matcher:
    entries = [o for s in catalogue.scene_types() for o in catalogue.scene(s).objects]
    if library is None or not params.enabled:
        return Matcher({e.type: None for e in entries}, library, params.max_stretch)
    context = context_words(catalogue)
    places = place_names(catalogue)
    fallbacks: dict[str, str] = {}
    good = candidate_table(entries, library.models, context, params.threshold,
                           params.max_stretch, params.variety, places=places,
                           fallbacks=fallbacks)
    table = {t: (ms[0] if ms else None) for t, ms in good.items()}
    return Matcher(table, library, params.max_stretch, params.openings, params.threshold,
                   tuple(context), good, params.variety, params.models_per_name, places,
                   fallbacks, params.small_models_per_name)


def place_names(catalogue: Catalogue) -> tuple[str, ...]:
    """The catalogue's scene and room type names, sorted."""
    names = set(catalogue.scene_types())
    names |= {r for s in catalogue.scene_types() for r in catalogue.scene(s).rooms}
    return tuple(sorted(names))


def load_matcher(assets_dir: str, params: MatchParams) -> Matcher:
    """The matcher of a run, computed once per process (it depends only on the catalogue, the
    index and these params)."""
    return _load_matcher(assets_dir, params.model_dump_json())


@functools.lru_cache(maxsize=4)
def _load_matcher(assets_dir: str, params_json: str) -> Matcher:
    from pipeline.scene.catalogue import load_catalogue

    params = MatchParams.model_validate_json(params_json)
    return build_matcher(open_library(Path(assets_dir)), load_catalogue(), params)


# ----- doors and windows ------------------------------------------------------------------


NOT_RECTANGULAR = frozenset({"triangle", "round", "rounded", "arched", "half", "turn"})


def opening_candidates(library: ModelLibrary | None, kind: str) -> list[AssetRecord]:
    """The library's models for an opening: door frames for doors (the opening stays open, as
    the agent walks through it), rectangular windows for windows (the holes are rectangles);
    by id; worked out once per process and kind."""
    if library is None:
        return []
    key = f"opening_candidates/{kind}"
    if key not in library.derived:
        library.derived[key] = _opening_candidates(library, kind)
    return list(library.derived[key])  # type: ignore[call-overload]


def _opening_candidates(library: ModelLibrary, kind: str) -> list[AssetRecord]:
    vocab = load_vocabulary()
    out = []
    for m in library.models:
        if not m.door_or_window:
            continue
        words = set(vocab.tokens(m.name))
        if words & NOT_RECTANGULAR:
            continue
        if kind == "door" and {"door", "frame"} <= words:
            out.append(m)
        elif kind == "window" and "window" in words and "door" not in words:
            out.append(m)
    return sorted(out, key=lambda m: m.asset_id)


def pick_opening_model(candidates: Sequence[AssetRecord], width_m: float, height_m: float,
                       max_stretch: float) -> AssetRecord | None:
    """The candidate whose width-to-height proportion is nearest the opening's, if within
    the stretch bound (ties by id). Depth does not count: it takes the wall's thickness."""
    best, best_d = None, math.inf
    for m in candidates:
        d = abs(math.log((width_m / height_m) / (m.width_m / m.height_m)))
        if d <= math.log(max_stretch) + 1e-9 and d < best_d - 1e-12:
            best, best_d = m, d
    return best


def _door_frames(library: ModelLibrary | None) -> list[AssetRecord]:
    """The door frame candidates, each sized as its clear passage (once per process)."""
    if library is None:
        return []
    if "door_frames" not in library.derived:
        library.derived["door_frames"] = [
            m.model_copy(update={"width_m": p.width, "height_m": p.top})
            for m in opening_candidates(library, "door")
            if (p := library.passage(m.asset_id)) is not None]
    return library.derived["door_frames"]  # type: ignore[return-value]


def with_opening_models(house: House, library: ModelLibrary | None, max_stretch: float,
                        body: Body | None = None) -> House:
    """The house with a door frame in every door and a window model in every window whose
    proportions allow one (the others stay bare holes). A frame's proportions are those of its
    clear passage, which is fitted to the door's hole (pipeline/scene/library.py door_frame_mesh). A
    window the agent can walk through (`body`: its sill at most step_over, its top at least the
    agent's height; the grid cuts it out as it does a door) keeps no model."""
    frames = _door_frames(library)
    windows = opening_candidates(library, "window")
    doors = []
    for d in house.doors:
        m = pick_opening_model(frames, d.width_m, d.height_m, max_stretch)
        doors.append(d.model_copy(update={"asset_id": m.asset_id if m else None,
                                          "asset_library": m.library if m else None}))
    wins = []
    for w in house.windows:
        walkable = body is not None and w.sill_m <= body.step_over_m \
            and w.top_m >= body.agent_height_m
        m = None if walkable else pick_opening_model(windows, w.width_m, w.top_m - w.sill_m,
                                                     max_stretch)
        wins.append(w.model_copy(update={"asset_id": m.asset_id if m else None,
                                         "asset_library": m.library if m else None}))
    return house.model_copy(update={"doors": doors, "windows": wins})
