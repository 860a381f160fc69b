"""Every difference between the supported Blender versions (4.5 LTS, 5.0, 5.2 LTS) in one place."""

import math

import bpy

IS_5 = bpy.app.version >= (5, 0, 0)


def material_node_tree(material):
    """The material's node tree, creating it where Blender does not (4.5's use_nodes)."""
    if material.node_tree is None:
        material.use_nodes = True
    return material.node_tree


def material_uses_nodes(material) -> bool:
    """Whether renders shade the material with its node tree (4.5: use_nodes; 5.x always does)."""
    return material.node_tree is not None and (IS_5 or material.use_nodes)


# -- compositor -------------------------------------------------------------------------------
def compositor_tree(scene):
    """The scene's compositor node tree in use, or None."""
    if IS_5:
        return scene.compositing_node_group
    return scene.node_tree if scene.use_nodes else None


def output_socket(tree):
    """The socket whose input is the composited image (Group Output in 5.x, Composite in 4.5)."""
    kind = "NodeGroupOutput" if IS_5 else "CompositorNodeComposite"
    outputs = [node for node in tree.nodes if node.bl_idname == kind]
    active = [node for node in outputs if getattr(node, "is_active_output", False)] or outputs
    return active[0].inputs[0] if active else None


def new_compositor(scene):
    """Give the scene an active compositor with Render Layers feeding its output.

    Returns (tree, state); remove_compositor(scene, state) undoes it exactly."""
    if IS_5:
        tree = bpy.data.node_groups.new("Compositor", "CompositorNodeTree")
        tree.interface.new_socket("Image", in_out="OUTPUT", socket_type="NodeSocketColor")
        scene.compositing_node_group = tree
        state = {"created_tree": tree.name}
    else:
        if scene.node_tree is not None and len(scene.node_tree.nodes):
            raise ValueError(f"scene={scene.name!r}: its compositor is switched off but still holds nodes; "
                             "switch it on (Use Nodes) or clear it before adding the colour pass")
        state = {"use_nodes": scene.use_nodes}
        scene.use_nodes = True
        tree = scene.node_tree
        tree.nodes.clear()
    layers = tree.nodes.new("CompositorNodeRLayers")
    layers.scene = scene  # a new node renders the window's scene, which need not be this one
    output = tree.nodes.new("NodeGroupOutput" if IS_5 else "CompositorNodeComposite")
    layers.location = (-600.0, 0.0)
    output.location = (400.0, 0.0)
    tree.links.new(layers.outputs["Image"], output.inputs[0])
    return tree, state


def remove_compositor(scene, state):
    """Undo new_compositor (state as it returned)."""
    if IS_5:
        tree = bpy.data.node_groups.get(state["created_tree"])
        if scene.compositing_node_group == tree:
            scene.compositing_node_group = None
        if tree is not None and tree.users == 0:
            bpy.data.node_groups.remove(tree)
    else:  # 4.5 cannot delete a scene's tree once made: leave it empty and switched off
        scene.node_tree.nodes.clear()
        scene.use_nodes = state["use_nodes"]


def view_transform_nodes(tree, view_settings, display_device):
    """Nodes applying the scene's exposure, view transform, look and gamma to scene-linear
    input, giving display-encoded values (what the view shows), in the order they must be
    linked. 5.x: Convert to Display does the view and look (its exposure and gamma
    are read-only); 4.5: Convert Colorspace to the view's display colour space."""
    nodes = []
    if view_settings["exposure"] != 0.0:
        nodes.append(_vector_math(tree, "SCALE", scale=2.0 ** view_settings["exposure"]))
    if IS_5:
        view = tree.nodes.new("CompositorNodeConvertToDisplay")
        view.display_settings.display_device = display_device
        view.view_settings.view_transform = view_settings["view_transform"]
        view.view_settings.look = view_settings["look"]
    else:
        view = tree.nodes.new("CompositorNodeConvertColorSpace")
        view.from_color_space = "Linear Rec.709"
        view.to_color_space = VIEW_COLOR_SPACES_4_5[view_settings["view_transform"]]
    nodes.append(view)
    if view_settings["gamma"] != 1.0:
        clipped = _vector_math(tree, "MAXIMUM", (0.0, 0.0, 0.0))
        nodes += [clipped, _vector_math(tree, "POWER", (1.0 / view_settings["gamma"],) * 3)]
    return nodes


