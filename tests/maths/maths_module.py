"""Load a module of addon/maths by its file path.

addon/maths is plain numpy, so its tests need no Blender: loading the file directly works under
bpy's Python (where conftest has also enabled the extension) and on a plain CPython with numpy
(``python -m pytest --noconftest tests/maths/test_blinn_phong_anchors.py``).
"""

import importlib.util
import pathlib
import sys

MATHS = pathlib.Path(__file__).resolve().parents[2] / "addon" / "maths"


def load(name):
    module_name = f"shading_lab_maths_{name}"
    if module_name not in sys.modules:
        spec = importlib.util.spec_from_file_location(module_name, MATHS / f"{name}.py")
        module = importlib.util.module_from_spec(spec)
        sys.modules[module_name] = module  # dataclasses look their module up while the file runs
        spec.loader.exec_module(module)
    return sys.modules[module_name]
