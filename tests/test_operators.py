"""Every button of the extension (README: "Every button has a tooltip, is greyed out with the
reason where it cannot run (no active object, linked data) and is undone by Ctrl+Z exactly"):
each registered operator has a tooltip and an undo step, and each poll that refuses says why,
in the user's words. The reason is read as Blender reports it to a script: calling an operator
whose poll fails raises RuntimeError "Operator bpy.ops.<id>.poll() <poll_message_set text>"
(checked on 4.5.17, 5.0.1 and 5.2.2); the UI shows the same text in the button's tooltip."""

import ast
import inspect
import pathlib
import re

import bpy
import pytest

import helpers
from conftest import extension_module

registration = extension_module("addon.ui.registration")
operators = extension_module("addon.ui.operators")
node_group_operators = extension_module("addon.ui.node_group_operators")

ADDON = pathlib.Path(operators.__file__).parents[1]
MODULE_PATHS = sorted(path for path in ADDON.rglob("*.py") if "presets" not in path.relative_to(ADDON).parts)
"""Every module of addon/ (the preset files are scripts Blender runs, not modules)."""

NOT_UNDOABLE = {
    "shading_lab.material_preset_add": "writes or deletes a preset file in the user's scripts folder, not the .blend",
    "shading_lab.legibility_check": "renders and puts every setting back; its result lives in the session, not the .blend",
}
"""Operators that change no data in the .blend, and why (all others must be REGISTER + UNDO)."""


def extension_operators():
    return [cls for cls in registration.CLASSES if issubclass(cls, bpy.types.Operator)]


def test_every_operator_of_the_extension_is_registered():
    defined = set()
    for path in MODULE_PATHS:
        name = ".".join(path.relative_to(ADDON).with_suffix("").parts).removesuffix("__init__").rstrip(".")
        module = extension_module("addon" + (f".{name}" if name else ""))
        defined |= {cls for _name, cls in inspect.getmembers(module, inspect.isclass)
                    if issubclass(cls, bpy.types.Operator) and cls.__module__ == module.__name__}
    assert defined == set(extension_operators())
    registered = {f"shading_lab.{name}" for name in dir(bpy.ops.shading_lab)}
    assert registered == {cls.bl_idname for cls in extension_operators()}


@pytest.mark.parametrize("cls", extension_operators(), ids=lambda cls: cls.bl_idname)
def test_every_operator_has_a_tooltip_and_undo_where_it_changes_data(cls):
    module, name = cls.bl_idname.split(".")
    assert module == "shading_lab"
    tooltip = getattr(bpy.ops.shading_lab, name).get_rna_type().description
    assert len(tooltip.split()) >= 5, f"{cls.bl_idname}: tooltip {tooltip!r}"
    if cls is node_group_operators.SHADING_LAB_OT_node_group_add:  # one tooltip per Add menu entry
        for group, (_label, _tree, description) in node_group_operators.NODE_GROUPS.items():
            properties = type("Properties", (), {"group": group})
            assert cls.description(bpy.context, properties) == description and len(description.split()) >= 5
    if cls.bl_idname in NOT_UNDOABLE:
        assert "UNDO" not in getattr(cls, "bl_options", set())
    else:
        assert {"REGISTER", "UNDO"} <= cls.bl_options, cls.bl_idname


def test_panels_and_menus_are_named_for_the_extension():
    for cls in registration.CLASSES:
        if issubclass(cls, (bpy.types.Panel, bpy.types.Menu)):
            assert cls.__name__.startswith(("SHADING_LAB_PT_", "SHADING_LAB_MT_")), cls


