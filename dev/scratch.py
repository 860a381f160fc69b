"""Temporary folders that are removed when the process exits: Blender user profiles (each holds
the extension's unpacked colour-science, ~90 MB), renders, figures. Tests run many Blender
processes; without this they would fill a small disk."""

import atexit
import shutil
import tempfile


def scratch_dir(prefix: str) -> str:
    path = tempfile.mkdtemp(prefix=prefix)
    atexit.register(shutil.rmtree, path, True)
    return path
