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
