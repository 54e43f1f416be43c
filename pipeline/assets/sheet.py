"""A contact sheet of converted models: each drawn from its front (+z), a little from above
and from the right, so a wrong front, a missing part or a dark material shows at a glance.

Flat-shaded triangles, each in the texel colour at its centroid, painted far to near (PIL);
a look for people, not a renderer of the dataset.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import trimesh
from PIL import Image, ImageDraw

TILE_PX = 200
LABEL_PX = 14
LIGHT = np.array([0.4, 0.8, 0.6]) / np.linalg.norm([0.4, 0.8, 0.6])


def _view(yaw_deg: float = 30.0, pitch_deg: float = 20.0) -> np.ndarray:
    """Rows: the camera's right, up and backward axes, for a camera on the +z side of the
    model turned yaw_deg towards +x and raised pitch_deg."""
    yaw, pitch = math.radians(yaw_deg), math.radians(pitch_deg)
    back = np.array([math.sin(yaw) * math.cos(pitch), math.sin(pitch),
                     math.cos(yaw) * math.cos(pitch)])
    right = np.cross([0.0, 1.0, 0.0], back)
    right /= np.linalg.norm(right)
    up = np.cross(back, right)
    return np.vstack([right, up, back])


def face_colours(mesh: trimesh.Trimesh) -> np.ndarray:
    """(n, 3) uint8: the texel under each face's UV centroid, or grey without a texture."""
    visual = mesh.visual
    material = getattr(visual, "material", None)
    image = getattr(material, "image", None) or getattr(material, "baseColorTexture", None)
    uv = getattr(visual, "uv", None)
    if image is None or uv is None or not len(uv):
        return np.full((len(mesh.faces), 3), 180, dtype=np.uint8)
    rgb = np.asarray(image.convert("RGB"))
    centre = uv[mesh.faces].mean(axis=1) % 1.0
    cols = np.clip((centre[:, 0] * rgb.shape[1]).astype(int), 0, rgb.shape[1] - 1)
    rows = np.clip(((1 - centre[:, 1]) * rgb.shape[0]).astype(int), 0, rgb.shape[0] - 1)
    return rgb[rows, cols]


def draw_model(mesh: trimesh.Trimesh, px: int = TILE_PX) -> Image.Image:
    view = _view()
    points = mesh.vertices @ view.T
    tri = points[mesh.faces]
    normals = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    lengths = np.linalg.norm(normals, axis=1)
    ok = lengths > 0
    normals[ok] /= lengths[ok, None]
    world_normals = normals @ view  # back to the model's frame for the light
    light = 0.35 + 0.65 * np.abs(world_normals @ LIGHT)
    colours = face_colours(mesh).astype(float) * light[:, None]
    lo, hi = points[:, :2].min(axis=0), points[:, :2].max(axis=0)
    scale = 0.9 * px / max(float((hi - lo).max()), 1e-6)
    centre = (lo + hi) / 2
    image = Image.new("RGB", (px, px), (235, 235, 240))
    draw = ImageDraw.Draw(image)
    for i in np.argsort(tri[:, :, 2].mean(axis=1), kind="stable"):  # far (-back) first
        xy = [(px / 2 + (p[0] - centre[0]) * scale, px / 2 - (p[1] - centre[1]) * scale)
              for p in tri[i]]
        draw.polygon(xy, fill=tuple(int(c) for c in np.clip(colours[i], 0, 255)))
    return image


def contact_sheet(models: Sequence[tuple[str, trimesh.Trimesh]], columns: int = 10) -> Image.Image:
    rows = max(1, math.ceil(len(models) / columns))
    sheet = Image.new("RGB", (columns * TILE_PX, rows * (TILE_PX + LABEL_PX)), "white")
    draw = ImageDraw.Draw(sheet)
    for k, (label, mesh) in enumerate(models):
        x, y = (k % columns) * TILE_PX, (k // columns) * (TILE_PX + LABEL_PX)
        sheet.paste(draw_model(mesh), (x, y))
        draw.text((x + 3, y + TILE_PX + 1), label[:32], fill="black")
    return sheet


def write_sheet(models: Sequence[tuple[str, trimesh.Trimesh]], path: Path,
                columns: int = 10) -> Path:
    tmp = path.with_name(path.name + ".tmp")
    contact_sheet(models, columns).save(tmp, format="PNG")
    tmp.replace(path)
    return path
