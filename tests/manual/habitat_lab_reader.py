"""One-off: habitat-lab's own ObjectNavDatasetV1 reader on the export. habitat-lab installs from
PyPI, but importing it needs habitat-sim's `magnum` bindings (no habitat-sim wheel installs here),
so `magnum` (and quaternion-free sim bits) are stood in by MagicMock for the import only; the
reader (`from_json`, ObjectGoalNavEpisode, ObjectGoal, AgentState) is habitat-lab's own code."""
import gzip
import importlib.abc
import importlib.machinery
import os
import sys
from unittest import mock


class _Meta(type):
    def __getattr__(cls, attr):
        if attr.startswith("__"):
            raise AttributeError(attr)
        return mock.MagicMock()


class _Stand(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    def find_spec(self, name, path, target=None):
        if name.split(".")[0] in ("magnum", "habitat_sim", "corrade"):
            return importlib.machinery.ModuleSpec(name, self, is_package=True)
    def create_module(self, spec):
        import types

        class Stand(types.ModuleType):
            def __getattr__(self, attr):
                if attr.startswith("__"):
                    raise AttributeError(attr)
                value = _Meta(attr, (), {"__init__": lambda self, *a, **k: None,
                                       "__getattr__": lambda self, a: mock.MagicMock()}) if attr[:1].isupper() else mock.MagicMock()
                setattr(self, attr, value)
                return value

        m = Stand(spec.name); m.__path__ = []; return m
    def exec_module(self, module):
        pass

sys.meta_path.insert(0, _Stand())
from habitat.datasets.object_nav.object_nav_dataset import ObjectNavDatasetV1

dest = sys.argv[1]
total = 0
for split in sorted(os.listdir(f"{dest}/objectnav")):
    ds = ObjectNavDatasetV1()
    with gzip.open(f"{dest}/objectnav/{split}/{split}.json.gz", "rt") as f:
        ds.from_json(f.read(), scenes_dir=dest)
    total += len(ds.episodes)
    e = ds.episodes[0]
    assert all(os.path.exists(ep.scene_id) for ep in ds.episodes)
    assert all(ep.goals and ep.goals[0].view_points for ep in ds.episodes)
    print(split, len(ds.episodes), "episodes;", e.scene_id, e.object_category, e.start_position,
          e.start_rotation, e.goals[0].object_id, e.goals[0].view_points[0].agent_state,
          len(e.shortest_paths[0]), e.shortest_paths[0][-1])
print("total", total)
