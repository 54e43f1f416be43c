"""map_ordered streams: results in input order, the items read from their iterator only a
bounded number ahead of the results taken, and a task's error reaching the caller as its own
exception, with its own one-line message."""

from __future__ import annotations

import time
from collections.abc import Iterator

import pytest
import yaml

from pipeline.checkpoint import Checkpoint
from pipeline.config import ExecutionParams
from pipeline.execution import map_ordered, reusing_workers
from pipeline.grid import compute_grid
from pipeline.local_backend import look_ahead
from pipeline.parquet import write_records
from schemas.grid import GridRecord
from schemas.house import HouseRow
from stages import episodes
from tests.grid.test_grid import furnished_objects, two_room_house
from tests.support.pool_work import fail_on_three, first_waits_for, pid_of, square

TWO = ExecutionParams(workers=2)


class Counted:
    """A generator of 0..n-1 that records how many items were taken from it."""

    def __init__(self, n: int) -> None:
        self.n = n
        self.taken = 0

    def __iter__(self) -> Iterator[int]:
        for i in range(self.n):
            self.taken += 1
            yield i


def consumed_per_result(results: Iterator[int], source: Counted) -> list[tuple[int, int]]:
    """(result, items taken from the source when that result arrived)."""
    return [(result, source.taken) for result in results]


@pytest.mark.parametrize("workers", [1, 2])
def test_in_order_with_bounded_look_ahead(workers):
    source = Counted(100)
    seen = consumed_per_result(map_ordered(square, iter(source), ExecutionParams(workers=workers)),
                               source)
    assert [r for r, _ in seen] == [i * i for i in range(100)]
    bound = 0 if workers == 1 else look_ahead(workers)
    for k, (_, taken) in enumerate(seen, start=1):
        assert taken <= min(100, k + bound), (k, taken)
    if workers > 1:  # the pool did read ahead: work was handed out before it was asked for
        assert seen[0][1] > 1


def test_a_slow_item_holds_back_its_results_not_the_other_workers(tmp_path):
    # item 0 runs until item 12 has run: more than the 2 x 4 items the pool once kept in
    # flight behind the oldest one, fewer than look_ahead(2). With that old pool it fails
    # after 60 s without a new item, naming items 1-7 (tried with IN_FLIGHT_PER_WORKER = 4).
    until = 12
    assert until < look_ahead(2)
    items = [(i, str(tmp_path), until) for i in range(30)]
    assert list(map_ordered(first_waits_for, items, ExecutionParams(workers=2))) == list(
        range(30))


def test_a_worker_that_frees_up_while_work_is_handed_out_is_given_more(tmp_path, monkeypatch):
    # the other worker finishes every item it was given before the pool lists what is still
    # running (here: each hand-out then pauses): only the slow oldest item is left, and
    # waiting for it alone kept that worker idle until it was done. CI met it by chance
    # under load (the test above, 120 s); with the pause, every run (items 1-3, then 60 s).
    import pipeline.local_backend as local_backend

    hand_out = local_backend._hand_out

    def pausing(*args):
        ran_out = hand_out(*args)
        time.sleep(0.2)
        return ran_out

    monkeypatch.setattr(local_backend, "_hand_out", pausing)
    items = [(i, str(tmp_path), 12) for i in range(30)]
    assert list(map_ordered(first_waits_for, items, TWO)) == list(range(30))


def test_a_consumer_that_stops_leaves_the_rest_unread():
    source = Counted(1000)
    results = map_ordered(square, iter(source), ExecutionParams(workers=2))
    assert [next(results) for _ in range(3)] == [0, 1, 4]
    results.close()
    assert source.taken <= 3 + look_ahead(2)


@pytest.mark.parametrize("workers", [1, 2])
def test_a_task_error_is_its_own_exception_with_one_line(workers):
    got = []
    with pytest.raises(ValueError) as caught:
        for result in map_ordered(fail_on_three, iter(range(50)), ExecutionParams(workers=workers)):
            got.append(result)
    assert got == [0, 1, 2]  # everything before the bad item arrived, in order
    assert str(caught.value) == "item 3 is bad"


