"""prompts/layout/shapes.yaml: the one table of mesh-kind rules, checked when read."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from pipeline.layout.shapes import SHAPES_FILE, load_shape_rules
from pipeline.scene.meshes import BUILDERS


def test_every_mesh_kind_has_rules_and_a_builder():
    rules = load_shape_rules()
    assert set(rules.families) == set(BUILDERS)
    assert rules.front <= rules.faced
    assert {"shelf", "cabinet", "counter"} <= rules.front and "chair" in rules.faced - rules.front


def test_hang_heights_fixed_ranged_and_default():
    rules = load_shape_rules()
    rng = np.random.default_rng(0)
    assert rules.hang_height("mirror", rng) == 1.45
    assert rules.hang_height("box", rng) == rules.default_hang_m
    lo, hi = rules.hang_m["shelf"]
    assert all(lo <= rules.hang_height("shelf", rng) <= hi for _ in range(20))


def test_a_missing_kind_or_a_bad_value_is_one_line_naming_it(tmp_path):
    raw = yaml.safe_load(SHAPES_FILE.read_text())
    del raw["shapes"]["sofa"]
    path = tmp_path / "shapes.yaml"
    path.write_text(yaml.safe_dump(raw))
    with pytest.raises(ValueError, match=r"missing \['sofa'\]") as caught:
        load_shape_rules(path)
    assert "\n" not in str(caught.value)
    raw = yaml.safe_load(SHAPES_FILE.read_text())
    raw["shapes"]["bed"]["families"] = []
    path.write_text(yaml.safe_dump(raw))
    with pytest.raises(ValueError, match=r"shapes\.bed\.families"):
        load_shape_rules(path)
