"""The asset library: converted 3D models and textures that layout, the simulator and the
pictures draw instead of procedural shapes (stage `assets`, pipeline/assets/).

Models: `artifacts/assets/models/<asset_id>.glb`, one textured mesh each, in metres, +y up,
origin at the centre of the bottom of the bounding box, whose sides are width_m (x), height_m (y)
and depth_m (z): the catalogue's size (the source model is scaled to it; decimation can move
the mesh's extremes by a few millimetres, and the record gives the mesh's own size). Front: +z,
the side Sweet Home 3D shows in its front view (a chair's seat, a TV's screen and a wardrobe's
doors face +z). Colours of untextured materials are packed into the
mesh's texture atlas, so every model is one trimesh with TextureVisuals (uv + image).
"""

from __future__ import annotations

from typing import Literal

from schemas.base import Record

# "ceiling": hung from the ceiling (pendant lamps); the agreed four plus that one
Placement = Literal["floor", "wall", "surface", "opening", "ceiling"]


class AssetRecord(Record):
    SCHEMA_NAME = "asset"
    SCHEMA_VERSION = 3  # 3: two_sided_faces; 2: factory and seed

    asset_id: str  # "<library slug>.<model slug>", also the GLB's file name
    library: str  # e.g. "Scopia", "BlendSwap-CC-0", "SweetHome3D-default", "objathor", "Infinigen"
    source_id: str  # the id inside its library (Sweet Home 3D `id#N`, objathor uid)
    name: str
    category: str
    tags: list[str]
    width_m: float  # along x; the GLB's own extent (the catalogue's, give or take decimation)
    depth_m: float  # along z (front is +z)
    height_m: float  # along y
    elevation_m: float  # the library's default height of the bottom above the floor
    door_or_window: bool
    placement: Placement  # where it goes: see pipeline/assets/catalogue.py `placement_of`
    licence: str  # a short identifier: cc0-1.0, cc-by-3.0, cc-by-3.0-us, ...
    licence_text: str  # the library's own licence line
    creator: str
    source_sha256: str  # of the file the model came from (the .deb, .sh3f or .pkl.gz)
    source_triangles: int
    triangles: int  # after decimation
    textures: int  # texture images the source model uses (0: colours only)
    model_path: str  # relative to the assets directory: models/<asset_id>.glb
    concave_faces: int = 0  # source faces triangulated on their plane (pipeline/assets/polygons)
    glass_triangles: int = 0  # left out of a door or window (pipeline/assets/glass.py)
    # faces the camera would see from behind, given a twin wound the other way (in `triangles`;
    # pipeline/assets/views.py two_sided_where_seen)
    two_sided_faces: int = 0
    # Infinigen's: the procedural factory and the seed the model was generated from
    factory: str | None = None
    seed: int | None = None


class TextureRecord(Record):
    SCHEMA_NAME = "asset_texture"
    SCHEMA_VERSION = 1

    texture_id: str  # Sweet Home 3D's id without the creator: textures/<texture_id>.png
    library: str
    source_id: str
    name: str
    category: str  # Sweet Home 3D's: Floor, Wall, Sky, Miscellaneous, ...
    width_m: float  # of one tile
    height_m: float
    licence: str
    licence_text: str
    creator: str
    source_sha256: str
    image_path: str  # relative to the assets directory
