"""Free-text attribute values -> the layout's knobs (room count, room size, style, materials,
colours, named objects), by matching against the vocabularies in prompts/layout/knobs.yaml and the
catalogue's keyword map and object types. A value nothing matches is kept, never an error."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any, Literal

import yaml

from pipeline.layout.effects import (
    Effects,
    ValueEffect,
    catalogue_types,
    entry_for,
    house_effects,
    matching_rules,
    resolve_object,
    whole_words,
)
from pipeline.paths import PROMPTS_DIR
from schemas.description import Attribute

RoomSize = Literal["small", "medium", "large"]
KNOBS_FILE = PROMPTS_DIR / "layout" / "knobs.yaml"


@dataclass(frozen=True)
class LayoutKnobs:
    n_rooms: int | None = None  # None: the floor plan draws it
    room_size: RoomSize | None = None
    style: str | None = None  # a style name from the catalogue's modifier pools
    materials: list[str] = field(default_factory=list)  # material names from the pools
    colors: list[str] = field(default_factory=list)  # colour names from the pools
    named_objects: list[str] = field(default_factory=list)  # the scene's catalogue base types
    unmatched: list[Attribute] = field(default_factory=list)  # values no knob took
    # entries of named objects from other scene types (a grand piano asked of a bakery)
    borrowed: list[Any] = field(default_factory=list)
    floor: str | None = None  # every room's floor material
    wall_finish: str | None = None  # every room's wall finish ("exposed brick")
    accent_styles: list[str] = field(default_factory=list)  # the other values' styles
    effects: Effects = field(default_factory=Effects)  # windows, light, layout features
    values: list[ValueEffect] = field(default_factory=list)  # per value: what it asks


@dataclass(frozen=True)
class Vocabulary:
    room_counts: dict[str, int]
    room_sizes: dict[str, RoomSize]
    room_size_factors: dict[RoomSize, float]  # scales the mean room area
    count_attributes: frozenset[str]
    size_attributes: frozenset[str]
    object_attributes: frozenset[str]
    style_priority: tuple[str, ...]
    object_separators: tuple[str, ...]
    object_fillers: frozenset[str]


@lru_cache(maxsize=4)
def load_vocabulary(path: Path = KNOBS_FILE) -> Vocabulary:
    try:
        data = yaml.safe_load(path.read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f"{path}: cannot read the knob vocabulary: {exc}") from None
    try:
        sizes = {str(k).lower(): v for k, v in data["room_sizes"].items()}
        for word, size in sizes.items():
            if size not in ("small", "medium", "large"):
                raise ValueError(f"room_sizes.{word}: must be small, medium or large, got {size}")
        counts = {str(k).lower(): int(v) for k, v in data["room_counts"].items()}
        for word, n in counts.items():
            if n < 1:
                raise ValueError(f"room_counts.{word}: must be at least 1, got {n}")
        factors = {k: float(v) for k, v in data["room_size_factors"].items()}
        if set(factors) != {"small", "medium", "large"} or min(factors.values()) <= 0:
            raise ValueError(f"room_size_factors: need positive small, medium, large: {factors}")
        return Vocabulary(
            room_counts=counts,
            room_sizes=sizes,
            room_size_factors=factors,
            count_attributes=frozenset(a.lower() for a in data["count_attributes"]),
            size_attributes=frozenset(a.lower() for a in data["size_attributes"]),
            object_attributes=frozenset(a.lower() for a in data["object_attributes"]),
            style_priority=tuple(a.lower() for a in data["style_priority"]),
            object_separators=tuple(data["object_separators"]),
            object_fillers=frozenset(w.lower() for w in data["object_fillers"]),
        )
    except KeyError as exc:
        raise ValueError(f"{path}: missing key {exc.args[0]!r}") from None
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None


# --- text matching ---------------------------------------------------------------------------


def _norm(text: str) -> str:
    return " ".join(re.findall(r"[a-z0-9]+(?:[-'][a-z0-9]+)*", text.lower()))


def _find(phrase: str, text: str) -> int:
    """Position of `phrase` as whole words in normalised `text`, or -1."""
    match = whole_words(phrase).search(text)
    return match.start() if match else -1


def _matches(vocab: dict[str, Any], text: str) -> list[tuple[int, str]]:
    """(position, key) of every vocabulary key found in `text`; a key inside a longer match at
    the same place is dropped ("moderately sized" hides "sized")."""
    found: list[tuple[int, int, str]] = []
    for key in vocab:
        pos = _find(_norm(key), text)
        if pos >= 0:
            found.append((pos, pos + len(_norm(key)), key))
    found.sort(key=lambda f: (f[0], -(f[1] - f[0]), f[2]))
    kept: list[tuple[int, str]] = []
    end = -1
    for start, stop, key in found:
        if start >= end:
            kept.append((start, key))
            end = stop
    return kept


def singular(word: str) -> str:
    """A plain English singular of one word: chairs -> chair, shelves -> shelf, boxes -> box."""
    if len(word) <= 3 or word.endswith(("ss", "us", "is")) or word in ("series", "species"):
        return word
    if word.endswith("ies"):
        return word[:-3] + "y"
    if word.endswith("ves") and word not in ("eaves",):
        return word[:-3] + ("fe" if word.endswith("ives") else "f")
    if word.endswith(("ches", "shes", "sses", "xes", "zes")):
        return word[:-2]
    if word.endswith("oes"):
        return word[:-2]
    if word.endswith("s"):
        return word[:-1]
    return word


def singular_phrase(phrase: str) -> str:
    words = _norm(phrase).split()
    return " ".join([*words[:-1], singular(words[-1])]) if words else ""


# --- the knobs -------------------------------------------------------------------------------


def room_count(value: str, vocab: Vocabulary) -> int | None:
    """The largest count the text suggests: "an open space with a small side room" is 2, "a
    large main hall and two side rooms" is 3."""
    text = _norm(value)
    counts = [int(d) for d in re.findall(r"\b(\d{1,2})\b", text) if int(d) >= 1]
    counts += [vocab.room_counts[key] for _, key in _matches(vocab.room_counts, text)]
    return max(counts) if counts else None


