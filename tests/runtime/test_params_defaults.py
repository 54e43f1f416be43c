"""params.yaml is the one source of defaults: the models' defaults equal it, and the full-scale
profile is an overlay of only the keys that differ."""

from __future__ import annotations

import subprocess
import sys

import pytest
import yaml

from pipeline.config import REPO_ROOT, Params, ParamsError, load_params
from pipeline.profile import deep_merge, load_overlaid


def _leaves(data: dict, prefix: str = "") -> dict[str, object]:
    out: dict[str, object] = {}
    for key, value in data.items():
        if isinstance(value, dict):
            out.update(_leaves(value, f"{prefix}{key}."))
        else:
            out[f"{prefix}{key}"] = value
    return out


def test_model_defaults_equal_params_yaml():
    defaults = _leaves(Params().model_dump(mode="json"))
    declared = _leaves(load_params(REPO_ROOT / "params.yaml").model_dump(mode="json"))
    differ = {k: (defaults.get(k), declared.get(k)) for k in set(defaults) | set(declared)
              if defaults.get(k) != declared.get(k)}
    assert not differ, f"pipeline/config.py defaults differ from params.yaml: {differ}"


def test_full_profile_holds_only_keys_that_differ():
    base = _leaves(yaml.safe_load((REPO_ROOT / "params.yaml").read_text()))
    overlay = _leaves(yaml.safe_load((REPO_ROOT / "params-full.yaml").read_text()))
    assert overlay, "params-full.yaml is empty"
    for key, value in overlay.items():
        assert key in base, f"params-full.yaml: {key} is not a key of params.yaml"
        assert base[key] != value, f"params-full.yaml: {key} repeats params.yaml's {value!r}"
    full = load_overlaid(REPO_ROOT / "params.yaml", REPO_ROOT / "params-full.yaml")
    assert full.describe.n_houses == 4614
    assert (full.layout.split.valid_houses, full.layout.split.test_scene_types) == (27, 81)


def test_overlay_merges_sections_and_the_command_prints_valid_params(tmp_path):
    assert deep_merge({"a": {"b": 1, "c": 2}, "d": 3}, {"a": {"c": 5}}) == \
        {"a": {"b": 1, "c": 5}, "d": 3}
    (tmp_path / "bad.yaml").write_text("describe:\n  n_houses: -1\n")
    with pytest.raises(ParamsError, match="n_houses"):
        load_overlaid(REPO_ROOT / "params.yaml", tmp_path / "bad.yaml")
    out = subprocess.run([sys.executable, "-m", "pipeline.profile", "params.yaml",
                          "params-full.yaml"], cwd=REPO_ROOT, capture_output=True, text=True,
                         check=True).stdout
    (tmp_path / "merged.yaml").write_text(out)
    assert load_params(tmp_path / "merged.yaml").describe.n_houses == 4614
