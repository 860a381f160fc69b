"""The README's Lights paragraph: a light's colour carries its temperature tint, and only lights
in collections that render count (not disabled for renders, not excluded from the view layer).
Its animated Disable in Renders is tested, here and on a farm, in test_farm_safety.py."""

import bpy
import numpy as np
import pytest

import helpers
from helpers import LIGHT_TYPES, assert_matches_reference, make, stage

TINT_RATIO_TOLERANCE = 2e-6
"""|tinted / untinted - tint| on lit pixels: float32 rounding of the two renders (measured on
5.0.1: 3.6e-7)."""
LIT = 1e-3
WARM, COLD = 3200.0, 12000.0
NO_AMBIENT = dict(ambient=(0.0, 0.0, 0.0))
"""L is then the light's terms alone, proportional to its colour channel by channel."""


def test_every_supported_blender_has_light_temperature():
    """Blender 4.5, 5.0 and 5.2 all have it; the Color drivers read use_temperature and
    temperature_color, so a Blender without them could not run those drivers."""
    properties = bpy.types.Light.bl_rna.properties
    assert {"use_temperature", "temperature", "temperature_color"} <= set(properties.keys())
    assert properties["temperature_color"].is_readonly


@pytest.mark.parametrize("kind", LIGHT_TYPES)
def test_temperature_tints_the_light_colour(api, scene, kind):
    stage(scene)
    make(api, scene, **NO_AMBIENT)
    light = helpers.add_stage_light(scene, kind, color=(0.9, 0.95, 1.0))
    untinted, _ = helpers.render(scene, f"temperature-{kind}-off")
    data = light.data
    data.use_temperature = True
    for temperature in (WARM, COLD):
        data.temperature = temperature
        tint = np.array(data.temperature_color, dtype=np.float64)
        assert (tint[0] > tint[2]) == (temperature == WARM), f"{temperature} K: {tint}"
        tinted, _, _ = assert_matches_reference(scene, NO_AMBIENT, f"temperature-{kind}-{temperature:.0f}")
        # L = tint x (L without the tint), channel by channel: an anchor apart from the reference.
        lit = untinted[..., :3] > LIT
        ratio = tinted[..., :3][lit] / untinted[..., :3][lit]
        expected = np.broadcast_to(tint, untinted[..., :3].shape)[lit]
        assert lit.sum() > 100 and np.abs(ratio - expected).max() <= TINT_RATIO_TOLERANCE, \
            f"{temperature} K: tinted / untinted is off the tint by {np.abs(ratio - expected).max():.3g}"


def move_to(collection, obj):
    for owner in obj.users_collection:
        owner.objects.unlink(obj)
    collection.objects.link(obj)
    return obj


def new_collection(parent, name):
    collection = bpy.data.collections.new(name)
    parent.children.link(collection)
    return collection


def test_lights_in_collections_that_do_not_render_do_not_count(api, scene):
    """Lights of every type in a collection disabled for renders (and in its child), and in a
    collection excluded from the view layer: they count only once it renders again. A light
    also linked to a collection that renders always counts (Cycles renders it)."""
    stage(scene)
    make(api, scene)
    key = helpers.add_light(scene, "SUN", name="Key", rotation=(0.6, -0.3, 0.0), color=(0.3, 0.4, 1.0))
    disabled = new_collection(scene.collection, "Disabled for renders")
    child = new_collection(disabled, "Child of disabled")
    excluded = new_collection(scene.collection, "Excluded")
    dim = dict(color=(0.25, 0.2, 0.15))
    in_disabled = [move_to(disabled, helpers.add_stage_light(scene, kind, name=f"Disabled {kind}", **dim))
                   for kind in LIGHT_TYPES]
    in_child = [move_to(child, helpers.add_light(scene, "POINT", name="In child", location=(-2.0, 1.0, 2.0), **dim))]
    in_excluded = [move_to(excluded, helpers.add_stage_light(scene, kind, name=f"Excluded {kind}", **dim))
                   for kind in LIGHT_TYPES]
    shared = move_to(disabled, helpers.add_light(scene, "POINT", name="Shared", location=(1.0, -2.0, 2.0), **dim))
    scene.collection.objects.link(shared)
    layer_excluded = scene.view_layers[0].layer_collection.children["Excluded"]

    disabled.hide_render = True
    layer_excluded.exclude = True
    assert_matches_reference(scene, {}, "collections-neither", lights=[key, shared])
    disabled.hide_render = False
    assert_matches_reference(scene, {}, "collections-disabled-renders", lights=[key, shared, *in_disabled, *in_child])
    layer_excluded.exclude = False
    assert_matches_reference(scene, {}, "collections-both", lights=[key, shared, *in_disabled, *in_child,
                                                                    *in_excluded])
    child.hide_render = True
    layer_excluded.exclude = True
    assert_matches_reference(scene, {}, "collections-child-disabled", lights=[key, shared, *in_disabled])
