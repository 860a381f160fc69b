"""Drive Shading Lab's UI in the real Blender GUI (5.2, under Xvfb) and take screenshots:

    DISPLAY=:N blender --factory-startup --enable-event-simulate --python-use-system-env \
        --python tests/gui/drive_ui.py -- OUT_DIR

It enables the extension from the checkout, builds a demo scene (a sphere, two lights, a
camera) and then, one step per timer tick so that Blender redraws in between: shows each
panel (Material, Light, Render, the compositor's sidebar) and the Add menu, runs every
operator through the UI's context (window, area, region of the editor its button is in),
checks what it changed, undoes it with Ctrl+Z's operator (ed.undo) and checks that the
material's nodes and the compositor are exactly as before, redoes it and goes on. Screenshots
(ImageMagick `import`, cropped to the area shown) go to OUT_DIR; OUT_DIR/report.json says what
ran, what was checked and every failure. Blender quits when done (or after a failure).
"""

import json
import pathlib
import subprocess
import sys
import time
import traceback

import bpy

TESTS = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(TESTS))
sys.path.insert(0, str(TESTS.parent / "dev"))
import extension_loader  # noqa: E402
import helpers  # noqa: E402

OUT = pathlib.Path(sys.argv[sys.argv.index("--") + 1] if "--" in sys.argv else "out/ui").resolve()
OUT.mkdir(parents=True, exist_ok=True)
REPORT = {"blender": bpy.app.version_string, "steps": [], "checks": [], "failures": [], "screenshots": {},
          "undo": {}, "done": False}


# -- the window and its areas -----------------------------------------------------------------------
def window():
    return bpy.context.window_manager.windows[0]


def area(kind):
    return next(a for a in window().screen.areas if a.type == kind)


def region(a, kind="WINDOW"):
    return next(r for r in a.regions if r.type == kind)


def override(kind, region_kind="WINDOW"):
    a = area(kind)
    return bpy.context.temp_override(window=window(), screen=window().screen, area=a, region=region(a, region_kind))


def redraw():
    with bpy.context.temp_override(window=window()):
        bpy.ops.wm.redraw_timer(type="DRAW_WIN_SWAP", iterations=2)


def screenshot(name, kind=None, *, rect=None):
    """Capture the screen (as a person sees it), cropped to an area of the given type."""
    redraw()
    path = OUT / f"{name}.png"
    full = OUT / f"{name}-full.png"
    subprocess.run(["import", "-window", "root", str(full)], check=True)
    height = window().height
    if kind is not None:
        a = area(kind)
        rect = (a.x, a.y, a.width, a.height)
    if rect is not None:
        x, y, width, h = rect  # Blender's y is from the bottom
        subprocess.run(["convert", str(full), "-crop", f"{width}x{h}+{x}+{height - y - h}", "+repage", str(path)],
                       check=True)
        full.unlink()
    else:
        full.rename(path)
    REPORT["screenshots"][name] = {"path": str(path), "rect": rect}
    return path


def check(name, condition, detail=""):
    REPORT["checks"].append({"name": name, "ok": bool(condition), "detail": str(detail)[:500]})
    if not condition:
        REPORT["failures"].append(f"{name}: {detail}")


# -- dumps for undo --------------------------------------------------------------------------------
def state():
    """The material's nodes, the compositor and what else the operators touch, comparable with ==."""
    scene = bpy.data.scenes["Scene"]
    sphere = bpy.data.objects["Sphere"]
    material = sphere.active_material
    return {
        "material": material.name if material else None,
        "material_tree": helpers.dump_tree(material.node_tree) if material else None,
        "material_custom": sorted(material.keys()) if material else None,
        "slots": [slot.material.name if slot.material else None for slot in sphere.material_slots],
        "compositing": helpers.dump_compositing(scene),
        "lights": {obj.name: sorted((k, obj.data[k]) for k in obj.data.keys() if k.startswith("shading_lab"))
                   for obj in scene.objects if obj.type == "LIGHT"},
        "active": bpy.context.view_layer.objects.active.name if bpy.context.view_layer.objects.active else None,
        "nodes_in_material": len(material.node_tree.nodes) if material else 0,
        "views": view_settings(),
    }


def view_settings():
    """{"screen/area index": use_compositor} of every 3D view of the file (screens are not undone)."""
    return {f"{screen.name}/{index}": space.shading.use_compositor
            for screen in bpy.data.screens for index, area in enumerate(screen.areas)
            for space in area.spaces if space.type == "VIEW_3D"}