def room_size(value: str, vocab: Vocabulary) -> RoomSize | None:
    found = _matches(vocab.room_sizes, _norm(value))
    return vocab.room_sizes[found[0][1]] if found else None


def _get(entry: Any, name: str) -> Any:
    if isinstance(entry, dict):
        return entry.get(name)
    return getattr(entry, name, None)


def _names(pool: Any) -> list[str]:
    if pool is None:
        return []
    return list(pool.keys()) if isinstance(pool, dict) else [_get(p, "name") for p in pool]


@dataclass
class _StyleHits:
    style: str | None = None
    materials: list[str] = field(default_factory=list)
    colors: list[str] = field(default_factory=list)


def _style_hits(value: str, modifiers: Any) -> _StyleHits:
    """Styles, materials and colours a value suggests: through the keyword map, and by naming a
    style, material or colour of the pools directly."""
    text = _norm(value)
    hits = _StyleHits()
    keyword_map = _get(modifiers, "keyword_map") or {}
    for _, key in _matches(keyword_map, text):
        entry = keyword_map[key]
        hits.style = hits.style or _get(entry, "style")
        hits.materials += list(_get(entry, "materials") or [])
        hits.colors += list(_get(entry, "colors") or [])
    styles = {name: name for name in _names(_get(modifiers, "styles"))}
    for _, name in _matches(styles, text):
        hits.style = hits.style or name
    materials = {name: name for name in _names(_get(modifiers, "materials"))}
    hits.materials += [name for _, name in _matches(materials, text)]
    colors = {name: name for name in _names(_get(modifiers, "colors"))}
    hits.colors += [name for _, name in _matches(colors, text)]
    return hits


def split_objects(value: str, vocab: Vocabulary) -> list[str]:
    text = f" {value.lower()} "
    for sep in vocab.object_separators:
        text = text.replace(sep, "|")
    items = []
    for raw in text.split("|"):
        words = _norm(raw).split()
        while words and words[0] in vocab.object_fillers:
            words.pop(0)
        if words:
            items.append(" ".join(words))
    return items


