"""Glass of doors and windows, left out of their converted models.

The renderer draws every face opaque (no blending), so a window's pane would stand as a grey
slab between the room and the outside. Sweet Home 3D itself draws two things see-through: the
faces of groups named `sweethome3d_window_pane...` (its own catalogue's panes, whose materials
are opaque) and materials with a transparency (MTL `d` below 1, or `Tr` above 0). For door and
window models both are dropped, so the opening shows what is behind it. Furniture keeps its
glass (a glass, a vase, a glass table must stay visible).
"""

from __future__ import annotations

import re

import trimesh

# Sweet Home 3D's prefix of see-through group names (ModelManager.WINDOW_PANE_SHAPE_PREFIX)
PANE_PREFIX = "sweethome3d_window_pane"
# A material at most this opaque is glass: 0.2-0.5 in the libraries' windows; an almost opaque
# material (0.9) is drawn as a solid.
GLASS_MAX_ALPHA = 0.75

_GROUP = re.compile(r"^g(?:[ \t]+(.*?))?[ \t]*$", re.MULTILINE)
_FACE = re.compile(r"^f[ \t].*$\n?", re.MULTILINE)


def without_window_panes(text: str) -> tuple[str, int]:
    """The OBJ text without the faces of its window-pane groups, and how many triangles they
    made (a face of k corners: k - 2)."""
    marks = list(_GROUP.finditer(text))
    if not any(_is_pane(m.group(1)) for m in marks):
        return text, 0
    out, dropped, last = [], 0, 0
    for k, mark in enumerate(marks):
        if not _is_pane(mark.group(1)):
            continue
        end = marks[k + 1].start() if k + 1 < len(marks) else len(text)
        section = text[mark.start():end]
        dropped += sum(max(0, len(f.split()) - 3) for f in _FACE.findall(section))
        out += [text[last:mark.start()], _FACE.sub("", section)]
        last = end
    out.append(text[last:])
    return "".join(out), dropped


def _is_pane(names: str | None) -> bool:
    return names is not None and any(n.startswith(PANE_PREFIX) for n in names.split())


def material_alpha(material: object) -> float:
    """The opacity an MTL material states (`d`, else 1 - `Tr`), 1 when it states none."""
    kwargs = getattr(material, "kwargs", None) or {}
    for key, flip in (("d", False), ("tr", True)):
        raw = kwargs.get(key)
        if raw is None:
            continue
        try:
            value = float(raw[0] if isinstance(raw, list | tuple) else raw)
        except (TypeError, ValueError, IndexError):
            continue
        return 1.0 - value if flip else value
    return 1.0


def without_glass(meshes: list[trimesh.Trimesh]) -> tuple[list[trimesh.Trimesh], int]:
    """The meshes whose material is not glass, and how many triangles the others had."""
    kept = [m for m in meshes if material_alpha(getattr(m.visual, "material", None))
            > GLASS_MAX_ALPHA]
    return kept, sum(len(m.faces) for m in meshes) - sum(len(m.faces) for m in kept)