def run_with_undo(label, kind, operator, expect, *, region_kind="WINDOW", **properties):
    """Run an operator in an editor's context, check it, undo (exact state back), redo."""
    before = state()
    with override(kind, region_kind):
        poll = operator.poll()
        # 'EXEC_DEFAULT', True: as a button does, with an undo step (Python calls push none)
        result = operator("EXEC_DEFAULT", True, **properties) if poll else {"POLL_FAILED"}
    after = state()
    check(f"{label}: ran", result == {"FINISHED"}, result)
    check(f"{label}: changed the data as expected", expect(before, after), "")
    with bpy.context.temp_override(window=window()):
        bpy.ops.ed.undo()
    undone = state()
    exact = undone == before
    REPORT["undo"][label] = exact
    check(f"{label}: undo restores the exact prior state", exact, _first_difference(before, undone))
    with bpy.context.temp_override(window=window()):
        bpy.ops.ed.redo()
    check(f"{label}: redo gives the state after it again", state() == after, _first_difference(after, state()))


def undo_push(message):
    with bpy.context.temp_override(window=window()):
        bpy.ops.ed.undo_push(message=message)


def _first_difference(a, b, path=""):
    if type(a) is not type(b):
        return f"{path}: {a!r} != {b!r}"
    if isinstance(a, dict):
        for key in sorted(set(a) | set(b), key=str):
            if a.get(key) != b.get(key):
                return _first_difference(a.get(key), b.get(key), f"{path}/{key}")
    elif a != b:
        return f"{path}: {str(a)[:200]} != {str(b)[:200]}"
    return ""


# -- the scene ---------------------------------------------------------------------------------------
def viewport_cycles(scene):
    """Rendered shading by Cycles on the CPU, 2 samples, full resolution, Standard view, no world."""
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.preview_samples = 2
    scene.cycles.use_preview_denoising = False
    scene.render.preview_pixel_size = "1"
    helpers.standard_view(scene)
    scene.world = None


def build_scene():
    bpy.context.preferences.view.show_splash = False
    scene = bpy.context.scene
    for obj in list(scene.objects):
        bpy.data.objects.remove(obj)
    viewport_cycles(scene)
    scene.view_settings.view_transform = "AgX"
    bpy.ops.mesh.primitive_uv_sphere_add(segments=48, ring_count=24, radius=1.0)
    sphere = bpy.context.object
    sphere.name = "Sphere"
    bpy.ops.object.shade_smooth()
    material = bpy.data.materials.new("My Material")  # the user's own material, to convert
    material.diffuse_color = (0.2, 0.4, 0.8, 1.0)
    principled = material.node_tree.nodes.get("Principled BSDF")
    principled.inputs["Base Color"].default_value = (0.2, 0.4, 0.8, 1.0)
    sphere.data.materials.append(material)
    helpers.add_light(scene, "POINT", name="Key Light", location=(3.0, -3.0, 3.0), energy=800.0)
    helpers.add_light(scene, "SUN", name="Fill Sun", rotation=(0.9, 0.0, -2.4), color=(0.6, 0.7, 1.0), energy=1.0)
    camera = helpers.add_camera(scene, (0.0, -6.0, 1.0), (1.45, 0.0, 0.0))
    camera.data.lens = 45
    bpy.context.view_layer.objects.active = sphere
    sphere.select_set(True)


