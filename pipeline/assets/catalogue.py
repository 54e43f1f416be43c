"""Sweet Home 3D furniture and texture catalogues (Java properties files) as plain entries.

A catalogue lists models under numbered keys: `id#1`, `name#1`, `width#1` (cm), ... The
library-wide keys (`id`, `name`, `license`, ...) have no number. Files are ISO-8859-1 with
Java escapes (`\\uXXXX`, continuation lines); javaproperties reads them.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import IO

import javaproperties

from schemas.asset import Placement

_NUMBERED = re.compile(r"^(?P<key>[A-Za-z_]+)#(?P<n>\d+)$")


class CatalogueError(ValueError):
    """A catalogue file cannot be read; the message says which and why."""


@dataclass(frozen=True)
class Catalogue:
    header: dict[str, str]  # the keys without a number: id, name, license, ...
    entries: list[dict[str, str]]  # one per model or texture, in number order


def parse_catalogue(fp: IO[bytes], origin: str) -> Catalogue:
    try:
        props = javaproperties.load(fp)
    except (ValueError, UnicodeDecodeError) as exc:
        raise CatalogueError(f"{origin}: not a readable properties file: {exc}") from None
    header: dict[str, str] = {}
    numbered: dict[int, dict[str, str]] = {}
    for key, value in props.items():
        match = _NUMBERED.match(key)
        if match:
            numbered.setdefault(int(match["n"]), {})[match["key"]] = value
        else:
            header[key] = value
    entries = [numbered[n] for n in sorted(numbered) if "id" in numbered[n]]
    return Catalogue(header=header, entries=entries)


def centimetres(entry: dict[str, str], key: str, default: float | None = None) -> float:
    """A length in metres from a catalogue value in centimetres."""
    raw = entry.get(key)
    if raw is None or raw.strip() == "":
        if default is None:
            raise CatalogueError(f"no {key}")
        return default
    try:
        value = float(raw)
    except ValueError:
        raise CatalogueError(f"{key} is not a number: {raw!r}") from None
    return value / 100.0


def model_rotation(entry: dict[str, str]) -> list[list[float]] | None:
    """`modelRotation` is a row-major 3x3 matrix Sweet Home 3D applies to the raw model before
    it fits the model's box to width x height x depth."""
    raw = entry.get("modelRotation")
    if not raw:
        return None
    values = [float(v) for v in raw.split()]
    if len(values) != 9:
        raise CatalogueError(f"modelRotation needs 9 numbers, got {raw!r}")
    return [values[0:3], values[3:6], values[6:9]]


def tags_of(entry: dict[str, str]) -> list[str]:
    return [t.strip() for t in entry.get("tags", "").split(",") if t.strip()]


def is_true(entry: dict[str, str], key: str) -> bool:
    return entry.get(key, "false").strip().lower() == "true"


# Where a model goes, from what the catalogue says of it (Sweet Home 3D has no such field):
# doors and windows fill openings; a light (or a deep model) hung high whose top nears a ceiling
# hangs from it; one raised above the floor and shallow hangs on a wall (an upper cabinet); a
# small low one stands on furniture.
CEILING_MIN_ELEVATION_M = 1.2
CEILING_MIN_TOP_M = 2.3
WALL_MIN_ELEVATION_M = 0.05
WALL_MAX_DEPTH_M = 0.65
SURFACE_MAX_SIDE_M = 0.5
SURFACE_MAX_HEIGHT_M = 0.5


def placement_of(width_m: float, depth_m: float, height_m: float, elevation_m: float,
                 door_or_window: bool, category: str = "") -> Placement:
    if door_or_window:
        return "opening"
    high = elevation_m >= CEILING_MIN_ELEVATION_M and elevation_m + height_m >= CEILING_MIN_TOP_M
    if high and (category.lower() == "lights" or depth_m > WALL_MAX_DEPTH_M):
        return "ceiling"
    if elevation_m >= WALL_MIN_ELEVATION_M and depth_m <= WALL_MAX_DEPTH_M:
        return "wall"
    if max(width_m, depth_m) <= SURFACE_MAX_SIDE_M and height_m <= SURFACE_MAX_HEIGHT_M:
        return "surface"
    return "floor"


_LICENCES = (  # (pattern in the library's licence line, identifier); first match wins
    (re.compile(r"\b(NC|ND|non.?commercial|no.?deriv)", re.I), None),
    (re.compile(r"public domain|\bCC.?0\b", re.I), "cc0-1.0"),
    (re.compile(r"attribution[ -]share.?alike 4|\bCC.?BY.?SA 4", re.I), "cc-by-sa-4.0"),
    (re.compile(r"attribution[ -]share.?alike 3|\bCC.?BY.?SA 3", re.I), "cc-by-sa-3.0"),
    (re.compile(r"attribution 3\.0 United States", re.I), "cc-by-3.0-us"),
    (re.compile(r"attribution 4|\bCC.?BY 4", re.I), "cc-by-4.0"),
    (re.compile(r"attribution 3|\bCC.?BY 3", re.I), "cc-by-3.0"),
)


def licence_id(text: str) -> str | None:
    """A short identifier for a free licence line, or None when it is not free or unknown."""
    for pattern, ident in _LICENCES:
        if pattern.search(text):
            return ident
    return None


def slug(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "_", text.lower()).strip("_") or "x"
