"""A library model takes the colour its object's name states (pipeline/scene/library.py tinted)."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh
from PIL import Image

from pipeline.scene.library import tinted

OAK = (0.62, 0.45, 0.28)


def _textured_box(texel_rgb: tuple[int, int, int], detail: bool = False) -> trimesh.Trimesh:
    box = trimesh.creation.box((1.0, 1.0, 1.0))
    pixels = np.zeros((8, 8, 4), dtype=np.uint8)
    pixels[..., :3] = texel_rgb
    if detail:
        pixels[::2, ::2, :3] = np.minimum(np.array(texel_rgb) * 2 + 4, 255)
    pixels[..., 3] = 255
    uv = np.random.default_rng(0).random((len(box.vertices), 2))
    material = trimesh.visual.material.SimpleMaterial(image=Image.fromarray(pixels, "RGBA"))
    box.visual = trimesh.visual.TextureVisuals(uv=uv, material=material)
    return box


def _mean(mesh: trimesh.Trimesh) -> np.ndarray:
    image = mesh.visual.material.image.convert("RGB")
    return np.asarray(image, dtype=np.float64).reshape(-1, 3).mean(axis=0) / 255


@pytest.mark.parametrize("texel", [(120, 90, 60), (10, 10, 6), (0, 0, 0)])
def test_the_model_takes_the_named_colour(texel: tuple[int, int, int]) -> None:
    """A mid-tone model is scaled; a near-black one (a black trunk named "oak") is lifted by
    an offset where the gain is capped, so it is not drawn black."""
    assert _mean(tinted(_textured_box(texel), OAK)) == pytest.approx(OAK, abs=0.06)


def test_detail_survives_the_tint() -> None:
    mesh = tinted(_textured_box((60, 45, 30), detail=True), OAK)
    image = mesh.visual.material.image.convert("RGB")
    assert len(np.unique(np.asarray(image).reshape(-1, 3), axis=0)) == 2


def test_only_a_stated_colour_tints_the_model() -> None:
    """The model takes the colour its name states; a plain "basketball" keeps its own orange
    (the catalogue's silent render material, white melamine, drew a white basketball)."""
    from pipeline.scene.catalogue import load_catalogue, name_states_colour

    colors = load_catalogue().modifiers.colors
    assert not name_states_colour("basketball", "melamine", colors)
    assert name_states_colour("oak steamer trunk", "oak", colors)
    assert name_states_colour("white upholstered dining chair", "velvet", colors)
    assert not name_states_colour("victorian cocktail drink", "laminate", colors)