def _vector_math(tree, operation, second=None, *, scale=None):
    node = tree.nodes.new("ShaderNodeVectorMath")
    node.operation = operation
    if second is not None:
        node.inputs[1].default_value = second
    if scale is not None:
        node.inputs["Scale"].default_value = scale
    return node


VIEW_COLOR_SPACES_4_5 = {
    "Standard": "sRGB",
    "AgX": "AgX Base sRGB",
    "Filmic": "Filmic sRGB",
    "Khronos PBR Neutral": "Khronos PBR Neutral sRGB",
}
"""Views of 4.5's sRGB display that exist as colour spaces (so a node can apply them)."""


def view_unsupported_reason(view_settings):
    """Why this Blender's compositor cannot apply the view (an sRGB display's), or None."""
    if IS_5:
        return None
    if view_settings["view_transform"] not in VIEW_COLOR_SPACES_4_5:
        return (f"view transform {view_settings['view_transform']!r}: Blender 4.5's compositor can apply only "
                f"{', '.join(VIEW_COLOR_SPACES_4_5)}")
    if view_settings["look"] != "None":
        return f"look {view_settings['look']!r}: Blender 4.5's compositor cannot apply looks"
    return None


def split_node_settings(*, left, right, position):
    """(inputs, properties) of a Split node showing left | right at position (0..1 of the width)."""
    if IS_5:  # the line through (position, -1): float32(pi / 2) tilts it by 4e-8, which at a position on a
        # pixel boundary (0.5 of an even width) moved the split one column at the line's anchor row; from below
        # the image, every row falls on the same side (the column 4.5 splits at, round(position * width))
        return {"Image": left, "Image_001": right, "Position": (position, -1.0), "Rotation": math.pi / 2}, {}
    # 4.5: an integer percentage; its first image is on the right
    return {"Image": right, "Image_001": left}, {"axis": "X", "factor": round(position * 100)}


def map_uv_settings(*, image, uv):
    """(inputs, properties) of a Map UV node sampling image at uv with the nearest texel (exact texel values)."""
    if IS_5:  # the interpolation is a menu input
        return {"Image": image, "UV": uv, "Interpolation": "Nearest"}, {}
    return {"Image": image, "UV": uv}, {"filter_type": "NEAREST"}


def set_alpha_settings(*, color, alpha):
    """(inputs, properties) of a Set Alpha node that replaces color's alpha by alpha."""
    if IS_5:  # the mode is a menu input
        return {"Image": color, "Alpha": alpha, "Type": "Replace Alpha"}, {}
    return {"Image": color, "Alpha": alpha}, {"mode": "REPLACE_ALPHA"}


# -- materials ----------------------------------------------------------------------------------
def material_uses_nodes(material) -> bool:
    """Whether the material renders its node tree (4.5's use_nodes; 5.x materials always do)."""
    if IS_5:
        return material.node_tree is not None
    return bool(material.use_nodes)


def set_material_uses_nodes(material, value: bool):
    """Undo material_node_tree's switch (4.5); 5.x has nothing to switch."""
    if not IS_5:
        material.use_nodes = value


# -- rendering and files --------------------------------------------------------------------
def set_still_image_output(image_settings):
    """Make the output a still image (5.x's media_type; 4.5 has only file formats)."""
    if hasattr(image_settings, "media_type"):
        image_settings.media_type = "IMAGE"


FACTORY_SAMPLING_PATTERN = "TABULATED_SOBOL" if bpy.app.version[:2] == (5, 0) else "AUTOMATIC"
"""Cycles' sampling pattern in the factory startup file's scene (5.0.1's startup file has
Tabulated Sobol; 4.5's and 5.2's, like every new scene, Automatic)."""


def set_multilayer_exr_output(image_settings):
    """Make the output a multilayer OpenEXR (every pass; 5.x's media_type, 4.5's file format)."""
    if hasattr(image_settings, "media_type"):
        image_settings.media_type = "MULTI_LAYER_IMAGE"
    else:
        image_settings.file_format = "OPEN_EXR_MULTILAYER"


INDEX_PASS_CHANNELS = {"MATERIAL": "Material Index.X", "OBJECT": "Object Index.X"} if IS_5 else {
    "MATERIAL": "IndexMA.X", "OBJECT": "IndexOB.X"}
"""The index passes' channel names in a multilayer EXR, after the view layer's name and a dot."""


def working_space() -> str:
    """The blend file's scene-linear working space (5.0 can change it; 4.5: Linear Rec.709)."""
    colorspace = getattr(bpy.data, "colorspace", None)
    return getattr(colorspace, "working_space", None) or "Linear Rec.709"
