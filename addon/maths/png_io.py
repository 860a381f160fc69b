"""8-bit PNG files without Pillow or Blender: encode an RGB image, decode the RGB or RGBA
PNGs that renders write, and write any file atomically. The codes written are exactly the
codes read, whatever the colour management (PNG, ISO/IEC 15948: zlib data, one filter type
per row).

Images are uint8 arrays H x W x 3 with row 0 at the TOP.
"""

import os
import struct
import zlib

import numpy as np

SIGNATURE = b"\x89PNG\r\n\x1a\n"
CHANNELS = {2: 3, 6: 4}
"""The colour types read (truecolour, truecolour with alpha) and their channel counts."""


def _chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def png_bytes(image):
    """An 8-bit RGB PNG of a uint8 H x W x 3 array (row 0 top)."""
    image = np.ascontiguousarray(image, dtype=np.uint8)
    height, width = image.shape[:2]
    raw = np.concatenate([np.zeros((height, 1), dtype=np.uint8), image.reshape(height, width * 3)], axis=1)
    return (SIGNATURE + _chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
            + _chunk(b"IDAT", zlib.compress(raw.tobytes(), 6)) + _chunk(b"IEND", b""))


def _chunks(data, path):
    if data[:8] != SIGNATURE:
        raise ValueError(f"path={path!r}: not a PNG file")
    offset = 8
    while offset + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[offset:offset + 8])
        yield kind, data[offset + 8:offset + 8 + length]
        offset += 12 + length
        if kind == b"IEND":
            return
    raise ValueError(f"path={path!r}: the PNG file is truncated")


def _unfilter_row(kind, row, prior, bpp):
    """One row's bytes before filtering (kind 0-4), given the row above (already unfiltered)."""
    if kind == 0:
        return row
    if kind == 1:  # Sub: a running sum of each channel along the row, modulo 256
        return np.cumsum(row.reshape(-1, bpp), axis=0, dtype=np.uint8).reshape(-1)
    if kind == 2:  # Up
        return row + prior
    if kind not in (3, 4):
        raise ValueError(f"filter type {kind}: expected 0 to 4")
    out, above = bytearray(row.tobytes()), prior.tobytes()
    for i in range(len(out)):
        a = out[i - bpp] if i >= bpp else 0
        b = above[i]
        if kind == 3:  # Average
            out[i] = (out[i] + ((a + b) >> 1)) & 0xFF
            continue
        c = above[i - bpp] if i >= bpp else 0  # Paeth: the neighbour nearest a + b - c
        pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
        out[i] = (out[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 0xFF
    return np.frombuffer(bytes(out), dtype=np.uint8)


def read_png(path):
    """A non-interlaced 8-bit RGB or RGBA PNG's codes as uint8 H x W x 3 (row 0 top; alpha
    dropped); ValueError for any other PNG."""
    with open(path, "rb") as file:
        data = file.read()
    header, compressed = None, []
    for kind, body in _chunks(data, path):
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            compressed.append(body)
    if header is None:
        raise ValueError(f"path={path!r}: the PNG file has no header")
    width, height, depth, colour_type, _compression, _filter, interlace = header
    if depth != 8 or colour_type not in CHANNELS or interlace:
        raise ValueError(f"path={path!r}: a {depth}-bit PNG of colour type {colour_type}, interlace {interlace}: "
                         "expected a non-interlaced 8-bit RGB or RGBA PNG")
    bpp = CHANNELS[colour_type]
    stride = width * bpp
    raw = np.frombuffer(zlib.decompress(b"".join(compressed)), dtype=np.uint8)
    if raw.size != height * (stride + 1):
        raise ValueError(f"path={path!r}: the image data does not fill {width}x{height} pixels")
    rows = raw.reshape(height, stride + 1)
    image = np.empty((height, stride), dtype=np.uint8)
    prior = np.zeros(stride, dtype=np.uint8)
    for y in range(height):
        prior = image[y] = _unfilter_row(int(rows[y, 0]), rows[y, 1:], prior, bpp)
    return image.reshape(height, width, bpp)[..., :3].copy()


def write_atomic(path, data: bytes):
    """Write data to path through a temporary name in the same folder, then rename."""
    path = os.fspath(path)
    folder, name = os.path.split(path)
    temporary = os.path.join(folder, f".partial-{os.getpid()}-{name}")
    try:
        with open(temporary, "wb") as file:
            file.write(data)
            file.flush()
            os.fsync(file.fileno())
        os.replace(temporary, path)
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)
