"""Shading Lab's batch command from the venv's Python (the bpy module has no `blender -c`):

    .venv/bin/python examples/batch_render.py render --demo --out out/batch \
        --vary shininess=8,32,128 --vary deficiency=none,DEUTAN --resolution 320x180 --samples 8
    .venv/bin/python examples/batch_render.py --help

The same command as `blender -c shading_lab ...` in a Blender with the extension installed:
this wrapper only loads the extension from this checkout (in a throw-away user profile) and
calls api.batch(argv); its exit code is the command's.
"""

import importlib
import os
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "dev"))  # the development loader: the extension from this checkout
from scratch import scratch_dir  # noqa: E402

if "BLENDER_USER_RESOURCES" not in os.environ:  # a profile of its own, removed at exit
    os.environ["BLENDER_USER_RESOURCES"] = scratch_dir("shading-lab-batch-user-")

import extension_loader  # noqa: E402


def main(argv):
    extension_loader.add_checkout_repository()
    api = importlib.import_module(f"{extension_loader.enable().__name__}.api")
    return api.batch(argv)


if __name__ == "__main__":
    sys.exit(main(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else sys.argv[1:]))
