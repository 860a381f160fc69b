"""Save the .blend tests/test_file_from_0_2_0.py opens, made by Shading Lab 0.2.0 itself:

    git worktree add --detach /tmp/v020 3cba3c9
    .venv/bin/python tests/data/make_0_2_0_file.py -- /tmp/v020 tests/data/shading_lab_0.2.0-5.0.blend
    .venv-4.5/bin/python tests/data/make_0_2_0_file.py -- /tmp/v020 tests/data/shading_lab_0.2.0-4.5.blend

The scene: a Phong sphere under one classic light of each type (point, sun, spot, area), the colour pass at
Deuteranopia with a split (the values tests/test_file_from_0_2_0.py expects).
"""

import importlib
import os
import pathlib
import sys
import tempfile

os.environ["BLENDER_USER_RESOURCES"] = tempfile.mkdtemp(prefix="shading-lab-0.2.0-user-")

import bpy  # noqa: E402  (after the user folder is set)
import bmesh  # noqa: E402

OLD_CHECKOUT, OUT = sys.argv[sys.argv.index("--") + 1:][:2]


def enable_old_release():
    repo = pathlib.Path(tempfile.mkdtemp(prefix="shading-lab-0.2.0-repo-"))
    (repo / "shading_lab").symlink_to(OLD_CHECKOUT, target_is_directory=True)
    bpy.context.preferences.extensions.repos.new(name="Shading Lab 0.2.0", module="shading_lab_020",
                                                 custom_directory=str(repo), source="USER")
    assert bpy.ops.preferences.addon_enable(module="bl_ext.shading_lab_020.shading_lab") == {"FINISHED"}
    return importlib.import_module("bl_ext.shading_lab_020.shading_lab.api")


def add_light(scene, kind, name, location, rotation=(0.0, 0.0, 0.0), color=(1.0, 1.0, 1.0)):
    data = bpy.data.lights.new(name, kind)
    data.color = color
    data.shadow_soft_size = 0.0
    obj = bpy.data.objects.new(name, data)
    obj.location, obj.rotation_euler = location, rotation
    scene.collection.objects.link(obj)
    return obj


def add_sphere(scene, material):
    mesh = bpy.data.meshes.new("Sphere")
    bm = bmesh.new()
    bmesh.ops.create_uvsphere(bm, u_segments=32, v_segments=16, radius=1.5)
    for face in bm.faces:
        face.smooth = True
    bm.to_mesh(mesh)
    bm.free()
    mesh.materials.append(material)
    scene.collection.objects.link(bpy.data.objects.new("Sphere", mesh))


def main():
    api = enable_old_release()
    bpy.ops.wm.read_homefile(use_factory_startup=True, use_empty=True)
    scene = bpy.context.scene
    scene.name = "From 0.2.0"
    camera = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    camera.location = (0.0, 0.0, 6.0)
    scene.collection.objects.link(camera)
    scene.camera = camera
    point = add_light(scene, "POINT", "Point", (1.5, -1.0, 3.0), color=(1.0, 0.9, 0.8))
    sun = add_light(scene, "SUN", "Sun", (0.0, 0.0, 5.0), rotation=(0.5, 0.3, 0.0), color=(0.8, 0.9, 1.0))
    api.set_classic_light(point, intensity=0.7, constant=1.0, linear=0.1, quadratic=0.05)
    spot = add_light(scene, "SPOT", "Spot", (-2.0, -1.0, 4.0), rotation=(0.25, -0.45, 0.0), color=(0.9, 1.0, 0.8))
    spot.data.spot_size, spot.data.spot_blend = 1.2, 0.3
    area = add_light(scene, "AREA", "Area", (0.0, 2.5, 3.0), rotation=(-0.7, 0.0, 0.0), color=(1.0, 0.8, 0.9))
    area.data.size = 0.5
    api.set_classic_light(sun, intensity=0.4)
    api.set_classic_light(spot, intensity=0.5, quadratic=0.02)
    api.set_classic_light(area, intensity=0.3, linear=0.05)
    add_sphere(scene, api.blinn_phong_material(
        "Made by 0.2.0", scene=scene, diffuse=(0.6, 0.3, 0.2), specular=(0.5, 0.5, 0.5), ambient=(0.1, 0.05, 0.02),
        ambient_light=(0.3, 0.3, 0.3), shininess=77.0, specular_model="PHONG"))
    scene.display_settings.display_device = "sRGB"
    scene.view_settings.view_transform = "Standard"
    api.color_pass(scene, deficiency="DEUTAN", compare=0.5)
    bpy.ops.wm.save_as_mainfile(filepath=OUT, compress=True, copy=True)


main()
