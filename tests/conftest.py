"""The session's fixtures; the factories and the tiny pipeline they build live in
tests/support/tiny.py (`make_params`, `TINY`, `procedural_assets`, `build_tiny_run`).

- `tiny_run` (session): describe -> layout -> grid -> episodes -> instruct -> postprocess on a
  few houses with small frames, built once per test session (once per xdist worker) into a
  temporary artifacts root. Tests read it; a test that writes must copy what it changes into
  its own tmp_path.
"""

from __future__ import annotations

import os

import pytest

from tests.support.tiny import TinyRun, build_tiny_run

os.environ.setdefault("DIVSCENE_NO_PROGRESS", "1")


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Under `--dist loadgroup` (`make test`), the tests of a file run on one worker, so its
    module fixtures (a built run, a DVC repository, a browser) are built once: each test with
    no `xdist_group` of its own gets its file's. Files that share something across files (a
    Ray instance) name one group, and so run on one worker, one after another."""
    for item in items:
        if item.get_closest_marker("xdist_group") is None:
            item.add_marker(pytest.mark.xdist_group(item.nodeid.split("::", 1)[0]))


@pytest.fixture(scope="session")
def tiny_run(tmp_path_factory: pytest.TempPathFactory) -> TinyRun:
    return build_tiny_run(tmp_path_factory)