# -- greyed out with the reason --------------------------------------------------------------------
@pytest.fixture
def stage(api, scene, tmp_path):
    """A scene with every situation a button can refuse: a Blinn-Phong sphere, a cube with a
    user's material, a bare mesh, a point light, and linked data (an object with a linked
    Blinn-Phong material, a light, a node group and a scene from a library file)."""
    library_material = api.blinn_phong_material("Library Material", scene=scene)
    helpers.add_plane(scene, library_material, name="Linked Cube")
    helpers.add_light(scene, "POINT", name="Linked Light")
    bpy.data.node_groups.new("Linked Group", "ShaderNodeTree").use_fake_user = True
    scene.name = "Library Scene"
    library = tmp_path / "library.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(library), copy=True)

    bpy.ops.wm.read_homefile(use_factory_startup=True, use_empty=True)
    scene = bpy.context.scene
    with bpy.data.libraries.load(str(library), link=True) as (_source, target):
        target.objects = ["Linked Cube", "Linked Light"]
        target.scenes = ["Library Scene"]
        target.node_groups = ["Linked Group"]
    for obj in list(bpy.data.objects):
        scene.collection.objects.link(obj)
    helpers.add_sphere(scene, api.blinn_phong_material("BP", scene=scene), name="Sphere")
    helpers.add_plane(scene, bpy.data.materials.new("User"), name="Cube")
    helpers.add_plane(scene, None, name="Bare")
    helpers.add_light(scene, "POINT", name="Point")
    return scene


def editor(kind, **space_settings):
    """Context members for the largest area of the window turned into an editor of this kind."""
    window = bpy.context.window_manager.windows[0]
    area = max(window.screen.areas, key=lambda a: a.width * a.height)
    area.type = kind
    space = area.spaces.active
    for key, value in space_settings.items():
        setattr(space, key, value() if callable(value) else value)
    region = next(r for r in area.regions if r.type == "WINDOW")
    return dict(window=window, area=area, region=region, space_data=space)


def active(name):
    bpy.context.view_layer.objects.active = bpy.data.objects[name] if name else None
    return {}


def edit_mode(name):
    active(name)
    bpy.ops.object.mode_set(mode="EDIT")
    return {}


def camera_in_workbench():
    helpers.add_camera(bpy.context.scene)
    bpy.context.scene.render.engine = "BLENDER_WORKBENCH"
    return {}


legibility_ui = extension_module("addon.ui.legibility_ui")


@pytest.fixture(autouse=True)
def no_legibility_session_state():
    """The Legibility panel's results and running checks are kept per scene name for the session:
    none leaks from one case to the next."""
    yield
    legibility_ui.RESULTS.clear()
    legibility_ui.PROGRESS.clear()


def check_running():
    """A scene the check can run on while a check of it runs (as the modal check leaves it between steps)."""
    camera_in_workbench()
    bpy.context.scene.render.engine = "CYCLES"
    legibility_ui.PROGRESS[bpy.context.scene.name_full] = (0.0, "Rendering")
    legibility_ui.RESULTS[bpy.context.scene.name_full] = {"fixes": []}
    return {}


def checked_nothing_to_apply():
    legibility_ui.RESULTS[bpy.context.scene.name_full] = {"fixes": [{"a": "A", "b": "B", "apply": None}]}
    return {}


def with_pass():
    helpers.standard_view(bpy.context.scene)
    bpy.ops.shading_lab.color_pass_add()
    return {}


def spectral_lights(*illuminants):
    """The stage's point light's colour from the first illuminant; a sun's from the second."""
    api = extension_module("api")
    api.light_color_from_spectrum(bpy.data.objects["Point"], illuminant=illuminants[0])
    for illuminant in illuminants[1:]:
        api.light_color_from_spectrum(helpers.add_light(bpy.context.scene, "SUN", name="Sun"), illuminant=illuminant)
    return {}


def sphere_from_spectrum(illuminant):
    extension_module("api").material_color_from_spectrum(
        bpy.data.materials["BP"], reflectance="ColorChecker N Ohta/orange", illuminant=illuminant)
    return {}


def matched_experiment():
    api = extension_module("api")
    experiment = api.color_matching_experiment(500.0)
    api.match_colors(experiment)
    return dict(scene=experiment)


