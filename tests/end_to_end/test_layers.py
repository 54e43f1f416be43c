"""The code's layers point one way: schemas -> runtime -> shared domain -> stage domain -> entry
points. A module imports only from its own layer or the ones before it (in-function imports
counted, as DVC's deps are), no two modules import each other round a cycle, and a stage imports
only what its work needs (its import closure is its DVC deps: a smaller one reruns it less)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from tests.end_to_end.test_dvc_deps import (
    PACKAGES,
    ROOT,
    _has_code,
    _imported,
    _module_path,
    import_closure,
)

# Earlier layers first. A module belongs to the layer of its longest matching prefix.
LAYERS: list[tuple[str, tuple[str, ...]]] = [
    ("schemas", ("schemas",)),  # records, their Arrow schemas, the closed vocabularies
    ("runtime", (  # params, paths, atomic files, parquet, workers, checkpoints: no domain
        "pipeline.config", "pipeline.paths", "pipeline.io", "pipeline.parquet", "pipeline.memo",
        "pipeline.geometry", "pipeline.seeding", "pipeline.progress", "pipeline.interrupt",
        "pipeline.execution", "pipeline.local_backend", "pipeline.ray_backend",
        "pipeline.ray_files", "pipeline.checkpoint", "pipeline.png", "pipeline.manifest",
        "pipeline.profile", "pipeline.headline", "pipeline.paper", "pipeline.frames",
        "pipeline.llm.redact", "pipeline.registry", "pipeline.hf_features", "pipeline.hf_shards",
    )),
    # shared domain, in three steps: what a house is built from, language models and text;
    # the simulator over it; the reachable grid and the planner over the simulator's moves
    ("scene", ("pipeline.scene", "pipeline.llm", "pipeline.text")),
    ("simulator", ("pipeline.sim",)),
    ("navigation", ("pipeline.grid", "pipeline.planning")),
    ("stage domain", (  # one stage's work each (pictures: what the stages and `show` draw)
        "pipeline.describe", "pipeline.assets", "pipeline.layout", "pipeline.layout_task",
        "pipeline.grid_task", "pipeline.grid_run", "pipeline.layout_run", "pipeline.episodes_run",
        "pipeline.episodes", "pipeline.instruct", "pipeline.postprocess",
        "pipeline.publish", "pipeline.evaluate", "pipeline.export", "pipeline.pictures",
    )),
    # the numpy references compiled and optimised code is checked against: tests and bench only
    ("reference", ("pipeline.reference",)),
    # the DVC stages, the `divscene` commands and NavEnv, the step API over a built dataset
    ("entry points", ("stages", "pipeline.cli", "pipeline.download", "pipeline.env")),
]
STAGE_DOMAIN = "stage domain"
# One stage's domain code imports another's only here, each for a reason; anything shared
# more widely belongs in an earlier layer (as the manifest's format, once publish's, now is).
STAGE_DOMAIN_EDGES = {
    ("pipeline.evaluate", "pipeline.instruct"): "the agents are prompted as the samples are",
    ("pipeline.layout_task", "pipeline.layout"): "the layout stage's per-house task",
    ("pipeline.layout_run", "pipeline.layout"): "the layout stage's aggregation",
    ("pipeline.grid_run", "pipeline.grid_task"): "the grid stage's aggregation",
    ("pipeline.episodes_run", "pipeline.episodes"): "the episodes stage's aggregation",
    ("pipeline.pictures", "pipeline.episodes"): "an episode picture's errors are the stage's",
    ("pipeline.publish", "pipeline.pictures"): "a top-down plan when layout wrote no picture",
}
GRID_CLOSURE_MAX = 30  # modules, the stage's own and the worker backends' included


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def modules() -> dict[str, Path]:
    """Every module of the repository's packages, docstring-only package __init__s left out."""
    paths = [p for package in PACKAGES for p in sorted((ROOT / package).rglob("*.py"))]
    return {_module_name(p): p for p in paths if p.name != "__init__.py" or _has_code(p)}


def layer_of(module: str) -> int | None:
    best: tuple[int, int] | None = None  # (prefix length, layer index)
    for index, (_, prefixes) in enumerate(LAYERS):
        for prefix in prefixes:
            if module == prefix or module.startswith(prefix + "."):
                if best is None or len(prefix) > best[0]:
                    best = (len(prefix), index)
    return None if best is None else best[1]


def edges(path: Path) -> set[str]:
    """The repository modules a file's imports run (a.b.c runs a and a.b first), docstring-only
    package __init__s left out: importing one runs nothing."""
    out = set()
    for name in _imported(path):
        parts = name.split(".")
        for k in range(1, len(parts) + 1):
            target = _module_path(".".join(parts[:k]))
            if target is None or target == path:
                continue
            if target.name == "__init__.py" and not _has_code(target):
                continue
            out.add(_module_name(target))
    return out


def package_of(module: str) -> str:
    """pipeline.<package> (or the top-level module); schemas and stages as one each."""
    parts = module.split(".")
    return ".".join(parts[:2]) if parts[0] == "pipeline" and len(parts) > 1 else parts[0]


