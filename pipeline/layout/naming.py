"""Open-vocabulary display names for catalogue objects: "rustic oak bread rack", "navy blue velvet
armchair". A house gets one coherent style; the words come from the description's knobs, that
style's preferences and the object's own catalogue materials and colours. The render colour
follows the named colour if there is one, else the material.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from pipeline.layout.shapes import load_shape_rules
from pipeline.scene.catalogue import mentions
from schemas.catalogue import CatalogueObject

RGB = tuple[float, float, float]

P_STYLE_WORD = 0.45  # share of a styled house's objects whose name carries the style
P_MAIN_STYLE = 0.6  # with accent styles, the share of style words that name the house style
P_MATERIAL_WORD = 0.75
P_COLOR_WORD = 0.5
P_KNOB = 0.8  # how often a matching knob value wins over the object's own pool
P_DRAWN_STYLE = 0.7  # houses whose description names no style still get one this often
# Materials on which a colour word reads naturally ("navy blue velvet", "red plastic").
COLORABLE_FAMILIES = frozenset({"fabric", "leather", "plastic", "ceramic"})
NEUTRAL_RGB: RGB = (0.7, 0.68, 0.64)


@dataclass(frozen=True)
class Variant:
    """How one object type looks in one room: its display name and render material."""

    name: str
    material: str
    rgb: RGB


def pick_style(knob_style: str | None, modifiers: Any, rng: np.random.Generator) -> str | None:
    """The house's style: the description's, else usually one drawn from the pool (for the
    floor plan to call and record in House.style; furnish uses House.style or the knobs')."""
    if knob_style:
        if knob_style not in modifiers.styles:
            raise ValueError(f"knobs.style: unknown style {knob_style!r}")
        return knob_style
    if rng.random() < P_DRAWN_STYLE:
        names = sorted(modifiers.styles)
        return names[int(rng.integers(len(names)))]
    return None


class Namer:
    """Names objects for one house: `style` is fixed; knob materials/colours are preferred."""

    def __init__(self, modifiers: Any, style: str | None, materials: list[str],
                 colors: list[str], accents: list[str] | None = None) -> None:
        self.modifiers = modifiers
        self.style = style
        # the description's other styles (its era's, its theme's): some style words name them
        self.accents = [a for a in accents or [] if a != style and a in modifiers.styles]
        style_spec = modifiers.styles[style] if style else None
        self.knob_materials = [m for m in materials if m in modifiers.materials]
        self.knob_colors = [c for c in colors if c in modifiers.colors]
        self.style_materials = list(style_spec.materials) if style_spec else []
        self.style_colors = list(style_spec.colors) if style_spec else []

    def variant(self, entry: CatalogueObject, rng: np.random.Generator) -> Variant:
        material, named_material = self._material(entry, rng)
        color = self._color(entry, material, rng)
        words: list[str] = []
        style = self.style
        if style and self.accents and rng.random() >= P_MAIN_STYLE:
            style = _choice(self.accents, rng)
        if style and rng.random() < P_STYLE_WORD and style not in entry.type:
            words.append(style)
        if color and not mentions(entry.type, color):
            words.append(color)
        if named_material and not mentions(entry.type, material):
            words.append(material)
        words.append(entry.type)
        rgb = self.modifiers.colors[color] if color else self._material_rgb(material)
        return Variant(name=" ".join(words), material=material, rgb=_rgb(rgb))

    def _material_rgb(self, material: str) -> RGB:
        spec = self.modifiers.materials.get(material)
        return tuple(spec.rgb) if spec is not None else NEUTRAL_RGB

    def _family(self, material: str) -> str | None:
        spec = self.modifiers.materials.get(material)
        return spec.family if spec is not None else None

    def _material(self, entry: CatalogueObject, rng: np.random.Generator) -> tuple[str, bool]:
        """(material, whether the name says it). Objects without catalogue materials get a
        silent render material: "oak bread loaf" would be wrong, an oak-brown loaf is fine."""
        own = [m for m in entry.materials if m in self.modifiers.materials]
        if own:
            families = {self._family(m) for m in own}
            preferred = [m for m in self.knob_materials + self.style_materials
                         if m in own or self._family(m) in families]
            if preferred and rng.random() < P_KNOB:
                return _choice(preferred, rng), rng.random() < P_MATERIAL_WORD
            return _choice(own, rng), rng.random() < P_MATERIAL_WORD
        # the kind's plausible families (prompts/layout/shapes.yaml)
        families = set(load_shape_rules().families.get(entry.shape, ("other",)))
        fitting = [m for m in self.style_materials if self._family(m) in families]
        if not fitting:
            fitting = sorted(m for m, spec in self.modifiers.materials.items()
                             if spec.family in families)
        if not fitting:
            fitting = sorted(self.modifiers.materials)
        return _choice(fitting, rng), False

    def _color(self, entry: CatalogueObject, material: str,
               rng: np.random.Generator) -> str | None:
        own = [c for c in entry.colors if c in self.modifiers.colors]
        if not own and self._family(material) not in COLORABLE_FAMILIES:
            return None
        if not entry.materials and not own:
            return None  # an object we know nothing about keeps a neutral look
        if rng.random() >= P_COLOR_WORD:
            return None
        preferred = self.knob_colors or self.style_colors
        if preferred and (not own or rng.random() < P_KNOB):
            return _choice(preferred, rng)
        return _choice(own, rng) if own else None


def _choice(items: list[str], rng: np.random.Generator) -> str:
    return items[int(rng.integers(len(items)))]


def _rgb(values: Any) -> RGB:
    r, g, b = (float(v) for v in values)
    return (r, g, b)
