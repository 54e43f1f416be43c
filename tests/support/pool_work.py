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
    """Item 0 waits until item `until` has run, leaving a file in `folder`: it finishes only if
    the pool hands out later items while the first one is still running. It gives up when the
    other items stop coming: 60 s without a new one once one ran, 600 s before any ran (a
    loaded machine can start a pool's other worker slowly). Its error names the items that ran
    and the processes that ran them."""
    import os
    import time
    from pathlib import Path

    i, folder, until = item
    if i == 0:
        _wait_for_item(Path(folder), until)
    (Path(folder) / str(i)).write_text(f"{os.getpid()} {time.monotonic():.3f}")
    return i


def _wait_for_item(folder, until: int) -> None:
    import time

    started = last_change = time.monotonic()
    seen = 0
    while not (folder / str(until)).exists():
        now = time.monotonic()
        ran = len(list(folder.iterdir()))
        if ran != seen:
            seen, last_change = ran, now
        if (seen and now - last_change > 60) or now - started > 600:
            raise TimeoutError(f"item {until} never ran while item 0 was running "
                               f"({now - started:.0f} s): {_ran(folder)}")
        time.sleep(0.01)


def _ran(folder) -> str:
    """Which items ran, in which process and when (seconds on this machine's clock)."""
    runs = sorted((p.read_text(), p.name) for p in folder.iterdir())
    return ", ".join(f"{name} in {text}" for text, name in runs) or "no other item"


def pid_of(x: int) -> tuple[int, int]:
    """The item and the process that ran it."""
    import os
    import time

    time.sleep(0.01)  # long enough that both workers of a pool take items
    return x, os.getpid()
