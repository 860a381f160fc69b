"""The colour pass live in the 3D views (addon/scene/viewport.py), in bpy (4.5, 5.0; also run on 5.2):
bpy's factory startup has its screens (every workspace's) with their 3D views and one
window, so Show in Viewport, Remove, undo and save/reopen are checked on every 3D view of the
file. Each view starts at its own setting (cycling DISABLED, CAMERA, ALWAYS over the views),
so putting back "exactly" is checked per view, not against a default."""

import types

import bpy
import pytest

from conftest import extension_module

viewport = extension_module("addon.scene.viewport")
viewport_ui = extension_module("addon.ui.viewport_ui")
color_pass = extension_module("addon.scene.color_pass")

SETTINGS = ("DISABLED", "CAMERA", "ALWAYS")


def view_settings():
    """{(screen name, area index): use_compositor} of every 3D view in the file."""
    return {(screen.name, index): space.shading.use_compositor
            for screen in bpy.data.screens for index, area in enumerate(screen.areas)
            for space in [viewport.view_space(area)] if space is not None}


@pytest.fixture
def views(scene):
    """The file's 3D views, each set to its own starting setting; returns those settings."""
    for number, (screen_name, index) in enumerate(sorted(view_settings())):
        viewport.view_space(bpy.data.screens[screen_name].areas[index]).shading.use_compositor = \
            SETTINGS[number % len(SETTINGS)]
    own = view_settings()
    assert len(own) >= 3 and set(own.values()) == set(SETTINGS)  # bpy's startup has 10 views
    return own


def test_show_in_viewport_turns_every_view_on_and_remove_puts_each_back(api, scene, views):
    api.color_pass(scene, deficiency="DEUTAN", show_in_viewport=True)
    assert set(view_settings().values()) == {"ALWAYS"}
    assert scene.shading_lab_pass_settings.show_in_viewport
    api.remove_color_pass(scene)
    assert view_settings() == views
    assert viewport.VIEW_KEY not in scene


def test_a_script_leaves_the_views_as_they_are_unless_asked(api, scene, views):
    api.color_pass(scene)
    assert view_settings() == views
    assert not scene.shading_lab_pass_settings.show_in_viewport
    api.color_pass(scene, show_in_viewport=True)
    api.color_pass(scene, encoding="GAMMA")  # a script changing a setting of a pass shown in the UI
    assert set(view_settings().values()) == {"ALWAYS"}
    api.color_pass(scene, encoding="GAMMA", show_in_viewport=False)
    assert view_settings() == views


def test_show_in_viewport_refuses_a_non_boolean_and_changes_nothing(api, scene, views):
    with pytest.raises(ValueError, match=r"show_in_viewport=1: expected None, True or False"):
        api.color_pass(scene, show_in_viewport=1)
    assert color_pass.state(scene) is None and view_settings() == views


def test_the_panel_switch_turns_the_views_on_and_off(api, scene, views):
    api.color_pass(scene)
    settings = scene.shading_lab_pass_settings
    settings.show_in_viewport = True
    assert set(view_settings().values()) == {"ALWAYS"}
    settings.show_in_viewport = False
    assert view_settings() == views


def test_without_a_pass_the_switch_does_nothing(scene, views):
    scene.shading_lab_pass_settings.show_in_viewport = True
    assert view_settings() == views and not scene.shading_lab_pass_settings.show_in_viewport


def test_a_view_the_user_changed_since_keeps_the_users_choice(api, scene, views):
    api.color_pass(scene, show_in_viewport=True)
    changed = sorted(views)[0]
    space = viewport.view_space(bpy.data.screens[changed[0]].areas[changed[1]])
    space.shading.use_compositor = "CAMERA"
    api.remove_color_pass(scene)
    assert view_settings() == {**views, changed: "CAMERA"}


def test_a_view_made_after_showing_is_not_changed_and_its_header_says_why(api, scene, views):
    window = bpy.context.window_manager.windows[0]
    api.color_pass(scene, show_in_viewport=True)
    area = next(a for a in window.screen.areas if a.type != "VIEW_3D" and viewport.view_space(a) is None)
    kind = area.type
    area.type = "VIEW_3D"  # a new 3D view (Blender's default: compositor off)
    try:
        space = area.spaces.active
        assert space.shading.use_compositor == "DISABLED"
        assert viewport.hidden_reason(scene, space) == "Color pass not shown: viewport compositor off"
        region = next(r for r in area.regions if r.type == "WINDOW")
        with bpy.context.temp_override(window=window, area=area, region=region):
            assert bpy.ops.shading_lab.viewport_show.poll()
            bpy.ops.shading_lab.viewport_show()
            assert not bpy.ops.shading_lab.viewport_show.poll()
        assert space.shading.use_compositor == "ALWAYS" and viewport.hidden_reason(scene, space) is None
        api.remove_color_pass(scene)
        assert space.shading.use_compositor == "DISABLED"
    finally:
        area.type = kind
    now = view_settings()  # the area keeps its (inactive) new 3D view
    assert {key: now[key] for key in views} == views


