"""What each description attribute value does to the house, by the rules of
prompts/layout/effects.yaml: windows (count, size, sill and top), the house's light (the
`Lighting` record the renderer reads, and light fixtures as objects), layout features (open plan,
an L-shaped main room, an attached storage room, wide doors, a window seat), the objects the
occupants use, and style, materials, floor and wall finishes.

`house_effects` turns a description's attributes into one `Effects`; `realised` then states per
value what the built house holds of it, from the house itself."""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any, Literal

import yaml

from pipeline.paths import PROMPTS_DIR
from schemas.catalogue import CatalogueObject
from schemas.description import Attribute
from schemas.house import Lighting, Vec3

EFFECTS_FILE = PROMPTS_DIR / "layout" / "effects.yaml"
PLAN_FEATURES = frozenset({"open_plan", "l_shape", "storage_room", "wide_doors", "window_seat"})
WindowCount = Literal["none", "one", "few", "normal", "many"]
WINDOW_COUNTS = ("none", "one", "few", "normal", "many")
TALL_RATIO = 1.4  # a "tall" window (proportion: tall) is at least this much higher than wide
RULE_KEYS = frozenset({"match", "objects", "fixtures", "plan", "windows", "lighting", "style",
                       "materials", "colors", "floor", "wall"})
WINDOW_KEYS = frozenset({"count", "width", "sill", "top", "proportion"})
LIGHTING_KEYS = frozenset({"kelvin", "sun", "ambient", "elevation"})
DEFAULT_LIGHTING = Lighting()
DEFAULT_KELVIN = 5500.0
DEFAULT_ELEVATION_DEG = 53.0


@dataclass(frozen=True)
class Rule:
    attribute: str  # lower case
    match: tuple[str, ...]
    objects: tuple[Any, ...] = ()  # str (a type) or {head: default type}
    fixtures: tuple[Any, ...] = ()
    plan: frozenset[str] = frozenset()
    windows: dict[str, Any] = field(default_factory=dict)
    lighting: dict[str, float] = field(default_factory=dict)
    style: str | None = None
    materials: tuple[str, ...] = ()
    colors: tuple[str, ...] = ()
    floor: str | None = None
    wall: str | None = None


@dataclass(frozen=True)
class WindowPlan:
    count: WindowCount = "normal"
    width: tuple[float, float] = (0.6, 1.8)
    sill: tuple[float, float] = (0.75, 1.0)
    top: tuple[float, float] = (2.0, 2.3)
    proportion: Literal["tall", "square"] | None = None
    set_by: tuple[str, ...] = ()  # the values that shaped it


@dataclass
class ValueEffect:
    """One attribute value and what it asks of the house."""

    attribute: Attribute
    effects: list[str] = field(default_factory=list)  # knob and rule effects, stated
    objects: list[str] = field(default_factory=list)  # catalogue types it adds
    plan: set[str] = field(default_factory=set)
    windows: bool = False
    lighting: bool = False


@dataclass
class Effects:
    windows: WindowPlan = field(default_factory=WindowPlan)
    lighting: dict[str, float] = field(default_factory=dict)  # kelvin, sun, ambient, elevation
    lighting_source: str = "default"
    plan: set[str] = field(default_factory=set)
    objects: list[CatalogueObject] = field(default_factory=list)  # entries, borrowed included
    fixtures: list[str] = field(default_factory=list)  # light fixture types: in every room
    style: str | None = None
    materials: list[str] = field(default_factory=list)
    colors: list[str] = field(default_factory=list)
    floor: str | None = None
    wall: str | None = None
    values: list[ValueEffect] = field(default_factory=list)


# --- loading ---------------------------------------------------------------------------------


def _pair(value: Any, where: str) -> tuple[float, float]:
    if not (isinstance(value, list) and len(value) == 2 and all(
            isinstance(v, int | float) for v in value) and 0 <= value[0] <= value[1]):
        raise ValueError(f"{where}: must be [lo, hi] with 0 <= lo <= hi, got {value!r}")
    return (float(value[0]), float(value[1]))


def _check_windows(spec: dict[str, Any], where: str) -> dict[str, Any]:
    unknown = set(spec) - WINDOW_KEYS
    if unknown:
        raise ValueError(f"{where}: unknown window keys {sorted(unknown)}")
    out: dict[str, Any] = {}
    for key, value in spec.items():
        if key == "count":
            if value not in WINDOW_COUNTS:
                raise ValueError(f"{where}.count: one of {WINDOW_COUNTS}, got {value!r}")
            out[key] = value
        elif key == "proportion":
            if value not in ("tall", "square"):
                raise ValueError(f"{where}.proportion: tall or square, got {value!r}")
            out[key] = value
        else:
            out[key] = _pair(value, f"{where}.{key}")
    return out


