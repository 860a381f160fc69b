"""The batch command (addon/batch/runner.py): `blender -c shading_lab render ...` and api.batch(argv).

Renders run in fresh Blender processes (tests/scripts/batch_run.py: the add-on enabled from
the checkout, then api.batch), tiny: 64x36 pixels, 4 samples. Usage checks run in-process.
"""

import hashlib
import json
import os
import pathlib
import signal
import subprocess
import sys
import time

import bpy
import numpy as np
import pytest

import helpers
from scratch import scratch_dir
from conftest import PACKAGE, extension_module

TINY = ("--resolution", "64x36", "--samples", "4")
GRID_2X3 = ("--vary", "shininess=8,128", "--vary", "encoding=SRGB,GAMMA,DOUBLE")


@pytest.fixture(scope="module")
def sheet_module():
    return extension_module("addon.maths.sheet")


def fresh_env():
    return dict(os.environ, BLENDER_USER_RESOURCES=scratch_dir("shading-lab-batch-user-"))


def run_batch(*args, timeout=300):
    """Run the command in a fresh Blender; return (exit code, stdout, stderr)."""
    result = subprocess.run(helpers.blender_command("batch_run.py", *args), capture_output=True, text=True,
                            timeout=timeout, env=fresh_env())
    return result.returncode, result.stdout, result.stderr


def run_ok(*args):
    code, out, err = run_batch(*args)
    assert code == 0, f"exit {code}\n{out[-3000:]}\n{err[-3000:]}"
    return err


def pngs(folder):
    """The finished variant images (not the sheet, not hidden temporary files)."""
    return sorted(p.name for p in pathlib.Path(folder).glob("*.png") if p.name != "sheet.png"
                  and not p.name.startswith("."))


def partials(folder):
    return sorted(p.name for p in pathlib.Path(folder).iterdir() if p.name.startswith(".partial-"))


def codes(path):
    """An 8-bit PNG's codes, H x W x 3, row 0 top."""
    return np.rint(helpers.load_pixels(path)[..., :3] * 255).astype(np.int64)


def progress_lines(stderr):
    return [line for line in stderr.splitlines() if line.startswith("shading_lab render: ") and " done, " in line]


# -- usage ---------------------------------------------------------------------------------------
def test_help_documents_every_option(api, capsys):
    assert api.batch(["--help"]) == 0
    text = capsys.readouterr().out
    assert text.startswith("usage: blender -c shading_lab")
    _, render = extension_module("addon.batch.arguments").build_parser()
    options = [o for action in render._actions for o in action.option_strings]
    assert len(options) > 12
    for option in options:
        assert option in text, f"--help should document {option}"
    for key in extension_module("addon.batch.grid").AXES:
        assert f"    {key} " in text, f"--help should document --vary {key}"
    assert "exit codes" in text
    assert api.batch(["render", "--help"]) == 0
    assert "--sheet-only" in capsys.readouterr().out


def test_cli_command_is_registered_and_runs(sl, capsys):
    """Where this Blender has no `blender -c` (the bpy module), the registered command's callback
    is called directly; test_blender_c_help_in_an_installed_blender runs the real one."""
    cli = sys.modules[f"{PACKAGE}.addon.ui.cli"] if f"{PACKAGE}.addon.ui.cli" in sys.modules else None
    assert cli is not None and cli._handle is not None, \
        "addon.ui.cli must be in registration.MODULES: the add-on registers `-c shading_lab`"
    assert cli.COMMAND_ID == "shading_lab"
    assert cli.execute(["--help"]) == 0
    assert "render" in capsys.readouterr().out
    assert cli.execute([]) == 2  # no subcommand


