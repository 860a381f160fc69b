"""Saved files render the same in a Blender without the add-on, with Python auto-run off."""

import bpy
import numpy as np

import helpers
from helpers import make, stage

TOLERANCE_RELATIVE = 1e-6


def all_drivers():
    for collection in (bpy.data.node_groups, bpy.data.materials, bpy.data.objects, bpy.data.lights):
        for datablock in collection:
            for owner in (datablock, getattr(datablock, "node_tree", None)):
                animation = getattr(owner, "animation_data", None) if owner is not None else None
                if animation:
                    yield from animation.drivers


def test_saved_file_renders_the_same_without_the_addon(api, scene, tmp_path):
    stage(scene)
    make(api, scene, diffuse=(0.7, 0.4, 0.3), shininess=16.0)
    helpers.add_light(scene, "SUN", rotation=(0.4, 0.5, 0.0), color=(1.0, 0.9, 0.7))
    spot = helpers.add_light(scene, "SPOT", location=(1.0, -1.0, 3.0), spot_size=0.9, spot_blend=0.5)
    api.set_classic_light(spot, intensity=2.0, linear=0.3)
    ours, _ = helpers.render(scene, "farm-with-addon")

    drivers = list(all_drivers())
    assert len(drivers) > 20, "the lights should be driven"
    assert all(d.driver.is_simple_expression for d in drivers), "no driver may need Python"

    blend = tmp_path / "farm.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(blend), copy=True)
    farm_exr = tmp_path / "farm.exr"
    helpers.run_blender("render_file.py", blend, farm_exr)
    farm = helpers.load_pixels(farm_exr)
    assert farm.shape == ours.shape
    assert np.all(np.abs(farm - ours) <= TOLERANCE_RELATIVE * np.maximum(1.0, np.abs(ours)))
