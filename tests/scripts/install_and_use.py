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
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "dev"))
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
# A plane facing an orthographic camera, lit by one sun turned 60 degrees about X: every pixel
# sees the same n.l and n.h (the test knows them in closed form).
helpers.add_camera(scene, (0.0, 0.0, 5.0), ortho_scale=2.0)
material = api.blinn_phong_material(scene=scene, ambient=(0.1, 0.2, 0.3), ambient_light=(1.0, 0.9, 0.8),
                                    diffuse=(0.5, 0.4, 0.3), specular=(0.2, 0.3, 0.4), shininess=8.0,
                                    emission=(0.05, 0.0, 0.1))
helpers.add_plane(scene, material, size=4.0)
helpers.add_light(scene, "SUN", rotation=(helpers.radians(60.0), 0.0, 0.0), color=(1.0, 0.8, 0.6))
pixels, _ = helpers.render(scene, pathlib.Path(output).stem)
print("REPORT" + json.dumps({"module": api.__name__.rsplit(".", 1)[0], "colour_file": colour.__file__,
                             "pixels": pixels[..., :3].tolist()}))
