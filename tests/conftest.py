"""Test set-up shared by the whole suite.

tests/maths and tests/unit need no Blender: they import this checkout as the package
``shading_lab`` (checkout_package.py) and run on plain CPython (``make test-plain``). Every
other test file runs in Blender: before pytest imports the first of them, blender_session.py
starts Blender and enables the extension from the checkout as
``bl_ext.shading_lab_dev.shading_lab`` (PACKAGE).
"""

import pathlib
import sys

import pytest

TESTS = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(TESTS.parent / "dev"))  # scratch, extension_loader, scenes: shared with bench/ and examples/

import blender_session  # noqa: E402
import checkout_package  # noqa: E402
from extension_loader import PACKAGE, extension_module  # noqa: E402,F401  (tests import them from here)

BPY_FREE_FOLDERS = (TESTS / "maths", TESTS / "unit")

checkout_package.put_on_path()


def needs_blender(path) -> bool:
    return not any(pathlib.Path(path).resolve().is_relative_to(folder) for folder in BPY_FREE_FOLDERS)


def pytest_collectstart(collector):
    # Before the module is imported: Blender test modules import bpy and the enabled extension.
    if isinstance(collector, pytest.Module) and needs_blender(collector.path):
        blender_session.start()


def pytest_terminal_summary(terminalreporter):
    python = f"Python {sys.version.split()[0]}"
    if blender_session.started():
        import bpy

        where = "bpy module" if bpy.app.binary_path == "" else bpy.app.binary_path
        terminalreporter.write_line(f"Shading Lab tests ran on Blender {bpy.app.version_string} ({where}), {python}, "
                                    f"extension {PACKAGE} from {checkout_package.ROOT}")
    else:
        terminalreporter.write_line(f"Shading Lab tests ran without Blender, {python}, package "
                                    f"{checkout_package.NAME} from {checkout_package.ROOT}")


@pytest.fixture(scope="session")
def sl():
    """The extension package as Blender imported it."""
    return sys.modules[PACKAGE]


@pytest.fixture(scope="session")
def api():
    return extension_module("api")


@pytest.fixture
def scene():
    """A clean, empty factory scene (add-ons stay enabled)."""
    import bpy

    bpy.ops.wm.read_homefile(use_factory_startup=True, use_empty=True)
    return bpy.context.scene


USER_PATH_VARIABLES = ("BLENDER_USER_RESOURCES", "BLENDER_USER_CONFIG", "BLENDER_USER_SCRIPTS",
                       "BLENDER_USER_EXTENSIONS", "BLENDER_USER_DATAFILES")
"""Blender's environment variables for the user's folders: an installed profile sets the first
and drops the others, so nothing of the machine's own profile is read."""


@pytest.fixture(scope="session")
def installed_profile(tmp_path_factory):
    """(env, user folder): a fresh Blender user profile with the built linux zip installed and
    enabled, as Install from Disk... does (binary only: `blender -c shading_lab` runs with env)."""
    import os
    import subprocess

    import bpy

    import helpers
    from tools import build_extension

    dist = tmp_path_factory.mktemp("dist")
    linux = next(path for path in build_extension.build(dist) if "linux_x64" in path.name)
    user = tmp_path_factory.mktemp("user")
    env = {key: value for key, value in os.environ.items() if key not in USER_PATH_VARIABLES and key != "PYTHONPATH"}
    env["BLENDER_USER_RESOURCES"] = str(user)  # PYTHONPATH dropped: the installed copy brings its colour-science
    result = subprocess.run([bpy.app.binary_path, "-b", "--python-exit-code", "1", "-P",
                             str(helpers.SCRIPTS / "install_zip.py"), "--", str(linux)],
                            capture_output=True, text=True, env=env, timeout=600)
    assert result.returncode == 0 and "INSTALLED" in result.stdout, result.stdout[-3000:] + result.stderr[-3000:]
    return env, user