@pytest.mark.parametrize("arguments, message", [
    (("--vary", "colour=1,2"), "unknown key 'colour'"),
    (("--vary", "shininess=8,-1"), "shininess=-1"),
    (("--vary", "shininess=8,fast"), "'fast': expected a number"),
    (("--vary", "encoding=SRGB,GAMMMA"), "GAMMMA"),
    (("--vary", "deficiency=TRITAN", "--vary", "method=VIENOT1999"), "TRITAN"),
    (("--vary", "shininess"), "expected KEY=V1,V2"),
    (("--vary", "shininess=8,8"), "given twice"),
    (("--vary", "illuminant=D65,D99"), "illuminant=D99: illuminant='D99': expected one of A, B, C"),
    (("--vary", "illuminant=-300"), "> 0"),
    (("--vary", "frame=1", "--frames", "2"), "already an axis"),
    (("--part", "3/2"), "--part"),
    (("--part", "1of2"), "--part"),
    (("--resolution", "64"), "--resolution"),
    (("--samples", "0"), "--samples"),
    (("--frames", "4-1"), "--frames"),
    (("--materials", "Floor"), "no material parameter is varied"),
    (("--sheet-only", "--part", "1/2"), "drop --part"),
    (("--bogus",), "unrecognized arguments: --bogus"),
])
def test_bad_argument_exits_2_with_a_clear_message(api, capsys, tmp_path, arguments, message):
    out = tmp_path / "out"
    assert api.batch(["render", "--demo", "--out", str(out), *arguments]) == 2
    error = capsys.readouterr().err
    assert message in error and "error:" in error, error
    assert not out.exists(), "nothing may be written for bad arguments"


def test_bad_usage_without_subcommand_or_source(api, capsys, tmp_path):
    assert api.batch([]) == 2
    assert "required" in capsys.readouterr().err
    assert api.batch(["render", "--out", str(tmp_path)]) == 2
    assert "--blend" in capsys.readouterr().err
    assert api.batch(["render", "--demo", "--blend", "x.blend", "--out", str(tmp_path)]) == 2
    assert "not allowed with" in capsys.readouterr().err


def test_missing_blend_exits_1_naming_the_path(api, capsys, tmp_path):
    missing = tmp_path / "no" / "such.blend"
    out = tmp_path / "out"
    assert api.batch(["render", "--blend", str(missing), "--out", str(out), "--vary", "shininess=8"]) == 1
    error = capsys.readouterr().err
    assert str(missing) in error and "no such file" in error, error
    assert not out.exists()


def test_missing_blend_through_a_fresh_process(tmp_path):
    missing = tmp_path / "gone.blend"
    code, _, err = run_batch("render", "--blend", missing, "--out", tmp_path / "out")
    assert code == 1 and str(missing) in err, err


# -- the grid: parts, sheet, manifest, re-runs ------------------------------------------------------
@pytest.fixture(scope="module")
def split_grid(tmp_path_factory):
    """A 2x3 grid rendered as --part 1/2 then --part 2/2 into one folder, with a --sheet-only
    before the second part is done and one after."""
    out = tmp_path_factory.mktemp("grid")
    arguments = ("render", "--demo", "--out", out, *GRID_2X3, *TINY)
    first = run_ok(*arguments, "--part", "1/2")
    assert pngs(out) and not (out / "sheet.png").exists() and not (out / "manifest.json").exists()
    early = run_batch(*arguments, "--sheet-only")
    second = run_ok(*arguments, "--part", "2/2")
    sheet_only = run_ok(*arguments, "--sheet-only")
    return {"out": out, "arguments": arguments, "first": first, "early": early, "second": second,
            "sheet_only": sheet_only}


def test_parts_render_disjoint_deterministic_shares(split_grid):
    out = split_grid["out"]
    shares = {}
    for k in (1, 2):
        part = json.loads((out / f"manifest-part-{k}-of-2.json").read_text())
        assert part["part"] == [k, 2]
        shares[k] = [v["index"] for v in part["variants"]]
        assert all(v["status"] == "done" for v in part["variants"])
    assert shares == {1: [0, 2, 4], 2: [1, 3, 5]}
    assert len(progress_lines(split_grid["first"])) == 3 and len(progress_lines(split_grid["second"])) == 3
    assert "3/3 done" in progress_lines(split_grid["first"])[-1]
    assert "ETA" in progress_lines(split_grid["first"])[0] and "variants/s" in progress_lines(split_grid["first"])[0]
    assert len(pngs(out)) == 6 and not partials(out)


