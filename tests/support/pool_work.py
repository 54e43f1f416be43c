"""Work for process pools in tests: top-level functions in a module that imports nothing
heavy, so each pool worker starts in a moment (a worker imports the module of what it runs)."""

from __future__ import annotations


def square(x: int) -> int:
    return x * x


def fail_on_three(x: int) -> int:
    if x == 3:
        raise ValueError("item 3 is bad")
    return x


def first_waits_for(item: tuple[int, str, int]) -> int:
    """Item 0 waits (up to 30 s) until item `until` has run, leaving a file in `folder`: it
    finishes only if the pool hands out later items while the first one is still running."""
    import time
    from pathlib import Path

    i, folder, until = item
    if i == 0:
        deadline = time.monotonic() + 30
        while not (Path(folder) / str(until)).exists():
            if time.monotonic() > deadline:
                raise TimeoutError(f"item {until} never ran while item 0 was running")
            time.sleep(0.01)
    (Path(folder) / str(i)).touch()
    return i
