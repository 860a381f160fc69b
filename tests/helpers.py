"""Shared test helpers: building small scenes, exact Cycles settings, rendering to files and
reading the pixels back into numpy (row 0 = top)."""

import math
import pathlib
import tempfile

import bmesh
import bpy
import numpy as np

OUT = pathlib.Path(tempfile.mkdtemp(prefix="shading-lab-renders-"))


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
    world = bpy.data.worlds.new("Black")
    world.color = (0.0, 0.0, 0.0)
    scene.world = world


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


def probe_material(output):
    """An emission material showing one Geometry output (or 'Backfacing' as grey)."""
    material = bpy.data.materials.new(f"Probe {output}")
    material.use_nodes = True
    tree = material.node_tree
    tree.nodes.clear()
    geometry = tree.nodes.new("ShaderNodeNewGeometry")
    emission = tree.nodes.new("ShaderNodeEmission")
    out = tree.nodes.new("ShaderNodeOutputMaterial")
    tree.links.new(geometry.outputs[output], emission.inputs["Color"])
    tree.links.new(emission.outputs[0], out.inputs["Surface"])
    return material


def probe(scene, name):
    """Per-pixel world-space position, normal (as shading sees it), incoming and backfacing,
    rendered with the same settings, and a mask of the pixels that hit geometry."""
    view_layer = scene.view_layers[0]
    saved = view_layer.material_override
    result = {}
    try:
        for output in ("Position", "Normal", "Incoming", "Backfacing"):
            view_layer.material_override = probe_material(output)
            pixels, _ = render(scene, f"{name}-probe-{output}")
            result[output] = pixels[..., :3].astype(np.float64)
    finally:
        view_layer.material_override = saved
    result["Backfacing"] = result["Backfacing"][..., 0]
    result["hit"] = np.linalg.norm(result["Normal"], axis=-1) > 0.5
    return result


def world_axis(obj, column):
    """A column of the object's world matrix (0..2: local axes, 3: location), as float64."""
    return np.array(obj.matrix_world, dtype=np.float64)[:3, column]


def radians(degrees):
    return math.radians(degrees)


def reference_light(obj):
    """The reference model's description of a Blender light object (read from bpy)."""
    from importlib import import_module

    bp = import_module("bl_ext.shading_lab_dev.shading_lab.addon.maths.blinn_phong")
    data = obj.data
    color = np.array(data.color, dtype=np.float64)
    if getattr(data, "use_temperature", False):
        color = color * np.array(data.temperature_color, dtype=np.float64)
    return bp.Light(
        kind=data.type,
        location=world_axis(obj, 3),
        axis=world_axis(obj, 2),
        color=color,
        intensity=data.get("shading_lab_intensity", 1.0),
        attenuation=tuple(data.get(f"shading_lab_{k}", d) for k, d in
                          (("constant", 1.0), ("linear", 0.0), ("quadratic", 0.0))),
        power=data.energy,
        exposure=data.exposure,
        spot_size=getattr(data, "spot_size", 0.0),
        spot_blend=getattr(data, "spot_blend", 0.0),
        diffuse_factor=data.diffuse_factor,
        specular_factor=data.specular_factor,
        visible=not obj.hide_render,
    )
