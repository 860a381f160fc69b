"""Uncompressed OpenEXR files without Blender or OpenEXR: read every channel of the
scanline images that Blender's multilayer output writes with codec NONE (single-part in 4.5,
one part per pass in 5.x), e.g. a render's Material Index pass, which Python cannot read
from the Render Result in background mode.

The layout is OpenEXR's "file layout" document: magic, version flags, header attributes
(name, type, size, value) ending in a null byte, one header per part in a multipart file,
then the offset tables and the scanline chunks (a part number first in a multipart file,
then y, the byte count and each channel's row in the header's channel order).

Channels come back as float arrays H x W with row 0 at the TOP (increasing y).
"""

import struct

import numpy as np

MAGIC = 20000630
MULTIPART = 0x1000
TILED = 0x200
PIXEL_TYPES = {0: np.dtype("<u4"), 1: np.dtype("<f2"), 2: np.dtype("<f4")}
"""OpenEXR's pixel types UINT, HALF and FLOAT as little-endian numpy types."""


def _null_terminated(data, at):
    end = data.index(b"\0", at)
    return data[at:end].decode("latin-1"), end + 1


def _channels(value):
    channels, at = [], 0
    while value[at:at + 1] != b"\0":
        name, at = _null_terminated(value, at)
        pixel_type, _linear, x_sampling, y_sampling = struct.unpack_from("<iB3xii", value, at)
        at += 16
        channels.append((name, pixel_type, x_sampling, y_sampling))
    return channels


def _headers(data, at, multipart):
    headers = []
    while True:
        header = {}
        while data[at:at + 1] != b"\0":
            name, at = _null_terminated(data, at)
            _kind, at = _null_terminated(data, at)
            (size,) = struct.unpack_from("<i", data, at)
            header[name] = data[at + 4:at + 4 + size]
            at += 4 + size
        headers.append(header)
        at += 1
        if not multipart or data[at:at + 1] == b"\0":
            return headers, at + (1 if multipart else 0)


def read_exr(path) -> dict:
    """Every channel of an uncompressed scanline OpenEXR file, {name: float64 H x W}
    (multilayer names as Blender writes them, e.g. "ViewLayer.IndexMA.X"); ValueError for a
    compressed, tiled, deep or subsampled file."""
    with open(path, "rb") as file:
        data = file.read()
    magic, version = struct.unpack_from("<ii", data, 0) if len(data) >= 8 else (None, 0)
    if magic != MAGIC or version & TILED:
        raise ValueError(f"path={path!r}: expected a scanline OpenEXR file")
    multipart = bool(version & MULTIPART)
    headers, at = _headers(data, 8, multipart)
    parts = []
    for header in headers:
        compression = header.get("compression", b"\0")[0]
        kind = header.get("type", b"scanlineimage").rstrip(b"\0")
        channels = _channels(header["channels"])
        if compression or kind != b"scanlineimage" or any(c[2:] != (1, 1) for c in channels):
            raise ValueError(f"path={path!r}: expected uncompressed scanline images without subsampling")
        x_min, y_min, x_max, y_max = struct.unpack("<iiii", header["dataWindow"])
        parts.append((channels, x_max - x_min + 1, y_max - y_min + 1, y_min))
    at += 8 * sum(height for _channels, _width, height, _y in parts)  # the offset tables
    images = [{name: np.zeros((height, width)) for name, *_rest in channels}
              for channels, width, height, _y in parts]
    while at < len(data):
        part = 0
        if multipart:
            (part,) = struct.unpack_from("<i", data, at)
            at += 4
        y, size = struct.unpack_from("<ii", data, at)
        at += 8
        channels, width, _height, y_min = parts[part]
        row = at
        for name, pixel_type, *_sampling in channels:
            dtype = PIXEL_TYPES[pixel_type]
            images[part][name][y - y_min] = np.frombuffer(data, dtype, width, row)
            row += width * dtype.itemsize
        at += size
    return {name: image for part in images for name, image in part.items()}
