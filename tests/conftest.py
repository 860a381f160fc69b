"""Test set-up shared by the whole suite.

Blender is either the bpy module (the venvs: 4.5.17, 5.0.1) or a Blender binary running
tests/run_in_blender.py (5.2). The extension is loaded from this checkout the way Blender
loads extensions: a temporary local extension repository holds a link to the checkout, and
the add-on is enabled as ``bl_ext.shading_lab_dev.shading_lab``.
"""

import os
import sys

from scratch import scratch_dir

# Isolate the Blender user profile before bpy starts (the binary gets it from the runner).
if "BLENDER_USER_RESOURCES" not in os.environ:
    os.environ["BLENDER_USER_RESOURCES"] = scratch_dir("shading-lab-user-")

import bpy  # noqa: E402
import pytest  # noqa: E402

import extension_loader  # noqa: E402
from extension_loader import PACKAGE, extension_module  # noqa: E402,F401  (tests import them from here)

extension_loader.add_checkout_repository()
extension_loader.enable()


def pytest_report_header(config):
    return [f"Blender {bpy.app.version_string} ({'bpy module' if bpy.app.binary_path == '' else bpy.app.binary_path}), "
            f"Python {sys.version.split()[0]}, extension {PACKAGE} from {extension_loader.ROOT}"]


def pytest_terminal_summary(terminalreporter):
    terminalreporter.write_line(f"Shading Lab tests ran on Blender {bpy.app.version_string}")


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
    bpy.ops.wm.read_homefile(use_factory_startup=True, use_empty=True)
    return bpy.context.scene
