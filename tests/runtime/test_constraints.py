"""constraints.txt pins the versions that built the committed dvc.lock, and the venv follows it.

A fresh clone once got pyarrow 27.0.0 from PyPI where the lock was built with 26.0.1, and every
Parquet file from describe on changed (the footer names its writer). The libraries below write
output bytes the same way: a release of any of them would change dvc.lock without a line of ours.
"""

from __future__ import annotations

import re
import tomllib
from importlib import metadata

import pytest

from pipeline.config import REPO_ROOT

# Each writes bytes that dvc.lock hashes: Parquet, PNG streams, meshes, decimation, CSG, rasters.
OUTPUT_WRITERS = (
    "pyarrow", "numpy", "numba", "llvmlite", "opencv-python-headless", "deflate", "trimesh",
    "fast-simplification", "manifold3d", "scipy", "shapely", "pillow", "pybullet", "rouge-score",
    "pyyaml", "pydantic",
)


def _canonical(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def _pins() -> dict[str, str]:
    pins: dict[str, str] = {}
    for line in (REPO_ROOT / "constraints.txt").read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            name, _, version = line.partition("==")
            assert version, f"constraints.txt: {line!r} is not an exact pin (name==version)"
            pins[_canonical(name)] = version
    return pins


def _requirement_name(requirement: str) -> str:
    return _canonical(re.split(r"[\s<>=!~;\[]", requirement, maxsplit=1)[0])


def _pyproject() -> dict:
    return tomllib.loads((REPO_ROOT / "pyproject.toml").read_text())


def test_every_dependency_is_pinned() -> None:
    project = _pyproject()["project"]
    wanted = list(project["dependencies"]) + list(project["optional-dependencies"]["test"])
    missing = sorted({_requirement_name(r) for r in wanted} - set(_pins()))
    assert not missing, f"constraints.txt pins no version of {missing}"


def test_pyproject_pins_agree() -> None:
    pins = _pins()
    for requirement in _pyproject()["project"]["dependencies"]:
        exact = re.search(r"==\s*([^\s,;]+)", requirement)
        if exact:
            name = _requirement_name(requirement)
            assert pins[name] == exact.group(1), (
                f"pyproject pins {name} {exact.group(1)}, constraints.txt {pins[name]}"
            )


@pytest.mark.parametrize("name", OUTPUT_WRITERS)
def test_venv_has_the_pinned_output_writers(name: str) -> None:
    pinned = _pins().get(_canonical(name))
    assert pinned, f"constraints.txt does not pin {name}, which writes output bytes"
    installed = metadata.version(name)
    assert installed == pinned, (
        f"{name} {installed} is installed, constraints.txt pins {pinned}: outputs may differ from "
        "dvc.lock; rebuild the venv with `make venv` (it installs with -c constraints.txt)"
    )
