"""Small Blender scenes for the tests, the benchmarks and the examples: exact Cycles settings,
a camera, meshes, lights, materials, a plane showing known colours texel for pixel, rendering to
a file and reading the pixels back into numpy (row 0 = top)."""

import pathlib

import bmesh
import bpy
import numpy as np

from scratch import scratch_dir

OUT = pathlib.Path(scratch_dir("shading-lab-renders-"))

EEVEE_ENGINE = "BLENDER_EEVEE" if bpy.app.version >= (5, 0, 0) else "BLENDER_EEVEE_NEXT"
"""The EEVEE render engine id (4.5 calls EEVEE Next by its own id), for the tests and benchmarks
that render with it; dev/ never imports the extension, whose compat.EEVEE_ENGINE tells the same
(tests/test_legibility.py checks that they agree)."""


def exact_cycles(scene, width=64, height=64):
    """Cycles settings under which a render is the shader evaluated once at each pixel centre."""
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = 1
    scene.cycles.use_adaptive_sampling = False
    scene.cycles.use_denoising = False
    scene.render.resolution_x = width
    scene.render.resolution_y = height
    scene.render.resolution_percentage = 100
    scene.render.dither_intensity = 0.0
    scene.render.film_transparent = False
    standard_view(scene)
    scene.world = None  # a black background that lights nothing


def standard_view(scene):
    scene.display_settings.display_device = "sRGB"
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0


def add_camera(scene, location=(0.0, 0.0, 6.0), rotation=(0.0, 0.0, 0.0), *, ortho_scale=None, lens=50.0):
    camera = bpy.data.cameras.new("Camera")
    if ortho_scale is not None:
        camera.type = "ORTHO"
        camera.ortho_scale = ortho_scale
    else:
        camera.lens = lens
    obj = bpy.data.objects.new("Camera", camera)
    obj.location = location
    obj.rotation_euler = rotation
    scene.collection.objects.link(obj)
    scene.camera = obj
    return obj


def add_sphere(scene, material=None, *, location=(0.0, 0.0, 0.0), radius=1.0, name="Sphere", segments=48):
    mesh = bpy.data.meshes.new(name)
    bm = bmesh.new()
    bmesh.ops.create_uvsphere(bm, u_segments=segments, v_segments=segments // 2, radius=radius)
    for face in bm.faces:
        face.smooth = True
    bm.to_mesh(mesh)
    bm.free()
    return _link(scene, mesh, material, location, name)


def add_plane(scene, material=None, *, location=(0.0, 0.0, 0.0), size=10.0, name="Plane"):
    mesh = bpy.data.meshes.new(name)
    bm = bmesh.new()
    bmesh.ops.create_grid(bm, x_segments=1, y_segments=1, size=size / 2)
    bm.to_mesh(mesh)
    bm.free()
    return _link(scene, mesh, material, location, name)


def _link(scene, mesh, material, location, name):
    if material is not None:
        mesh.materials.append(material)
    obj = bpy.data.objects.new(name, mesh)
    obj.location = location
    scene.collection.objects.link(obj)
    return obj


def add_light(scene, kind, *, name=None, location=(0.0, 0.0, 0.0), rotation=(0.0, 0.0, 0.0),
              color=(1.0, 1.0, 1.0), energy=None, **settings):
    data = bpy.data.lights.new(name or kind.title(), kind)
    data.color = color
    if energy is not None:
        data.energy = energy
    if hasattr(data, "shadow_soft_size"):
        data.shadow_soft_size = 0.0
    if kind == "SUN":
        data.angle = 0.0
    for key, value in settings.items():
        setattr(data, key, value)
    obj = bpy.data.objects.new(name or kind.title(), data)
    obj.location = location
    obj.rotation_euler = rotation
    scene.collection.objects.link(obj)
    return obj


def render(scene, name, file_format="OPEN_EXR", color_depth=None):
    """Render the scene's camera to a file and return (pixels H x W x 4 float, row 0 top, path)."""
    settings = scene.render.image_settings
    settings.file_format = file_format
    if file_format == "OPEN_EXR":
        settings.color_depth = color_depth or "32"
        settings.exr_codec = "ZIP"
        suffix = ".exr"
    else:
        settings.color_depth = color_depth or "8"
        settings.color_mode = "RGBA"
        suffix = ".png"
    path = OUT / f"{name}{suffix}"
    scene.render.filepath = str(path)
    bpy.ops.render.render(write_still=True, scene=scene.name)
    return load_pixels(path), path


def load_pixels(path):
    """A file's pixels as Blender loads them (EXR and 16-bit PNG: linear; 8-bit PNG: codes/255)."""
    image = bpy.data.images.load(str(path), check_existing=False)
    try:
        width, height = image.size
        pixels = np.empty(width * height * 4, dtype=np.float32)
        image.pixels.foreach_get(pixels)
    finally:
        bpy.data.images.remove(image)
    return pixels.reshape(height, width, 4)[::-1].copy()


def new_material(name, *, empty=True):
    """A new material and its node tree (4.5 makes the tree only on request); empty: no nodes
    (else Blender's default Principled BSDF -> Material Output)."""
    material = bpy.data.materials.new(name)
    if material.node_tree is None:
        material.use_nodes = True
    if empty:
        material.node_tree.nodes.clear()
    return material, material.node_tree


def add_uv_plane(scene, material, *, size=(2.0, 2.0), name="Screen"):
    """A rectangle centred at the origin facing +Z, its UVs spanning [0, 1]."""
    width, height = size
    mesh = bpy.data.meshes.new(name)
    mesh.from_pydata([(-width / 2, -height / 2, 0), (width / 2, -height / 2, 0), (width / 2, height / 2, 0),
                      (-width / 2, height / 2, 0)], [], [(0, 1, 2, 3)])
    uv = mesh.uv_layers.new(name="UVMap")
    for loop, coordinate in zip(uv.data, ((0, 0), (1, 0), (1, 1), (0, 1))):
        loop.uv = coordinate
    return _link(scene, mesh, material, (0.0, 0.0, 0.0), name)


# -- Known colours through the compositor --------------------------------------------------------
def known_colors_scene(scene, rgb):
    """An orthographic view of a plane whose emission shows rgb texel for pixel."""
    height, width = rgb.shape[:2]
    exact_cycles(scene, width, height)
    image = bpy.data.images.new("Known colours", width, height, float_buffer=True, alpha=True)
    pixels = np.concatenate([rgb, np.ones((height, width, 1))], axis=-1)[::-1]
    image.pixels.foreach_set(pixels.astype(np.float32).ravel())
    material, tree = new_material("Known colours")
    texture = tree.nodes.new("ShaderNodeTexImage")
    texture.image = image
    texture.interpolation = "Closest"
    texture.extension = "EXTEND"
    emission = tree.nodes.new("ShaderNodeEmission")
    output = tree.nodes.new("ShaderNodeOutputMaterial")
    tree.links.new(texture.outputs["Color"], emission.inputs["Color"])
    tree.links.new(emission.outputs[0], output.inputs["Surface"])
    aspect = height / width
    add_uv_plane(scene, material, size=(2.0, 2.0 * aspect))
    add_camera(scene, (0.0, 0.0, 5.0), ortho_scale=2.0)
    return rgb
