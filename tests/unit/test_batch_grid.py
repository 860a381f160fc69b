"""The batch grid without Blender: --vary parsing, the variants and their ids, --part shares,
the options' parsers and the manifest (addon/batch/grid.py)."""

import argparse
import itertools
import os

import pytest

from shading_lab.addon.batch import arguments, grid


def parse(*argv):
    _top, render = arguments.build_parser()
    return render.parse_args(["--demo", "--out", "out", *argv])


def variants(*argv):
    args = parse(*argv)
    return grid.make_grid(args, grid.parse_axes(args.vary, args.frames))


# Ids written by Shading Lab 0.2.0's batch.py for the same arguments: a re-run after the
# upgrade must find the files a 0.2.0 run rendered.
IDS_0_2_0 = {
    ("--vary", "shininess=8,32", "--vary", "diffuse=0.5,0.8:0.1:0.1", "--resolution", "64x48", "--samples", "2"): [
        "shininess-8-diffuse-0.5-25bcba4e", "shininess-8-diffuse-0.8-0.1-0.1-352bac1b",
        "shininess-32-diffuse-0.5-aa9309f6", "shininess-32-diffuse-0.8-0.1-0.1-2fd15c66"],
    ("--vary", "deficiency=none,DEUTAN", "--frames", "1-2"): [
        "deficiency-none-frame-1-83831a02", "deficiency-none-frame-2-32415e3f",
        "deficiency-DEUTAN-frame-1-e7c48a85", "deficiency-DEUTAN-frame-2-8138d382"],
}


@pytest.mark.parametrize("argv", IDS_0_2_0, ids=lambda argv: " ".join(argv[:2]))
def test_variant_ids_are_those_of_release_0_2_0(argv):
    _base, found = variants(*argv)
    assert [variant["id"] for variant in found] == IDS_0_2_0[argv]


def test_grid_is_the_cartesian_product_with_the_last_axis_fastest():
    _base, found = variants("--vary", "shininess=8,32,128", "--vary", "encoding=srgb,GAMMA", "--frames", "3,5")
    expected = list(itertools.product((8.0, 32.0, 128.0), ("SRGB", "GAMMA"), (3, 5)))
    assert [tuple(v["parameters"].values()) for v in found] == expected
    assert [v["index"] for v in found] == list(range(12))
    assert found[1]["label"] == ["[1]", "shininess=8", "encoding=srgb", "frame=5"]
    assert found[1]["tokens"] == {"shininess": "8", "encoding": "srgb", "frame": "5"}


def test_values_are_parsed_as_their_axis_says():
    axes = dict(grid.parse_axes(["diffuse=0.25,1:0:0.5", "gate_specular=on,No", "terms=diffuse+ambient,none",
                                 "deficiency=none,tritan", "compare=none,0.5", "storage_bits=8"], None))
    assert [value for _, value in axes["diffuse"]] == [(0.25, 0.25, 0.25), (1.0, 0.0, 0.5)]
    assert [value for _, value in axes["gate_specular"]] == [True, False]
    assert [value for _, value in axes["terms"]] == [("AMBIENT", "DIFFUSE"), ()]
    assert [value for _, value in axes["deficiency"]] == [None, "TRITAN"]
    assert [value for _, value in axes["compare"]] == [None, 0.5]
    assert [value for _, value in axes["storage_bits"]] == [8]


@pytest.mark.parametrize("vary, message", [
    ("shininess", "expected KEY=V1,V2,..."),
    ("gloss=1,2", "unknown key 'gloss'"),
    ("shininess=8,,32", "--vary shininess='': empty value"),
    ("shininess=eight", "--vary shininess='eight': expected a number (Blinn-Phong exponent p >= 0"),
    ("diffuse=1:2", "expected a grey level or R:G:B"),
    ("normalize=maybe", "expected on or off"),
    ("storage_bits=1.5", "expected a whole number"),
    ("shininess=8,8.0", "'8.0' is given twice"),
])
def test_bad_vary_values_are_refused_naming_them(vary, message):
    with pytest.raises(grid.UsageError) as error:
        grid.parse_axes([vary], None)
    assert message in str(error.value)


def test_an_axis_given_twice_is_refused():
    with pytest.raises(grid.UsageError, match="'shininess' is already an axis"):
        grid.parse_axes(["shininess=8", "shininess=16"], None)
    with pytest.raises(grid.UsageError, match=r"--frames makes the axis 'frame'"):
        grid.parse_axes(["frame=1"], "2")


