"""Work for process pools in tests: top-level functions in a module that imports nothing
heavy, so each pool worker starts in a moment (a worker imports the module of what it runs)."""

from __future__ import annotations


def square(x: int) -> int:
    return x * x


def fail_on_three(x: int) -> int:
    if x == 3:
        raise ValueError("item 3 is bad")
    return x