def test_sheet_only_refuses_an_unfinished_grid(split_grid):
    code, _, err = split_grid["early"]
    assert code == 1 and "3 of 6 variants are not rendered yet" in err, err


def test_manifest_lists_every_variant_with_its_parameters(split_grid):
    out = split_grid["out"]
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["total"] == 6 and manifest["sheet"] == "sheet.png"
    assert manifest["axes"] == [{"key": "shininess", "values": ["8", "128"]},
                                {"key": "encoding", "values": ["SRGB", "GAMMA", "DOUBLE"]}]
    assert manifest["settings"] == {"resolution": [64, 36], "samples": 4, "materials": None}
    expected = [{"shininess": s, "encoding": e} for s in (8.0, 128.0) for e in ("SRGB", "GAMMA", "DOUBLE")]
    assert [v["parameters"] for v in manifest["variants"]] == expected
    assert [v["index"] for v in manifest["variants"]] == list(range(6))
    assert len({v["id"] for v in manifest["variants"]}) == 6
    assert sorted(v["file"] for v in manifest["variants"]) == pngs(out)
    assert all(v["status"] == "done" for v in manifest["variants"])
    first = manifest["variants"][0]
    assert first["file"].startswith("shininess-8-encoding-SRGB-")
    assert first["label"] == ["[0]", "shininess=8", "encoding=SRGB"]


def test_variants_differ_as_their_parameters_do(split_grid):
    out = split_grid["out"]
    manifest = json.loads((out / "manifest.json").read_text())
    images = [codes(out / v["file"]) for v in manifest["variants"]]
    assert images[0].shape == (36, 64, 3)
    for i in range(6):
        for j in range(i + 1, 6):
            assert np.any(images[i] != images[j]), (i, j)
    # DOUBLE (sRGB encoded twice) is much brighter than SRGB; GAMMA is close to it
    for row in (0, 3):
        assert images[row + 2].mean() > images[row].mean() + 20
        assert abs(images[row + 1].mean() - images[row].mean()) < 10


def test_contact_sheet_holds_every_tile_and_its_label(split_grid, sheet_module):
    out = split_grid["out"]
    manifest = json.loads((out / "manifest.json").read_text())
    sheet = codes(out / "sheet.png")
    tiles = [v["sheet_cell"]["tile"] for v in manifest["variants"]]
    assert [y for _, y, _, _ in tiles] == [tiles[0][1]] * 3 + [tiles[3][1]] * 3, "2 rows of 3 (the last axis)"
    for variant in manifest["variants"]:
        x, y, width, height = variant["sheet_cell"]["tile"]
        np.testing.assert_array_equal(sheet[y:y + height, x:x + width], codes(out / variant["file"]))
        lx, ly = variant["sheet_cell"]["label"]
        mask = sheet_module.text_mask(variant["label"], variant["sheet_cell"]["font_scale"])
        region = sheet[ly:ly + mask.shape[0], lx:lx + mask.shape[1]]
        assert np.all(region[mask] == sheet_module.INK), variant["label"]
        assert np.all(region[~mask] == sheet_module.BACKGROUND), variant["label"]


def test_rerun_skips_finished_variants(split_grid):
    out = split_grid["out"]
    arguments = split_grid["arguments"]
    stamps = {name: os.stat(out / name).st_mtime_ns for name in pngs(out)}
    err = run_ok(*arguments)  # the whole grid, unsplit: everything is there already
    assert "6 already done" in err and not progress_lines(err), err
    assert {name: os.stat(out / name).st_mtime_ns for name in pngs(out)} == stamps
    removed = sorted(stamps)[2]
    (out / removed).unlink()
    err = run_ok(*arguments)
    assert "5 already done" in err and len(progress_lines(err)) == 1, err
    assert "6/6 done" in progress_lines(err)[0]
    assert (out / removed).exists()
    assert {name: os.stat(out / name).st_mtime_ns for name in pngs(out) if name != removed} == \
        {name: stamp for name, stamp in stamps.items() if name != removed}


