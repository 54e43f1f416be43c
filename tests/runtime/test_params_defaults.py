"""params.yaml is the one source of defaults: the models' defaults equal it, and the full-scale
profile is an overlay of only the keys that differ."""

from __future__ import annotations

import ast
import subprocess
import sys

import pytest
import yaml

from pipeline.config import REPO_ROOT, Params, ParamsError, load_params, parse_params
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


def _section_fields() -> list[tuple[str, str, ast.expr]]:
    """(class, field, default expression) of every field of pipeline/config.py's models."""
    tree = ast.parse((REPO_ROOT / "pipeline" / "config.py").read_text())
    fields = []
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            for st in node.body:
                if isinstance(st, ast.AnnAssign) and st.value is not None:
                    fields.append((node.name, st.target.id, st.value))
    return fields


def _is_params_yaml_default(value: ast.expr) -> bool:
    """`_d("key")`, `Field(_d("key"), ...)`, or a nested section's `Field(default_factory=X)`."""
    def is_d(e: ast.expr) -> bool:
        return isinstance(e, ast.Call) and getattr(e.func, "id", None) == "_d"

    if is_d(value):
        return True
    if isinstance(value, ast.Call) and getattr(value.func, "id", None) == "Field":
        if value.args:
            return is_d(value.args[0])
        factory = [k.value for k in value.keywords if k.arg == "default_factory"]
        return bool(factory) and getattr(factory[0], "id", "").endswith("Params")
    return False


def test_config_spells_no_default_of_its_own():
    """Every default of the params models is read from params.yaml (one source): a literal
    default in pipeline/config.py fails here. AssetSource is the schema of one item of
    assets.sources (its keys' absence means 'not this kind's'), not a section."""
    own = [f"{cls}.{name}" for cls, name, value in _section_fields()
           if cls != "AssetSource" and not _is_params_yaml_default(value)]
    assert not own, f"pipeline/config.py spells these defaults itself: {own}"
    keys = {ast.literal_eval(a) for _, _, v in _section_fields() for a in _d_keys(v)}
    raw = _leaves(yaml.safe_load((REPO_ROOT / "params.yaml").read_text()))
    nested_llm = {k for k in raw if ".llm." in k}
    assert set(raw) - nested_llm <= keys | {k for k in raw if k.startswith("assets.sources")}


def _d_keys(value: ast.expr) -> list[ast.expr]:
    return [n.args[0] for n in ast.walk(value)
            if isinstance(n, ast.Call) and getattr(n.func, "id", None) == "_d"]


def test_each_llm_section_fills_a_partial_block_from_its_own_defaults():
    """layout.llm and eval.llm share LLMParams with describe.llm; a block that sets only
    base_url keeps its own section's model and temperature, not the offline sampler's."""
    raw = yaml.safe_load((REPO_ROOT / "params.yaml").read_text())
    url = {"base_url": "http://127.0.0.1:9/v1"}
    params = parse_params({"layout": {"llm": url}, "eval": {"llm": url},
                           "describe": {"llm": url}})
    for section in ("describe", "layout", "eval"):
        llm = getattr(params, section).llm
        assert llm.base_url == url["base_url"]
        expected = {**raw[section]["llm"], **url}
        assert llm.model_dump(mode="json") == {k: expected[k] for k in llm.model_dump()}
    assert params.layout.llm.model != params.describe.llm.model