def stage_domain_problems(graph: dict[str, set[str]]) -> list[str]:
    own = [name for name, _ in LAYERS].index(STAGE_DOMAIN)
    problems = []
    for module in sorted(graph):
        for target in sorted(graph[module]):
            pair = (package_of(module), package_of(target))
            if layer_of(module) == own == layer_of(target) and pair[0] != pair[1] \
                    and pair not in STAGE_DOMAIN_EDGES:
                problems.append(f"{module} imports {target}: another stage's domain code "
                                "(move what both need to an earlier layer)")
    return problems


def layer_problems(graph: dict[str, set[str]]) -> list[str]:
    problems = []
    for module in sorted(graph):
        own = layer_of(module)
        if own is None:
            problems.append(f"{module}: in no layer (add it to LAYERS in "
                            "tests/end_to_end/test_layers.py)")
            continue
        for target in sorted(graph[module]):
            theirs = layer_of(target)
            if theirs is not None and theirs > own:
                problems.append(f"{module} ({LAYERS[own][0]}) imports {target} "
                                f"({LAYERS[theirs][0]}, a later layer)")
    return problems


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components of more than one node (Tarjan's, iterative)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph.get(root, ()))))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = len(index)
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(graph.get(child, ())))))
                elif child in on_stack:
                    low[node] = min(low[node], index[child])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    top = stack.pop()
                    on_stack.discard(top)
                    component.append(top)
                    if top == node:
                        break
                if len(component) > 1:
                    found.append(sorted(component))
    return found


def package_graph(graph: dict[str, set[str]]) -> dict[str, set[str]]:
    """pipeline.<package> (or the top-level module) -> the ones it imports from."""
    out: dict[str, set[str]] = {}
    for module, targets in graph.items():
        out.setdefault(package_of(module), set()).update(
            package_of(t) for t in targets if package_of(t) != package_of(module))
    return out


@pytest.fixture(scope="module")
def graph() -> dict[str, set[str]]:
    return {name: edges(path) for name, path in modules().items()}


def test_every_import_points_to_its_own_or_an_earlier_layer(graph):
    problems = layer_problems(graph)
    assert not problems, "\n" + "\n".join(problems)


def test_stage_domains_import_each_other_only_where_listed(graph):
    problems = stage_domain_problems(graph)
    assert not problems, "\n" + "\n".join(problems)


def test_no_module_or_package_imports_round_a_cycle(graph):
    assert cycles(graph) == []
    assert cycles(package_graph(graph)) == []


def test_the_checks_catch_what_they_are_for():
    # an upward import (the simulator reaching for the episode planner) and a cycle
    assert layer_problems({"pipeline.sim.agent": {"pipeline.planning"}}) == [
        "pipeline.sim.agent (simulator) imports pipeline.planning (navigation, a later layer)"]
    assert layer_problems({"pipeline.nowhere": set()})[0].startswith("pipeline.nowhere: in no")
    assert cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    # the LLaVA export reaching into the publish stage for the manifest's safe paths
    assert stage_domain_problems({"pipeline.instruct.export": {"pipeline.publish.manifest"}})
    assert layer_of("pipeline.layout.planner.plan") == layer_of("pipeline.layout")
    assert layer_of("pipeline.llm.redact") < layer_of("pipeline.llm.base")


def test_in_function_imports_are_edges(tmp_path):
    # edges() sees the import inside a function (as Python runs it when the function is called)
    assert "pipeline.scene.house" in edges(ROOT / "pipeline" / "pictures" / "house_files.py")
    assert "pipeline.describe.offline" in edges(ROOT / "pipeline" / "describe" / "backend.py")


def test_package_inits_run_nothing():
    """Importing pipeline.sim.camera must not import the agent, nor pipeline.publish.manifest the
    whole publish stage: every package __init__ is a docstring (stages/ installs the Ctrl-C
    handler before a stage's heavy imports, see stages/__init__.py)."""
    eager = [path.relative_to(ROOT).as_posix() for package in PACKAGES
             for path in sorted((ROOT / package).rglob("__init__.py")) if _has_code(path)]
    assert eager == ["stages/__init__.py"]


def test_the_grid_stage_imports_only_what_it_needs():
    closure = import_closure(ROOT / "stages" / "grid.py")
    assert len(closure) <= GRID_CLOSURE_MAX, sorted(closure)
    # it draws reachable cells over the top-down plan: no meshes, no simulator, no renderer
    assert not [p for p in closure if p.startswith(("pipeline/scene/", "pipeline/sim/"))]


def test_download_imports_no_simulator_or_publish_stage():
    closure = import_closure(ROOT / "pipeline" / "download" / "run.py")
    assert not [p for p in closure if p.startswith(("pipeline/sim/", "pipeline/publish/",
                                                    "pipeline/scene/"))], sorted(closure)


@pytest.mark.slow  # a fresh interpreter each
@pytest.mark.parametrize("entry", ["stages.grid", "stages.layout", "stages.publish",
                                   "pipeline.download.run", "pipeline.cli"])
def test_entry_points_that_draw_no_frames_load_no_simulator(entry):
    """In a fresh process, as `dvc repro` and `divscene` run them: importing the entry point
    loads neither pybullet nor numba (main's `divscene download` loaded both)."""
    code = (f"import sys, {entry}; print(' '.join(sorted(n for n in sys.modules "
            "if n.startswith(('pybullet', 'numba', 'pipeline.sim.')))))")
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.strip() == ""