def match_object(item: str, types: list[str]) -> str | None:
    """The catalogue type an object phrase names: the same type (up to plurals), else the longest
    type the phrase contains ("ergonomic office chairs" -> "office chair"), else the shortest type
    whose head noun the phrase is ("computers" -> "desktop computer"), else the shortest type
    that mentions it ("servers" -> "server rack")."""
    item_s = singular_phrase(item)
    by_singular = _singular_index(tuple(sorted(types)))
    if item_s in by_singular:
        return by_singular[item_s]
    # the substring test first: it is cheap and the word-boundary regex is not
    contained = [t for s, t in by_singular.items() if s and s in item_s and _find(s, item_s) >= 0]
    if contained:
        return max(contained, key=lambda t: (len(t), t))
    headed = [t for s, t in by_singular.items() if s.endswith(" " + item_s)]
    if headed:
        return min(headed, key=lambda t: (len(t), t))
    mentioned = [t for s, t in by_singular.items() if item_s in s and _find(item_s, s) >= 0]
    if mentioned:
        return min(mentioned, key=lambda t: (len(t), t))
    return None


@lru_cache(maxsize=256)
def _singular_index(types: tuple[str, ...]) -> dict[str, str]:
    return {singular_phrase(t): t for t in types}


_HEAD_CUTS = (" of ", " for ", " on ", " along ", " by ", " in ", " with ", " over ", " above ",
              " from ", " against ", " hanging ", " leaning ", " filled ", " overlooking ",
              " facing ", " playing ", " lined ", " beneath ", " under ")
_GROUP_WORDS = frozenset({"row", "rows", "collection", "set", "sets", "pair", "group", "line",
                          "lines", "wall", "bank", "stack", "stacks", "pile", "piles"})


def object_phrases(item: str) -> list[tuple[str, bool]]:
    """The phrases an object item may name a type by, most specific first, each with whether the
    whole catalogue may answer it (False: only the scene's own types): the item; its head before
    "of", "for", "along" ... (the tail for "rows of chairs", the head without its group word for
    "sofa sets"); then the head without its leading words ("leather armchairs" -> "armchairs"),
    single words of it only within the scene unless the word is the whole head."""
    text = f" {_norm(item)} "
    cut = min((text.find(c) for c in _HEAD_CUTS if text.find(c) > 0), default=-1)
    head, tail = (text[:cut], text[cut:]) if cut > 0 else (text, "")
    words = head.split()
    out = [(_norm(item), True)]
    if words and words[-1] in _GROUP_WORDS:
        if tail.startswith(" of "):
            out.append((tail[4:].strip(), True))
        words = words[:-1]
    out += [(" ".join(words[i:]), len(words) - i > 1 or len(words) == 1)
            for i in range(len(words))]
    seen: set[str] = set()
    kept = []
    for phrase, anywhere in out:
        if phrase and phrase not in seen:
            seen.add(phrase)
            kept.append((phrase, anywhere))
    return kept


def match_item(item: str, scene_types: list[str], all_types: list[str]) -> str | None:
    """The catalogue type an object item names: the scene's types first, then the whole
    catalogue's, each phrase of `object_phrases` in turn."""
    for phrase, anywhere in object_phrases(item):
        for types in (scene_types, all_types) if anywhere else (scene_types,):
            found = match_object(phrase, types)
            if found is not None:
                return found
    return None


def _scene_types(scene_type: str, catalogue: Any) -> list[str]:
    return [o.type for o in catalogue.scene(scene_type).objects]


