"""The legibility check as a pipeline runs it (issue #14): the built zip installed into a fresh
user profile of the real Blender binary, then `blender -b -c shading_lab check --blend FILE
--out DIR [--json]` in a subprocess, on saved files with known answers (the orange and green
planes that protan and deutan simulations confuse; black and white, legible to everyone).

Runs on the Blender 5.2 binary only: the bpy modules of 4.5 and 5.0 are Python modules with no
`blender` executable, so there is no installed command to start (their suite checks the same
command in-process, api.batch(["check", ...]), in tests/test_legibility.py). On them this file
holds `test_the_installed_check_is_run_by_make_test`, which fails if `make test` stopped
running the 5.2 suite with this file in it; nothing is skipped.
"""

import json
import pathlib
import re
import subprocess

import bpy
import numpy as np

from conftest import extension_module

ROOT = pathlib.Path(__file__).resolve().parents[1]
IS_BINARY = bool(bpy.app.binary_path)
CONFUSABLE_EXIT = 3  # README, The legibility check: 0 legible, 3 some pair confusable


def saved_two_planes(tmp_path, name, left, right):
    """A user's file: two flat-coloured planes side by side (test_legibility's scene), saved."""
    import test_legibility

    bpy.ops.wm.read_homefile(use_factory_startup=True, use_empty=True)
    test_legibility.two_plane_scene(bpy.context.scene, left, right)
    path = tmp_path / f"{name}.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(path), copy=True)
    return path


def installed_check(env, blend, out, *options):
    return subprocess.run([bpy.app.binary_path, "-b", "-c", "shading_lab", "check", "--blend", str(blend),
                           "--out", str(out), *options], capture_output=True, text=True, env=env, timeout=300)


BLENDER_LINE = re.compile(r"Blender \d+\.\d+|\d\d:\d\d\.\d{3} +[\w.]+ +\| ")
"""Blender's own lines on stdout: its version, its log (time, category | level and message)."""


def report_on_stdout(stdout):
    """The report --json printed: stdout from its first line that is "{" to the end (README),
    after nothing but Blender's own lines."""
    lines = stdout.splitlines()
    start = lines.index("{")
    assert all(BLENDER_LINE.match(line) for line in lines[:start]), lines[:start]
    return json.loads("\n".join(lines[start:]))


# Only the binary has a `blender` command: on the bpy modules these are not defined (not skipped).
if IS_BINARY:
    def test_the_installed_check_exits_3_for_a_confusable_pair_and_0_for_a_legible_file(installed_profile, tmp_path):
        from test_legibility import BLACK, GREEN, ORANGE, SIZE, WHITE

        env, user = installed_profile
        assert (user / "extensions" / "user_default" / "shading_lab" / "blender_manifest.toml").exists()
        blend = saved_two_planes(tmp_path, "orange-green", ("Orange", ORANGE), ("Green", GREEN))
        out = tmp_path / "confusable"
        result = installed_check(env, blend, out, "--json")
        assert result.returncode == CONFUSABLE_EXIT, result.stdout[-3000:] + result.stderr[-3000:]
        printed = report_on_stdout(result.stdout)
        written = json.loads((out / "legibility.json").read_text())
        assert printed == written
        (pair,) = written["pairs"]
        assert {pair["a"], pair["b"]} == {"Orange", "Green"}
        assert pair["confusable"] == {"PROTAN": True, "DEUTAN": True, "TRITAN": False}
        assert written["confusable"] is True
        assert pathlib.Path(written["figure"]) == out / "legibility.png"
        figure = extension_module("addon.maths.png_io").read_png(written["figure"])
        srgb = extension_module("addon.maths.srgb")
        normal = np.all(figure == srgb.code8(srgb.srgb_encode(np.array(ORANGE))), axis=-1)  # the normal panel's half
        assert normal.sum() == SIZE[0] * SIZE[1] // 2
        assert "frame 1: confusable, 1 pairs, 1 confusable" in result.stderr, result.stderr[-3000:]

        blend = saved_two_planes(tmp_path, "black-white", ("Black", BLACK), ("White", WHITE))
        out = tmp_path / "legible"
        result = installed_check(env, blend, out)
        assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
        written = json.loads((out / "legibility.json").read_text())
        assert written["confusable"] is False and not any(written["pairs"][0]["confusable"].values())
        assert (out / "legibility.png").exists()


def test_the_installed_check_is_run_by_make_test():
    """Why the check above is not defined on 4.5 and 5.0: their bpy module has no binary to
    install the zip into and start with `-c`. `make test` runs the 5.2 suite in the binary
    (.ci/blender-5.2.sh), whose default TESTS hold this file."""
    makefile = (ROOT / "Makefile").read_text()
    assert "for version in 4.5 5.0 5.2" in makefile
    assert "bash .ci/blender-5.2.sh tests/run_in_blender.py $(PYTEST_ARGS) $(TESTS)" in makefile
    assert "exec blender -b" in (ROOT / ".ci" / "blender-5.2.sh").read_text()
    assert "\nTESTS ?= tests $(addprefix --ignore=,$(PLAIN_TESTS))\n" in makefile
    assert "\nPLAIN_TESTS := tests/maths tests/unit\n" in makefile  # this file is in tests/ itself