REFUSALS = [  # (operator, how to get there, the reason the user reads)
    ("material_new", lambda: active(None), "No active object"),
    ("material_new", lambda: active("Linked Cube"), "Object 'Linked Cube' or its data is linked from a library"),
    ("material_new", lambda: active("Point"), "Object 'Point' (Light) cannot have materials"),
    ("material_convert", lambda: active("Bare"), "No active material"),
    ("material_convert", lambda: active("Linked Cube"),
     "Material 'Library Material' is linked from a library: make it local first"),
    ("material_convert", lambda: active("Sphere"), "Material 'BP' is already Blinn-Phong"),
    ("material_new_from", lambda: active(None), "No active object"),
    ("material_new_from", lambda: active("Linked Cube"), "Object 'Linked Cube' or its data is linked from a library"),
    ("material_new_from", lambda: active("Point"), "Object 'Point' (Light) cannot have materials"),
    ("material_new_from", lambda: active("Bare"), "Object 'Bare' has no material in its active slot"),
    ("material_new_from", lambda: active("Sphere"), "Material 'BP' is already Blinn-Phong"),
    ("material_restore", lambda: active("Cube"),
     "Material 'User' was not converted: it has no original to switch back to"),
    ("material_restore", lambda: active("Sphere"),
     "Material 'BP' was not converted: it has no original to switch back to"),
    ("material_preset_apply", lambda: active("Cube"), "Material 'User' has no Shading Lab Blinn-Phong node"),
    ("material_preset_add", lambda: active("Cube"), "Material 'User' has no Shading Lab Blinn-Phong node"),
    ("material_preset_add", lambda: active(None), "No active material"),
    ("light_classic_settings", lambda: active("Cube"), "The active object is not a light"),
    ("light_classic_settings", lambda: active("Linked Light"),
     "Light 'Linked Light' is linked from a library: make it local first"),
    ("light_select", lambda: dict(view_layer=None), "No view layer"),
    ("light_color_from_spectrum", lambda: active("Cube"),
     "The active object must be a light that can be edited (not linked)"),
    ("light_color_from_spectrum", lambda: active("Linked Light"),
     "The active object must be a light that can be edited (not linked)"),
    ("color_pass_add", with_pass, "The scene already has a color pass"),
    ("material_color_from_spectrum", lambda: active("Cube"), "Material 'User' has no Shading Lab Blinn-Phong node"),
    ("material_color_from_spectrum", lambda: active("Bare"), "No active material"),
    ("material_color_from_spectrum", lambda: active("Linked Cube"),
     "Material 'Library Material' is linked from a library: make it local first"),
    ("color_pass_add", lambda: dict(scene=bpy.data.scenes["Library Scene"]),
     "Scene 'Library Scene' is linked from a library"),
    ("color_pass_remove", lambda: {}, "The scene has no color pass"),
    ("color_pass_remove", lambda: dict(scene=bpy.data.scenes["Library Scene"]),
     "Scene 'Library Scene' is linked from a library"),
    ("node_group_add", lambda: {}, "Needs a node editor with a node tree"),
    ("node_group_add", lambda: editor("NODE_EDITOR", tree_type="ShaderNodeTree",
                                      node_tree=lambda: bpy.data.node_groups["Linked Group"]),
     "Node tree 'Linked Group' cannot be edited"),
    ("viewport_show", lambda: {}, "The scene has no color pass"),
    ("viewport_show", with_pass, "Needs a 3D view"),
    ("viewport_show", lambda: with_pass() or editor("VIEW_3D"),  # Add Color Pass showed it there
     "This 3D view already shows the color pass"),
    ("chromaticity_diagram", lambda: {}, "Needs an Image editor showing an image"),
    ("chromaticity_diagram", lambda: editor("IMAGE_EDITOR", image=None), "Needs an Image editor showing an image"),
    ("legibility_check", lambda: {}, "The scene has no camera"),
    ("legibility_check", camera_in_workbench, "The check renders with Cycles or EEVEE"),
    ("legibility_check", check_running, "The check is running"),
    ("legibility_apply", lambda: {}, "Check Legibility first"),
    ("legibility_apply", check_running, "The check is running"),
    ("legibility_apply", checked_nothing_to_apply, "No suggested fix can be applied now (each pair says why)"),
    ("legibility_select", lambda: dict(view_layer=None), "No view layer"),
    ("lecture_scenes", lambda: edit_mode("Cube"),
     "Switch to Object Mode first: in other modes undo could not remove the scenes"),
    ("color_matching_experiment", lambda: edit_mode("Cube"),
     "Switch to Object Mode first: in other modes undo could not remove the scene"),
    ("color_match", lambda: {},
     "This scene is not a color matching experiment: add one with Color Matching Experiment"),
    ("color_match", lambda: dict(scene=bpy.data.scenes["Library Scene"]),
     "Scene 'Library Scene' is linked from a library"),
    ("color_match", matched_experiment, "The halves already match"),
    ("relight_from_scene_light", lambda: {},
     "No light of this scene has a color from a spectrum: set one with Light Color from Spectrum"),
    ("relight_from_scene_light", lambda: spectral_lights("A", "FL2"),
     "The lights 'Point' (A), 'Sun' (FL2) have different spectra: a color from a reflectance is exact under one only"),
    ("relight_from_scene_light", lambda: spectral_lights("A"), "No material of this scene has a color from a spectrum"),
    ("relight_from_scene_light", lambda: spectral_lights("A") or sphere_from_spectrum("A"),
     "Every color from a spectrum here is already under the light's spectrum (A)"),
]

