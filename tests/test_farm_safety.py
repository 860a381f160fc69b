"""Saved files render the same in a Blender without the add-on, with Python auto-run off (a
render farm), including after the farm moves a light, renders another frame of an animated
light, or a frame where an animated Disable in Renders hides one; a light the farm adds is not
picked up (the README's stated limit).

Each farm render (tests/scripts/render_file.py in a fresh Blender) is compared with the add-on's
own render of the same state in this process, and both with the numpy reference; the changed
state differs from the saved one by at least CHANGE_MIN, so a farm that rendered values baked
into the file would fail.
"""

import bpy
import numpy as np
import pytest

import helpers
from helpers import LIGHT_TYPES, assert_matches_reference, make, stage

TOLERANCE_RELATIVE = 1e-6
"""Farm against this process, same Blender: about 1 pixel in 70 differs by 1 ULP across processes."""
CHANGE_MIN = 0.05
"""The least max |difference| between the saved and the changed state's renders (measured on
5.0.1: 0.53 to 37): a farm keeping the saved state fails by at least this."""
KEYWORDS = dict(diffuse=(0.7, 0.4, 0.3), shininess=16.0)
ANIMATION_END = 10
FARM_FRAME = 7
"""Keys at frames 1 and ANIMATION_END; the farm renders FARM_FRAME, between them."""
HIDDEN_FROM = 5
"""The animated Disable in Renders: off at frame 1, on from this frame."""


def mirrored(kind):
    """The stage placement of a light turned half a turn about the vertical axis: the other side."""
    placement = helpers.STAGE_LIGHTS[kind]
    x, y, z = placement.get("location", (0.0, 0.0, 0.0))
    rx, ry, rz = placement.get("rotation", (0.0, 0.0, 0.0))
    return dict(location=(-x, -y, z), rotation=(-rx, -ry, rz))


def all_drivers():
    for collection in (bpy.data.node_groups, bpy.data.materials, bpy.data.objects, bpy.data.lights):
        for datablock in collection:
            for owner in (datablock, getattr(datablock, "node_tree", None)):
                animation = getattr(owner, "animation_data", None) if owner is not None else None
                if animation:
                    yield from animation.drivers


def save(tmp_path):
    blend = tmp_path / "farm.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(blend), copy=True)
    return blend


def assert_farm_matches(path, ours, reference, hit):
    """The farm's render equals ours (every pixel) and the reference (the pixels that hit)."""
    farm = helpers.load_pixels(path)
    assert farm.shape == ours.shape
    difference = np.abs(farm - ours)
    assert np.all(difference <= TOLERANCE_RELATIVE * np.maximum(1.0, np.abs(ours))), \
        f"{path.name}: the farm differs from the add-on's render by up to {difference.max():.3g}"
    error = np.abs(farm[..., :3] - reference)[hit]
    assert np.all(error <= helpers.TOLERANCE_FLOAT32 * np.maximum(1.0, np.abs(reference[hit]))), \
        f"{path.name}: the farm differs from the reference by up to {error.max():.3g}"


def assert_changed(saved, changed):
    change = np.abs(changed[..., :3] - saved[..., :3]).max()
    assert change >= CHANGE_MIN, f"the change should show (max |difference| {change:.3g})"


def test_saved_file_renders_the_same_without_the_addon(api, scene, tmp_path):
    stage(scene)
    make(api, scene, **KEYWORDS)
    for kind in LIGHT_TYPES:
        light = helpers.add_stage_light(scene, kind, color=(1.0, 0.9, 0.7))
        api.set_classic_light(light, intensity=0.6, linear=0.3)
    ours, reference, hit = assert_matches_reference(scene, KEYWORDS, "farm-saved")

    drivers = list(all_drivers())
    assert len(drivers) > 20 * len(LIGHT_TYPES), "the lights should be driven"
    assert all(d.driver.is_simple_expression for d in drivers), "no driver may need Python"

    farm = tmp_path / "farm.exr"
    helpers.run_blender("render_file.py", save(tmp_path), farm)
    assert_farm_matches(farm, ours, reference, hit)


@pytest.mark.parametrize("kind", LIGHT_TYPES)
def test_farm_script_moves_a_light(api, scene, tmp_path, kind):
    stage(scene)
    make(api, scene, **KEYWORDS)
    light = helpers.add_stage_light(scene, kind, name="Key")
    api.set_classic_light(light, intensity=1.5, quadratic=0.05)
    saved, saved_reference, saved_hit = assert_matches_reference(scene, KEYWORDS, f"farm-{kind}-before-move")
    blend = save(tmp_path)

    placement = mirrored(kind)
    light.location, light.rotation_euler = placement["location"], placement["rotation"]
    moved, reference, hit = assert_matches_reference(scene, KEYWORDS, f"farm-{kind}-moved")
    assert_changed(saved, moved)

    farm_saved, farm_moved = tmp_path / "farm-saved.exr", tmp_path / "farm-moved.exr"
    helpers.run_blender("render_file.py", blend, farm_moved, "--render", farm_saved,
                        "--place", "Key", *placement["location"], *placement["rotation"])
    assert_farm_matches(farm_saved, saved, saved_reference, saved_hit)
    assert_farm_matches(farm_moved, moved, reference, hit)


