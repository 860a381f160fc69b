"""Each scene's Blinn-Phong groups, and keeping its lights group in step with its lights.

Moving, recolouring or animating a light needs nothing from here: drivers follow it. What
drivers cannot follow (a light added, deleted, moved to an excluded collection, or given
another type or datablock) is handled by :func:`sync_scene`, which the add-on calls at edit
time and before each render.
"""

import bpy

from ..maths import checks
from ...node_groups import builder
from ...node_groups import blinn_phong as bp_spec
from ...node_groups import srgb as srgb_spec
from . import light_slots
from .groups import build_for_scene, is_current, kept_name, scene_tree

STATIC_SPECS = (srgb_spec.ENCODE, srgb_spec.DECODE, bp_spec.LIGHT)


def rendered_lights(scene) -> list:
    """Light objects in the collections that render in any of the scene's view layers, by name.

    Lights hidden with their own render toggle are included: a driver zeroes them, so
    animating the toggle works without the add-on.
    """
    found = {}
    for view_layer in scene.view_layers:
        if view_layer.use:
            _collect_lights(view_layer.layer_collection, scene.collection, found)
    return sorted(found.values(), key=lambda obj: obj.name)


def _collect_lights(layer_collection, collection, found):
    """Walk the layer collections; a view layer Blender has not synced yet (5.2: a new scene's
    layer_collection is None) has no exclusions, so walk the collections themselves."""
    if layer_collection is not None and layer_collection.exclude or collection.hide_render:
        return
    for obj in collection.objects:
        if obj.type == "LIGHT":
            found[obj.as_pointer()] = obj
    if layer_collection is None:
        for child in collection.children:
            _collect_lights(None, child, found)
    else:
        for child in layer_collection.children:
            _collect_lights(child, child.collection, found)


def ensure_static_groups():
    """Build the groups every scene shares, or upgrade them from an older release."""
    for spec in STATIC_SPECS:
        tree = builder.find(spec.id, spec.tree_type)
        if not is_current(tree, spec):
            builder.build(spec, tree, name=None if tree is None else kept_name(spec, tree))


def ensure_scene_groups(scene):
    """The scene's Blinn-Phong group (built, upgraded and its lights in sync)."""
    ensure_static_groups()
    lights_tree = sync_scene(scene, create=True)
    tree = scene_tree(bp_spec.BLINN_PHONG, scene)
    if not is_current(tree, bp_spec.BLINN_PHONG):
        tree = build_for_scene(bp_spec.BLINN_PHONG, scene, lights_tree_name=lights_tree.name)
    return tree


def sync_scene(scene, *, create: bool = False):
    """Bring the scene's lights group in step with its set of lights; return the group.

    A light added, deleted or changed in type moves in or out of a slot of the group (its
    drivers are pointed at it; the node graph stays as it is, so EEVEE compiles nothing);
    the group is rebuilt only when the lights need another number of slots.
    Without create, a scene that has no Blinn-Phong materials is left alone (returns None).
    """
    tree = scene_tree(bp_spec.LIGHTS, scene)
    if tree is None and not create:
        return None
    found = rendered_lights(scene)
    for obj in found:
        ensure_classic_properties(obj.data)
    wanted = [bp_spec.light_signature(obj) for obj in found]
    if tree is None or not is_current(tree, bp_spec.LIGHTS) or not light_slots.refill(tree, wanted):
        ensure_static_groups()
        tree = build_for_scene(bp_spec.LIGHTS, scene, light_objects=light_slots.initial_slots(wanted))
    return tree


def light_data(light_object):
    """The light datablock of a light object, checked editable; ValueError otherwise."""
    if not isinstance(light_object, bpy.types.Object) or light_object.type != "LIGHT":
        kind = getattr(light_object, "type", type(light_object).__name__)
        raise ValueError(f"light_object={getattr(light_object, 'name', light_object)!r} is a {kind}, "
                         "expected a light object")
    return checks.editable(light_object.data, "light_object.data")


def ensure_classic_properties(light_data):
    """Give a light datablock the classic intensity and attenuation properties it lacks."""
    if light_data.library is not None:
        return  # linked lights cannot be changed; their drivers fall back to the socket defaults
    missing = [key for key, prop in bp_spec.CLASSIC_KEYS.items() if prop not in light_data]
    for key in missing:
        set_classic_property(light_data, key, bp_spec.CLASSIC_DEFAULTS[key])


def set_classic_light(light_object, *, intensity, constant, linear, quadratic):
    """api.set_classic_light: check the four values, then store them on the light's datablock."""
    data = light_data(light_object)
    values = {
        "intensity": checks.real(intensity, "intensity", minimum=0.0),
        **checks.attenuation(constant=constant, linear=linear, quadratic=quadratic),
    }
    for key, value in values.items():
        set_classic_property(data, key, value)


def set_classic_property(light_data, key, value):
    """Set one classic property (intensity, constant, linear, quadratic) on a light datablock."""
    prop = bp_spec.CLASSIC_KEYS[key]
    light_data[prop] = value
    light_data.id_properties_ui(prop).update(min=0.0, soft_max=10.0 if key == "intensity" else 1.0,
                                             description=CLASSIC_DESCRIPTIONS[key])
    # Setting an ID property does not tell the depsgraph; drivers read the evaluated copy.
    light_data.update_tag()


CLASSIC_DESCRIPTIONS = {
    "intensity": "Shading Lab: classic light intensity I (unitless)",
    "constant": "Shading Lab: constant attenuation k0 in 1 / (k0 + k1 d + k2 d^2)",
    "linear": "Shading Lab: linear attenuation k1 in 1 / (k0 + k1 d + k2 d^2)",
    "quadratic": "Shading Lab: quadratic attenuation k2 in 1 / (k0 + k1 d + k2 d^2)",
}


def upgrade_all():
    """After a file loads: upgrade groups made by older releases, then sync every scene."""
    if not any(tree.get(builder.TAG) for tree in bpy.data.node_groups):
        return
    for scene in bpy.data.scenes:
        if scene.library is None and scene_tree(bp_spec.BLINN_PHONG, scene) is not None:
            ensure_scene_groups(scene)
