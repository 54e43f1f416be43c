"""Load and cross-check the object catalogue (prompts/objects/*.yaml) and its modifier pools.

The schema models in schemas/catalogue.py validate each object on its own; this module adds what
they cannot see: references between objects of a scene type (holds, relation, rooms), the paper's
81 scene types (listed in prompts/objects/scene_types.yaml) and the modifier names the catalogue
uses. Every failure is a CatalogueError naming the file, scene type, object and field.
"""

from __future__ import annotations

import functools
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal, TypeVar

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from pipeline.paths import PROMPTS_DIR
from schemas.catalogue import CatalogueFile, CatalogueObject, SceneCatalogue

DEFAULT_PROMPTS_DIR = PROMPTS_DIR
OBJECTS_SUBDIR = "objects"
INDEX_FILE = "scene_types.yaml"
MODIFIERS_FILE = "modifiers.yaml"
MAX_QUANTITY = 30
MIN_POOL = 40  # materials, colours and styles each need at least this many entries
_YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # the C loader is ~10x faster

MaterialFamily = Literal["wood", "metal", "stone", "glass", "ceramic", "fabric", "leather",
                         "plastic", "other"]


class CatalogueError(ValueError):
    """A catalogue or modifier file is malformed or inconsistent."""

    def __init__(self, file: str, message: str, scene_type: str | None = None,
                 obj: str | None = None, field: str | None = None) -> None:
        self.file, self.scene_type, self.obj, self.field = file, scene_type, obj, field
        where = [file]
        if scene_type is not None:
            where.append(f"scene type {scene_type!r}")
        if obj is not None:
            where.append(f"object {obj!r}")
        if field is not None:
            where.append(f"field {field!r}")
        super().__init__(f"{': '.join(where)}: {message}")


# ----- modifier pools -----------------------------------------------------------------------

Rgb = tuple[float, float, float]


def _check_rgb(rgb: Rgb) -> Rgb:
    if not all(0.0 <= c <= 1.0 for c in rgb):
        raise ValueError(f"rgb components must be in 0-1, got {list(rgb)}")
    return rgb


class Material(BaseModel):
    model_config = ConfigDict(extra="forbid")
    rgb: Rgb
    family: MaterialFamily

    _rgb_range = field_validator("rgb")(_check_rgb)


class Style(BaseModel):
    model_config = ConfigDict(extra="forbid")
    materials: list[str] = Field(min_length=1)
    colors: list[str] = Field(min_length=1)


class KeywordTarget(BaseModel):
    """What a free-text keyword suggests; at least one of the three is set."""

    model_config = ConfigDict(extra="forbid")
    style: str | None = None
    materials: list[str] = Field(default_factory=list)
    colors: list[str] = Field(default_factory=list)

    def is_empty(self) -> bool:
        return self.style is None and not self.materials and not self.colors


class Modifiers(BaseModel):
    """prompts/objects/modifiers.yaml: the pools that turn base types into open-vocab names."""

    model_config = ConfigDict(extra="forbid")
    materials: dict[str, Material] = Field(min_length=MIN_POOL)
    colors: dict[str, Rgb] = Field(min_length=MIN_POOL)
    styles: dict[str, Style] = Field(min_length=MIN_POOL)
    keyword_map: dict[str, KeywordTarget] = Field(min_length=1)

    @field_validator("colors")
    @classmethod
    def _colors_in_range(cls, colors: dict[str, Rgb]) -> dict[str, Rgb]:
        for name, rgb in colors.items():
            try:
                _check_rgb(rgb)
            except ValueError as exc:
                raise ValueError(f"colour {name!r}: {exc}") from None
        return colors

    def rgb_of(self, name: str) -> Rgb:
        """The render colour of a material or colour name."""
        if name in self.materials:
            return self.materials[name].rgb
        if name in self.colors:
            return self.colors[name]
        raise KeyError(f"unknown material or colour {name!r}")


