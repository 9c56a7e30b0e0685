"""A PNG encoder in plain Python (zlib and struct), so that sandwater.save_png needs no imaging
package: 8-bit RGBA (or RGB) truecolour, no interlacing, filter type 0 on every row."""

import os
import struct
import zlib

import numpy as np


def _chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def save_png(image, path):
    """Writes image, an (H, W, 4) RGBA or (H, W, 3) RGB uint8 array (top row first, as render()
    returns), to path as an 8-bit PNG."""
    array = np.asarray(image)
    if array.dtype != np.uint8:
        raise TypeError(f"save_png needs a uint8 image, not {array.dtype}")
    if array.ndim != 3 or array.shape[2] not in (3, 4) or array.shape[0] < 1 or array.shape[1] < 1:
        raise ValueError(f"save_png needs an (H, W, 4) or (H, W, 3) image, not shape {array.shape}")
    height, width, channels = array.shape
    rows = np.zeros((height, 1 + width * channels), dtype=np.uint8)  # a 0 (no filter) byte starts each row
    rows[:, 1:] = array.reshape(height, width * channels)
    header = struct.pack(">IIBBBBB", width, height, 8, 6 if channels == 4 else 2, 0, 0, 0)
    data = (b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", header) + _chunk(b"IDAT", zlib.compress(rows.tobytes(), 6))
            + _chunk(b"IEND", b""))
    with open(os.fspath(path), "wb") as f:
        f.write(data)
