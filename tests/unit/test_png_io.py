"""addon/maths/png_io.py against Pillow: what it writes Pillow reads back exactly, and it reads
exactly what Pillow reads from PNGs using every row filter, with and without alpha."""

import io
import struct
import zlib

import numpy as np
import pytest
from PIL import Image

from shading_lab.addon.maths import png_io

RNG = np.random.default_rng(12)


def random_image(height, width, channels):
    return RNG.integers(0, 256, size=(height, width, channels), dtype=np.uint8)


def filtered_png(image, filter_types):
    """A PNG whose row y uses filter_types[y % len(filter_types)], filtered as ISO/IEC 15948
    section 9.2 defines (written here independently of png_io's decoder)."""
    height, width, channels = image.shape
    rows = image.reshape(height, width * channels).astype(np.int64)
    data = bytearray()
    for y in range(height):
        kind = filter_types[y % len(filter_types)]
        x = rows[y]
        b = rows[y - 1] if y else np.zeros_like(x)
        a = np.concatenate([np.zeros(channels, np.int64), x[:-channels]])
        c = np.concatenate([np.zeros(channels, np.int64), b[:-channels]])
        p = a + b - c
        pa, pb, pc = np.abs(p - a), np.abs(p - b), np.abs(p - c)
        predictor = {0: 0, 1: a, 2: b, 3: (a + b) // 2,
                     4: np.where((pa <= pb) & (pa <= pc), a, np.where(pb <= pc, b, c))}[kind]
        data.append(kind)
        data += ((x - predictor) % 256).astype(np.uint8).tobytes()

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))

    colour_type = {3: 2, 4: 6}[channels]
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(bytes(data))) + chunk(b"IEND", b""))


def pillow_codes(data):
    return np.asarray(Image.open(io.BytesIO(data)).convert("RGB"))


@pytest.mark.parametrize("channels", [3, 4])
@pytest.mark.parametrize("filter_types", [(0,), (1,), (2,), (3,), (4,), (0, 1, 2, 3, 4)])
def test_reads_every_row_filter_as_pillow_does(tmp_path, channels, filter_types):
    image = random_image(9, 13, channels)
    path = tmp_path / "filtered.png"
    path.write_bytes(filtered_png(image, filter_types))
    np.testing.assert_array_equal(pillow_codes(path.read_bytes()), image[..., :3])  # the file is right
    np.testing.assert_array_equal(png_io.read_png(path), image[..., :3])


def test_reads_pillows_own_png(tmp_path):
    image = random_image(31, 17, 3)
    path = tmp_path / "pillow.png"
    Image.fromarray(image).save(path, optimize=True)
    np.testing.assert_array_equal(png_io.read_png(path), image)


def test_writes_what_pillow_reads_and_reads_it_back(tmp_path):
    image = random_image(20, 7, 3)
    data = png_io.png_bytes(image)
    np.testing.assert_array_equal(pillow_codes(data), image)
    path = tmp_path / "written.png"
    png_io.write_atomic(path, data)
    np.testing.assert_array_equal(png_io.read_png(path), image)
    assert [p.name for p in tmp_path.iterdir()] == ["written.png"]  # no temporary left


@pytest.mark.parametrize("mode", ["L", "I;16", "P"])
def test_other_pngs_are_refused_naming_the_file(tmp_path, mode):
    path = tmp_path / f"{mode.replace(';', '')}.png"
    Image.new(mode, (4, 3)).save(path)
    with pytest.raises(ValueError, match="expected a non-interlaced 8-bit RGB or RGBA PNG") as error:
        png_io.read_png(path)
    assert str(path) in str(error.value)


def test_a_file_that_is_not_a_png_is_refused(tmp_path):
    path = tmp_path / "not.png"
    path.write_bytes(b"GIF89a")
    with pytest.raises(ValueError, match="not a PNG file"):
        png_io.read_png(path)