CODE_WORDS = re.compile(r"[_\[\]{}<>=]|\w\(|\b(None|True|False|context|bpy|poll|obj|self|cls)\b")
"""What a reason in the user's words does not contain (quoted names are left out first)."""


def assert_in_users_words(reason):
    assert reason[:1].isupper() and not reason.endswith("."), reason
    words = re.sub(r"'[^']*'", "NAME", reason)
    assert CODE_WORDS.search(words) is None, f"{reason!r} reads like code: {CODE_WORDS.search(words).group()!r}"


def refusal_reason(name, situation):
    """The reason Blender gives for not running the operator in this situation."""
    operator = getattr(bpy.ops.shading_lab, name)
    with bpy.context.temp_override(**situation()):
        assert not operator.poll(), "the button should be greyed out here"
        with pytest.raises(RuntimeError) as raised:
            operator()
    prefix = f"Operator bpy.ops.shading_lab.{name}.poll() "
    message = str(raised.value)
    assert message.startswith(prefix), message
    return message[len(prefix):]


@pytest.mark.parametrize("name, situation, reason", REFUSALS,
                         ids=[f"{case[0]}-{index}" for index, case in enumerate(REFUSALS)])
def test_a_button_that_cannot_run_is_greyed_out_with_the_reason(stage, name, situation, reason):
    window = bpy.context.window_manager.windows[0]
    area = max(window.screen.areas, key=lambda a: a.width * a.height)
    area_type = area.type
    try:
        said = refusal_reason(name, situation)
    finally:
        area.type = area_type
    assert said == reason
    assert_in_users_words(said)


def poll_message_patterns():
    """Every poll_message_set call in the extension's source, as a regex of each text it can
    make (an f-string's fields match any text)."""
    patterns = []
    for path in MODULE_PATHS:
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Call) and getattr(node.func, "attr", None) == "poll_message_set":
                texts = [text for text in ast.walk(node.args[0]) if isinstance(text, ast.JoinedStr)]
                inside = {id(part) for text in texts for part in text.values}
                texts += [text for text in ast.walk(node.args[0]) if isinstance(text, ast.Constant)
                          and isinstance(text.value, str) and id(text) not in inside]
                patterns += ["".join(re.escape(part.value) if isinstance(part, ast.Constant) else ".+"
                                     for part in text.values) if isinstance(text, ast.JoinedStr)
                             else re.escape(text.value) for text in texts]
    return patterns


NOT_REACHABLE = {
    "No scene": "a context without a scene crashes Blender (temp_override(scene=None) segfaults in 5.0.1)",
    "Wait for the render to finish": "no render job runs while a test's Python does (a render from Python blocks)",
}
"""Poll messages no test can produce, and why."""