def test_the_header_note_explains_camera_only_and_is_silent_without_a_pass(api, scene, views):
    space = next(viewport.view_space(area) for screen in bpy.data.screens for area in screen.areas
                 if viewport.view_space(area) is not None)
    space.shading.use_compositor = "CAMERA"
    assert viewport.hidden_reason(scene, space) is None  # no pass: nothing to say
    api.color_pass(scene)
    perspective = types.SimpleNamespace(view_perspective="PERSP")
    camera = types.SimpleNamespace(view_perspective="CAMERA")
    assert viewport.hidden_reason(scene, space, perspective) == \
        "Color pass not shown: viewport compositor is on in camera view only"
    assert viewport.hidden_reason(scene, space, camera) is None


def test_the_show_operator_is_greyed_out_with_the_reason(api, scene):
    with pytest.raises(RuntimeError, match="The scene has no color pass"):
        bpy.ops.shading_lab.viewport_show()
    api.color_pass(scene)
    with pytest.raises(RuntimeError, match="Needs a 3D view"):
        bpy.ops.shading_lab.viewport_show()


def test_undo_and_redo_of_add_and_remove_keep_the_views_right(scene, views):
    bpy.ops.ed.undo_push(message="views set")
    assert bpy.ops.shading_lab.color_pass_add("EXEC_DEFAULT", True) == {"FINISHED"}  # as the button
    shown = view_settings()
    assert set(shown.values()) == {"ALWAYS"}
    bpy.ops.ed.undo()
    assert color_pass.state(bpy.context.scene) is None and view_settings() == views
    bpy.ops.ed.redo()
    assert view_settings() == shown
    assert bpy.ops.shading_lab.color_pass_remove("EXEC_DEFAULT", True) == {"FINISHED"}
    assert view_settings() == views
    bpy.ops.ed.undo()
    assert view_settings() == shown and viewport.is_shown(bpy.context.scene)
    bpy.ops.ed.redo()
    assert view_settings() == views


def test_save_and_reopen_keep_the_record_and_remove_puts_each_view_back(api, scene, views, tmp_path):
    api.color_pass(scene, show_in_viewport=True)
    path = str(tmp_path / "shown.blend")
    bpy.ops.wm.save_as_mainfile(filepath=path)
    bpy.ops.wm.read_homefile(use_factory_startup=True, use_empty=True)
    bpy.ops.wm.open_mainfile(filepath=path)  # with its UI: the views as saved
    scene = bpy.context.scene
    assert set(view_settings().values()) == {"ALWAYS"} and viewport.is_shown(scene)
    api.remove_color_pass(scene)
    assert view_settings() == views


def test_the_sidebar_panels_draw_with_the_shared_functions(api, scene):
    from test_ui import context_for, draw

    material = api.blinn_phong_material("BP", scene=scene)
    obj = bpy.data.objects.new("Sphere", bpy.data.meshes.new("Sphere"))
    scene.collection.objects.link(obj)
    obj.data.materials.append(material)
    context = context_for(scene, obj=obj)
    labels = [entry[2] for entry in draw(viewport_ui.SHADING_LAB_PT_view3d_material, context)]
    assert labels == ["Ambient (ka)", "Ambient Light (Ia)", "Diffuse (kd)", "Specular (ks)", "Shininess (p)",
                      "Emission"]
    assert ("operator", "shading_lab.color_pass_add", None) in draw(viewport_ui.SHADING_LAB_PT_view3d_color_pass,
                                                                    context)
    api.color_pass(scene)
    assert ("prop", "show_in_viewport", None) in draw(viewport_ui.SHADING_LAB_PT_view3d_color_pass, context)


# -- Material Preview's background: the pass keeps the render's alpha ---------------------------------
DEUTAN_RED = (0.8, 0.0, 0.0253)
"""A red the deutan model shows as the olive of GREEN below (see tests/gui/drive_ui.py)."""
TOLERANCE_FLOAT32 = 1e-6  # float32 maths in the compositor against float64: measured 6e-8


@pytest.mark.parametrize("compare", [None, 0.5])
def test_the_pass_keeps_a_transparent_background_transparent(api, scene, compare):
    """Material Preview renders the background transparent (the viewport draws its own behind
    it); the pass's maths nodes made it opaque black. Here: a transparent Cycles film, the top
    half an emissive plane: the background keeps alpha 0 (and no colour), the plane is the
    model's simulated colour, opaque."""
    import numpy as np

    import helpers

    cvd = extension_module("addon.maths.cvd")
    helpers.exact_cycles(scene, 8, 8)
    scene.render.film_transparent = True
    material, tree = helpers.new_material("Red")
    emission = tree.nodes.new("ShaderNodeEmission")
    emission.inputs["Color"].default_value = (*DEUTAN_RED, 1.0)
    tree.links.new(emission.outputs[0], tree.nodes.new("ShaderNodeOutputMaterial").inputs["Surface"])
    plane = helpers.add_plane(scene, material, location=(0.0, 0.5, 0.0), size=1.0)
    plane.scale = (4.0, 1.0, 1.0)
    helpers.add_camera(scene, (0.0, 0.0, 5.0), ortho_scale=2.0)
    api.color_pass(scene, deficiency="DEUTAN", compare=compare)
    pixels, _path = helpers.render(scene, f"viewport-alpha-{compare}")
    background, top = pixels[4:], pixels[:4, 5:]  # right of the split (its column 4 is still the left)
    assert np.all(background == 0.0)
    expected = np.clip(cvd.simulate_linear(np.array(DEUTAN_RED), "DEUTAN"), 0.0, 1.0)
    assert np.abs(top[..., :3] - expected).max() <= TOLERANCE_FLOAT32
    assert np.all(top[..., 3] == 1.0)


