"""Load the extension from this checkout the way Blender loads extensions: a temporary local
extension repository holds a link to the checkout, and the add-on is enabled from it. Importing
this module does not start Blender (PACKAGE is the name the tests import)."""

import importlib
import pathlib
import sys

from scratch import scratch_dir

ROOT = pathlib.Path(__file__).resolve().parents[1]
REPO_MODULE = "shading_lab_dev"
PACKAGE = f"bl_ext.{REPO_MODULE}.shading_lab"


def extension_module(name):
    """The extension's module name (e.g. "addon.scene.materials") as Blender imported it."""
    return importlib.import_module(f"{PACKAGE}.{name}")


def add_checkout_repository():
    import bpy

    repo_dir = pathlib.Path(scratch_dir("shading-lab-repo-"))
    (repo_dir / "shading_lab").symlink_to(ROOT, target_is_directory=True)
    bpy.context.preferences.extensions.repos.new(
        name="Shading Lab (checkout)", module=REPO_MODULE, custom_directory=str(repo_dir), source="USER")


def enable():
    import bpy

    result = bpy.ops.preferences.addon_enable(module=PACKAGE)
    if result != {"FINISHED"} or PACKAGE not in sys.modules:
        raise RuntimeError(f"could not enable {PACKAGE} from {ROOT}")
    return sys.modules[PACKAGE]


def disable():
    import bpy

    bpy.ops.preferences.addon_disable(module=PACKAGE)
