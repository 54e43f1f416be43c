"""The episodes tests' params (tests/episodes/test_episodes.py PARAMS over the tiny build's)
and their houses with grids, made once per module."""

from __future__ import annotations

import pytest

from pipeline.config import Params
from pipeline.grid import ReachableGrid
from schemas.house import House
from tests.episodes.test_episodes import PARAMS, build_houses, grid_for
from tests.support.tiny import make_params


@pytest.fixture(scope="module")
def params() -> Params:
    return make_params(PARAMS)


@pytest.fixture(scope="module")
def houses(params: Params) -> list[tuple[House, ReachableGrid]]:
    return [(h, grid_for(h, params)) for h in build_houses(params)]
