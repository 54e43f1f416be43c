"""pipeline/memo.py: values built once per key, the memo emptied whole at its limit."""

from __future__ import annotations

from pipeline.memo import BoundedMemo


def test_a_value_is_built_once_and_the_memo_empties_at_its_limit():
    built: list[str] = []

    def build(key: str):
        return lambda: built.append(key) or key.upper()

    memo: BoundedMemo[str, str] = BoundedMemo(2)
    assert [memo.get(k, build(k)) for k in ("a", "b", "a")] == ["A", "B", "A"]
    assert built == ["a", "b"] and len(memo) == 2
    assert memo.get("c", build("c")) == "C" and len(memo) == 1  # full: emptied, then c
    assert memo.get("a", build("a")) == "A" and built == ["a", "b", "c", "a"]
