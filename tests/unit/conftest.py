"""Bpy-free tests of the extension's plain-Python modules (batch grid, PNG files).

The checkout is imported as the package ``shading_lab`` through a symbolic link in a
temporary folder put on sys.path (the checkout's own folder name is not a package name).
Nothing here imports bpy, so these tests run on plain CPython and inside Blender alike.
"""

import atexit
import os
import shutil
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PACKAGE = "shading_lab"


def _put_checkout_on_path():
    if PACKAGE in sys.modules:
        return
    folder = tempfile.mkdtemp(prefix="shading-lab-unit-")
    atexit.register(shutil.rmtree, folder, ignore_errors=True)
    os.symlink(ROOT, os.path.join(folder, PACKAGE), target_is_directory=True)
    sys.path.insert(0, folder)


_put_checkout_on_path()