def _check_lighting(spec: dict[str, Any], where: str) -> dict[str, float]:
    unknown = set(spec) - LIGHTING_KEYS
    if unknown:
        raise ValueError(f"{where}: unknown lighting keys {sorted(unknown)}")
    out = {k: float(v) for k, v in spec.items()}
    if "kelvin" in out and not 1000 <= out["kelvin"] <= 12000:
        raise ValueError(f"{where}.kelvin: between 1000 and 12000, got {out['kelvin']}")
    if "elevation" in out and not 0 < out["elevation"] <= 90:
        raise ValueError(f"{where}.elevation: in (0, 90], got {out['elevation']}")
    for key in ("sun", "ambient"):
        if key in out and not 0 <= out[key] <= 3:
            raise ValueError(f"{where}.{key}: between 0 and 3, got {out[key]}")
    return out


def _rule(attribute: str, raw: Any, where: str) -> Rule:
    if not isinstance(raw, dict) or "match" not in raw:
        raise ValueError(f"{where}: a rule is a mapping with a match list")
    unknown = set(raw) - RULE_KEYS
    if unknown:
        raise ValueError(f"{where}: unknown keys {sorted(unknown)}")
    if len(raw) == 1:
        raise ValueError(f"{where}: the rule has no effect")
    plan = frozenset(raw.get("plan") or [])
    if plan - PLAN_FEATURES:
        raise ValueError(f"{where}.plan: unknown features {sorted(plan - PLAN_FEATURES)}")
    for key in ("objects", "fixtures"):
        for spec in raw.get(key) or []:
            if not (isinstance(spec, str) or (isinstance(spec, dict) and len(spec) == 1)):
                raise ValueError(f"{where}.{key}: a type or one {{head: default type}}, "
                                 f"got {spec!r}")
    return Rule(
        attribute=attribute,
        match=tuple(_norm(m) for m in raw["match"]),
        objects=tuple(raw.get("objects") or ()),
        fixtures=tuple(raw.get("fixtures") or ()),
        plan=plan,
        windows=_check_windows(raw.get("windows") or {}, f"{where}.windows"),
        lighting=_check_lighting(raw.get("lighting") or {}, f"{where}.lighting"),
        style=raw.get("style"),
        materials=tuple(raw.get("materials") or ()),
        colors=tuple(raw.get("colors") or ()),
        floor=raw.get("floor"),
        wall=raw.get("wall"),
    )


@lru_cache(maxsize=4)
def load_rules(path: Path = EFFECTS_FILE) -> dict[str, tuple[Rule, ...]]:
    """attribute name (lower case) -> its rules, in file order."""
    try:
        data = yaml.safe_load(path.read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f"{path}: cannot read the attribute effects: {exc}") from None
    if not isinstance(data, dict) or not isinstance(data.get("attributes"), dict):
        raise ValueError(f"{path}: attributes must map attribute names to rule lists")
    try:
        return {
            str(attr).lower(): tuple(_rule(str(attr).lower(), raw, f"attributes.{attr}[{i}]")
                                     for i, raw in enumerate(rules or []))
            for attr, rules in data["attributes"].items()
        }
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None


@dataclass(frozen=True)
class StorageRoom:
    scene_rooms: tuple[str, ...]  # a scene's own room types that are storage rooms
    room_type: str  # the room type when the scene has none
    objects: tuple[str, ...]  # catalogue types such a room holds
    area_share: float  # its area, as a share of the area drawn for it


@lru_cache(maxsize=4)
def load_storage_room(path: Path = EFFECTS_FILE) -> StorageRoom:
    try:
        raw = yaml.safe_load(path.read_text())["storage_room"]
        share = float(raw["area_share"])
        if not 0 < share <= 1:
            raise ValueError(f"storage_room.area_share: in (0, 1], got {share}")
        return StorageRoom(tuple(raw["scene_rooms"]), str(raw["room_type"]),
                           tuple(raw["objects"]), share)
    except (OSError, yaml.YAMLError, TypeError, ValueError) as exc:
        raise ValueError(f"{path}: cannot read storage_room: {exc}") from None
    except KeyError as exc:
        raise ValueError(f"{path}: storage_room: missing key {exc.args[0]!r}") from None


@lru_cache(maxsize=4)
def _window_seat_spec(path: Path = EFFECTS_FILE) -> dict[str, Any]:
    try:
        raw = yaml.safe_load(path.read_text())["window_seat"]
        return {"type": str(raw["type"]), "like": str(raw["like"]), "size_cm": raw["size_cm"]}
    except (OSError, yaml.YAMLError, TypeError) as exc:
        raise ValueError(f"{path}: cannot read window_seat: {exc}") from None
    except KeyError as exc:
        raise ValueError(f"{path}: window_seat: missing key {exc.args[0]!r}") from None


