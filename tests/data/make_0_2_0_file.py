"""Save the .blend tests/test_file_from_0_2_0.py opens, made by Shading Lab 0.2.0 itself:

    git worktree add --detach /tmp/v020 3cba3c9
    .venv/bin/python tests/data/make_0_2_0_file.py -- /tmp/v020 tests/data/shading_lab_0.2.0-5.0.blend
    .venv-4.5/bin/python tests/data/make_0_2_0_file.py -- /tmp/v020 tests/data/shading_lab_0.2.0-4.5.blend
"""
import importlib, math, os, pathlib, sys, tempfile
os.environ["BLENDER_USER_RESOURCES"] = tempfile.mkdtemp(prefix="sl020-user-")
import bpy
repo = pathlib.Path(tempfile.mkdtemp(prefix="sl020-repo-"))
(repo / "shading_lab").symlink_to(sys.argv[sys.argv.index("--") + 1], target_is_directory=True)
bpy.context.preferences.extensions.repos.new(name="0.2.0", module="shading_lab_020", custom_directory=str(repo), source="USER")
assert bpy.ops.preferences.addon_enable(module="bl_ext.shading_lab_020.shading_lab") == {"FINISHED"}
api = importlib.import_module("bl_ext.shading_lab_020.shading_lab.api")
bpy.ops.wm.read_homefile(use_factory_startup=True, use_empty=True)
scene = bpy.context.scene
scene.name = "From 0.2.0"
cam = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera")); cam.location = (0, 0, 6)
scene.collection.objects.link(cam); scene.camera = cam
def light(kind, name, location, rotation=(0, 0, 0), color=(1, 1, 1)):
    data = bpy.data.lights.new(name, kind); data.color = color
    if hasattr(data, "shadow_soft_size"): data.shadow_soft_size = 0.0
    obj = bpy.data.objects.new(name, data); obj.location = location; obj.rotation_euler = rotation
    scene.collection.objects.link(obj); return obj
point = light("POINT", "Point", (1.5, -1.0, 3.0), color=(1.0, 0.9, 0.8))
sun = light("SUN", "Sun", (0, 0, 5), rotation=(0.5, 0.3, 0.0), color=(0.8, 0.9, 1.0))
api.set_classic_light(point, intensity=0.7, constant=1.0, linear=0.1, quadratic=0.05)
api.set_classic_light(sun, intensity=0.4)
material = api.blinn_phong_material("Made by 0.2.0", scene=scene, diffuse=(0.6, 0.3, 0.2), specular=(0.5, 0.5, 0.5),
                                    ambient=(0.1, 0.05, 0.02), ambient_light=(0.3, 0.3, 0.3), shininess=77.0,
                                    specular_model="PHONG")
mesh = bpy.data.meshes.new("Sphere")
import bmesh
bm = bmesh.new(); bmesh.ops.create_uvsphere(bm, u_segments=32, v_segments=16, radius=1.5)
for f in bm.faces: f.smooth = True
bm.to_mesh(mesh); bm.free(); mesh.materials.append(material)
scene.collection.objects.link(bpy.data.objects.new("Sphere", mesh))
scene.display_settings.display_device = "sRGB"; scene.view_settings.view_transform = "Standard"
api.color_pass(scene, deficiency="DEUTAN", compare=0.5)
out = sys.argv[sys.argv.index("--") + 2]
bpy.ops.wm.save_as_mainfile(filepath=out, compress=True, copy=True)
print("SAVED", out, os.path.getsize(out))
