"""The uncompressed OpenEXR reader (addon/maths/exr_io.py) on files laid out by hand from
OpenEXR's "file layout" document: a single-part file (Blender 4.5's multilayer output) and a
multipart one (5.x's, one part per pass), FLOAT, HALF and UINT channels, only some channels
decoded, the headers' string attributes (Cryptomatte's manifest); compressed refused.
The Blender tests read real renders with it (tests/test_legibility.py)."""

import struct

import numpy as np
import pytest

from shading_lab.addon.maths import exr_io

WIDTH, HEIGHT = 3, 2


def attribute(name, kind, value):
    return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(value)) + value


def header(channels, extra=b""):
    """channels: [(name, pixel type)], in the file's (alphabetical) order."""
    chlist = b"".join(name.encode() + b"\0" + struct.pack("<iB3xii", kind, 0, 1, 1) for name, kind in channels)
    return (attribute("channels", "chlist", chlist + b"\0") + attribute("compression", "compression", b"\0")
            + attribute("dataWindow", "box2i", struct.pack("<iiii", 0, 0, WIDTH - 1, HEIGHT - 1)) + extra + b"\0")


def rows(channels, values):
    """Each scanline's bytes: every channel's row in order."""
    dtypes = {0: "<u4", 1: "<f2", 2: "<f4"}
    return [b"".join(np.asarray(values[name][y], dtype=dtypes[kind]).tobytes() for name, kind in channels)
            for y in range(HEIGHT)]


VALUES = {"A.Combined.R": [[0.25, 0.5, 1.0], [2.0, -1.0, 0.0]], "A.IndexMA.X": [[0, 1, 2], [3, 1, 0]],
          "B.Depth.Z": [[1.5, 2.5, 3.5], [4.5, 5.5, 6.5]], "C.Count.U": [[7, 8, 9], [10, 11, 4000000000]]}


def test_single_part_file_reads_every_channel_top_row_first(tmp_path):
    channels = [("A.Combined.R", 2), ("A.IndexMA.X", 2), ("B.Depth.Z", 1), ("C.Count.U", 0)]
    data = struct.pack("<ii", exr_io.MAGIC, 2) + header(channels)
    lines = rows(channels, VALUES)
    offset = len(data) + 8 * HEIGHT
    offsets = []
    for line in lines:
        offsets.append(offset)
        offset += 8 + len(line)
    data += struct.pack(f"<{HEIGHT}Q", *offsets)
    data += b"".join(struct.pack("<ii", y, len(line)) + line for y, line in enumerate(lines))
    (tmp_path / "single.exr").write_bytes(data)
    read = exr_io.read_exr(tmp_path / "single.exr")
    assert sorted(read) == sorted(VALUES)
    for name, values in VALUES.items():
        np.testing.assert_array_equal(read[name], values)  # every value exact in its type


def test_multipart_file_reads_every_part(tmp_path):
    parts = [[("A.Combined.R", 2)], [("A.IndexMA.X", 2)]]
    data = struct.pack("<ii", exr_io.MAGIC, 2 | exr_io.MULTIPART)
    for index, channels in enumerate(parts):
        data += header(channels, attribute("name", "string", f"part{index}".encode())
                       + attribute("type", "string", b"scanlineimage")
                       + attribute("chunkCount", "int", struct.pack("<i", HEIGHT)))
    data += b"\0"
    data += b"\0" * (8 * HEIGHT * len(parts))  # offset tables (the reader reads chunks in order)
    for index, channels in enumerate(parts):
        for y, line in enumerate(rows(channels, VALUES)):
            data += struct.pack("<iii", index, y, len(line)) + line
    (tmp_path / "multi.exr").write_bytes(data)
    read = exr_io.read_exr(tmp_path / "multi.exr")
    assert sorted(read) == ["A.Combined.R", "A.IndexMA.X"]
    np.testing.assert_array_equal(read["A.IndexMA.X"], VALUES["A.IndexMA.X"])
    np.testing.assert_array_equal(read["A.Combined.R"], VALUES["A.Combined.R"])


