"""What the dataset card says about licences: the Hub's `license` field and the text cover every
licence of what the published files hold or show, and every CC-BY model the published houses
draw is credited by title, creator and library with the changes made to it (CC-BY 3.0 section
4(b): credit the author, name the work, say that it was modified).

- The pipeline's own output (houses, episodes, texts, the frames' composition): `publish.license`,
  the licence of this project's code too (LICENSE in the repository).
- The library models and textures seen in the frames and the houses' GLBs: each under its
  library's licence as the asset index records it (`licence`, `licence_text`, `creator`).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from pipeline.parquet import iter_records
from pipeline.scene.assets import INDEX, TEXTURES, load_index, load_textures
from pipeline.scene.meshes import _states_colour
from schemas.asset import AssetRecord, TextureRecord
from schemas.house import HouseRow

# The index's licence ids -> the Hub's (which has no "-us" variants of CC-BY 3.0).
HUB_IDS = {"cc0-1.0": "cc0-1.0", "cc-by-3.0": "cc-by-3.0", "cc-by-3.0-us": "cc-by-3.0",
           "bsd-3-clause": "bsd-3-clause"}
GPL_MARK = "GNU GPL"  # Sweet Home 3D's default catalogue and textures: "GNU GPL / CC-BY 3.0"
NO_ATTRIBUTION = {"cc0-1.0"}
NAMES = {"cc0-1.0": "CC0 1.0 (public domain)", "cc-by-3.0": "CC-BY 3.0",
         "cc-by-3.0-us": "CC-BY 3.0 United States", "bsd-3-clause": "BSD 3-Clause"}


@dataclass
class ModelUse:
    record: AssetRecord
    uses: int = 0  # objects, doors and windows drawn with it in the published houses
    recoloured: int = 0  # of them, tinted to the colour their name states


def model_uses(houses: Path, assets_dir: Path) -> list[ModelUse]:
    """Every library model the houses draw, with its uses, by library then title."""
    if not (assets_dir / INDEX).exists():
        return []
    index = {r.asset_id: r for r in load_index(assets_dir)}
    uses: dict[str, ModelUse] = {}
    for row in iter_records(houses, HouseRow):
        house = row.house()
        for obj in house.objects:
            if obj.asset_id:
                use = uses.setdefault(obj.asset_id, ModelUse(index[obj.asset_id]))
                use.uses += 1
                use.recoloured += _states_colour(obj.name, obj.material)
        for item in (*house.doors, *house.windows):
            if item.asset_id:
                uses.setdefault(item.asset_id, ModelUse(index[item.asset_id])).uses += 1
    return sorted(uses.values(), key=lambda u: (u.record.library, u.record.name.lower(),
                                                u.record.asset_id))


def used_textures(assets_dir: Path, textured: bool) -> list[TextureRecord]:
    """The texture catalogue the frames' floors and walls are drawn with (none when flat)."""
    if not textured or not (assets_dir / TEXTURES).exists():
        return []
    return load_textures(assets_dir)


def _licences(records: Iterable[AssetRecord | TextureRecord]) -> list[tuple[str, str]]:
    return sorted({(r.licence, r.licence_text) for r in records})


def licence_ids(own: str, uses: list[ModelUse], textures: list[TextureRecord]) -> list[str]:
    """The card's `license` list: the project's own, then every licence of the models and
    textures shown (Hub ids), `gpl` when a library offers its files under the GNU GPL too."""
    ids = [own]
    for licence, text in _licences([*(u.record for u in uses), *textures]):
        ids.append(HUB_IDS.get(licence, "other"))
        if GPL_MARK in text:
            ids.append("gpl")
    return list(dict.fromkeys(ids))


def changes(use: ModelUse) -> str:
    """What was done to a model before it reached the frames, as CC-BY asks to indicate."""
    r = use.record
    done = ["converted to glTF, materials baked into one texture atlas",
            "scaled to each object's (or opening's) box"]
    if r.triangles < r.source_triangles:
        done.append(f"decimated from {r.source_triangles:,} to {r.triangles:,} triangles")
    if r.glass_triangles:
        done.append("glass left out")
    if use.recoloured:
        done.append(f"recoloured in {use.recoloured} of {use.uses} uses")
    return "; ".join(done)


def _cell(text: str) -> str:
    return " ".join(str(text).replace("|", "\\|").split()) or "-"


def attribution_table(uses: list[ModelUse]) -> str:
    """Every model that needs attribution (all but CC0): title, creator, library, licence,
    uses and the changes made."""
    rows = [u for u in uses if u.record.licence not in NO_ATTRIBUTION]
    if not rows:
        return ""
    lines = ["| model | creator | library | licence | uses | changes |",
             "|---|---|---|---|---|---|"]
    lines += [f"| {_cell(u.record.name)} | {_cell(u.record.creator)} | {_cell(u.record.library)} "
              f"| {NAMES.get(u.record.licence, u.record.licence)} | {u.uses} | {changes(u)} |"
              for u in rows]
    return "\n".join(lines) + "\n"


def _library_lines(uses: list[ModelUse]) -> list[str]:
    by_library: dict[str, list[ModelUse]] = {}
    for u in uses:
        by_library.setdefault(u.record.library, []).append(u)
    lines = []
    for library, group in by_library.items():
        r = group[0].record
        lines.append(f"- **{library}**: {len(group)} models, {sum(u.uses for u in group):,} "
                     f"uses; {NAMES.get(r.licence, r.licence)} (the library says: "
                     f"\"{_cell(r.licence_text)}\")")
    return lines


def licence_section(own: str, project: str, uses: list[ModelUse],
                    textures: list[TextureRecord]) -> str:
    """The card's licence text (markdown), the attribution table included."""
    ids = ", ".join(f"`{i}`" for i in licence_ids(own, uses, textures))
    parts = [f"`license` lists every licence that applies here: {ids}.", "",
             f"- **This project's output** (houses, episodes, grids, instruction texts, the "
             f"frames as compositions) and **its code** ({project}): `{own}`."]
    if not uses and not textures:
        parts.append("- No library 3D model or texture appears: every shape and colour is "
                     "procedural.")
        return "\n".join(parts) + "\n"
    parts.append("- **The 3D models the frames and the houses' GLB files show**, each under "
                 "its library's licence:")
    parts += ["  " + line for line in _library_lines(uses)]
    if textures:
        t = textures[0]
        creators = ", ".join(sorted({x.creator for x in textures if x.creator})) or "-"
        parts.append(f"- **Floor, wall and ground textures**: from {t.library}'s catalogue of "
                     f"{len(textures)}, by {creators}, recoloured to each room's stated colour "
                     f"and tiled; the library says: \"{_cell(t.licence_text)}\".")
    if any(GPL_MARK in r.licence_text for r in [*(u.record for u in uses), *textures]):
        parts.append("- Sweet Home 3D's default catalogue and textures come with the "
                     "`sweethome3d` package (a GNU GPL program), whose catalogue gives their "
                     "licence as \"GNU GPL / CC-BY 3.0\": they are credited here as CC-BY 3.0 "
                     "asks, and `gpl` is listed for them too.")
    table = attribution_table(uses)
    if table:
        n = table.count("\n") - 2
        parts += ["", "CC-BY asks that each model be credited and its changes indicated: every "
                  "model the published houses draw under an attribution licence (CC0 models need "
                  "no credit), by title, creator and library.", "",
                  f"<details><summary>Credits: {n} models</summary>", "", table,
                  "</details>"]
    return "\n".join(parts) + "\n"
