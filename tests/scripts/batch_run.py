"""Run Shading Lab's batch command in a fresh Blender, the add-on enabled from the checkout:

    batch_run.py -- ARGS...        (the arguments of `blender -c shading_lab ARGS...`)

Exits with the command's exit code.
"""

import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "dev"))
import extension_loader  # noqa: E402

arguments = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
extension_loader.add_checkout_repository()
extension_loader.enable()
api = extension_loader.extension_module("api")
sys.stdout.flush()
sys.exit(api.batch(arguments))