def test_an_error_of_the_source_reaches_the_caller():
    def broken() -> Iterator[int]:
        yield from range(5)
        raise OSError("houses.parquet: row 5: damaged")

    with pytest.raises(OSError, match="row 5: damaged"):
        list(map_ordered(square, broken(), ExecutionParams(workers=2)))


def test_checkpoint_map_streams_and_holds_only_keys_of_reused_items(tmp_path):
    first = Checkpoint("demo", tmp_path / "ck", {})
    assert list(first.map(square, range(0, 40, 2), str)) == [i * i for i in range(0, 40, 2)]
    again = Checkpoint("demo", tmp_path / "ck", {})  # the even items are stored, odd ones not
    source = Counted(40)
    seen = consumed_per_result(again.map(square, iter(source), str, ExecutionParams(workers=2)),
                               source)
    assert [r for r, _ in seen] == [i * i for i in range(40)]
    assert (again.reused, again.computed) == (20, 20)
    for k, (_, taken) in enumerate(seen, start=1):
        # reused items are never sent to the pool; each in-flight one may bring a reused one
        assert taken <= min(40, k + 2 * look_ahead(2) + 1), (k, taken)


def pids(results) -> set[int]:
    return {pid for _, pid in results}


def taken_as_checkpoint_takes(n: int) -> set[int]:
    """n results taken one by one, then the map closed, as Checkpoint.map does after the
    last: the pool must count it as finished, not as closed early."""
    results = map_ordered(pid_of, range(n), TWO)
    got = [next(results) for _ in range(n)]
    results.close()
    return pids(got)


def test_maps_inside_reusing_workers_share_one_pool_and_outside_do_not():
    with reusing_workers():
        first, second = taken_as_checkpoint_takes(20), pids(map_ordered(pid_of, range(20), TWO))
    assert len(first | second) <= 2  # the same two workers (the episodes stage's waves)
    alone = taken_as_checkpoint_takes(20)
    assert alone.isdisjoint(first | second)  # the kept pool was shut down on the way out
    assert alone.isdisjoint(pids(map_ordered(pid_of, range(20), TWO)))  # a pool per map


def test_a_map_failed_or_closed_early_gives_up_its_kept_pool():
    with reusing_workers():
        results = map_ordered(pid_of, range(50), TWO)
        early = pids([next(results) for _ in range(3)])
        results.close()  # work was still in flight: that pool is shut down
        after_close = pids(map_ordered(pid_of, range(20), TWO))
        with pytest.raises(ValueError, match="item 3 is bad"):
            list(map_ordered(fail_on_three, range(20), TWO))
        after_error = pids(map_ordered(pid_of, range(20), TWO))
    assert early.isdisjoint(after_close)
    assert after_close.isdisjoint(after_error)  # the failed map had taken the kept pool


@pytest.mark.slow  # a stage on a pool: the workers import the whole episodes code
def test_a_pool_workers_error_reaches_the_stage_as_one_line(tmp_path, capsys):
    """Two houses whose grids name another split, on 2 workers: the first worker's
    EpisodeError stops the stage with its one line, no traceback."""
    root = tmp_path / "artifacts"
    houses = [two_room_house(furnished_objects()).model_copy(
        update={"house_id": f"house-{k}", "split": "train"}) for k in range(2)]
    write_records(root / "houses" / "houses.parquet", HouseRow,
                  [HouseRow.from_house(h) for h in houses])
    grids = []
    for house in houses:
        reachable, stats = compute_grid(house, 0.25, 0.2, 1.8, 0.05)
        grids.append(reachable.to_record(house.house_id, "validation", stats))
    write_records(root / "grid" / "grids.parquet", GridRecord, grids)
    params = tmp_path / "params.yaml"
    params.write_text(yaml.safe_dump({"execution": {"workers": 2}}))
    assert episodes.main(["--params", str(params), "--artifacts", str(root)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["episodes: house house-0: split 'train' in houses.parquet but 'validation' in "
                   "grids.parquet"]
    assert not (root / "episodes" / "episodes.parquet").exists()