# ----- scene-type index ---------------------------------------------------------------------


class CategoryEntry(BaseModel):
    model_config = ConfigDict(extra="forbid")
    file: str
    scene_types: list[str] = Field(min_length=1)


class SceneTypeIndex(BaseModel):
    model_config = ConfigDict(extra="forbid")
    categories: dict[str, CategoryEntry] = Field(min_length=1)


# ----- the loaded catalogue -----------------------------------------------------------------


@dataclass(frozen=True)
class Catalogue:
    """The validated catalogue; shared per process, so treat it as read-only."""

    index: SceneTypeIndex
    files: dict[str, CatalogueFile]  # category -> its file
    modifiers: Modifiers

    def categories(self) -> list[str]:
        return list(self.index.categories)

    def scene_types(self) -> list[str]:
        return [s for entry in self.index.categories.values() for s in entry.scene_types]

    def category_of(self, scene_type: str) -> str:
        for category, entry in self.index.categories.items():
            if scene_type in entry.scene_types:
                return category
        raise KeyError(f"unknown scene type {scene_type!r}")

    def scene(self, scene_type: str) -> SceneCatalogue:
        return self.files[self.category_of(scene_type)].scene_types[scene_type]

    def object(self, scene_type: str, obj_type: str) -> CatalogueObject:
        for obj in self.scene(scene_type).objects:
            if obj.type == obj_type:
                return obj
        raise KeyError(f"scene type {scene_type!r} has no object {obj_type!r}")

    def distinct_types(self) -> set[str]:
        return {o.type for f in self.files.values() for s in f.scene_types.values()
                for o in s.objects}


def fits_on(small: CatalogueObject, holder: CatalogueObject) -> bool:
    """True when the largest `small` fits on the largest top of `holder`, turned if need be."""
    sw, sd = small.size_cm.width[1], small.size_cm.depth[1]
    hw, hd = holder.size_cm.width[1], holder.size_cm.depth[1]
    return (sw <= hw and sd <= hd) or (sw <= hd and sd <= hw)


def load_catalogue(prompts_dir: Path = DEFAULT_PROMPTS_DIR) -> Catalogue:
    """Read, validate and cross-check every catalogue file under prompts_dir/objects."""
    return _load_cached(Path(prompts_dir).resolve())


@functools.lru_cache(maxsize=8)
def _load_cached(prompts_dir: Path) -> Catalogue:
    objects_dir = prompts_dir / OBJECTS_SUBDIR
    index = _parse(objects_dir / INDEX_FILE, SceneTypeIndex)
    modifiers = _parse(objects_dir / MODIFIERS_FILE, Modifiers)
    _check_modifiers(modifiers, str(objects_dir / MODIFIERS_FILE))
    _check_no_stray_files(objects_dir, index)
    files: dict[str, CatalogueFile] = {}
    seen: dict[str, str] = {}
    for category, entry in index.categories.items():
        path = objects_dir / entry.file
        parsed = _parse(path, CatalogueFile)
        _check_file(parsed, category, entry, modifiers, str(path))
        for scene_type in parsed.scene_types:
            if scene_type in seen:
                raise CatalogueError(str(path), f"also listed in {seen[scene_type]}",
                                     scene_type=scene_type)
            seen[scene_type] = entry.file
        files[category] = parsed
    return Catalogue(index=index, files=files, modifiers=modifiers)


# ----- parsing ------------------------------------------------------------------------------


M = TypeVar("M", bound=BaseModel)


def _parse(path: Path, model: type[M]) -> M:
    name = str(path)
    if not path.is_file():
        raise CatalogueError(name, "file not found")
    try:
        raw = yaml.load(path.read_text(encoding="utf-8"), Loader=_YAML_LOADER)
    except yaml.YAMLError as exc:
        raise CatalogueError(name, f"not valid YAML: {exc}") from None
    if not isinstance(raw, dict):
        raise CatalogueError(name, "top level must be a mapping")
    try:
        return model.model_validate(raw)
    except ValidationError as exc:
        raise _from_validation(name, raw, exc) from None