def test_every_reason_in_the_source_is_checked_and_every_operator_has_one():
    patterns = [pattern for pattern in poll_message_patterns() if pattern not in map(re.escape, NOT_REACHABLE)]
    assert len(patterns) >= 15, patterns
    reasons = [reason for _name, _situation, reason in REFUSALS]
    unchecked = [pattern for pattern in patterns if not any(re.fullmatch(pattern, reason) for reason in reasons)]
    assert unchecked == [], "poll messages no test case produces"
    with_reasons = {name for name, _situation, _reason in REFUSALS}
    assert with_reasons == {cls.bl_idname.split(".")[1] for cls in extension_operators()}


# -- reports in the user's words ---------------------------------------------------------------------
def reported_error(operator, **keywords):
    """The text of the error an operator reports (Blender raises it to a script as RuntimeError
    "Error: <report>")."""
    with pytest.raises(RuntimeError) as raised:
        operator(**keywords)
    message = str(raised.value).strip()
    assert message.startswith("Error: "), message
    return message.removeprefix("Error: ")


@pytest.fixture
def preferences():
    prefs = extension_module("addon.ui.preferences").get(bpy.context)
    before = {key: getattr(prefs, key) for key in ("deficiency", "method")}
    yield prefs
    for key, value in before.items():
        setattr(prefs, key, value)


def test_add_color_pass_reports_refused_preferences_with_the_labels(scene, preferences):
    helpers.standard_view(scene)
    preferences.deficiency, preferences.method = "TRITAN", "VIENOT1999"
    said = reported_error(bpy.ops.shading_lab.color_pass_add)
    assert said == ("Method Viénot 1999 does not model Deficiency Tritanopia (it models Protanopia, Deuteranopia); "
                    "use Method Brettel 1997, Machado 2009 or Automatic")
    assert scene.get("shading_lab_color_pass") is None


def test_add_color_pass_names_the_scene_as_the_ui_does(scene):
    helpers.standard_view(scene)
    scene.display_settings.display_device = "Display P3"
    said = reported_error(bpy.ops.shading_lab.color_pass_add)
    assert said == (f"Scene {scene.name!r}: display device 'Display P3': the colour pass models an sRGB display")


def test_classic_light_settings_report_the_fields_labels(scene):
    light = helpers.add_light(scene, "POINT", name="Point")
    with bpy.context.temp_override(object=light, active_object=light):
        said = reported_error(bpy.ops.shading_lab.light_classic_settings, constant=0.0, linear=0.0, quadratic=0.0)
    assert said == ("Constant (k0) 0.0, Linear (k1, 1/m) 0.0, Quadratic (k2, 1/m²) 0.0: "
                    "expected at least one attenuation constant > 0")


def test_light_color_from_spectrum_reports_the_csv_field_by_its_label(scene, tmp_path):
    light = helpers.add_light(scene, "POINT", name="Point")
    bad = tmp_path / "three columns.csv"
    bad.write_text("400,1,2\n500,1,2\n")
    with bpy.context.temp_override(object=light, active_object=light):
        said = reported_error(bpy.ops.shading_lab.light_color_from_spectrum, source="CSV", filepath=str(bad))
        missing = reported_error(bpy.ops.shading_lab.light_color_from_spectrum, source="CSV", filepath="")
    assert said == (f"CSV File {str(bad)!r}: line 1 has 3 column(s), expected 2 (wavelength in nm, value): "
                    "'400,1,2'")
    assert missing == "CSV File '': expected the path of a CSV file"
    assert "spd_csv" not in said + missing


def test_chromaticity_diagram_reports_the_file_path_by_its_label(scene, tmp_path):
    image = bpy.data.images.new("Pixels", 4, 4)
    image.filepath_raw = str(tmp_path / "pixels.png")
    image.file_format = "PNG"
    image.save()
    window = bpy.context.window_manager.windows[0]
    area = max(window.screen.areas, key=lambda a: a.width * a.height)
    area_type = area.type
    try:
        with bpy.context.temp_override(**editor("IMAGE_EDITOR", image=image)):
            said = reported_error(bpy.ops.shading_lab.chromaticity_diagram, filepath=str(tmp_path / "diagram.txt"))
    finally:
        area.type = area_type
    assert said == f"File Path {str(tmp_path / 'diagram.txt')!r}: expected a path ending in .png"
