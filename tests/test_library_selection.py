"""Selection prefers catalogue types a library model draws (`layout.match.prefer_library`), as
Holodeck draws from the assets it has: seeded, holders and named objects kept, off at 0."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from pipeline.config import LayoutParams, MatchParams
from pipeline.layout.furnish import _preference
from pipeline.layout.select import LibraryPreference, select_objects
from tests.test_furnish import BODY, SHOP, two_room_house

MATCHED = frozenset({"cup", "sofa", "round table", "cafe chair", "painting"})


def _has_model(entry) -> bool:
    return entry.type in MATCHED


def _picks(seed: int, leave_out: float | None, named=()):
    pref = None if leave_out is None else LibraryPreference(_has_model, leave_out, 100.0)
    picks = select_objects(two_room_house(), SHOP, list(named), np.random.default_rng(seed),
                           LayoutParams(), BODY.step_over_m, preference=pref)
    return [(room, p.entry.type, p.count) for room, ps in picks.items() for p in ps]


def _share(picks) -> float:
    total = sum(n for _, _, n in picks)
    return sum(n for _, t, n in picks if t in MATCHED) / total


def test_preferred_types_take_a_larger_share_of_the_objects():
    seeds = range(12)
    before = np.mean([_share(_picks(s, None)) for s in seeds])
    after = np.mean([_share(_picks(s, 0.65)) for s in seeds])
    assert after > before + 0.1, (before, after)


def test_leaving_out_everything_keeps_only_models_holders_and_named_types():
    holders = {o.type for o in SHOP.objects if o.holds}
    for seed in range(6):
        picks = _picks(seed, 1.0, named=["wall mirror"])
        types = {t for _, t, _ in picks}
        assert types <= MATCHED | holders | {"wall mirror"}, types - MATCHED - holders
        assert "wall mirror" in types  # the description asked for it
        assert types & MATCHED


def test_the_preference_is_seeded():
    assert _picks(3, 0.65) == _picks(3, 0.65)
    assert any(_picks(s, 0.65) != _picks(s + 1, 0.65) for s in range(4))


def test_off_without_a_library_or_at_zero():
    class NoLibrary:
        library = None

    class WithLibrary:
        library = SimpleNamespace(models=["a model"])

        def match(self, entry):
            return entry.type if entry.type in MATCHED else None

    on = LayoutParams(match=MatchParams(prefer_library=0.65))
    off = LayoutParams(match=MatchParams(prefer_library=0.0))
    assert _preference(NoLibrary(), on) is None
    assert _preference(None, on) is None
    assert _preference(WithLibrary(), off) is None
    pref = _preference(WithLibrary(), on)
    assert pref is not None and pref.leave_out == 0.65
    assert [pref.has_model(o) for o in SHOP.objects] == [o.type in MATCHED for o in SHOP.objects]