def window_seat_type() -> str:
    return _window_seat_spec()["type"]


def window_seat_entry(catalogue: Any) -> CatalogueObject | None:
    """The window seat's catalogue entry: the `like` entry renamed and resized, no room or
    relation of its own; None if the catalogue lacks the `like` entry."""
    spec = _window_seat_spec()
    base = _all_entries(catalogue).get(spec["like"])
    if base is None:
        return None
    size = base.size_cm.model_copy(update={k: tuple(v) for k, v in spec["size_cm"].items()})
    return borrowed_entry(base).model_copy(update={"type": spec["type"], "size_cm": size,
                                                   "placement": "floor_wall", "quantity": (1, 1)})


def storage_room_type(scene_rooms: list[str]) -> str:
    """The room type of an attached storage room in a scene with these room types."""
    spec = load_storage_room()
    own = [r for r in scene_rooms[1:] if r in spec.scene_rooms]
    return own[0] if own else spec.room_type


# --- matching --------------------------------------------------------------------------------


def _norm(text: str) -> str:
    return " ".join(re.findall(r"[a-z0-9]+(?:[-'][a-z0-9]+)*", str(text).lower()))


@lru_cache(maxsize=4096)
def whole_words(phrase: str) -> re.Pattern[str]:
    """`phrase` as whole words of a normalised text (a hyphen joins words), compiled once: the
    vocabularies' phrases are looked for in every house's texts, more of them than re's own
    cache holds."""
    return re.compile(rf"(?<![a-z0-9-]){re.escape(phrase)}(?![a-z0-9-])")


def _has(phrase: str, text: str) -> bool:
    return whole_words(phrase).search(text) is not None


def matching_rules(attribute: str, value: str) -> list[Rule]:
    """The rules of `attribute` whose match words occur in `value` (hyphenated words also match
    their parts: "Japanese-inspired" meets "japanese")."""
    text = _norm(value)
    loose = text.replace("-", " ")
    out = []
    for rule in load_rules().get(attribute.strip().lower(), ()):
        if any(_has(m, text) or _has(m.replace("-", " "), loose) for m in rule.match):
            out.append(rule)
    return out


# --- objects ---------------------------------------------------------------------------------


_ENTRIES: dict[int, tuple[Any, dict[str, CatalogueObject]]] = {}


def _all_entries(catalogue: Any) -> dict[str, CatalogueObject]:
    """Every catalogue type -> its first entry (scene types in catalogue order); cached per
    catalogue object (the catalogue is loaded once per process)."""
    cached = _ENTRIES.get(id(catalogue))
    if cached is not None and cached[0] is catalogue:
        return cached[1]
    out: dict[str, CatalogueObject] = {}
    for scene_type in catalogue.scene_types():
        for obj in catalogue.scene(scene_type).objects:
            out.setdefault(obj.type, obj)
    _ENTRIES[id(catalogue)] = (catalogue, out)
    return out


def borrowed_entry(entry: CatalogueObject) -> CatalogueObject:
    """A catalogue entry from another scene type, free of its room restriction and relation,
    one or two of it (the description asked for the thing, not for its home scene's rows)."""
    quantity = (1, max(1, min(2, entry.quantity[1])))
    return entry.model_copy(update={"rooms": [], "relation": None, "quantity": quantity})


def find_entry(catalogue: Any, scene_type: str, obj_type: str) -> CatalogueObject | None:
    """The scene's own entry for the type, else another scene's (borrowed), else None (a
    catalogue other than the shipped one may lack a type the rules name; the tests check the
    shipped one has them all)."""
    for obj in catalogue.scene(scene_type).objects:
        if obj.type == obj_type:
            return obj
    found = _all_entries(catalogue).get(obj_type)
    return None if found is None else borrowed_entry(found)


def entry_for(catalogue: Any, scene_type: str, obj_type: str) -> CatalogueObject:
    found = find_entry(catalogue, scene_type, obj_type)
    if found is None:
        raise ValueError(f"object type {obj_type!r} is not in the catalogue")
    return found


def resolve_object(spec: Any, scene_type: str, catalogue: Any) -> CatalogueObject | None:
    """A rule's object entry: a type, or the scene's first type headed by the word, else the
    default type; None when the catalogue has neither."""
    if isinstance(spec, str):
        return find_entry(catalogue, scene_type, spec)
    ((head, default),) = spec.items()
    head = _norm(head)
    for obj in catalogue.scene(scene_type).objects:
        if _norm(obj.type).endswith(head) and (_norm(obj.type) == head
                                                or _norm(obj.type).endswith(" " + head)):
            return obj
    return find_entry(catalogue, scene_type, str(default))


def catalogue_types(catalogue: Any) -> list[str]:
    return sorted(_all_entries(catalogue))  # sorted: match_object's ties break by name


