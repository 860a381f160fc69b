"""Uncompressed OpenEXR files without Blender or OpenEXR: read every channel of the
scanline images that Blender's multilayer output writes with codec NONE (single-part in 4.5,
one part per pass in 5.x), e.g. a render's Material Index pass, which Python cannot read
from the Render Result in background mode.

The layout is OpenEXR's "file layout" document: magic, version flags, header attributes
(name, type, size, value) ending in a null byte, one header per part in a multipart file,
then the offset tables and the scanline chunks (a part number first in a multipart file,
then y, the byte count and each channel's row in the header's channel order).

Channels come back as arrays H x W in the file's pixel type (float32, float16 or uint32) with
row 0 at the TOP (increasing y); only the channels asked for are decoded. The string attributes
of the headers (e.g. Cryptomatte's manifest, "cryptomatte/<key>/manifest") are read apart.
"""

import mmap
import struct

import numpy as np

MAGIC = 20000630
MULTIPART = 0x1000
TILED = 0x200
HEADER_READ = 1 << 16
"""Bytes read first for the headers alone (more while they go on)."""
PIXEL_TYPES = {0: np.dtype("<u4"), 1: np.dtype("<f2"), 2: np.dtype("<f4")}
"""OpenEXR's pixel types UINT, HALF and FLOAT as little-endian numpy types."""


def _null_terminated(data, at):
    end = data.find(b"\0", at)  # bytes or mmap (which has no index)
    if end < 0:
        raise ValueError("a header ends before its null byte")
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
    """([{attribute name: (type name, value bytes)}] one per part, the offset after them)."""
    headers = []
    while True:
        header = {}
        while data[at:at + 1] != b"\0":
            name, at = _null_terminated(data, at)
            kind, at = _null_terminated(data, at)
            (size,) = struct.unpack_from("<i", data, at)
            header[name] = (kind, data[at + 4:at + 4 + size])
            at += 4 + size
        headers.append(header)
        at += 1
        if not multipart or data[at:at + 1] == b"\0":
            return headers, at + (1 if multipart else 0)


def _layout(path, data):
    magic, version = struct.unpack_from("<ii", data, 0) if len(data) >= 8 else (None, 0)
    if magic != MAGIC or version & TILED:
        raise ValueError(f"path={path!r}: expected a scanline OpenEXR file")
    multipart = bool(version & MULTIPART)
    headers, at = _headers(data, 8, multipart)
    return multipart, headers, at


def read_exr(path, names=None) -> dict:
    """The channels of an uncompressed scanline OpenEXR file, {name: H x W array} (multilayer
    names as Blender writes them, e.g. "ViewLayer.IndexMA.X"): every channel, or those of
    ``names`` that the file has; ValueError for a compressed, tiled, deep or subsampled file."""
    with open(path, "rb") as file, mmap.mmap(file.fileno(), 0, access=mmap.ACCESS_READ) as data:
        return _read_channels(path, data, names)


def _read_channels(path, data, names):
    """read_exr on the file's bytes (mapped: only the rows of the channels asked for are read)."""
    multipart, headers, at = _layout(path, data)
    parts = []
    for header in headers:
        compression = header.get("compression", ("", b"\0"))[1][0]
        kind = header.get("type", ("", b"scanlineimage"))[1].rstrip(b"\0")
        channels = _channels(header["channels"][1])
        if compression or kind != b"scanlineimage" or any(c[2:] != (1, 1) for c in channels):
            raise ValueError(f"path={path!r}: expected uncompressed scanline images without subsampling")
        x_min, y_min, x_max, y_max = struct.unpack("<iiii", header["dataWindow"][1])
        parts.append((channels, x_max - x_min + 1, y_max - y_min + 1, y_min))
    at += 8 * sum(height for _channels, _width, height, _y in parts)  # the offset tables
    wanted = None if names is None else set(names)
    images, layouts = [], []
    for channels, width, height, y_min in parts:
        image, layout, row = {}, [], 0  # layout: (array, byte offset in a chunk, dtype) per channel read
        for name, pixel_type, *_sampling in channels:
            dtype = PIXEL_TYPES[pixel_type]
            if wanted is None or name in wanted:
                image[name] = np.empty((height, width), dtype)
                layout.append((image[name], row, dtype))
            row += width * dtype.itemsize
        images.append(image)
        layouts.append((layout, width, y_min))
    while at < len(data):
        part = 0
        if multipart:
            (part,) = struct.unpack_from("<i", data, at)
            at += 4
        y, size = struct.unpack_from("<ii", data, at)
        at += 8
        layout, width, y_min = layouts[part]
        for image, row, dtype in layout:
            image[y - y_min] = np.frombuffer(data, dtype, width, at + row)
        at += size
    return {name: image for part in images for name, image in part.items()}


def read_exr_strings(path) -> dict:
    """The string attributes of an OpenEXR file's headers, {name: str} (every part's; in a
    multilayer file from Blender, e.g. "cryptomatte/<key>/manifest", its JSON). Reads the
    headers only, not the pixels."""
    with open(path, "rb") as file:
        data = file.read(HEADER_READ)
        while True:
            try:
                _multipart, headers, _at = _layout(path, data)
                break
            except (ValueError, struct.error):  # the headers go on past what was read
                more = file.read(len(data))
                if not more:
                    raise
                data += more
    return {name: value.decode("utf-8") for header in headers for name, (kind, value) in header.items()
            if kind == "string"}
