"""dvc.yaml lists the code each stage runs: the import closure of `stages/<name>.py` over the
repository's own packages, derived here from the source. A module missing from a stage's deps
would let DVC (and the checkpoints, which hash the same list) reuse outputs built by other code."""

from __future__ import annotations

import ast
import re
from functools import cache
from pathlib import Path

import yaml

from tests.support.tiny import make_params

ROOT = Path(__file__).resolve().parents[2]
PACKAGES = ("pipeline", "stages", "schemas")
# Where per-item work runs; outputs are byte-identical whatever the backend (as for the
# undeclared `execution.*` params), so a stage does not rerun when these change.
EXEMPT = {"pipeline/execution.py", "pipeline/local_backend.py", "pipeline/ray_backend.py",
          "pipeline/ray_files.py"}


def _module_path(module: str) -> Path | None:
    base = ROOT.joinpath(*module.split("."))
    for path in (base.with_suffix(".py"), base / "__init__.py"):
        if path.is_file():
            return path
    return None


def _package_of(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts[:-1])


@cache
def _imported(path: Path) -> set[str]:
    """Every module an `import` anywhere in the file names (in-function imports included)."""
    names: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                package = _package_of(path).split(".")
                package = package[: len(package) - node.level + 1]
                base = ".".join([*package, base] if base else package)
            names.add(base)
            names.update(f"{base}.{alias.name}" for alias in node.names)
    return {n for n in names if n.split(".")[0] in PACKAGES}


DATA_REF = re.compile(r'PROMPTS_DIR((?:\s*/\s*"[^"]+")+)')


def data_files(path: Path) -> list[str]:
    """The prompts/ files or folders a module names as `PROMPTS_DIR / "a" / "b"`."""
    found = []
    for match in DATA_REF.finditer(path.read_text()):
        parts = re.findall(r'"([^"]+)"', match.group(1))
        found.append("/".join(["prompts", *parts]))
    return found


def _has_code(path: Path) -> bool:
    """A package __init__ holding only a docstring runs nothing a stage could depend on."""
    body = ast.parse(path.read_text()).body
    return any(not (isinstance(s, ast.Expr) and isinstance(s.value, ast.Constant)) for s in body)


def import_closure(entry: Path) -> dict[str, str]:
    """repo-relative path -> the module that first imports it, for every module reached."""
    seen: dict[str, str] = {entry.relative_to(ROOT).as_posix(): "(the stage)"}
    todo = [entry]
    while todo:
        current = todo.pop()
        for module in sorted(_imported(current)):
            parts = module.split(".")
            for k in range(1, len(parts) + 1):  # importing a.b.c runs a and a.b first
                path = _module_path(".".join(parts[:k]))
                if path is None:
                    continue
                rel = path.relative_to(ROOT).as_posix()
                if rel in seen or (path.name == "__init__.py" and not _has_code(path)):
                    continue
                seen[rel] = current.relative_to(ROOT).as_posix()
                todo.append(path)
    return seen


def _stages() -> dict[str, dict]:
    return yaml.safe_load((ROOT / "dvc.yaml").read_text())["stages"]


def _code_deps(entry: dict) -> list[str]:
    deps = [d if isinstance(d, str) else next(iter(d)) for d in entry.get("deps") or []]
    return [d for d in deps if not d.startswith("artifacts")]


def _covered(path: str, deps: list[str]) -> list[str]:
    return [d for d in deps if path == d or path.startswith(d.rstrip("/") + "/")]


def deps_problems() -> list[str]:
    problems = []
    for name, entry in _stages().items():
        cmd = entry.get("cmd", "")
        if not cmd.startswith("python -m stages."):
            continue
        deps = _code_deps(entry)
        for dep in sorted({d for d in deps if deps.count(d) > 1}):
            problems.append(f"dvc.yaml: stage {name}: {dep} is listed twice")
        for dep in deps:
            if not (ROOT / dep).exists():
                problems.append(f"dvc.yaml: stage {name}: {dep} does not exist")
        entry_file = ROOT / (cmd.removeprefix("python -m ").split()[0].replace(".", "/") + ".py")
        for path, via in sorted(import_closure(entry_file).items()):
            if path in EXEMPT:
                continue
            for data in data_files(ROOT / path):
                if not _covered(data, deps):
                    problems.append(f"dvc.yaml: stage {name}: add {data} to deps (read by {path})")
            covering = _covered(path, deps)
            if not covering:
                problems.append(f"dvc.yaml: stage {name}: add {path} to deps (imported by {via})")
            elif len(covering) > 1:
                problems.append(f"dvc.yaml: stage {name}: {path} is listed twice "
                                f"({', '.join(covering)})")
    return problems


def test_every_stage_lists_the_code_it_imports_once():
    problems = deps_problems()
    assert not problems, "\n" + "\n".join(problems)


def test_the_closure_follows_in_function_and_package_imports():
    closure = import_closure(ROOT / "stages" / "grid.py")
    assert "pipeline/grid.py" in closure and "pipeline/pictures/house.py" in closure
    assert "pipeline/layout/__init__.py" not in closure  # a docstring only
    assert closure["pipeline/pictures/grid.py"] == "stages/grid.py"
    assert data_files(ROOT / "pipeline" / "layout" / "walls.py") == ["prompts/layout/finishes.yaml"]


def test_checkpoints_fingerprint_exactly_the_declared_deps(tmp_path):
    from pipeline.checkpoint import stage_fingerprint
    from pipeline.paths import Artifacts

    entry = _stages()["grid"]
    fingerprint = stage_fingerprint("grid", entry, make_params(), Artifacts(tmp_path))
    listed = [d if isinstance(d, str) else next(iter(d)) for d in entry["deps"]]
    assert sorted(fingerprint["deps"]) == sorted(set(listed))