def test_changed_settings_are_new_variants(split_grid):
    """A variant's id hashes its render settings: other samples do not reuse old files."""
    out = split_grid["out"]
    code, _, err = run_batch("render", "--demo", "--out", out, *GRID_2X3, "--resolution", "64x36",
                             "--samples", "5", "--sheet-only")
    assert code == 1 and "6 of 6 variants are not rendered yet" in err, err


# -- parts that do not divide the grid evenly ------------------------------------------------------
SEVEN = ("--vary", "shininess=1,2,4,8,16,32,64", "--resolution", "16x16", "--samples", "1")


@pytest.fixture(scope="module")
def seven_in_three(tmp_path_factory):
    """7 variants rendered as --part 1/3, 2/3 and 3/3, then the empty part 8/8 (more parts than
    variants) and --sheet-only."""
    out = tmp_path_factory.mktemp("seven")
    arguments = ("render", "--demo", "--out", out, *SEVEN)
    errs = {k: run_ok(*arguments, "--part", f"{k}/3") for k in (1, 2, 3)}
    errs["empty"] = run_ok(*arguments, "--part", "8/8")
    run_ok(*arguments, "--sheet-only")
    return out, errs


def test_uneven_parts_render_every_variant_exactly_once(seven_in_three):
    out, errs = seven_in_three
    whole = json.loads((out / "manifest.json").read_text())
    shares = {}
    for k in (1, 2, 3):
        part = json.loads((out / f"manifest-part-{k}-of-3.json").read_text())
        assert part["part"] == [k, 3] and all(v["status"] == "done" for v in part["variants"])
        shares[k] = [v["id"] for v in part["variants"]]
        assert len(progress_lines(errs[k])) == len(shares[k]), errs[k]
    assert sorted(sum(shares.values(), [])) == sorted(v["id"] for v in whole["variants"])
    assert len(set(sum(shares.values(), []))) == whole["total"] == 7
    sizes = [len(share) for share in shares.values()]
    assert sizes == [3, 2, 2] and max(sizes) - min(sizes) <= 1
    assert len(pngs(out)) == 7 and not partials(out)


def test_a_part_beyond_the_grid_is_empty_and_still_valid(seven_in_three):
    out, errs = seven_in_three
    assert "7 variants in the grid, 0 in this run (part 8/8)" in errs["empty"], errs["empty"]
    assert not progress_lines(errs["empty"])
    empty = json.loads((out / "manifest-part-8-of-8.json").read_text())
    full = json.loads((out / "manifest-part-1-of-3.json").read_text())
    assert set(empty) == set(full) and empty["format"] == full["format"]
    assert empty["part"] == [8, 8] and empty["variants"] == [] and empty["axes"] == full["axes"]


@pytest.mark.parametrize("token", ["0/3", "4/3", "0/0", "1/0", "1/3/2", "a/3", "3"])
def test_part_out_of_range_is_refused_naming_it(api, capsys, tmp_path, token):
    out = tmp_path / "out"
    assert api.batch(["render", "--demo", "--out", str(out), *SEVEN, "--part", token]) == 2
    error = capsys.readouterr().err
    assert f"argument --part: {token!r}: expected K/N with 1 <= K <= N" in error, error
    assert not out.exists(), "nothing may be written for bad arguments"


