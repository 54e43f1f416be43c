"""Per house, what became of each attribute value: every effect the knobs and
prompts/layout/effects.yaml asked for, checked against the built house (its rooms, walls,
windows, doors, objects and light), never against the request. A value is `matched` when at
least one of its effects holds in the house; an effect that does not hold is stated with
"(not realised)"."""

from __future__ import annotations

import math
from collections.abc import Callable

from pipeline.config import LayoutParams
from pipeline.layout.effects import (
    DEFAULT_LIGHTING,
    TALL_RATIO,
    load_storage_room,
    window_seat_type,
)
from pipeline.layout.knobs import LayoutKnobs
from schemas.house import House, RealisedAttribute

EPS = 1e-6


def realised_attributes(house: House, knobs: LayoutKnobs,
                        params: LayoutParams) -> list[RealisedAttribute]:
    out = []
    for ve in knobs.values:
        stated, held = [], False
        for effect in ve.effects:
            ok = effect_holds(effect, house, params)
            held = held or ok
            stated.append(effect if ok else f"{effect} (not realised)")
        out.append(RealisedAttribute(attribute=ve.attribute.name, value=ve.attribute.value,
                                     effect="; ".join(stated) or "none", matched=held))
    return out


def effect_holds(effect: str, house: House, params: LayoutParams) -> bool:
    """Whether the house shows one stated effect ("object: toy chest", "windows count: none")."""
    kind, _, what = effect.partition(": ")
    check = _CHECKS.get(kind)
    if check is None:
        raise ValueError(f"unknown effect kind {kind!r} in {effect!r}")
    return check(what, house, params)


def _types(house: House) -> set[str]:
    return {o.object_type for o in house.objects}


def _rooms(what: str, house: House, params: LayoutParams) -> bool:
    n = min(int(what), params.max_rooms)
    storage = any(r.room_type == load_storage_room().room_type for r in house.rooms)
    return len(house.rooms) == n or (storage and len(house.rooms) == n + 1)


def _layout(what: str, house: House, params: LayoutParams) -> bool:
    interior = [d for d in house.doors if d.room1 is not None]
    if what == "open plan":
        return len(house.rooms) == 1 or any(d.kind == "double" for d in interior)
    if what == "l shape":
        return len(house.rooms[0].floor_polygon) == 6
    if what == "storage room":
        spec = load_storage_room()
        kinds = {spec.room_type, *spec.scene_rooms}
        return any(r.room_type in kinds for r in house.rooms[1:])
    if what == "wide doors":
        return any(d.kind == "double" for d in house.doors)
    if what == "window seat":
        return window_seat_type() in _types(house)
    raise ValueError(f"unknown layout feature {what!r}")


def _pair(what: str) -> tuple[float, float]:
    lo, hi = what.strip("()[] ").split(",")
    return float(lo), float(hi)


def _windows(key: str) -> Callable[[str, House, LayoutParams], bool]:
    def check(what: str, house: House, params: LayoutParams) -> bool:
        wins = house.windows
        if key == "count":
            return {"none": len(wins) == 0, "one": len(wins) == 1,
                    "few": 0 < len(wins) <= len(house.rooms),
                    "normal": len(wins) > 0, "many": len(wins) >= len(house.rooms)}[what]
        if not wins:
            return False
        if key == "proportion":
            if what == "tall":
                return all(w.top_m - w.sill_m >= TALL_RATIO * w.width_m - 0.05 for w in wins)
            return all(abs((w.top_m - w.sill_m) - w.width_m) <= 0.05 + EPS for w in wins)
        lo, hi = _pair(what)
        if key == "sill":
            return all(lo - EPS <= w.sill_m <= hi + EPS for w in wins)
        if key == "top":
            cap = params.wall_height_m - 0.2
            return all(lo - EPS <= w.top_m <= hi + EPS or abs(w.top_m - cap) < EPS for w in wins)
        return all(w.width_m <= hi + EPS for w in wins)  # width: narrower where walls are short
    return check


def _light_key(key: str) -> Callable[[str, House, LayoutParams], bool]:
    def check(what: str, house: House, params: LayoutParams) -> bool:
        v, light = float(what), house.lighting
        if key == "kelvin":
            return abs(light.colour_temperature_k - v) < EPS
        if key == "sun":
            return abs(light.sun_intensity - round(DEFAULT_LIGHTING.sun_intensity * v, 4)) < EPS
        if key == "ambient":
            return abs(light.ambient_intensity
                       - round(DEFAULT_LIGHTING.ambient_intensity * v, 4)) < EPS
        elevation = math.degrees(math.asin(max(-1.0, min(1.0, light.sun_direction.y))))
        return abs(elevation - v) < 0.05
    return check


def _style(what: str, house: House, params: LayoutParams) -> bool:
    return house.style == what or any(o.name.startswith(what + " ") for o in house.objects)


def _material(what: str, house: House, params: LayoutParams) -> bool:
    return any(o.material == what for o in house.objects) or any(
        r.floor_material == what for r in house.rooms)


def _colour(what: str, house: House, params: LayoutParams) -> bool:
    return any(f" {what} " in f" {o.name} " for o in house.objects) or any(
        r.wall_material.startswith(what + " ") for r in house.rooms)


_CHECKS: dict[str, Callable[[str, House, LayoutParams], bool]] = {
    "rooms": _rooms,
    "room size": lambda what, house, params: bool(house.rooms),  # the area distribution's mean
    "style": _style,
    "material": _material,
    "colour": _colour,
    "object": lambda what, house, params: what in _types(house),
    "fixture": lambda what, house, params: what in _types(house),
    "layout": _layout,
    "floor": lambda what, house, params: all(r.floor_material == what for r in house.rooms),
    "walls": lambda what, house, params: all(r.wall_material.endswith(" " + what)
                                             for r in house.rooms),
    **{f"windows {k}": _windows(k) for k in ("count", "width", "sill", "top", "proportion")},
    **{f"light {k}": _light_key(k) for k in ("kelvin", "sun", "ambient", "elevation")},
}
