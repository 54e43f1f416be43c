"""Selection prefers catalogue types a library model draws (`layout.match.prefer_library`), as
Holodeck draws from the assets it has, mostly by counts (`layout.match.library_copies`): seeded,
holders and named objects kept, the other types kept with small counts, off at 0."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from pipeline.config import LayoutParams, MatchParams
from pipeline.layout.furnish import _preference
from pipeline.layout.select import LibraryPreference, select_objects
from tests.layout.test_furnish import BODY, BY_TYPE, SHOP, two_room_house

MATCHED = frozenset({"cup", "sofa", "round table", "cafe chair", "painting"})


def _has_model(entry) -> bool:
    return entry.type in MATCHED


def _picks(seed: int, leave_out: float | None, named=(), copies: float = 1.0):
    pref = None if leave_out is None else LibraryPreference(_has_model, leave_out, 100.0, copies)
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

    on = LayoutParams(match=MatchParams(prefer_library=0.65, library_copies=2.5))
    off = LayoutParams(match=MatchParams(prefer_library=0.0))
    assert _preference(NoLibrary(), on) is None
    assert _preference(None, on) is None
    assert _preference(WithLibrary(), off) is None
    pref = _preference(WithLibrary(), on)
    assert pref is not None and pref.leave_out == 0.65 and pref.copies == 2.5
    assert [pref.has_model(o) for o in SHOP.objects] == [o.type in MATCHED for o in SHOP.objects]


def test_counts_alone_raise_the_share_and_keep_every_type():
    """Leaving nothing out, the preference still raises the share by counts: the drawn types
    take more copies, the others their small counts, and no type is lost."""
    seeds = range(12)
    before = [_picks(s, None) for s in seeds]
    after = [_picks(s, 0.0, copies=3.0) for s in seeds]
    assert np.mean([_share(p) for p in after]) > np.mean([_share(p) for p in before]) + 0.1
    assert np.mean([len({t for _, t, _ in p}) for p in after]) >= \
        np.mean([len({t for _, t, _ in p}) for p in before]) - 0.5


def test_max_count_by_kind():
    pref = LibraryPreference(_has_model, 0.0, 100.0, 2.5)
    assert pref.max_count(BY_TYPE["cup"]) == 15  # small, a model: 2.5 x its maximum (6)
    assert pref.max_count(BY_TYPE["cafe chair"]) == 6  # floor, a model: its catalogue maximum
    assert pref.max_count(BY_TYPE["book"]) == 10  # no model: its catalogue maximum
    capped = LibraryPreference(_has_model, 0.0, 100.0, 2.5, max_copies=8)
    assert capped.max_count(BY_TYPE["cup"]) == 8  # more copies, but not past the cap
    tight = LibraryPreference(_has_model, 0.0, 100.0, 2.5, max_copies=2)
    assert tight.max_count(BY_TYPE["cup"]) == 6  # never below its own catalogue maximum


def test_counts_stay_within_the_preference_limits():
    pref = LibraryPreference(_has_model, 0.0, 100.0, 3.0)
    beyond = 0
    for seed in range(8):
        for _, t, n in _picks(seed, 0.0, copies=3.0):
            assert n <= pref.max_count(BY_TYPE[t]), (seed, t, n)
            beyond += n > BY_TYPE[t].quantity[1]
    assert beyond  # the small drawn types did take more than the catalogue's maximum


def _picks_share(seed: int, share: float):
    pref = LibraryPreference(_has_model, 0.0, 100.0, 1.0, share)
    picks = select_objects(two_room_house(), SHOP, [], np.random.default_rng(seed),
                           LayoutParams(), BODY.step_over_m, preference=pref)
    return [(p.entry, p.count) for ps in picks.values() for p in ps]


def test_the_other_types_grow_only_while_the_share_holds():
    grew = 0
    for seed in range(8):
        for entry, n in _picks_share(seed, 1.0):  # never: they keep their catalogue minimum
            if not _has_model(entry):
                assert n == max(1, entry.quantity[0]), (seed, entry.type, n)
        grew += sum(n > max(1, e.quantity[0]) for e, n in _picks_share(seed, 0.0)
                    if not _has_model(e))
    assert grew  # with no share to keep, they do grow


def test_types_without_a_model_start_at_one_copy_when_unmatched_single():
    """`layout.match.unmatched_single`: a type no model draws starts at one copy rather than its
    catalogue minimum (the type stays in the room); holders keep their minimum."""
    pref = LibraryPreference(_has_model, 0.0, 100.0, 1.0, 1.0, unmatched_single=True)
    several = [e for e in SHOP.objects if not _has_model(e) and e.quantity[0] > 1]
    assert several  # the shop has types without a model whose catalogue minimum is above one
    for e in several:
        want = max(1, e.quantity[0]) if e.holds or e.relation is not None else 1
        assert pref.start_count(e, 7) == want, e.type
    assert pref.start_count(BY_TYPE["cup"], 7) == 7  # a model draws it: the drawn count
    off = LibraryPreference(_has_model, 0.0, 100.0, 1.0, 1.0)
    assert all(off.start_count(e, 7) == e.quantity[0] for e in several)
    for seed in range(6):
        picks = select_objects(two_room_house(), SHOP, [], np.random.default_rng(seed),
                               LayoutParams(), BODY.step_over_m, preference=pref)
        for p in (p for ps in picks.values() for p in ps):
            if not _has_model(p.entry) and not p.entry.holds and p.entry.relation is None:
                assert p.count == 1, (seed, p.entry.type, p.count)


def test_the_default_params_start_the_types_without_a_model_at_one():
    pref = _preference(SimpleNamespace(library=SimpleNamespace(models=[1]),
                                       match=lambda e: None), LayoutParams())
    assert pref is not None and pref.unmatched_single
