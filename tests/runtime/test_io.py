"""pipeline/io.py: a file or directory appears whole or not at all."""

from __future__ import annotations

import numpy as np
import pytest

from pipeline.io import atomic_file, json_text, write_bytes, write_json


def test_a_failed_write_keeps_the_old_file_and_leaves_no_temporary(tmp_path):
    path = tmp_path / "a" / "out.bin"
    write_bytes(path, b"old")
    with pytest.raises(RuntimeError), atomic_file(path, "wb") as f:
        f.write(b"half")
        raise RuntimeError("killed")
    assert path.read_bytes() == b"old"
    assert sorted(p.name for p in path.parent.iterdir()) == ["out.bin"]


def test_json_is_the_same_bytes_for_the_same_data(tmp_path):
    write_json(tmp_path / "m.json", {"b": np.int64(2), "a": np.float32(0.5)})
    assert (tmp_path / "m.json").read_text() == '{\n  "a": 0.5,\n  "b": 2\n}\n'
    assert json_text({"a": 0.5, "b": 2}) == (tmp_path / "m.json").read_text()
    with pytest.raises(TypeError, match="not JSON serialisable"):
        json_text({"x": object()})