def _from_validation(name: str, raw: dict[str, Any], exc: ValidationError) -> CatalogueError:
    """Turn pydantic's first error into one naming the scene type, object and field."""
    err = exc.errors()[0]
    loc = list(err["loc"])
    scene_type = obj = None
    if len(loc) >= 2 and loc[0] == "scene_types":
        scene_type = str(loc[1])
        loc = loc[2:]
        if len(loc) >= 2 and loc[0] == "objects" and isinstance(loc[1], int):
            obj = _object_name(raw, scene_type, loc[1])
            loc = loc[2:]
    field = ".".join(str(p) for p in loc) or None
    got = repr(err.get("input"))
    extra = f" (got {got})" if err["type"] != "missing" and len(got) <= 80 else ""
    return CatalogueError(name, f"{err['msg']}{extra}", scene_type=scene_type, obj=obj,
                          field=field)


def _object_name(raw: dict[str, Any], scene_type: str, i: int) -> str:
    try:
        typ = raw["scene_types"][scene_type]["objects"][i].get("type")
    except (KeyError, IndexError, TypeError, AttributeError):
        typ = None
    return str(typ) if typ else f"#{i}"


# ----- cross-checks -------------------------------------------------------------------------


def _check_modifiers(mods: Modifiers, name: str) -> None:
    for style, spec in mods.styles.items():
        _known(spec.materials, mods.materials, name, f"styles.{style}.materials", "material")
        _known(spec.colors, mods.colors, name, f"styles.{style}.colors", "colour")
    for key, target in mods.keyword_map.items():
        field = f"keyword_map.{key}"
        if target.is_empty():
            raise CatalogueError(name, "maps to nothing", field=field)
        if target.style is not None and target.style not in mods.styles:
            raise CatalogueError(name, f"unknown style {target.style!r}", field=field + ".style")
        _known(target.materials, mods.materials, name, field + ".materials", "material")
        _known(target.colors, mods.colors, name, field + ".colors", "colour")


def _known(names: list[str], pool: dict[str, Any], file: str, field: str, kind: str,
           scene_type: str | None = None, obj: str | None = None) -> None:
    for n in names:
        if n not in pool:
            raise CatalogueError(file, f"unknown {kind} {n!r}", scene_type=scene_type, obj=obj,
                                 field=field)


def _check_no_stray_files(objects_dir: Path, index: SceneTypeIndex) -> None:
    expected = {INDEX_FILE, MODIFIERS_FILE} | {e.file for e in index.categories.values()}
    for path in sorted(objects_dir.glob("*.yaml")):
        if path.name not in expected:
            raise CatalogueError(str(path), f"not listed in {INDEX_FILE}")


def _check_file(parsed: CatalogueFile, category: str, entry: CategoryEntry, mods: Modifiers,
                name: str) -> None:
    if parsed.category != category:
        raise CatalogueError(name, f"expected category {category!r}, got {parsed.category!r}",
                             field="category")
    missing = [s for s in entry.scene_types if s not in parsed.scene_types]
    if missing:
        raise CatalogueError(name, f"missing scene types {missing}", field="scene_types")
    extra = [s for s in parsed.scene_types if s not in entry.scene_types]
    if extra:
        raise CatalogueError(name, f"scene types not in {INDEX_FILE}: {extra}",
                             field="scene_types")
    for scene_type, scene in parsed.scene_types.items():
        _check_scene(scene_type, scene, mods, name)


@dataclass(frozen=True)
class _Where:
    file: str
    scene_type: str

    def error(self, msg: str, obj: str | None = None, field: str | None = None) -> CatalogueError:
        return CatalogueError(self.file, msg, scene_type=self.scene_type, obj=obj, field=field)