def test_compressed_and_non_exr_files_are_refused(tmp_path):
    compressed = header([("R", 2)]).replace(attribute("compression", "compression", b"\0"),
                                            attribute("compression", "compression", b"\3"))
    (tmp_path / "zip.exr").write_bytes(struct.pack("<ii", exr_io.MAGIC, 2) + compressed)
    with pytest.raises(ValueError, match="expected uncompressed scanline images"):
        exr_io.read_exr(tmp_path / "zip.exr")
    (tmp_path / "not.exr").write_bytes(b"\x89PNG\r\n\x1a\n")
    with pytest.raises(ValueError, match="expected a scanline OpenEXR file"):
        exr_io.read_exr(tmp_path / "not.exr")


def test_only_the_channels_asked_for_are_decoded_in_their_own_types(tmp_path):
    channels = [("A.Combined.R", 2), ("A.IndexMA.X", 2), ("B.Depth.Z", 1), ("C.Count.U", 0)]
    data = struct.pack("<ii", exr_io.MAGIC, 2) + header(channels) + b"\0" * (8 * HEIGHT)
    data += b"".join(struct.pack("<ii", y, len(line)) + line for y, line in enumerate(rows(channels, VALUES)))
    (tmp_path / "some.exr").write_bytes(data)
    read = exr_io.read_exr(tmp_path / "some.exr", ["B.Depth.Z", "C.Count.U", "D.Missing.X"])
    assert sorted(read) == ["B.Depth.Z", "C.Count.U"]
    assert (read["B.Depth.Z"].dtype, read["C.Count.U"].dtype) == (np.float16, np.uint32)
    np.testing.assert_array_equal(read["B.Depth.Z"], VALUES["B.Depth.Z"])
    np.testing.assert_array_equal(read["C.Count.U"], VALUES["C.Count.U"])
    assert exr_io.read_exr(tmp_path / "some.exr", []) == {}


def test_string_attributes_of_every_part_are_read(tmp_path):
    manifest = '{"Orange plane":"94ad5518"}'  # as Blender writes Cryptomatte's (tests/test_legibility.py)
    extra = (attribute("cryptomatte/542cafa/name", "string", b"ViewLayer.CryptoObject")
             + attribute("cryptomatte/542cafa/manifest", "string", manifest.encode())
             + attribute("owner", "string", "Ümlaut".encode()) + attribute("pixelAspectRatio", "float",
                                                                            struct.pack("<f", 1.0)))
    data = struct.pack("<ii", exr_io.MAGIC, 2 | exr_io.MULTIPART)
    data += header([("A.Combined.R", 2)], extra) + header([("A.IndexMA.X", 2)], attribute("name", "string", b"p1"))
    data += b"\0"
    path = tmp_path / "strings.exr"
    path.write_bytes(data)
    assert exr_io.read_exr_strings(path) == {"cryptomatte/542cafa/name": "ViewLayer.CryptoObject",
                                             "cryptomatte/542cafa/manifest": manifest, "owner": "Ümlaut",
                                             "name": "p1"}


def test_string_attributes_longer_than_the_first_read_are_read_whole(tmp_path):
    manifest = "{" + ",".join(f'"Object {i}":"{i:08x}"' for i in range(8000)) + "}"  # > HEADER_READ bytes
    assert len(manifest) > exr_io.HEADER_READ
    data = struct.pack("<ii", exr_io.MAGIC, 2) + header([("R", 2)], attribute("cryptomatte/1/manifest", "string",
                                                                               manifest.encode()))
    (tmp_path / "long.exr").write_bytes(data + b"\0" * (8 * HEIGHT))
    assert exr_io.read_exr_strings(tmp_path / "long.exr") == {"cryptomatte/1/manifest": manifest}
    (tmp_path / "short.exr").write_bytes(data[:-40])
    with pytest.raises(ValueError):
        exr_io.read_exr_strings(tmp_path / "short.exr")
