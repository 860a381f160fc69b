"""The lecture, live: the Lecture Scenes command builds the lecture figures' scenes in the open
file, each named, with its camera and a note, and rendering as the lecture's model says; it
replaces only the scenes it made, never a user's scene of the same name nor the current scene,
and one undo removes them all."""

import importlib
import pathlib
import sys

import bpy
import numpy as np
import pytest

import helpers
from conftest import extension_module

lecture = extension_module("addon.scene.lecture")
color_pass = extension_module("addon.scene.color_pass")
lecture_ui = extension_module("addon.ui.lecture_ui")

FIGURE_TOPICS = {  # the list of what the scenes show, and the keys that show it
    "with and without ambient": ("ambient_without", "ambient_with"),
    "the three terms": ("term_ambient", "term_diffuse", "term_specular", "term_sum"),
    "the exponents": ("exponent_1", "exponent_8", "exponent_32", "exponent_128", "exponent_512"),
    "coloured lights": ("coloured_lights",),
    "Phong against Blinn-Phong": ("phong", "blinn_phong"),
    "linear against gamma space": ("linear_shading", "gamma_shading"),
    "local model against path tracing": ("local_model", "path_tracing"),
    "the colour-pass scenes": ("grey_ramp", "banding", "srgb_vs_gamma", "split_comparison", "colour_blindness",
                               "severity"),
}
COLOR_PASS_KEYS = FIGURE_TOPICS["the colour-pass scenes"]
MADE_DATA = ("objects", "meshes", "materials", "lights", "cameras", "images", "node_groups", "scenes")


def counts():
    return {name: len(getattr(bpy.data, name)) for name in MADE_DATA}


def run_command():
    """As the button runs it (an undo step)."""
    assert bpy.ops.shading_lab.lecture_scenes("EXEC_DEFAULT", True) == {"FINISHED"}


def lecture_scenes():
    return [scene for scene in bpy.data.scenes if lecture.MARK in scene]


@pytest.fixture
def user_file(api, scene):
    """The user's file: their scene with a sphere, and a scene of theirs named as the first
    lecture scene."""
    helpers.add_sphere(scene, api.blinn_phong_material("Mine", scene=scene), name="My Sphere")
    clash = bpy.data.scenes.new("Lecture 01: Without Ambient")
    helpers.add_plane(clash, None, name="My Plane")
    clash["mine"] = 1
    bpy.ops.ed.undo_push(message="user's file")
    return scene, clash


def test_the_command_makes_every_scene_with_its_camera_and_note(user_file):
    scene, _clash = user_file
    run_command()
    made = lecture_scenes()
    keys = [made_scene[lecture.MARK] for made_scene in made]
    assert sorted(keys) == sorted([key for topic in FIGURE_TOPICS.values() for key in topic] + ["chromaticity"])
    for made_scene in made:
        assert made_scene.name.startswith("Lecture ") and ": " in made_scene.name
        assert made_scene.camera is not None and made_scene.camera.name in made_scene.objects
        note = made_scene[lecture.NOTE]
        assert isinstance(note, str) and len(note) > 30, made_scene.name
        assert made_scene.render.engine == "CYCLES"
        has_pass = color_pass.state(made_scene) is not None
        assert has_pass == (made_scene[lecture.MARK] in COLOR_PASS_KEYS), made_scene.name
    assert bpy.context.scene == scene  # the current scene stays current, with its content
    assert [obj.name for obj in scene.objects] == ["My Sphere"]


# The lecture scene rendered exactly (1 sample, 48 x 48) against the bpy-free reference model,
# with the material keywords its note names (helpers' float32 tolerance; p = 64: the
# high-exponent one).
REFERENCE_CASES = {
    "term_sum": (dict(ambient=(0.15, 0.15, 0.2)), helpers.TOLERANCE_FLOAT32),
    "phong": (dict(specular_model="PHONG", shininess=16.0), helpers.TOLERANCE_FLOAT32),
    "gamma_shading": (dict(diffuse=(0.6, 0.3, 0.1), shading_space="GAMMA"), helpers.TOLERANCE_FLOAT32),
    "blinn_phong": (dict(shininess=64.0), helpers.TOLERANCE_HIGH_EXPONENT),
}


