"""The built-in demo scene: three Blinn-Phong spheres on a floor, under a sun, a point light
and a spot, seen by a perspective camera. Used by the batch command, the examples and the
UI tests; it builds with the scene functions behind the API (materials, lights)."""

import math

import bmesh
import bpy

from . import lights, materials
from ..params import material as material_params

SPHERES = (  # name, location, diffuse kd, specular ks, shininess p
    ("Red Plastic", (-2.2, 0.0, 1.0), (0.8, 0.08, 0.05), (0.6, 0.6, 0.6), 64.0),
    ("Green Matte", (0.0, 0.0, 1.0), (0.1, 0.6, 0.15), (0.05, 0.05, 0.05), 4.0),
    ("Blue Shiny", (2.2, 0.0, 1.0), (0.08, 0.2, 0.8), (0.9, 0.9, 0.9), 256.0),
)


def mesh_object(scene, name, build, material, location=(0.0, 0.0, 0.0)):
    mesh = bpy.data.meshes.new(name)
    bm = bmesh.new()
    build(bm)
    for face in bm.faces:
        face.smooth = True
    bm.to_mesh(mesh)
    bm.free()
    mesh.materials.append(material)
    obj = bpy.data.objects.new(name, mesh)
    obj.location = location
    scene.collection.objects.link(obj)
    return obj


def blinn_phong(name, scene, **keywords):
    """A Blinn-Phong material with these API keywords (checked), lit by the scene's lights."""
    return materials.new_material(name, scene, material_params.socket_values(**keywords))


def light(scene, kind, name, location, rotation, color, **settings):
    data = bpy.data.lights.new(name, kind)
    data.color = color
    for key, value in settings.items():
        setattr(data, key, value)
    obj = bpy.data.objects.new(name, data)
    obj.location = location
    obj.rotation_euler = rotation
    scene.collection.objects.link(obj)
    return obj


def build_demo_scene(scene=None, *, resolution=(640, 360)):
    """Fill scene (default: a new scene "Shading Lab Demo") with the demo; return the scene."""
    if scene is None:
        scene = bpy.data.scenes.new("Shading Lab Demo")
    for index, (name, location, diffuse, specular, shininess) in enumerate(SPHERES):
        material = blinn_phong(name, scene, diffuse=diffuse, specular=specular, shininess=shininess,
                             ambient=(0.05, 0.05, 0.06))
        mesh_object(scene, name, lambda bm: bmesh.ops.create_uvsphere(bm, u_segments=64, v_segments=32,
                                                                          radius=1.0), material, location)
    floor = blinn_phong("Floor", scene, diffuse=(0.5, 0.5, 0.5), specular=(0.1, 0.1, 0.1), shininess=8.0,
                      ambient=(0.05, 0.05, 0.05))
    mesh_object(scene, "Floor", lambda bm: bmesh.ops.create_grid(bm, x_segments=1, y_segments=1, size=6.0),
                 floor)
    light(scene, "SUN", "Sun", (0.0, 0.0, 6.0), (math.radians(40), 0.0, math.radians(30)), (1.0, 0.95, 0.85))
    point = light(scene, "POINT", "Point", (-3.0, -2.5, 3.0), (0.0, 0.0, 0.0), (0.4, 0.6, 1.0),
                   shadow_soft_size=0.0)
    lights.set_classic_light(point, intensity=8.0, constant=1.0, linear=0.0, quadratic=1.0)
    spot = light(scene, "SPOT", "Spot", (3.0, -3.0, 4.5), (math.radians(40), 0.0, math.radians(45)),
                  (1.0, 0.6, 0.3), spot_size=math.radians(40), spot_blend=0.3, shadow_soft_size=0.0)
    lights.set_classic_light(spot, intensity=1.5, constant=1.0, linear=0.0, quadratic=0.0)
    camera = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    camera.location = (0.0, -11.5, 4.6)
    camera.rotation_euler = (math.radians(72), 0.0, 0.0)
    scene.collection.objects.link(camera)
    scene.camera = camera
    scene.render.resolution_x, scene.render.resolution_y = resolution
    scene.render.engine = "CYCLES"
    scene.cycles.samples = 16
    scene.cycles.use_denoising = False
    scene.view_settings.view_transform = "Standard"
    scene.world = None
    return scene
