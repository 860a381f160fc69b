"""The extension as a package: Blender's validator and builder, installing the built zip,
and a clean register/unregister cycle."""

import json
import math
import os
import re
import subprocess
import zipfile

import numpy as np
import pytest

import helpers
from tools import build_extension

PLATFORMS = ("linux_x64", "windows_x64", "macos_arm64", "macos_x64")
PYTHONS = ("cp311", "cp313", "cp314")  # 4.5/5.0, official 5.1+ builds, Debian's 5.2
# The installed extension's render (a 32-bit EXR) against the closed form: measured 4.3e-8
# (float32 rounding in Cycles' node maths, values near 0.5 whose ULP is 6e-8).
TOLERANCE_INSTALLED_RENDER = 1e-6


@pytest.fixture(scope="module")
def zips(tmp_path_factory):
    return build_extension.build(tmp_path_factory.mktemp("dist"))


def test_blender_validator_accepts_the_root():
    assert build_extension.validate() == 0


def test_builder_makes_a_zip_per_platform_with_only_the_extension(zips):
    names = {re.fullmatch(r"shading_lab-[\d.]+-(\w+)\.zip", path.name).group(1) for path in zips}
    assert names == set(PLATFORMS)
    for path in zips:
        members = zipfile.ZipFile(path).namelist()
        assert "blender_manifest.toml" in members and "__init__.py" in members and "api.py" in members
        assert not [m for m in members if m.startswith(("tests/", "examples/", "bench/", ".", "out/"))], members
        wheels = [m for m in members if m.startswith("wheels/")]
        assert wheels == ["wheels/colour_science-0.4.7-py3-none-any.whl"]


def wheel_supports(wheel_name, python_tag, platform):
    """Does a wheel's filename tag set (PEP 427) admit this CPython and Blender platform?"""
    _name, _version, pythons, abis, platforms = wheel_name[:-4].split("-")[-5:]
    python_ok = any(tag in ("py3", python_tag) or (tag.startswith("cp3") and tag == python_tag)
                    for tag in pythons.split("."))
    platform_ok = "any" in platforms.split(".") or any(platform.split("_")[0] in p for p in platforms.split("."))
    return python_ok and abis in ("none", "abi3", python_tag) and platform_ok


def test_every_platform_zip_has_wheels_for_every_supported_python(zips):
    for path in zips:
        platform = re.fullmatch(r"shading_lab-[\d.]+-(\w+)\.zip", path.name).group(1)
        wheels = [m.split("/")[-1] for m in zipfile.ZipFile(path).namelist() if m.endswith(".whl")]
        for python_tag in PYTHONS:
            assert any(wheel_supports(w, python_tag, platform) for w in wheels), (path.name, python_tag)


def test_installed_zip_works_with_its_bundled_colour_science(zips, tmp_path):
    linux = next(path for path in zips if "linux_x64" in path.name)
    env = dict(os.environ, BLENDER_USER_RESOURCES=str(tmp_path / "user"))
    env.pop("PYTHONPATH", None)  # the installed copy must bring its own colour-science
    result = subprocess.run(helpers.blender_command("install_and_use.py", linux, tmp_path / "render.exr"),
                            capture_output=True, text=True, env=env, timeout=600)
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    report = json.loads(result.stdout.split("REPORT", 1)[1].splitlines()[0])
    assert report["module"] == "bl_ext.user_default.shading_lab"
    assert report["colour_file"].startswith(str(tmp_path / "user")), report
    # tests/scripts/install_and_use.py: a plane (n = z) seen by an orthographic camera (v = z),
    # one sun turned 60 degrees about X (n.l = cos 60, n.h = cos 30); L = ka Ia + kd I n.l +
    # ks I (n.h)^p + emission on every pixel.
    ka, ia, kd, ks, emission = (np.array(c) for c in ((0.1, 0.2, 0.3), (1.0, 0.9, 0.8), (0.5, 0.4, 0.3),
                                                        (0.2, 0.3, 0.4), (0.05, 0.0, 0.1)))
    sun = np.array((1.0, 0.8, 0.6))
    expected = ka * ia + kd * sun * math.cos(math.radians(60)) + ks * sun * math.cos(math.radians(30)) ** 8 + emission
    pixels = np.array(report["pixels"])
    assert pixels.shape == (8, 8, 3)
    assert np.abs(pixels - expected).max() <= TOLERANCE_INSTALLED_RENDER, (np.abs(pixels - expected).max(), expected)


def test_enable_disable_cycle_leaves_nothing_behind():
    result = helpers.run_blender("enable_cycle.py", 10)
    report = json.loads(result.stdout.split("REPORT", 1)[1].splitlines()[0])
    assert report["after"] == report["before"], "disabling must remove everything enabling added"
    assert report["after_direct"] == report["before"]
    assert report["enabled"]["handlers"], "the handlers should be registered while enabled"
    assert report["enabled_all_same"]
    assert not report["colour_imported_by_enabling"], "enabling must not import colour-science"
    # Printed for the log only: the enable-time figure and its 100 ms goal are in bench/ (enable_time).
    register = sorted(report["register_seconds"])
    print(f"Blender {report['blender']}: register() median {register[len(register) // 2] * 1000:.2f} ms; "
          f"the enable operator (with Blender's wheel extraction) first {report['enable_seconds'][0] * 1000:.0f} ms")