def map_attributes(attributes: list[Attribute], scene_type: str, catalogue: Any) -> LayoutKnobs:
    """Map a description's free-text attribute values onto the layout's knobs and the effects of
    prompts/layout/effects.yaml. Values that neither takes end up in `unmatched`, with the
    attribute's name; `values` states for each value (each object item) what it asks."""
    vocab = load_vocabulary()
    modifiers = catalogue.modifiers
    effects = house_effects(attributes, scene_type, catalogue)
    by_attr = {id(v.attribute): v for v in effects.values}
    n_rooms: int | None = None
    size: RoomSize | None = None
    named: list[str] = []
    borrowed: list[Any] = []
    values: list[ValueEffect] = []
    hits_by_attr: list[tuple[str, _StyleHits]] = []
    scene_types = set(_scene_types(scene_type, catalogue))
    for attr in attributes:
        key = attr.name.strip().lower()
        ve = by_attr[id(attr)]
        if key in vocab.count_attributes:
            count = room_count(attr.value, vocab)
            n_rooms = count if count is not None else n_rooms
            if count is not None:
                ve.effects.insert(0, f"rooms: {count}")
        elif key in vocab.size_attributes:
            found = room_size(attr.value, vocab)
            size = found or size
            if found is not None:
                ve.effects.insert(0, f"room size: {found}")
        elif key in vocab.object_attributes:
            for item in split_objects(attr.value, vocab):
                item_effect = ValueEffect(Attribute(name=attr.name, value=item))
                found, plan, wall = _object_rule(item, scene_type, catalogue)
                if wall:
                    item_effect.effects.append(f"walls: {wall}")
                    effects.wall = effects.wall or wall
                for feature in sorted(plan):
                    item_effect.effects.append(f"layout: {feature.replace('_', ' ')}")
                    item_effect.plan.add(feature)
                    effects.plan.add(feature)
                if found is None and not plan:
                    found = match_item(item, sorted(scene_types), catalogue_types(catalogue))
                if found is not None and found not in scene_types and \
                        found not in [b.type for b in borrowed]:
                    borrowed.append(entry_for(catalogue, scene_type, found))
                if found is not None:
                    item_effect.effects.append(f"object: {found}")
                    item_effect.objects.append(found)
                    if found not in named:
                        named.append(found)
                values.append(item_effect)
            continue
        else:
            hits = _style_hits(attr.value, modifiers)
            hits.style = hits.style or _rule_style(ve)
            ve.effects[:0] = ([f"style: {hits.style}"] if hits.style else []) + [
                f"material: {m}" for m in hits.materials] + [f"colour: {c}" for c in hits.colors]
            hits_by_attr.append((key, hits))
        values.append(ve)
    for entry in effects.objects:
        if entry.type not in named:
            named.append(entry.type)
        if entry.type not in scene_types and entry.type not in [b.type for b in borrowed]:
            borrowed.append(entry)
    for ve in values:
        ve.effects = _unique(ve.effects)
    unmatched = [ve.attribute for ve in values if not ve.effects]
    style = _pick_style(hits_by_attr, vocab)
    return LayoutKnobs(
        n_rooms=n_rooms,
        room_size=size,
        style=style,
        accent_styles=_unique(h.style for _, h in hits_by_attr if h.style and h.style != style),
        materials=_unique([*(m for _, h in hits_by_attr for m in h.materials),
                           *effects.materials]),
        colors=_unique([*(c for _, h in hits_by_attr for c in h.colors), *effects.colors]),
        named_objects=named,
        unmatched=unmatched,
        borrowed=borrowed,
        floor=effects.floor,
        wall_finish=effects.wall,
        effects=effects,
        values=values,
    )


def _object_rule(item: str, scene_type: str,
                 catalogue: Any) -> tuple[str | None, set[str], str | None]:
    """The type, layout features and wall finish the "objects in the room" rules of
    effects.yaml give an item (they come before the catalogue's names: a window seat is a layout
    feature, not a seat)."""
    found: str | None = None
    plan: set[str] = set()
    wall: str | None = None
    for rule in matching_rules("objects in the room", item):
        plan |= rule.plan
        wall = wall or rule.wall
        for spec in rule.objects:
            entry = resolve_object(spec, scene_type, catalogue)
            found = found or (entry.type if entry is not None else None)
    return found, plan, wall


def _rule_style(ve: ValueEffect) -> str | None:
    for effect in ve.effects:
        if effect.startswith("style: "):
            return effect.removeprefix("style: ")
    return None


def _pick_style(hits_by_attr: list[tuple[str, _StyleHits]], vocab: Vocabulary) -> str | None:
    rank = {name: i for i, name in enumerate(vocab.style_priority)}
    ordered = sorted(enumerate(hits_by_attr), key=lambda e: (rank.get(e[1][0], len(rank)), e[0]))
    for _, (_, hits) in ordered:
        if hits.style:
            return hits.style
    return None


def _unique(items: Any) -> list[str]:
    seen: list[str] = []
    for item in items:
        if item not in seen:
            seen.append(item)
    return seen