def test_an_id_depends_on_the_variant_and_settings_not_on_the_rest_of_the_grid():
    _, small = variants("--vary", "shininess=8,32")
    _, other = variants("--vary", "shininess=32,128")
    assert small[1]["id"] == other[0]["id"]  # shininess=32 in both grids
    _, resized = variants("--vary", "shininess=8,32", "--resolution", "32x32")
    _, resampled = variants("--vary", "shininess=8,32", "--samples", "4")
    _, restricted = variants("--vary", "shininess=8,32", "--materials", "B", "A")
    _, reordered = variants("--vary", "shininess=8,32", "--materials", "A", "B")
    ids = [v["id"] for v in small]
    for changed in (resized, resampled, restricted):
        assert not set(ids) & {v["id"] for v in changed}
    assert [v["id"] for v in restricted] == [v["id"] for v in reordered]


def test_an_id_covers_the_blend_files_content(tmp_path):
    blend = tmp_path / "scene.blend"
    blend.write_bytes(b"first")
    _top, render = arguments.build_parser()
    args = render.parse_args(["--blend", str(blend), "--out", "out", "--vary", "shininess=8"])
    axes = grid.parse_axes(args.vary, args.frames)
    first = grid.make_grid(args, axes)[1][0]["id"]
    blend.write_bytes(b"second")
    assert grid.make_grid(args, axes)[1][0]["id"] != first
    assert grid.file_digest(blend) == "352f7829a2384b001cc12b0c2613c756454a1f6a"  # sha1sum of the bytes "second"


def test_a_grid_without_axes_is_one_base_variant():
    _, found = variants()
    assert len(found) == 1 and found[0]["id"].startswith("base-") and found[0]["parameters"] == {}


@pytest.mark.parametrize("total, n", [(7, 3), (4, 4), (2, 5), (12, 1)])
def test_parts_are_disjoint_and_cover_the_grid(total, n):
    everything = [{"index": i} for i in range(total)]
    shares = [grid.share(everything, (k, n)) for k in range(1, n + 1)]
    indices = sorted(v["index"] for part in shares for v in part)
    assert indices == list(range(total))
    assert all(v["index"] % n == k - 1 for k, part in enumerate(shares, 1) for v in part)
    assert grid.share(everything, None) == everything


@pytest.mark.parametrize("parser, token, expected", [
    (grid.parse_part, "2/3", (2, 3)), (grid.parse_part, "1/1", (1, 1)),
    (grid.parse_frames, "1,10", "1,10"), (grid.parse_frames, " 3 - 5 ,-1", "3,4,5,-1"),
    (grid.parse_resolution, "320x180", (320, 180)), (grid.parse_positive, "8", 8),
])
def test_option_parsers_accept(parser, token, expected):
    assert parser(token) == expected


@pytest.mark.parametrize("parser, token, message", [
    (grid.parse_part, "0/3", "expected K/N with 1 <= K <= N"), (grid.parse_part, "4/3", "1 <= K <= N"),
    (grid.parse_part, "1-3", "e.g. 2/3"), (grid.parse_frames, "5-1", "a range must go up"),
    (grid.parse_frames, "a", "expected frames like 1,10 or 1-4"),
    (grid.parse_resolution, "0x10", "expected WIDTHxHEIGHT"), (grid.parse_resolution, "65537x1", "WIDTHxHEIGHT"),
    (grid.parse_positive, "0", "expected a whole number > 0"), (grid.parse_positive, "x", "> 0"),
])
def test_option_parsers_refuse_naming_the_token(parser, token, message):
    with pytest.raises(argparse.ArgumentTypeError) as error:
        parser(token)
    assert message in str(error.value) and repr(token) in str(error.value)


def test_manifest_lists_every_variant_with_its_status(tmp_path):
    argv = ["--vary", "shininess=8,32,128", "--part", "2/2", "--save-blend"]
    args = parse(*argv)
    axes = grid.parse_axes(args.vary, args.frames)
    base, found = grid.make_grid(args, axes)
    mine = grid.share(found, args.part)
    png, blend = grid.variant_files(mine[0], str(tmp_path), args.save_blend)
    assert (png, blend) == (os.path.join(tmp_path, mine[0]["id"] + ".png"), os.path.join(tmp_path, mine[0]["id"] + ".blend"))
    open(png, "wb").close()
    assert not grid.is_done(mine[0], str(tmp_path), True)  # the .blend is missing
    open(blend, "wb").close()
    assert grid.is_done(mine[0], str(tmp_path), True)
    data = grid.manifest(args, ["render", *argv], base, axes, mine, str(tmp_path))
    assert data["format"] == "shading_lab.batch/1" and data["command"] == ["render", "render", *argv]
    assert data["part"] == [2, 2] and data["total"] is None and data["sheet"] is None
    assert data["axes"] == [{"key": "shininess", "values": ["8", "32", "128"]}]
    assert data["source"] == {"demo": True, "blend": None, "sha1": None, "scene": None}
    assert [(v["index"], v["status"]) for v in data["variants"]] == [(1, "done")]
    assert data["variants"][0]["parameters"] == {"shininess": 32.0}
    assert data["variants"][0]["file"] == mine[0]["id"] + ".png"