def layout_screen():
    """Wider, taller Properties editor; the viewport shows the camera view, rendered."""
    win = window()
    props = area("PROPERTIES")
    outliner = area("OUTLINER")
    with bpy.context.temp_override(window=win, screen=win.screen):
        bpy.ops.screen.area_move(x=props.x - 1, y=props.y + props.height // 2, delta=-170)
        bpy.ops.screen.area_move(x=outliner.x + outliner.width // 2, y=outliner.y - 1, delta=outliner.height - 90)
    view = area("VIEW_3D")
    space = view.spaces[0]
    space.shading.type = "RENDERED"
    space.overlay.show_overlays = False
    space.show_gizmo = False
    space.region_3d.view_perspective = "CAMERA"
    with override("VIEW_3D"):
        bpy.ops.view3d.view_center_camera()


def properties_tab(context_name):
    space = area("PROPERTIES").spaces[0]
    space.context = context_name
    redraw()  # lay the tab out, so that it can scroll
    with override("PROPERTIES"):
        for _ in range(25):
            bpy.ops.view2d.scroll_up(page=True)  # Shading Lab's panels are at the top
    redraw()


def image_differs(a, b):
    result = subprocess.run(["compare", "-metric", "AE", str(a), str(b), "null:"], capture_output=True, text=True)
    changed = float(result.stderr.split()[0]) if result.stderr.split() else 0.0
    return changed


# -- the steps ----------------------------------------------------------------------------------------
def step_start():
    win = window()
    win.event_simulate(type="ESC", value="PRESS")  # close the splash
    win.event_simulate(type="ESC", value="RELEASE")
    extension_loader.add_checkout_repository()
    extension_loader.enable()
    build_scene()
    layout_screen()
    undo_push("Demo scene")
    properties_tab("MATERIAL")


def step_material_before():
    REPORT["empty_panel"] = str(screenshot("00-material-before", "PROPERTIES"))


def step_convert():
    ops = bpy.ops.shading_lab
    run_with_undo("Convert to Blinn-Phong", "PROPERTIES", ops.material_convert,
                  lambda b, a: a["nodes_in_material"] == b["nodes_in_material"] + 3
                  and "shading_lab_original" in a["material_custom"])
    properties_tab("MATERIAL")


def step_material_after():
    path = screenshot("01-material-panel", "PROPERTIES")
    check("Material panel drawn and differs from the panel before", image_differs(path, REPORT["empty_panel"]) > 1000)


def step_preset():
    import os

    operators = sys.modules[f"{extension_loader.PACKAGE}.addon.ui.operators"]
    preset = os.path.join(operators.PRESETS_ROOT, "presets", operators.PRESET_SUBDIR, "Plastic.py")
    run_with_undo("Preset Plastic", "PROPERTIES", bpy.ops.shading_lab.material_preset_apply,
                  lambda b, a: a["material_tree"] != b["material_tree"], filepath=preset,
                  menu_idname="SHADING_LAB_MT_material_presets")


def viewport_geometry():
    """What the viewport's camera view shows, for the test's closed-form highlight: the
    camera's world matrix, the key light's position and the sphere's centre and radius."""
    scene = bpy.context.scene
    sphere = bpy.data.objects["Sphere"]
    return {"camera": [list(row) for row in scene.camera.matrix_world],
            "key_light": list(bpy.data.objects["Key Light"].matrix_world.translation),
            "sphere_centre": list(sphere.matrix_world.translation), "sphere_radius": max(sphere.dimensions) / 2}


def step_viewport_before_move():
    REPORT["viewport_before"] = str(screenshot("02-viewport", "VIEW_3D"))
    REPORT["viewport_geometry_before"] = viewport_geometry()


def step_move_light():
    light = bpy.data.objects["Key Light"]
    light.location = (-3.0, -3.0, 2.0)
    undo_push("Move light")


def step_viewport_after_move():
    path = screenshot("03-viewport-light-moved", "VIEW_3D")
    REPORT["viewport_geometry_after"] = viewport_geometry()
    check("The material follows the moved light (the viewport changed)",
          image_differs(path, REPORT["viewport_before"]) > 500)


def step_light_panel():
    run_with_undo("Select Light", "PROPERTIES", bpy.ops.shading_lab.light_select,
                  lambda b, a: a["active"] == "Key Light", name="Key Light")
    run_with_undo("Set Classic Light Settings", "PROPERTIES", bpy.ops.shading_lab.light_classic_settings,
                  lambda b, a: dict(a["lights"]["Key Light"])["shading_lab_linear"] == 0.25,
                  intensity=1.5, constant=1.0, linear=0.25, quadratic=0.0)
    properties_tab("DATA")


def step_light_screenshot():
    screenshot("04-light-panel", "PROPERTIES")
    bpy.context.view_layer.objects.active = bpy.data.objects["Sphere"]
    undo_push("Select sphere")


def step_color_pass():
    properties_tab("RENDER")
    REPORT["render_before"] = str(screenshot("05-render-before", "PROPERTIES"))
    run_with_undo("Add Color Pass", "PROPERTIES", bpy.ops.shading_lab.color_pass_add,
                  lambda b, a: a["compositing"]["compositor"] is not None
                  and "shading_lab_color_pass" in a["compositing"]["custom"])


def step_deficiency():
    scene = bpy.context.scene
    before = state()
    scene.shading_lab_pass_settings.deficiency = "DEUTAN"  # what the panel's drop-down does
    undo_push("Deficiency")
    check("Deficiency set through the panel's property",
          "DEUTAN" in json.loads(scene["shading_lab_color_pass"])["settings"]["deficiency"])
    with bpy.context.temp_override(window=window()):
        bpy.ops.ed.undo()
    REPORT["undo"]["Deficiency"] = state() == before
    check("Deficiency: undo restores the exact prior state", state() == before, _first_difference(before, state()))
    with bpy.context.temp_override(window=window()):
        bpy.ops.ed.redo()
    scene = bpy.context.scene
    scene.shading_lab_pass_settings.use_compare = True
    undo_push("Compare")
    properties_tab("RENDER")


def step_render_screenshot():
    path = screenshot("06-color-pass-panel", "PROPERTIES")
    check("Render panel drawn and differs from the panel before", image_differs(path, REPORT["render_before"]) > 1000)


def step_compositor():
    view = area("VIEW_3D")
    view.ui_type = "CompositorNodeTree"
    space = view.spaces[0]
    space.show_region_ui = True


def sidebar_tab_steps(kind, label, clicks=24):
    """Steps that click down the sidebar's tab strip of the editor, as a person would, until
    Shading Lab's tab is shown (Region.active_panel_category is read-only), one click per
    tick, then check that it is shown."""
    clicked = [0]

    def step_sidebar_tab():
        sidebar = region(area(kind), "UI")
        if sidebar.active_panel_category == "Shading Lab":
            return
        win = window()
        x = sidebar.x + sidebar.width - 10
        y = sidebar.y + sidebar.height - 30 - 25 * clicked[0]
        clicked[0] += 1
        win.event_simulate(type="MOUSEMOVE", value="NOTHING", x=x, y=y)
        win.event_simulate(type="LEFTMOUSE", value="PRESS", x=x, y=y)
        win.event_simulate(type="LEFTMOUSE", value="RELEASE", x=x, y=y)

    def step_sidebar_check():
        sidebar = region(area(kind), "UI")
        check(f"{label} shows the Shading Lab tab", sidebar.active_panel_category == "Shading Lab",
              sidebar.active_panel_category)

    return [(step_sidebar_tab, 0.3)] * clicks + [(step_sidebar_check, 0.5)]


def step_compositor_screenshot():
    screenshot("07-compositor-sidebar", "NODE_EDITOR")


def step_compositor_add():
    run_with_undo("Add menu: Color Pass", "NODE_EDITOR", bpy.ops.shading_lab.node_group_add,
                  lambda b, a: len(a["compositing"]["compositor"]["nodes"]) ==
                  len(b["compositing"]["compositor"]["nodes"]) + 1, group="COLOR_PASS")


def step_shader_editor():
    view = area("NODE_EDITOR")
    view.ui_type = "ShaderNodeTree"
    view.spaces[0].show_region_ui = False


def step_view_all():
    with override("NODE_EDITOR"):
        bpy.ops.node.view_all()


def step_add_menu_open():
    a = area("NODE_EDITOR")
    win = window()
    x, y = a.x + a.width // 3, a.y + a.height * 2 // 3
    win.event_simulate(type="MOUSEMOVE", value="NOTHING", x=x, y=y)


def step_add_menu_call():
    with override("NODE_EDITOR"):  # what Shift+A runs
        bpy.ops.wm.call_menu(name="NODE_MT_add")


def step_add_menu_search():
    screenshot("08-add-menu", "NODE_EDITOR")
    win = window()
    for char in "shading lab":
        kind = "SPACE" if char == " " else char.upper()
        win.event_simulate(type=kind, value="PRESS", unicode=char)
        win.event_simulate(type=kind, value="RELEASE")


def step_add_menu_screenshot():
    screenshot("09-add-menu-search", "NODE_EDITOR")
    win = window()
    win.event_simulate(type="ESC", value="PRESS")
    win.event_simulate(type="ESC", value="RELEASE")


def step_shader_add():
    undo_push("Menu closed")
    for group in ("SRGB_ENCODE", "BLINN_PHONG"):
        run_with_undo(f"Add menu: {group}", "NODE_EDITOR", bpy.ops.shading_lab.node_group_add,
                      lambda b, a: a["nodes_in_material"] == b["nodes_in_material"] + 1, group=group)


def step_switch_back():
    area("NODE_EDITOR").ui_type = "VIEW_3D"
    properties_tab("MATERIAL")
    # the Add-menu nodes above are part of the user's edit; take them out before switching back
    with bpy.context.temp_override(window=window()):
        bpy.ops.ed.undo()
        bpy.ops.ed.undo()
    run_with_undo("Switch Back to Original", "PROPERTIES", bpy.ops.shading_lab.material_restore,
                  lambda b, a: "shading_lab_original" not in a["material_custom"])
    run_with_undo("Remove Color Pass", "PROPERTIES", bpy.ops.shading_lab.color_pass_remove,
                  lambda b, a: "shading_lab_color_pass" not in a["compositing"]["custom"])
    properties_tab("MATERIAL")


def step_put_back_screenshot():
    screenshot("12-put-back", "PROPERTIES")


def step_new_material():
    run_with_undo("New Blinn-Phong Material", "PROPERTIES", bpy.ops.shading_lab.material_new,
                  lambda b, a: a["material"] != b["material"])
    properties_tab("MATERIAL")


def step_new_material_screenshot():
    screenshot("10-new-material-panel", "PROPERTIES")
    screenshot("11-window")

# -- the colour pass live in the viewport -------------------------------------------------------------
DEUTAN_RED = (0.8, 0.0, 0.0253)
DEUTAN_GREEN = (0.0, 0.3311, 0.0)
"""Emission colours the test expects to read as one olive for DEUTAN (tests/test_gui.py)."""
OWN_VIEW_SETTINGS = ("CAMERA", "ALWAYS", "DISABLED")
"""The other 3D views' own settings, cycled over them (the shown view's own: DISABLED)."""


def view_3d():
    return area("VIEW_3D").spaces[0]


def viewport_rect(kind="WINDOW"):
    r = region(area("VIEW_3D"), kind)
    return (r.x, r.y, r.width, r.height)


def step_cvd_scene():
    """A new scene in the window: a red strip above a green one, both emissive, across the
    camera's view with the background above and below them (Standard view, no dither: the
    viewport shows the codes of the values)."""
    import importlib

    api = importlib.import_module(f"{extension_loader.PACKAGE}.api")
    scene = bpy.data.scenes.new("Color Vision")
    window().scene = scene
    viewport_cycles(scene)
    scene.render.dither_intensity = 0.0
    for name, colour, height in (("Red", DEUTAN_RED, 0.25), ("Green", DEUTAN_GREEN, -0.25)):
        material, tree = helpers.new_material(name)
        emission = tree.nodes.new("ShaderNodeEmission")
        emission.inputs["Color"].default_value = (*colour, 1.0)
        tree.links.new(emission.outputs[0], tree.nodes.new("ShaderNodeOutputMaterial").inputs["Surface"])
        strip = helpers.add_plane(scene, material, location=(0.0, 0.0, height), size=1.0, name=name)
        strip.rotation_euler = (1.5708, 0.0, 0.0)
        strip.scale = (8.0, 0.5, 1.0)
    helpers.add_camera(scene, (0.0, -6.0, 0.0), (1.5708, 0.0, 0.0), ortho_scale=3.0)
    # an object with a Blinn-Phong material, out of the camera's view, for the sidebar's Material panel
    sphere = helpers.add_sphere(scene, api.blinn_phong_material("Lecture Plastic", scene=scene),
                                location=(20.0, 0.0, 0.0), name="Lecture Sphere")
    scene.view_layers[0].objects.active = sphere
    for number, space in enumerate(space for screen in bpy.data.screens for a in screen.areas
                                   for space in a.spaces if space.type == "VIEW_3D"):
        space.shading.use_compositor = OWN_VIEW_SETTINGS[number % len(OWN_VIEW_SETTINGS)]
    space = view_3d()
    space.shading.use_compositor = "DISABLED"
    space.shading.type = "RENDERED"
    space.region_3d.view_perspective = "CAMERA"
    with override("VIEW_3D"):
        bpy.ops.view3d.view_center_camera()
    undo_push("Color vision scene")
    REPORT["views_before"] = view_settings()
    REPORT["deutan_colours"] = {"red": DEUTAN_RED, "green": DEUTAN_GREEN}


def step_cvd_original():
    REPORT["viewport_original"] = str(screenshot("13-viewport-original", rect=viewport_rect()))
    screenshot("13-viewport-header", rect=viewport_rect("HEADER"))


def step_cvd_add():
    run_with_undo("Add Color Pass (viewport)", "PROPERTIES", bpy.ops.shading_lab.color_pass_add,
                  lambda b, a: set(a["views"].values()) == {"ALWAYS"} and a["views"] != b["views"])
    settings = bpy.context.scene.shading_lab_pass_settings
    settings.deficiency = "DEUTAN"
    settings.use_compare = True
    undo_push("Deuteranopia, split")
    check("Add Color Pass shows it in every 3D view", set(view_settings().values()) == {"ALWAYS"}, view_settings())


def step_cvd_live():
    screenshot("14-viewport-pass-live", rect=viewport_rect())
    screenshot("14-viewport-pass-live-window")


def step_cvd_regions():
    """The 3D view's regions as the live shot shows them: {type: (x, y, width, height)}, y from
    the bottom of the window (the test finds the toolbar's rectangle in the shot from them)."""
    REPORT["viewport_regions"] = {r.type: (r.x, r.y, r.width, r.height) for r in area("VIEW_3D").regions}
    REPORT["viewport_toolbar_shown"] = view_3d().show_region_toolbar
    render = bpy.context.scene.render
    REPORT["camera_resolution"] = (render.resolution_x, render.resolution_y)


def step_cvd_toolbar_hidden():
    view_3d().show_region_toolbar = False  # View > Toolbar (T): the shot without it shows what it covers


def step_cvd_toolbar_hidden_shot():
    screenshot("14-viewport-pass-live-no-toolbar", rect=viewport_rect())
    view_3d().show_region_toolbar = True


def step_cvd_material_preview():
    view_3d().shading.type = "MATERIAL"


def step_cvd_material_preview_shot():
    screenshot("14-viewport-material-preview", rect=viewport_rect())
    view_3d().shading.type = "RENDERED"


def step_cvd_hide():
    bpy.context.scene.shading_lab_pass_settings.show_in_viewport = False  # the panel's switch
    undo_push("Show in Viewport off")
    check("Show in Viewport off puts every 3D view back", view_settings() == REPORT["views_before"],
          _first_difference(REPORT["views_before"], view_settings()))


def step_cvd_hidden():
    screenshot("15-viewport-pass-hidden", rect=viewport_rect())
    screenshot("16-viewport-header-note", rect=viewport_rect("HEADER"))
    viewport = sys.modules[f"{extension_loader.PACKAGE}.addon.scene.viewport"]
    REPORT["header_note"] = viewport.hidden_reason(bpy.context.scene, view_3d())


def step_cvd_show_here():
    run_with_undo("Show Color Pass in This View", "VIEW_3D", bpy.ops.shading_lab.viewport_show,
                  lambda b, a: a["views"] == {**b["views"], shown_view_key(): "ALWAYS"})
    view_3d().show_region_ui = True


def shown_view_key():
    screen = window().screen
    return f"{screen.name}/{list(screen.areas).index(area('VIEW_3D'))}"


def step_cvd_sidebar_screenshot():
    screenshot("17-viewport-sidebar", "VIEW_3D")
    view_3d().show_region_ui = False


def step_cvd_remove():
    run_with_undo("Remove Color Pass (viewport)", "PROPERTIES", bpy.ops.shading_lab.color_pass_remove,
                  lambda b, a: a["views"] == REPORT["views_before"])


def step_cvd_removed():
    screenshot("18-viewport-removed", rect=viewport_rect())


CVD_STEPS = [
    (step_cvd_scene, 10.0), (step_cvd_original, 0.5), (step_cvd_add, 10.0), (step_cvd_live, 0.5),
    (step_cvd_regions, 0.1), (step_cvd_toolbar_hidden, 4.0), (step_cvd_toolbar_hidden_shot, 0.5),
    (step_cvd_material_preview, 30.0), (step_cvd_material_preview_shot, 8.0),
    (step_cvd_hide, 8.0), (step_cvd_hidden, 0.5), (step_cvd_show_here, 1.0),
    *sidebar_tab_steps("VIEW_3D", "3D view sidebar"), (step_cvd_sidebar_screenshot, 0.5),
    (step_cvd_remove, 8.0), (step_cvd_removed, 0.5),
]


STEPS = [
    (step_start, 1.0), (step_material_before, 8.0), (step_convert, 0.5), (step_material_after, 0.5),
    (step_preset, 0.5), (step_viewport_before_move, 8.0), (step_move_light, 0.5),
    (step_viewport_after_move, 6.0), (step_light_panel, 0.5), (step_light_screenshot, 0.5),
    (step_color_pass, 0.5), (step_deficiency, 0.5), (step_render_screenshot, 0.5), (step_compositor, 0.5), (step_view_all, 0.5), *sidebar_tab_steps("NODE_EDITOR", "Compositor sidebar"),
    (step_compositor_screenshot, 0.5), (step_compositor_add, 0.5), (step_shader_editor, 0.5),
    (step_view_all, 0.5), (step_add_menu_open, 0.5), (step_add_menu_call, 0.5), (step_add_menu_search, 0.5), (step_add_menu_screenshot, 0.5),
    (step_shader_add, 0.5), (step_switch_back, 0.5), (step_put_back_screenshot, 0.5), (step_new_material, 0.5),
    (step_new_material_screenshot, 0.5), *CVD_STEPS,
]
# -- the legibility check: progress, Apply, Ctrl+Z ----------------------------------------------------
LEGIBILITY_COLOURS = {"Orange": (0.9, 0.5, 0.05), "Green": (0.36, 0.67, 0.05)}
"""Rendered colours a protan and a deutan viewer confuse (tests/test_legibility.py's pair)."""
LEGIBILITY_AMBIENT = (0.02, 0.02, 0.0)  # ka of the Blinn-Phong planes (Ia = 1); their kd adds the rest
LEGIBILITY = {"progress": [], "checks": 0}


def legibility_ui():
    return sys.modules[f"{extension_loader.PACKAGE}.addon.ui.legibility_ui"]


def legibility_diffuse():
    """{material: its Blinn-Phong Diffuse} of the legibility scene's two planes, exactly."""
    return {f"{name} BP": list(bpy.data.materials[f"{name} BP"].node_tree.nodes["Blinn-Phong"]
                               .inputs["Diffuse"].default_value) for name in LEGIBILITY_COLOURS}


def legibility_trees():
    return {name: helpers.dump_tree(bpy.data.materials[name].node_tree) for name in legibility_diffuse()}


def step_legibility_scene():
    """A new scene: an orange and a green Blinn-Phong plane side by side under a sun, seen from
    above by an orthographic camera (Cycles, Standard view), and the Render tab shown."""
    import importlib
    import math

    api = importlib.import_module(f"{extension_loader.PACKAGE}.api")
    scene = bpy.data.scenes.new("Legibility")
    window().scene = scene
    helpers.exact_cycles(scene, 96, 48)
    helpers.add_camera(scene, (0.0, 0.0, 5.0), ortho_scale=4.0)
    sun = helpers.add_light(scene, "SUN", name="Legibility Sun", location=(0.0, 0.0, 3.0), energy=math.pi)
    api.set_classic_light(sun, intensity=1.0)
    for x, (name, rgb) in zip((-1.0, 1.0), LEGIBILITY_COLOURS.items()):
        diffuse = tuple(value - ambient for value, ambient in zip(rgb, LEGIBILITY_AMBIENT))
        material = api.blinn_phong_material(f"{name} BP", scene=scene, ambient=LEGIBILITY_AMBIENT,
                                            diffuse=diffuse, specular=(0.0, 0.0, 0.0))
        helpers.add_plane(scene, material, location=(x, 0.0, 0.0), size=2.0, name=f"{name} plane")
    undo_push("Legibility scene")
    properties_tab("RENDER")
    REPORT["legibility_before"] = str(screenshot("30-legibility-before", "PROPERTIES"))


def step_legibility_check():
    """Check Legibility as its button runs it (INVOKE_DEFAULT: the modal check, a step a tick)."""
    LEGIBILITY["checks"] += 1
    LEGIBILITY["progress"].append([])
    with override("PROPERTIES"):
        result = bpy.ops.shading_lab.legibility_check("INVOKE_DEFAULT")
    check(f"Check Legibility {LEGIBILITY['checks']}: runs as a modal operator", result == {"RUNNING_MODAL"}, result)


def step_legibility_watch():
    """While the check runs: what the panel's bar says now (one sample a tick); the first
    sample of the first check also taken as a screenshot."""
    scene = bpy.context.scene
    progress = legibility_ui().PROGRESS.get(scene.name_full)
    if progress is None:
        return
    samples = LEGIBILITY["progress"][-1]
    if not samples or samples[-1] != list(progress):
        samples.append(list(progress))
    if LEGIBILITY["checks"] == 1 and "30-legibility-running" not in REPORT["screenshots"]:
        screenshot("30-legibility-running", "PROPERTIES")
        REPORT["legibility_running_progress"] = list(progress)


def step_legibility_result():
    scene = bpy.context.scene
    result = legibility_ui().RESULTS.get(scene.name_full)
    check("Check Legibility 1: finished, the bar gone", result is not None
          and scene.name_full not in legibility_ui().PROGRESS, legibility_ui().PROGRESS)
    (fix,) = result["fixes"]
    REPORT["legibility_fix"] = fix
    check("Check Legibility 1: the pair is confusable and its fix goes to a Blinn-Phong Diffuse",
          result["confusable"] and fix["apply"] is not None and fix["apply"]["input"] == "Diffuse", fix)
    path = screenshot("30-legibility-panel", "PROPERTIES")
    REPORT["legibility_changed_pixels"] = image_differs(path, REPORT["legibility_before"])


def step_legibility_apply():
    fix = REPORT["legibility_fix"]
    LEGIBILITY["before"] = (legibility_diffuse(), legibility_trees())
    with override("PROPERTIES"):
        poll = bpy.ops.shading_lab.legibility_apply.poll()
        # as the button runs it: with an undo step
        result = bpy.ops.shading_lab.legibility_apply("EXEC_DEFAULT", True, a=fix["a"], b=fix["b"]) \
            if poll else {"POLL_FAILED"}
    check("Apply Fix: ran", result == {"FINISHED"}, result)
    LEGIBILITY["after"] = (legibility_diffuse(), legibility_trees())
    material = fix["apply"]["material"]
    check("Apply Fix: the Diffuse is the fix's value", LEGIBILITY["after"][0][material][:3] == fix["apply"]["to"],
          (LEGIBILITY["after"][0][material], fix["apply"]["to"]))


def step_legibility_applied_screenshot():
    screenshot("30-legibility-applied", "PROPERTIES")
    press_keys("Z", ctrl=True)  # Ctrl+Z, as a person undoes


def press_keys(key, **modifiers):
    a = area("PROPERTIES")
    win = window()
    x, y = a.x + a.width // 2, a.y + a.height // 2
    win.event_simulate(type="MOUSEMOVE", value="NOTHING", x=x, y=y)
    win.event_simulate(type=key, value="PRESS", **modifiers)
    win.event_simulate(type=key, value="RELEASE", **modifiers)


def step_legibility_undone():
    undone = (legibility_diffuse(), legibility_trees())
    exact = undone == LEGIBILITY["before"]
    REPORT["undo"]["Apply Fix (legibility)"] = exact
    REPORT["legibility_undo"] = {"before": LEGIBILITY["before"][0], "applied": LEGIBILITY["after"][0],
                                 "undone": undone[0]}
    check("Apply Fix: Ctrl+Z puts the materials back exactly", exact,
          _first_difference(LEGIBILITY["before"], undone))
    press_keys("Z", ctrl=True, shift=True)  # Ctrl+Shift+Z: redo


def step_legibility_redone():
    redone = (legibility_diffuse(), legibility_trees())
    REPORT["legibility_undo"]["redone"] = redone[0]
    check("Apply Fix: Ctrl+Shift+Z applies it again", redone == LEGIBILITY["after"],
          _first_difference(LEGIBILITY["after"], redone))


def step_legibility_recheck_result():
    result = legibility_ui().RESULTS.get(bpy.context.scene.name_full)
    REPORT["legibility_recheck"] = {"confusable": result["confusable"], "fixes": result["fixes"]}
    check("Check Legibility after Apply: no pair is confusable", result["confusable"] is False, result["pairs"])
    REPORT["legibility_progress"] = LEGIBILITY["progress"]
    screenshot("30-legibility-passes", "PROPERTIES")


def step_legibility_check_then_escape():
    """Check Legibility again, and Esc at once (before its render): the check stops."""
    scene = bpy.context.scene
    LEGIBILITY["kept_result"] = legibility_ui().RESULTS.get(scene.name_full)
    LEGIBILITY["render_settings"] = helpers.dump_rna(scene.render)
    with override("PROPERTIES"):
        result = bpy.ops.shading_lab.legibility_check("INVOKE_DEFAULT")
    check("Check Legibility 3: runs as a modal operator", result == {"RUNNING_MODAL"}, result)
    press_keys("ESC")


def step_legibility_escaped():
    scene = bpy.context.scene
    stopped = scene.name_full not in legibility_ui().PROGRESS
    kept = legibility_ui().RESULTS.get(scene.name_full) is LEGIBILITY["kept_result"]
    settings = helpers.dump_rna(scene.render) == LEGIBILITY["render_settings"]
    REPORT["legibility_escaped"] = {"stopped": stopped, "result kept": kept, "render settings": settings}
    check("Esc stops Check Legibility: the bar gone, the last result kept, the render settings as they were",
          stopped and kept and settings, REPORT["legibility_escaped"])


LEGIBILITY_WATCH = [(step_legibility_watch, 0.02)] * 400
"""Samples of the running check's bar, for about as long as a check takes here (an unused
sample returns at once)."""
LEGIBILITY_STEPS = [
    (step_legibility_scene, 1.0), (step_legibility_check, 0.0), *LEGIBILITY_WATCH, (step_legibility_result, 0.5),
    (step_legibility_apply, 0.5), (step_legibility_applied_screenshot, 1.0), (step_legibility_undone, 1.0),
    (step_legibility_redone, 0.5), (step_legibility_check, 0.0), *LEGIBILITY_WATCH,
    (step_legibility_recheck_result, 0.5), (step_legibility_check_then_escape, 2.0), (step_legibility_escaped, 0.5),
]
STEPS += LEGIBILITY_STEPS


_next = [0]


def write_report():
    (OUT / "report.json").write_text(json.dumps(REPORT, indent=1))


def tick():
    """Run the next step; the wait after it lets Blender redraw (and the viewport render)."""
    if _next[0] >= len(STEPS):
        REPORT["done"] = True
        write_report()
        bpy.ops.wm.quit_blender()
        return None
    function, wait = STEPS[_next[0]]
    _next[0] += 1
    start = time.perf_counter()
    try:
        function()
        REPORT["steps"].append({"step": function.__name__, "seconds": round(time.perf_counter() - start, 2)})
    except Exception:
        REPORT["failures"].append(f"{function.__name__} raised:\n{traceback.format_exc()}")
        write_report()
        bpy.ops.wm.quit_blender()
        return None
    write_report()
    return wait


bpy.app.timers.register(tick, first_interval=2.0)