# -- interrupts ------------------------------------------------------------------------------
@pytest.mark.parametrize("signal_name", ["SIGINT", "SIGTERM"])
def test_interrupted_run_leaves_only_finished_files(tmp_path, signal_name):
    """A real signal to a running batch, once the first variant is written: it stops after the
    render in progress, with 128 + the signal number, only finished files under real names,
    no temporary file, no sheet; running the same command again finishes the grid."""
    signum = getattr(signal, signal_name)
    out = tmp_path / "out"
    arguments = ("render", "--demo", "--out", out, "--vary", "shininess=2,4,8,16,32,64,128,256",
                 "--resolution", "64x36", "--samples", "64", "--save-blend")
    with open(tmp_path / "stdout", "w") as stdout, open(tmp_path / "stderr", "w") as stderr:
        process = subprocess.Popen(helpers.blender_command("batch_run.py", *arguments), stdout=stdout,
                                   stderr=stderr, env=fresh_env())
        try:
            deadline = time.monotonic() + 120
            while not (out.exists() and pngs(out)) and process.poll() is None and time.monotonic() < deadline:
                time.sleep(0.02)
            assert process.poll() is None, "the run ended before the first variant was seen"
            process.send_signal(signum)
            code = process.wait(timeout=120)
        finally:
            if process.poll() is None:
                process.kill()
    err = (tmp_path / "stderr").read_text()
    assert code == 128 + signum, f"exit {code}\n{err[-3000:]}"
    assert signal_name in err
    done = pngs(out)
    assert 1 <= len(done) < 8, done
    assert not partials(out), "temporary files must be removed"
    assert not (out / "sheet.png").exists() and not (out / "manifest.json").exists()
    blends = sorted(p.name for p in out.glob("*.blend"))
    for name in done:
        assert codes(out / name).shape == (36, 64, 3)
    assert len(blends) == len(done), "a variant stops after its .blend is saved"
    if signal_name == "SIGINT":
        resumed = run_ok(*arguments)
        assert f"{len(blends)} already done" in resumed
        assert len(pngs(out)) == 8 and (out / "sheet.png").exists() and not partials(out)


SLOW_SAMPLES = 30000
"""A 16x16 render of slow_blend at this many samples (adaptive sampling off) takes about 2.5 s
on 5.0.1 here: time to send signals in the middle of one."""
IN_RENDER_DELAY = 0.5
"""Seconds after a variant's progress line (its .blend saved) when the next one is rendering."""


@pytest.fixture
def slow_blend(api, scene, tmp_path):
    helpers.exact_cycles(scene, 16, 16)
    helpers.add_camera(scene, (0.0, 0.0, 6.0), ortho_scale=4.0)
    helpers.add_sphere(scene, api.blinn_phong_material("Ball", scene=scene))
    helpers.add_light(scene, "SUN", rotation=(0.3, 0.2, 0.0))
    path = tmp_path / "slow.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(path), copy=True)
    return path


def assert_variant_blend(path, png):
    """The .blend opens, is the variant its name says, farm-ready, and its PNG is whole."""
    shininess = float(path.name.split("-")[1])
    bpy.ops.wm.open_mainfile(filepath=str(path), load_ui=False)
    scene = bpy.context.scene
    node = next(n for n in bpy.data.materials["Ball"].node_tree.nodes if n.bl_idname == "ShaderNodeGroup")
    assert node.inputs["Shininess"].default_value == shininess
    assert scene.frame_start == scene.frame_end == scene.frame_current
    assert scene.render.filepath == "//" + path.stem and scene.cycles.samples == SLOW_SAMPLES
    assert codes(png).shape == (16, 16, 3)