@pytest.mark.parametrize("key", REFERENCE_CASES)
def test_a_lecture_scene_renders_as_the_reference_model(api, scene, key):
    (made,) = api.lecture_scenes([key])
    keywords, tolerance = REFERENCE_CASES[key]
    helpers.exact_cycles(made, helpers.SIZE, helpers.SIZE)
    helpers.assert_matches_reference(made, keywords, f"lecture-{key}", tolerance=tolerance)


def test_running_again_replaces_its_own_scenes_and_never_a_users(user_file):
    scene, clash = user_file
    run_command()
    first = counts()
    ours = next(made for made in lecture_scenes() if made[lecture.MARK] == "ambient_without")
    assert ours.name == "Lecture 01: Without Ambient.001"  # the user's has the name
    ours.camera.data.lens = 20.0  # a lecturer's live change: running again rebuilds
    run_command()
    assert counts() == first  # no duplicate scene, no datablock left behind
    rebuilt = next(made for made in lecture_scenes() if made[lecture.MARK] == "ambient_without")
    assert rebuilt.name == "Lecture 01: Without Ambient.001"
    assert rebuilt.camera.data.type == "ORTHO" and rebuilt.camera.data.lens == 50.0
    assert bpy.data.scenes["Lecture 01: Without Ambient"] == clash
    assert lecture.MARK not in clash and clash["mine"] == 1 and [o.name for o in clash.objects] == ["My Plane"]
    assert [obj.name for obj in scene.objects] == ["My Sphere"]


def test_a_lecture_scene_that_is_current_is_kept_as_it_is(api, scene):
    (made,) = api.lecture_scenes(["coloured_lights"])
    bpy.context.window.scene = made
    made.objects["Sun"].data.color = (1.0, 1.0, 0.0)  # changed live in class
    assert api.lecture_scenes(["coloured_lights"]) == [made]
    assert tuple(made.objects["Sun"].data.color) == (1.0, 1.0, 0.0)
    assert len(lecture_scenes()) == 1


def test_undo_removes_them(user_file):
    before = counts()
    run_command()
    assert counts()["scenes"] == before["scenes"] + len(lecture.DEFINITIONS)
    bpy.ops.ed.undo()
    assert counts() == before and lecture_scenes() == []
    bpy.ops.ed.redo()
    assert len(lecture_scenes()) == len(lecture.DEFINITIONS)


@pytest.mark.parametrize("names, message", [
    ("ambient_with", "names='ambient_with': expected None or a list of lecture scene keys"),
    (["ambient", "ambient_with"], "names=['ambient', 'ambient_with']: 'ambient' is not a lecture scene"),
    (3, "names=3: expected None or a list of lecture scene keys"),
])
def test_bad_names_are_refused_and_nothing_is_made(api, scene, names, message):
    before = counts()
    with pytest.raises(ValueError, match=message.replace("[", r"\[").replace("]", r"\]")):
        api.lecture_scenes(names)
    assert counts() == before


def test_the_add_menu_and_the_sidebar_offer_the_command():
    assert lecture_ui.draw_add_menu in bpy.types.VIEW3D_MT_add._dyn_ui_initialize()
    panel = bpy.types.SHADING_LAB_PT_view3d_lecture
    assert (panel.bl_space_type, panel.bl_region_type, panel.bl_category) == ("VIEW_3D", "UI", "Shading Lab")


EXAMPLES = pathlib.Path(__file__).resolve().parents[1] / "examples"
PANEL_SCALE_PERCENT = 25  # the figures' panels at a quarter of their size: 64 to 112 pixels wide


@pytest.fixture(scope="module")
def figures_module():
    sys.path.insert(0, str(EXAMPLES))
    try:
        return importlib.import_module("lecture_figures")
    finally:
        sys.path.remove(str(EXAMPLES))


@pytest.mark.parametrize("key", ["coloured_lights", "path_tracing", "split_comparison"])
def test_a_lecture_scene_in_a_users_file_renders_as_its_figure_panel(api, user_file, figures_module, key):
    """The scene the command adds next to the user's renders the very pixels the figure script's
    panel has (there built in a fresh file), code for code."""
    (made,) = api.lecture_scenes([key])
    made.render.resolution_percentage = PANEL_SCALE_PERCENT
    ours = figures_module.render(made)
    panel_scene = figures_module.built(key)
    for _label, settings in lecture.BY_KEY[key].passes[:1]:
        api.color_pass(panel_scene, **settings)
    panel_scene.render.resolution_percentage = PANEL_SCALE_PERCENT
    assert np.array_equal(ours, figures_module.render(panel_scene))
