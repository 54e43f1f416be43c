"""pipeline/png.py against the decoders users read frames with (Pillow, OpenCV)."""

from __future__ import annotations

import hashlib
import io

import cv2
import numpy as np
import pytest
from PIL import Image

from pipeline.png import encode_png


def frame(seed: int, h: int = 300, w: int = 300) -> np.ndarray:
    """Flat regions, a gradient and texture noise, as a textured frame has."""
    rng = np.random.default_rng(seed)
    rgb = np.zeros((h, w, 3), np.uint8)
    rgb[: h // 3] = rng.integers(0, 256, 3)
    rgb[h // 3: 2 * h // 3] = np.linspace(0, 255, w, dtype=np.uint8)[None, :, None]
    rgb[2 * h // 3:] = rng.integers(0, 256, (h - 2 * h // 3, w, 3))
    return rgb


@pytest.mark.parametrize("shape", [(300, 300), (1, 1), (7, 13), (64, 200)])
def test_both_decoders_read_back_the_very_pixels(shape):
    rgb = frame(sum(shape), *shape)
    data = encode_png(rgb)
    assert np.array_equal(np.asarray(Image.open(io.BytesIO(data)).convert("RGB")), rgb)
    back = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_COLOR)
    assert np.array_equal(back[..., ::-1], rgb)
    Image.open(io.BytesIO(data)).verify()  # chunk CRCs and structure


def test_same_frame_same_bytes_and_a_pinned_digest():
    rgb = frame(7)
    assert encode_png(rgb) == encode_png(rgb.copy())
    # a change of libdeflate's output (a new release) changes every stored frame's bytes, and
    # so dvc.lock: this digest says so first
    assert hashlib.sha256(encode_png(rgb)).hexdigest()[:16] == PINNED



def test_every_chunk_crc_is_zlibs():
    """The chunks' CRCs (libdeflate's crc32) are zlib's CRC-32 of tag and data."""
    import struct
    import zlib

    data = encode_png(frame(11))
    at, tags = 8, []
    while at < len(data):
        (length,) = struct.unpack(">I", data[at:at + 4])
        tag, body = data[at + 4:at + 8], data[at + 8:at + 8 + length]
        (crc,) = struct.unpack(">I", data[at + 8 + length:at + 12 + length])
        assert crc == zlib.crc32(tag + body)
        tags.append(tag)
        at += 12 + length
    assert tags == [b"IHDR", b"IDAT", b"IEND"]

def test_as_small_as_zlib_level_one():
    rgb = frame(3)
    ours = len(encode_png(rgb))
    zlib_1 = len(cv2.imencode(".png", rgb, [cv2.IMWRITE_PNG_COMPRESSION, 1,
                                             cv2.IMWRITE_PNG_FILTER,
                                             cv2.IMWRITE_PNG_FILTER_NONE])[1])
    assert ours <= 1.05 * zlib_1


def test_bad_input_is_one_clear_error():
    with pytest.raises(ValueError, match="uint8"):
        encode_png(np.zeros((4, 4, 3), np.float32))
    with pytest.raises(ValueError, match=r"\(h, w, 3\)"):
        encode_png(np.zeros((4, 4), np.uint8))


PINNED = "21c895ba340ddeae"


def test_the_same_bytes_as_the_plain_concatenation():
    """encode_png joins its chunks once and hands libdeflate the array itself: the bytes of
    the plain formula (each chunk concatenated, the CRC of tag + data, the rows copied to
    bytes first)."""
    import struct
    import zlib

    import deflate

    def chunk(tag: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data))

    for shape in [(300, 300), (1, 1), (7, 13)]:
        rgb = frame(3 + sum(shape), *shape)
        h, w = shape
        raw = np.concatenate([np.zeros((h, 1), np.uint8), rgb.reshape(h, 3 * w)], axis=1)
        header = struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)
        plain = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
                 + chunk(b"IDAT", deflate.zlib_compress(raw.tobytes(), 1)) + chunk(b"IEND", b""))
        assert encode_png(rgb) == plain