@pytest.mark.parametrize("signal_names", [("SIGINT",), ("SIGINT", "SIGTERM")], ids=["SIGINT", "SIGINT-then-SIGTERM"])
def test_signals_during_a_save_blend_run(slow_blend, tmp_path, signal_names):
    """Signals sent while the second of three variants renders. One: that render finishes and is
    kept with its .blend, then the run stops with 128 + its number. A second: the run stops as
    soon as the render returns (Blender runs no Python during one), the render in progress
    discarded, with 128 + the second's number. Either way every file left under a final name
    is whole (each .blend opens and is its variant), nothing else is left (no temporary, no
    sheet, no manifest), and the same command renders the rest without redoing any."""
    out = tmp_path / "out"
    arguments = ("render", "--blend", slow_blend, "--out", out, "--vary", "shininess=4,16,64",
                 "--samples", SLOW_SAMPLES, "--save-blend")
    stderr_path = tmp_path / "stderr"
    with open(tmp_path / "stdout", "w") as stdout, open(stderr_path, "w") as stderr:
        process = subprocess.Popen(helpers.blender_command("batch_run.py", *arguments), stdout=stdout,
                                   stderr=stderr, env=fresh_env())
        try:
            deadline = time.monotonic() + 120
            while not progress_lines(stderr_path.read_text()) and process.poll() is None \
                    and time.monotonic() < deadline:
                time.sleep(0.02)
            assert process.poll() is None, "the run ended before the first variant was done"
            time.sleep(IN_RENDER_DELAY)
            for name in signal_names:
                process.send_signal(getattr(signal, name))
            code = process.wait(timeout=120)
        finally:
            if process.poll() is None:
                process.kill()
    err = stderr_path.read_text()
    assert code == 128 + getattr(signal, signal_names[-1]), f"exit {code}\n{err[-3000:]}"
    finished = 2 if len(signal_names) == 1 else 1
    assert len(progress_lines(err)) == finished, err
    if len(signal_names) == 2:
        assert "SIGTERM again: stopping now" in err, err
    done = pngs(out)
    blends = sorted(p.name for p in out.glob("*.blend"))
    assert len(done) == finished and [name[:-4] for name in done] == [name[:-6] for name in blends]
    assert sorted(p.name for p in out.iterdir()) == sorted(done + blends), "only finished files may be left"
    stamps = {name: os.stat(out / name).st_mtime_ns for name in done + blends}
    for name in blends:
        assert_variant_blend(out / name, out / (name[:-6] + ".png"))

    resumed = run_ok(*arguments)
    assert f"{finished} already done" in resumed and len(progress_lines(resumed)) == 3 - finished, resumed
    assert len(pngs(out)) == 3 and len(list(out.glob("*.blend"))) == 3 and not partials(out)
    assert {name: os.stat(out / name).st_mtime_ns for name in stamps} == stamps
    assert (out / "sheet.png").exists() and (out / "manifest.json").exists()


# -- sources, materials, frames, farm files ------------------------------------------------------
@pytest.fixture
def animated_blend(api, scene, tmp_path):
    """A saved file: a Shading Lab sphere moving between frames 1 and 2, a plain material."""
    helpers.exact_cycles(scene, 16, 16)
    helpers.add_camera(scene, (0.0, 0.0, 6.0), ortho_scale=4.0)
    material = api.blinn_phong_material("Ball", scene=scene)
    sphere = helpers.add_sphere(scene, material)
    plain = bpy.data.materials.new("Plain")
    helpers.add_plane(scene, plain, location=(0.0, 0.0, -1.0))
    helpers.add_light(scene, "SUN", rotation=(0.3, 0.2, 0.0))
    for frame, x in ((1, -1.0), (2, 1.0)):
        sphere.location.x = x
        sphere.keyframe_insert("location", index=0, frame=frame)
    path = tmp_path / "scene.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(path), copy=True)
    return path


def test_blend_source_materials_and_frames(animated_blend, tmp_path):
    before = hashlib.sha1(animated_blend.read_bytes()).hexdigest()
    out = tmp_path / "out"
    run_ok("render", "--blend", animated_blend, "--out", out, "--vary", "diffuse=0.8:0.1:0.1,0.1:0.1:0.8",
           "--materials", "Ball", "--frames", "1-2", "--samples", "2")
    assert hashlib.sha1(animated_blend.read_bytes()).hexdigest() == before, "the source must not change"
    manifest = json.loads((out / "manifest.json").read_text())
    assert [v["parameters"] for v in manifest["variants"]] == [
        {"diffuse": [0.8, 0.1, 0.1], "frame": 1}, {"diffuse": [0.8, 0.1, 0.1], "frame": 2},
        {"diffuse": [0.1, 0.1, 0.8], "frame": 1}, {"diffuse": [0.1, 0.1, 0.8], "frame": 2}]
    assert manifest["source"]["sha1"] == before
    red1, red2, blue1, _ = (codes(out / v["file"]) for v in manifest["variants"])
    assert red1.shape == (16, 16, 3)
    assert red1[..., 0].sum() > red1[..., 2].sum() and blue1[..., 2].sum() > blue1[..., 0].sum()
    assert np.any(red1 != red2), "the sphere moves between the frames"
    code, _, err = run_batch("render", "--blend", animated_blend, "--out", tmp_path / "o2", "--vary",
                             "shininess=4", "--materials", "Plain")
    assert code == 1 and "'Plain' is not a Shading Lab Blinn-Phong material" in err, err


