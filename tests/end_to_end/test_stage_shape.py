"""Every stage has one shape: its module reads, calls domain functions, writes and reports
metrics. Types and aggregation live in domain modules, which get paths (never the artifacts
root), and the artifacts' file names are spelled once, in pipeline/paths.py."""

from __future__ import annotations

import ast
import re
from pathlib import Path

from pipeline.config import REPO_ROOT
from pipeline.paths import Artifacts, pipeline_stages

STAGES_DIR = REPO_ROOT / "stages"
# the stages' domain modules: what their entry points call for the work
DOMAIN = ["pipeline/grid_run.py", "pipeline/grid_task.py", "pipeline/layout_run.py",
          "pipeline/layout_task.py", "pipeline/episodes_run.py",
          *(f"pipeline/episodes/{m}.py" for m in ("base", "targets", "house_sim", "goal",
                                                  "replay", "house", "metrics")),
          "pipeline/evaluate/harness.py", "pipeline/evaluate/agents.py",
          "pipeline/evaluate/metrics.py", "pipeline/describe/generate.py",
          "pipeline/publish/build.py", "pipeline/publish/card.py"]
FILE_NAMES = ("houses.parquet", "grids.parquet", "episodes.parquet", "accepted.parquet",
              "samples.parquet", "metrics.json", "rejected.parquet")


def _tree(path: Path) -> ast.Module:
    return ast.parse(path.read_text(encoding="utf-8"))


def test_stage_modules_hold_no_types():
    """A class in a stage module is a type or an aggregation that belongs in the domain
    (stages/common.py's StageError is the stages' own)."""
    found = [f"{path.name}:{node.lineno} {node.name}"
             for path in sorted(STAGES_DIR.glob("*.py")) if path.name != "common.py"
             for node in ast.walk(_tree(path)) if isinstance(node, ast.ClassDef)]
    assert not found, f"classes in stage modules: {found}"


def _imported_names(tree: ast.Module) -> set[str]:
    return {alias.name for node in ast.walk(tree) if isinstance(node, ast.ImportFrom)
            for alias in node.names}


def test_domain_modules_never_see_the_artifacts_root():
    seen = [module for module in DOMAIN
            if (REPO_ROOT / module).exists()
            and "Artifacts" in _imported_names(_tree(REPO_ROOT / module))]
    assert not seen, f"domain modules importing Artifacts: {seen}"


def test_artifact_file_names_are_spelled_in_paths_only():
    pattern = re.compile(r"[\"'](" + "|".join(re.escape(n) for n in FILE_NAMES) + r")[\"']")
    found = []
    for path in sorted([*REPO_ROOT.glob("pipeline/**/*.py"), *STAGES_DIR.glob("*.py")]):
        if path == REPO_ROOT / "pipeline" / "paths.py":
            continue
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            if pattern.search(line):
                found.append(f"{path.relative_to(REPO_ROOT)}:{number}")
    assert not found, f"artifact file names spelled outside pipeline/paths.py: {found}"


def test_artifacts_name_the_files_dvc_yaml_declares():
    """The file names of pipeline/paths.py are the outputs dvc.yaml declares."""
    root = Artifacts(Path("artifacts"))
    files = [root.accepted_file, root.houses_file, root.grids_file, root.episodes_file,
             root.instruct_samples_file, root.postprocess_samples_file]
    outs = (REPO_ROOT / "dvc.yaml").read_text(encoding="utf-8")
    for path in files:
        assert f"- {path.as_posix()}" in outs, path


def test_the_stage_list_is_dvc_yamls():
    from pipeline.cli import STAGES

    assert STAGES == list(pipeline_stages())
    assert pipeline_stages()[0] == "check" and "publish" in pipeline_stages()
    assert sorted(p.stem for p in STAGES_DIR.glob("*.py")
                  if p.stem not in ("__init__", "common")) == sorted(pipeline_stages())