@pytest.mark.parametrize("units", ["CLASSIC", "PHYSICAL"])
@pytest.mark.parametrize("kind", LIGHT_TYPES)
def test_farm_renders_another_frame_of_an_animated_light(api, scene, tmp_path, kind, units):
    """Location, rotation, colour, temperature, energy, the classic intensity, the Diffuse and
    Specular factors (and a spot's size and blend) keyed at frames 1 and ANIMATION_END; the file
    is saved at frame 1 and the farm's first act after opening it is scene.frame_set(FARM_FRAME)."""
    keywords = dict(KEYWORDS, units=units)
    stage(scene)
    make(api, scene, **keywords)
    light = helpers.add_stage_light(scene, kind, name="Key")
    data = light.data
    data.use_temperature = True
    power = 3.0 if kind == "SUN" else 400.0  # PHYSICAL: about the classic brightness on the stage
    start = dict(color=(1.0, 1.0, 1.0), temperature=6500.0, energy=power, diffuse_factor=1.0, specular_factor=1.0)
    end = dict(color=(1.0, 0.6, 0.3), temperature=3000.0, energy=2.5 * power, diffuse_factor=0.6,
               specular_factor=1.5)
    if kind == "SPOT":  # float32 error at the cone's edge grows as 1 / ((1 - cos(size / 2)) blend):
        start.update(spot_size=data.spot_size, spot_blend=data.spot_blend)  # no sharper than the stage's
        end.update(spot_size=0.9 * data.spot_size, spot_blend=0.7)
    for frame, values, placement, intensity in ((1, start, helpers.STAGE_LIGHTS[kind], 1.0),
                                                (ANIMATION_END, end, mirrored(kind), 2.0)):
        light.location = placement.get("location", (0.0, 0.0, 0.0))
        light.rotation_euler = placement.get("rotation", (0.0, 0.0, 0.0))
        light.keyframe_insert("location", frame=frame)
        light.keyframe_insert("rotation_euler", frame=frame)
        api.set_classic_light(light, intensity=intensity)
        data.keyframe_insert('["shading_lab_intensity"]', frame=frame)
        for key, value in values.items():
            setattr(data, key, value)
            data.keyframe_insert(key, frame=frame)
    scene.frame_set(1)
    saved, _, _ = assert_matches_reference(scene, keywords, f"farm-{kind}-{units}-frame-1")
    blend = save(tmp_path)

    scene.frame_set(FARM_FRAME)
    ours, reference, hit = assert_matches_reference(scene, keywords, f"farm-{kind}-{units}-frame-{FARM_FRAME}")
    assert_changed(saved, ours)

    farm = tmp_path / f"farm-frame-{FARM_FRAME}.exr"
    helpers.run_blender("render_file.py", blend, farm, "--frame", FARM_FRAME)
    assert_farm_matches(farm, ours, reference, hit)


@pytest.mark.parametrize("kind", LIGHT_TYPES)
def test_farm_follows_an_animated_disable_in_renders(api, scene, tmp_path, kind):
    """The light's own Disable in Renders keyed off at frame 1 and on at HIDDEN_FROM: rendered
    at both frames here and on the farm (saved at frame 1, then frame HIDDEN_FROM, then back)."""
    stage(scene)
    make(api, scene, **KEYWORDS)
    light = helpers.add_stage_light(scene, kind, name="Key")
    fill = helpers.add_light(scene, "SUN", name="Fill", rotation=(0.6, -0.3, 0.0), color=(0.3, 0.4, 1.0))
    for frame, hidden in ((1, False), (HIDDEN_FROM, True)):
        light.hide_render = hidden
        light.keyframe_insert("hide_render", frame=frame)
    scene.frame_set(1)
    shown, shown_reference, shown_hit = assert_matches_reference(scene, KEYWORDS, f"farm-{kind}-shown",
                                                                 lights=[light, fill])
    blend = save(tmp_path)

    scene.frame_set(HIDDEN_FROM)
    assert light.hide_render
    hidden, reference, hit = assert_matches_reference(scene, KEYWORDS, f"farm-{kind}-hidden", lights=[fill])
    assert_changed(shown, hidden)

    farm_hidden, farm_shown = tmp_path / "farm-hidden.exr", tmp_path / "farm-shown-again.exr"
    helpers.run_blender("render_file.py", blend, farm_shown, "--frame", HIDDEN_FROM, "--render", farm_hidden,
                        "--frame", 1)
    assert_farm_matches(farm_hidden, hidden, reference, hit)
    assert_farm_matches(farm_shown, shown, shown_reference, shown_hit)


ADDED_LIGHT_LOCATION = (1.5, -1.0, 3.0)


def test_a_light_added_on_the_farm_is_not_picked_up(api, scene, tmp_path):
    """README: such a file does not pick up a light added on the farm without the add-on. The
    farm adds a point light and renders the saved state; here, with the add-on, the same light
    changes the render, so the farm's equality is the limit and not a light that adds nothing."""
    stage(scene)
    make(api, scene, **KEYWORDS)
    helpers.add_stage_light(scene, "SUN", name="Key")
    saved, reference, hit = assert_matches_reference(scene, KEYWORDS, "farm-before-adding")
    blend = save(tmp_path)

    helpers.add_light(scene, "POINT", name="Added", location=ADDED_LIGHT_LOCATION)
    with_light, _, _ = assert_matches_reference(scene, KEYWORDS, "farm-added-here")
    assert_changed(saved, with_light)

    farm = tmp_path / "farm-added.exr"
    helpers.run_blender("render_file.py", blend, farm, "--add-light", "POINT", *ADDED_LIGHT_LOCATION)
    assert_farm_matches(farm, saved, reference, hit)
