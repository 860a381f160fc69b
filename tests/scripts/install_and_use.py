"""Install a built Shading Lab zip into the user repository, enable it, use the installed API
and its bundled colour-science; print a JSON report:

    install_and_use.py -- ZIP OUTPUT.exr
"""

import importlib
import json
import pathlib
import sys

import bpy

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))
import helpers  # noqa: E402

zip_path, output = sys.argv[sys.argv.index("--") + 1:][:2]
result = bpy.ops.extensions.package_install_files(filepath=zip_path, repo="user_default", enable_on_install=True)
assert result == {"FINISHED"}, result
module = "bl_ext.user_default.shading_lab"
api = importlib.import_module(f"{module}.api")
cvd = importlib.import_module(f"{module}.addon.maths.cvd")
cvd.machado2009_matrix("DEUTAN", 0.5)  # needs colour-science
colour = sys.modules["colour"]

bpy.ops.wm.read_homefile(use_factory_startup=True, use_empty=True)
scene = bpy.context.scene
helpers.exact_cycles(scene, 8, 8)
helpers.add_camera(scene, (0.0, 0.0, 5.0))
helpers.add_sphere(scene, api.blinn_phong_material(scene=scene), radius=1.5)
helpers.add_light(scene, "SUN")
pixels, _ = helpers.render(scene, pathlib.Path(output).stem)
print("REPORT" + json.dumps({"module": api.__name__.rsplit(".", 1)[0], "colour_file": colour.__file__,
                             "pixel": pixels[4, 4].tolist()}))