def _check_scene(scene_type: str, scene: SceneCatalogue, mods: Modifiers, name: str) -> None:
    where = _Where(name, scene_type)
    if scene.rooms[0] != scene_type.lower():
        raise where.error(f"first room must be {scene_type.lower()!r}, got {scene.rooms[0]!r}",
                          field="rooms")
    if len(set(scene.rooms)) != len(scene.rooms):
        raise where.error("duplicate room types", field="rooms")
    by_type: dict[str, CatalogueObject] = {}
    for obj in scene.objects:
        if obj.type in by_type:
            raise where.error("duplicate object type", obj=obj.type, field="type")
        by_type[obj.type] = obj
    for obj in scene.objects:
        _check_object(obj, scene, by_type, mods, where)
    held = {h for o in scene.objects for h in o.holds}
    for obj in scene.objects:
        if obj.placement == "on_surface" and obj.type not in held:
            raise where.error("on_surface object that no surface holds", obj=obj.type,
                              field="placement")


def _check_object(obj: CatalogueObject, scene: SceneCatalogue,
                  by_type: dict[str, CatalogueObject], mods: Modifiers, where: _Where) -> None:
    t = obj.type
    if t != t.strip().lower() or "  " in t:
        raise where.error("type must be lower-case, trimmed, single-spaced", obj=t, field="type")
    lo, hi = obj.quantity
    if not 0 <= lo <= hi or not 1 <= hi <= MAX_QUANTITY:
        raise where.error(f"need 0 <= min <= max and 1 <= max <= {MAX_QUANTITY}, "
                          f"got [{lo}, {hi}]", obj=t, field="quantity")
    for room in obj.rooms:
        if room not in scene.rooms:
            raise where.error(f"room {room!r} is not one of {scene.rooms}", obj=t,
                              field="rooms")
    if obj.holds and obj.placement == "on_surface":
        raise where.error("an on_surface object cannot hold others", obj=t, field="holds")
    for h in obj.holds:
        _check_held(obj, by_type.get(h), h, where)
    if obj.relation is not None:
        other = by_type.get(obj.relation.of)
        if other is None or obj.relation.of == t:
            raise where.error(f"relation to unknown object {obj.relation.of!r}", obj=t,
                              field="relation.of")
        if not _rooms_meet(obj, other):
            raise where.error(f"relation to {other.type!r}, which shares no room with it",
                              obj=t, field="relation.of")
    _known(obj.materials, mods.materials, where.file, "materials", "material",
           where.scene_type, t)
    _known(obj.colors, mods.colors, where.file, "colors", "colour", where.scene_type, t)


def _check_held(holder: CatalogueObject, small: CatalogueObject | None, name: str,
                where: _Where) -> None:
    t = holder.type
    if small is None or name == t:
        raise where.error(f"holds unknown object {name!r}", obj=t, field="holds")
    if small.placement != "on_surface":
        raise where.error(f"holds {name!r}, which is {small.placement}, not on_surface", obj=t,
                          field="holds")
    if not _rooms_meet(holder, small):
        raise where.error(f"holds {name!r}, which shares no room with it", obj=t,
                          field="holds")
    if not fits_on(small, holder):
        raise where.error(f"holds {name!r}, which is too big for its top", obj=t,
                          field="holds")


def _rooms_meet(a: CatalogueObject, b: CatalogueObject) -> bool:
    return not a.rooms or not b.rooms or bool(set(a.rooms) & set(b.rooms))


def name_states_colour(name: str, material: str, colors: Iterable[str]) -> bool:
    """Whether an object's name says its colour or its material (the Namer writes the word), so
    its library model is drawn in it; a plain "basketball" keeps its model's own orange."""
    return (bool(material) and mentions(name, material)) or \
        any(mentions(name, color) for color in colors)


def mentions(base: str, word: str) -> bool:
    return any(part in base.split() for part in word.split())
