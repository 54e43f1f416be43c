"""The numpy reference of pipeline/sim/kernels.py's colour count (count_colours)."""

from __future__ import annotations

import numpy as np


def count_colours_reference(rgb: np.ndarray) -> tuple[int, int]:
    """`count_colours` with numpy (np.unique over the pixels), the reference its tests use."""
    if not len(rgb):
        return 0, 0
    keys = ((rgb[:, 0].astype(np.int64) << 16) | (rgb[:, 1].astype(np.int64) << 8)
            | rgb[:, 2].astype(np.int64))
    return len(np.unique(keys)), int(np.count_nonzero(keys == 0xFFFFFF))
