"""The big modules stay split along their seams (issue 28, point 6), and the numpy reference
implementations the tests and benchmarks check compiled code against live in
`pipeline/reference/`, which no stage imports (so a change to a reference reruns nothing)."""

from __future__ import annotations

import ast
from pathlib import Path

import yaml

from tests.end_to_end.test_dvc_deps import import_closure

ROOT = Path(__file__).resolve().parents[2]
# the packages the old flat modules became, and the most lines one of their modules may hold
SPLIT = {
    "pipeline/layout/place": 250,  # was place.py, 1,065 lines
    "pipeline/sim/raster": 350,  # was raster.py, 862 lines
    "pipeline/download": 200,  # was download.py, 633 lines
    "pipeline/layout/planner": 250,  # plan.py was 600 lines, one class of 300
    "pipeline/episodes": 300,  # was episodes.py, 1,011 lines
}
# the 300-line planner run was one; the largest now is the Rasterizer (251 lines: one frame's
# z-buffer, mask and textured shading, kept as one class)
MAX_CLASS_LINES = 260
# references still in production modules: one a fallback production calls, the others in
# modules the layers branch moves (pipeline/scene/); named here so a new one fails
LEFT_IN_PLACE = {
    "pipeline/sim/world.py": {"face_colours_reference", "colour_groups_reference"},
    "pipeline/scene/library.py": {"tinted_pixels_reference"},
}


def _lines(path: Path) -> int:
    return len(path.read_text().splitlines())


def test_the_split_packages_hold_no_big_module():
    too_big = []
    for folder, limit in SPLIT.items():
        modules = sorted((ROOT / folder).glob("*.py"))
        assert modules, f"{folder}: no package here"
        too_big += [f"{m.relative_to(ROOT)}: {_lines(m)} lines (at most {limit})"
                    for m in modules if _lines(m) > limit]
    assert not too_big, "\n".join(too_big)
    for old in ("pipeline/layout/place.py", "pipeline/sim/raster.py", "pipeline/download.py",
                "pipeline/episodes.py"):
        assert not (ROOT / old).exists(), f"{old} is back beside its package"


def test_no_class_of_the_split_packages_is_a_module_in_disguise():
    big = []
    for folder in SPLIT:
        for path in sorted((ROOT / folder).glob("*.py")):
            for node in ast.parse(path.read_text()).body:
                if isinstance(node, ast.ClassDef):
                    size = node.end_lineno - node.lineno + 1
                    if size > MAX_CLASS_LINES:
                        big.append(f"{path.relative_to(ROOT)}: class {node.name}, {size} lines")
    assert not big, "\n".join(big)


def _reference_defs(path: Path) -> set[str]:
    """Functions and methods named *_reference defined in the module."""
    return {n.name for n in ast.walk(ast.parse(path.read_text()))
            if isinstance(n, ast.FunctionDef | ast.AsyncFunctionDef)
            and n.name.endswith("_reference")}


def test_numpy_references_live_in_pipeline_reference():
    stray = []
    for path in sorted((ROOT / "pipeline").rglob("*.py")):
        rel = path.relative_to(ROOT).as_posix()
        if rel.startswith("pipeline/reference/"):
            continue
        extra = _reference_defs(path) - LEFT_IN_PLACE.get(rel, set())
        stray += [f"{rel}: {name}" for name in sorted(extra)]
    assert not stray, "move to pipeline/reference/:\n" + "\n".join(stray)
    moved = set().union(*(_reference_defs(p) for p in (ROOT / "pipeline/reference").glob("*.py")))
    assert {"bfs_reference", "greedy_filter_reference", "shade_reference",
            "visible_triangles_reference", "uv_maps_reference"} <= moved


def test_no_stage_imports_a_reference():
    stages = yaml.safe_load((ROOT / "dvc.yaml").read_text())["stages"]
    reached = []
    for name, entry in stages.items():
        cmd = entry.get("cmd", "")
        if not cmd.startswith("python -m stages."):
            continue
        entry_file = ROOT / (cmd.removeprefix("python -m ").split()[0].replace(".", "/") + ".py")
        reached += [f"stage {name}: {path} (imported by {via})"
                    for path, via in import_closure(entry_file).items()
                    if path.startswith("pipeline/reference/")]
    assert not reached, "\n".join(reached)