def test_saved_variant_blend_renders_without_the_addon(tmp_path):
    out = tmp_path / "out"
    run_ok("render", "--demo", "--out", out, "--vary", "shininess=64", "--vary", "encoding=GAMMA",
           "--vary", "deficiency=DEUTAN", "--frames", "3", *TINY, "--save-blend")
    variant = json.loads((out / "manifest.json").read_text())["variants"][0]
    blend = out / variant["blend"]
    farm = tmp_path / "farm.png"
    helpers.run_blender("render_file.py", blend, farm)  # a fresh Blender, no add-on, auto-run off
    assert np.abs(codes(farm) - codes(out / variant["file"])).max() <= 1
    bpy.ops.wm.open_mainfile(filepath=str(blend), load_ui=False)
    scene = bpy.context.scene
    assert scene.frame_start == scene.frame_end == scene.frame_current == 3
    assert scene.render.filepath == "//" + variant["id"]


def test_example_wrapper_runs_the_same_command():
    script = pathlib.Path(__file__).resolve().parents[1] / "examples" / "batch_render.py"
    command = ([bpy.app.binary_path, "-b", "--factory-startup", "--python-exit-code", "1", "--python-use-system-env",
                "-P", str(script), "--"] if bpy.app.binary_path else [sys.executable, str(script)])
    result = subprocess.run([*command, "render", "--help"], capture_output=True, text=True, env=fresh_env(),
                            timeout=300)
    assert result.returncode == 0 and "--sheet-only" in result.stdout, result.stdout[-2000:] + result.stderr[-2000:]
    result = subprocess.run([*command, "render", "--demo"], capture_output=True, text=True, env=fresh_env(),
                            timeout=300)
    assert result.returncode == 2 and "--out" in result.stderr, result.stderr[-2000:]


# -- the real command line ---------------------------------------------------------------------------
def test_blender_c_help_in_an_installed_blender(request, api, capsys, tmp_path):
    if not bpy.app.binary_path:  # the bpy module has no `blender -c`: its entry point, in-process
        assert api.batch(["--help"]) == 0
        assert "usage: blender -c shading_lab" in capsys.readouterr().out
        print("bpy module: no `blender -c` here; checked api.batch(['--help']) (the 5.2 binary runs the real one)")
        return
    env, _user = request.getfixturevalue("installed_profile")
    result = subprocess.run([bpy.app.binary_path, "-c", "shading_lab", "--help"], capture_output=True,
                            text=True, env=env, timeout=300)
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    assert "usage: blender -c shading_lab" in result.stdout and "--sheet-only" in result.stdout, result.stdout
    out = tmp_path / "out"
    result = subprocess.run([bpy.app.binary_path, "-c", "shading_lab", "render", "--demo", "--out", str(out),
                             "--vary", "shininess=8,64", "--resolution", "32x18", "--samples", "1"],
                            capture_output=True, text=True, env=env, timeout=300)
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    assert len(pngs(out)) == 2 and (out / "sheet.png").exists()
    result = subprocess.run([bpy.app.binary_path, "-c", "shading_lab", "render", "--demo", "--out", str(out),
                             "--vary", "shininess=-8"], capture_output=True, text=True, env=env, timeout=300)
    assert result.returncode == 2 and "shininess=-8" in result.stderr, result.stderr
