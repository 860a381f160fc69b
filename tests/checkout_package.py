"""This checkout as the package ``shading_lab``, importable without Blender.

The bpy-free tests (tests/maths, tests/unit) import ``shading_lab.addon.maths...`` and run on
plain CPython: a temporary folder on sys.path holds a link named ``shading_lab`` to the checkout,
as the extension repository of tests/extension_loader.py does for Blender. The package's root
__init__.py imports no bpy.
"""

import pathlib
import sys

from scratch import scratch_dir

ROOT = pathlib.Path(__file__).resolve().parents[1]
NAME = "shading_lab"


def put_on_path():
    """Make ``import shading_lab`` load this checkout (once per process)."""
    if any((pathlib.Path(entry) / NAME).resolve() == ROOT for entry in sys.path if entry):
        return
    folder = pathlib.Path(scratch_dir("shading-lab-package-"))
    (folder / NAME).symlink_to(ROOT, target_is_directory=True)
    sys.path.insert(0, str(folder))
