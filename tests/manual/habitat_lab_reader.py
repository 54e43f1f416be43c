"""habitat-lab's own ObjectNav reader on `divscene export habitat DEST` (run by hand, not by
pytest: habitat-lab is not a dependency).

    python3 -m venv /tmp/hab && /tmp/hab/bin/pip install habitat-lab
    /tmp/hab/bin/python tests/manual/habitat_lab_reader.py DEST

habitat-lab installs from PyPI, but importing it imports habitat-sim's compiled modules
(`habitat_sim`, `magnum`, `corrade`), and no habitat-sim wheel installs here. Those three are
stood in, for the import only, by empty modules; the code that reads the dataset
(`ObjectNavDatasetV1.from_json`, `ObjectGoalNavEpisode`, `ObjectGoal`, `ObjectViewLocation`,
`AgentState`, `ShortestPathPoint`) is habitat-lab's own and touches none of them.
"""

from __future__ import annotations

import gzip
import importlib.abc
import importlib.machinery
import os
import sys
import types
from unittest import mock

NATIVE = ("magnum", "habitat_sim", "corrade")


class _StandInType(type):
    def __getattr__(cls, attr):
        if attr.startswith("__"):
            raise AttributeError(attr)
        return mock.MagicMock()


def _stand_in_class(name: str) -> type:
    return _StandInType(name, (), {"__init__": lambda self, *a, **k: None,
                                   "__getattr__": lambda self, a: mock.MagicMock()})


class _StandInModule(types.ModuleType):
    def __getattr__(self, attr):
        if attr.startswith("__"):
            raise AttributeError(attr)
        value = _stand_in_class(attr) if attr[:1].isupper() else mock.MagicMock()
        setattr(self, attr, value)
        return value


class _StandIns(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    def find_spec(self, name, path, target=None):
        if name.split(".")[0] in NATIVE:
            return importlib.machinery.ModuleSpec(name, self, is_package=True)
        return None

    def create_module(self, spec):
        module = _StandInModule(spec.name)
        module.__path__ = []
        return module

    def exec_module(self, module):
        pass


def main(dest: str) -> None:
    sys.meta_path.insert(0, _StandIns())
    from habitat.datasets.object_nav.object_nav_dataset import ObjectNavDatasetV1

    total = 0
    for split in sorted(os.listdir(f"{dest}/objectnav")):
        dataset = ObjectNavDatasetV1()
        with gzip.open(f"{dest}/objectnav/{split}/{split}.json.gz", "rt") as f:
            dataset.from_json(f.read(), scenes_dir=dest)
        episodes = dataset.episodes
        assert all(os.path.exists(e.scene_id) for e in episodes)
        assert all(e.goals and e.goals[0].view_points for e in episodes)
        assert all(e.shortest_paths[0][-1].position
                   == e.goals[0].view_points[0].agent_state.position for e in episodes)
        total += len(episodes)
        first = episodes[0]
        print(f"{split}: {len(episodes)} episodes; first {first.scene_id} "
              f"{first.object_category!r} start {first.start_position} "
              f"{first.start_rotation}, goal view {first.goals[0].view_points[0].agent_state}")
    print(f"{total} episodes read by habitat-lab's ObjectNavDatasetV1")


if __name__ == "__main__":
    main(sys.argv[1])