# -- two scenes showing their passes in the same views ------------------------------------------------
def window():
    return bpy.context.window_manager.windows[0]


def reopened(path):
    """Save the file and open it again with its UI (the views as saved, the records read back)."""
    bpy.ops.wm.save_as_mainfile(filepath=path)
    bpy.ops.wm.read_homefile(use_factory_startup=True, use_empty=True)
    bpy.ops.wm.open_mainfile(filepath=path)


@pytest.mark.parametrize("reopen", [False, True], ids=["in-session", "reopened"])
@pytest.mark.parametrize("shown_first, removed_first", [("A", "A"), ("A", "B"), ("B", "A"), ("B", "B")])
def test_two_scenes_share_the_views_and_the_last_remove_puts_them_back(api, scene, views, tmp_path, reopen,
                                                                       shown_first, removed_first):
    """Scenes A and B both show their pass in every view (the window showing each in turn):
    the second records the first's originals, not the 'ALWAYS' it finds; removing either
    pass leaves the views on for the other, removing both gives each view its own setting."""
    scene.name = "A"
    bpy.data.scenes.new("B")
    path = str(tmp_path / "two-scenes.blend")

    def step():
        if reopen:
            reopened(path)

    for name in (shown_first, "AB".replace(shown_first, "")):
        window().scene = bpy.data.scenes[name]
        api.color_pass(bpy.data.scenes[name], deficiency="DEUTAN", show_in_viewport=True)
        step()
    assert set(view_settings().values()) == {"ALWAYS"}
    for name in "AB":
        assert {(view["screen"], view["area"]): view["original"]
                for view in viewport.records(bpy.data.scenes[name])} == views, name
    kept = "AB".replace(removed_first, "")
    window().scene = bpy.data.scenes[removed_first]
    api.remove_color_pass(bpy.data.scenes[removed_first])
    step()
    assert set(view_settings().values()) == {"ALWAYS"}, "the other scene's pass still holds the views"
    assert viewport.is_shown(bpy.data.scenes[kept]) and not viewport.is_shown(bpy.data.scenes[removed_first])
    window().scene = bpy.data.scenes[kept]
    api.remove_color_pass(bpy.data.scenes[kept])
    step()
    assert view_settings() == views


def test_show_in_viewport_off_in_one_scene_leaves_the_other_scenes_views_on(api, scene, views):
    scene.name = "A"
    other = bpy.data.scenes.new("B")
    api.color_pass(scene, show_in_viewport=True)
    window().scene = other
    api.color_pass(other)
    other.shading_lab_pass_settings.show_in_viewport = True  # the panel's switch
    window().scene = scene
    scene.shading_lab_pass_settings.show_in_viewport = False
    assert set(view_settings().values()) == {"ALWAYS"} and other.shading_lab_pass_settings.show_in_viewport
    other.shading_lab_pass_settings.show_in_viewport = False
    assert view_settings() == views


def test_undo_and_redo_of_two_scenes_removes_keep_the_views_right(scene, views):
    scene.name = "A"
    other = bpy.data.scenes.new("B")
    bpy.ops.ed.undo_push(message="views set")
    assert bpy.ops.shading_lab.color_pass_add("EXEC_DEFAULT", True) == {"FINISHED"}
    window().scene = other
    bpy.ops.ed.undo_push(message="window shows B")
    assert bpy.ops.shading_lab.color_pass_add("EXEC_DEFAULT", True) == {"FINISHED"}
    window().scene = bpy.data.scenes["A"]
    bpy.ops.ed.undo_push(message="window shows A")
    assert bpy.ops.shading_lab.color_pass_remove("EXEC_DEFAULT", True) == {"FINISHED"}
    assert set(view_settings().values()) == {"ALWAYS"}, "B's pass still holds the views"
    bpy.ops.ed.undo()
    assert viewport.is_shown(bpy.data.scenes["A"]) and set(view_settings().values()) == {"ALWAYS"}
    bpy.ops.ed.redo()
    assert not viewport.is_shown(bpy.data.scenes["A"]) and set(view_settings().values()) == {"ALWAYS"}
    window().scene = bpy.data.scenes["B"]
    bpy.ops.ed.undo_push(message="window shows B")
    assert bpy.ops.shading_lab.color_pass_remove("EXEC_DEFAULT", True) == {"FINISHED"}
    assert view_settings() == views
    bpy.ops.ed.undo()
    assert viewport.is_shown(bpy.data.scenes["B"]) and set(view_settings().values()) == {"ALWAYS"}
    bpy.ops.ed.redo()
    assert view_settings() == views
