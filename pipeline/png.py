"""Lossless PNG bytes of an RGB frame: 8-bit truecolour, no row filter, one zlib stream from
libdeflate (the `deflate` package).

libdeflate at level 1 makes the same size of file as zlib's level 1 in two thirds of the time
(1.97 against 3.11 ms and 88.7 against 88.1 KiB a default frame, measured against
`cv2.imencode` with level 1 and no filter); its output is a function of the input bytes and
the level only, with no per-CPU code path that changes it (its SIMD is in the checksums and the
match finder's table set-up), so a frame gives the same bytes on every machine. No row filter:
on the textured frames (nearest texels repeat along rows, texture noise defeats the
predictors) every filter makes the file larger (Sub +7%, Up +19%) and slower.
"""

from __future__ import annotations

import struct

import deflate
import numpy as np

SIGNATURE = b"\x89PNG\r\n\x1a\n"
LEVEL = 1  # libdeflate's compression level (1-12)


def _chunk(tag: bytes, data: bytes) -> list[bytes]:
    """A chunk's parts (length, tag, data, CRC of tag and data), joined once by the caller:
    no copy of the frame's data on the way but the join. The CRC is libdeflate's (the same
    CRC-32 as zlib's, `tests/runtime/test_png.py`; a sixth of zlib's time on a frame)."""
    return [struct.pack(">I", len(data)), tag, data,
            struct.pack(">I", deflate.crc32(data, deflate.crc32(tag)))]


def encode_png(rgb: np.ndarray, level: int = LEVEL) -> bytes:
    """(h, w, 3) uint8 RGB as PNG bytes."""
    if rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8:
        raise ValueError(f"encode_png: need an (h, w, 3) uint8 array, got {rgb.shape} {rgb.dtype}")
    h, w, _ = rgb.shape
    raw = np.empty((h, 1 + 3 * w), dtype=np.uint8)
    raw[:, 0] = 0  # filter type None on every row
    raw[:, 1:] = rgb.reshape(h, 3 * w)
    header = struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)  # 8 bits, truecolour, no interlace
    # libdeflate reads the array's buffer itself (no bytes copy of it)
    return b"".join([SIGNATURE, *_chunk(b"IHDR", header),
                     *_chunk(b"IDAT", deflate.zlib_compress(raw, level)),
                     *_chunk(b"IEND", b"")])