# --- building the effects --------------------------------------------------------------------


def house_effects(attributes: list[Attribute], scene_type: str, catalogue: Any) -> Effects:
    """The effects of every attribute value, rules applied in attribute then file order; the
    first value to set a window count, a colour temperature, a floor or a wall finish keeps it."""
    out = Effects()
    window: dict[str, Any] = {}
    window_by: list[str] = []
    have: set[str] = set()
    for attr in attributes:
        ve = ValueEffect(attr)
        for rule in matching_rules(attr.name, attr.value):
            _apply_rule(rule, ve, out, window, window_by, scene_type, catalogue, have)
        out.values.append(ve)
    out.windows = WindowPlan(**window, set_by=tuple(window_by))
    return out


def _apply_rule(rule: Rule, ve: ValueEffect, out: Effects, window: dict[str, Any],
                window_by: list[str], scene_type: str, catalogue: Any, have: set[str]) -> None:
    label = f"{ve.attribute.name}: {ve.attribute.value}"
    for spec in (*rule.objects, *rule.fixtures):
        entry = resolve_object(spec, scene_type, catalogue)
        if entry is None:
            continue
        kind = "fixture" if spec in rule.fixtures else "object"
        if kind == "fixture" and entry.type not in out.fixtures:
            out.fixtures.append(entry.type)
        ve.effects.append(f"{kind}: {entry.type}")
        ve.objects.append(entry.type)
        if entry.type not in have:
            have.add(entry.type)
            out.objects.append(entry)
    for feature in sorted(rule.plan):
        ve.effects.append(f"layout: {feature.replace('_', ' ')}")
        ve.plan.add(feature)
        out.plan.add(feature)
    for key, value in rule.windows.items():
        ve.effects.append(f"windows {key}: {value}")
        ve.windows = True
        if key not in window:
            window[key] = value
            if label not in window_by:
                window_by.append(label)
    for key, value in rule.lighting.items():
        ve.effects.append(f"light {key}: {value:g}")
        ve.lighting = True
        if key not in out.lighting:
            out.lighting[key] = value
            if out.lighting_source == "default":
                out.lighting_source = label
    if rule.style:
        ve.effects.append(f"style: {rule.style}")
        out.style = out.style or rule.style
    for m in rule.materials:
        ve.effects.append(f"material: {m}")
        if m not in out.materials:
            out.materials.append(m)
    for c in rule.colors:
        ve.effects.append(f"colour: {c}")
        if c not in out.colors:
            out.colors.append(c)
    if rule.floor:
        ve.effects.append(f"floor: {rule.floor}")
        out.floor = out.floor or rule.floor
    if rule.wall:
        ve.effects.append(f"walls: {rule.wall}")
        out.wall = out.wall or rule.wall


# --- light -----------------------------------------------------------------------------------


def kelvin_rgb(kelvin: float) -> tuple[float, float, float]:
    """The colour of a black body at `kelvin`, max channel 1 (Tanner Helland's fit)."""
    t = kelvin / 100.0
    r = 255.0 if t <= 66 else 329.698727446 * (t - 60) ** -0.1332047592
    g = (99.4708025861 * math.log(t) - 161.1195681661 if t <= 66
         else 288.1221695283 * (t - 60) ** -0.0755148492)
    b = 255.0 if t >= 66 else (0.0 if t <= 19 else
                               138.5177312231 * math.log(t - 10) - 305.0447927307)
    rgb = [min(255.0, max(0.0, c)) for c in (r, g, b)]
    top = max(rgb)
    return (round(rgb[0] / top, 4), round(rgb[1] / top, 4), round(rgb[2] / top, 4))


def make_lighting(effects: Effects, azimuth_deg: float) -> Lighting:
    """The house's Lighting: the rules' factors on the default, the sun at the rules' elevation
    (default DEFAULT_ELEVATION_DEG) from `azimuth_deg` (clockwise from north)."""
    light = effects.lighting
    kelvin = light.get("kelvin", DEFAULT_KELVIN)
    elevation = math.radians(light.get("elevation", DEFAULT_ELEVATION_DEG))
    az = math.radians(azimuth_deg)
    flat = math.cos(elevation)
    return Lighting(
        sun_intensity=round(DEFAULT_LIGHTING.sun_intensity * light.get("sun", 1.0), 4),
        ambient_intensity=round(DEFAULT_LIGHTING.ambient_intensity * light.get("ambient", 1.0),
                                4),
        colour_temperature_k=kelvin,
        rgb=kelvin_rgb(kelvin),
        sun_direction=Vec3(x=round(flat * math.sin(az), 4), y=round(math.sin(elevation), 4),
                           z=round(flat * math.cos(az), 4)),
        source=effects.lighting_source,
    )
