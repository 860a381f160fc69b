"""Shading Lab's UI in the real Blender GUI: panels, Add menu, operators, undo, screenshots.

Runs on the Blender 5.2 binary only (the bpy modules of 4.5 and 5.0 have no GUI). The 5.2
suite already runs inside the sid chroot's Blender; this test starts Xvfb there and a second,
windowed Blender with tests/gui/drive_ui.py, which drives the UI and writes out/ui/*.png and
out/ui/report.json; the test asserts that report. On the bpy modules the same file holds
`test_gui_is_run_by_make_test`, which fails if `make test` stopped running the 5.2 suite (so
the GUI cannot silently drop out of CI); nothing is skipped.

The screenshots are checked by their pixels: colour swatches against the sRGB codes of the
values they show, sliders and selected buttons (Blender's default theme colours) by how far
they are filled, the viewport's highlight against where the lecture's model puts it before and
after the light moves, and the panel after Switch Back and Remove against the panel before.
"""

import importlib
import json
import math
import os
import pathlib
import shutil
import subprocess
import time

import bpy
import numpy as np
import pytest
from conftest import PACKAGE
from scratch import scratch_dir

ROOT = pathlib.Path(__file__).resolve().parents[1]
OUT = ROOT / "out" / "ui"
IS_BINARY = bool(bpy.app.binary_path)
cvd = importlib.import_module(f"{PACKAGE}.addon.maths.cvd")
DIVIDER_CODES = importlib.import_module(f"{PACKAGE}.node_groups.color_pass").DIVIDER_CODES
split_labels = importlib.import_module(f"{PACKAGE}.addon.maths.split_labels")
SCREENSHOTS = ("00-material-before", "01-material-panel", "02-viewport", "03-viewport-light-moved",
               "04-light-panel", "06-color-pass-panel", "07-compositor-sidebar", "09-add-menu-search",
               "10-new-material-panel", "14-viewport-pass-live-window", "17-viewport-sidebar")
OPERATORS_UNDONE = ("Convert to Blinn-Phong", "Preset Plastic", "Select Light", "Set Classic Light Settings",
                    "Add Color Pass", "Deficiency", "Add menu: Color Pass", "Add menu: SRGB_ENCODE",
                    "Add menu: BLINN_PHONG", "Switch Back to Original", "Remove Color Pass",
                    "New Blinn-Phong Material", "Add Color Pass (viewport)", "Show Color Pass in This View",
                    "Remove Color Pass (viewport)")


GUI_RUN_SECONDS = 900
"""The windowed run's limit. Measured on two cores shared with other runs (load average 20):
about 690 s, 155 s of it the legibility steps; 400 s ran out before them."""


def _free_display():
    for number in range(91, 120):
        if not os.path.exists(f"/tmp/.X11-unix/X{number}") and not os.path.exists(f"/tmp/.X{number}-lock"):
            return number
    raise RuntimeError("no free X display number")


@pytest.fixture(scope="module")
def gui_report():
    if OUT.exists():
        shutil.rmtree(OUT)
    OUT.mkdir(parents=True)
    display = _free_display()
    xvfb = subprocess.Popen(["Xvfb", f":{display}", "-screen", "0", "1600x1200x24", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        for _ in range(50):
            if os.path.exists(f"/tmp/.X11-unix/X{display}"):
                break
            time.sleep(0.1)
        env = dict(os.environ, DISPLAY=f":{display}",
                   BLENDER_USER_RESOURCES=scratch_dir("shading-lab-gui-user-"))
        command = [bpy.app.binary_path, "--factory-startup", "--enable-event-simulate", "--python-use-system-env",
                   "--python", str(ROOT / "tests" / "gui" / "drive_ui.py"), "--", str(OUT)]
        result = subprocess.run(command, capture_output=True, text=True, timeout=GUI_RUN_SECONDS, env=env)
        (OUT / "blender.log").write_text(result.stdout + result.stderr)
    finally:
        xvfb.terminate()
        xvfb.wait(timeout=10)
    report_path = OUT / "report.json"
    assert report_path.exists(), f"the GUI script wrote no report:\n{result.stdout[-3000:]}\n{result.stderr[-3000:]}"
    return json.loads(report_path.read_text())


# Only the binary has a GUI: on the bpy modules these are not defined (not skipped).
if IS_BINARY:
    def test_gui_drives_every_panel_and_operator(gui_report):
        assert gui_report["done"], gui_report["failures"]
        assert gui_report["failures"] == [], "\n".join(gui_report["failures"])
        assert all(check["ok"] for check in gui_report["checks"])


    def test_gui_undo_restores_exactly_after_every_operator(gui_report):
        assert set(OPERATORS_UNDONE) <= set(gui_report["undo"]), sorted(gui_report["undo"])
        assert all(gui_report["undo"].values()), gui_report["undo"]


    def test_gui_screenshots_are_kept(gui_report):
        """Every screenshot the README shows was written (04 and 09 are text: what they show
        is checked through the data in the report, not their pixels)."""
        assert set(gui_report["screenshots"]) >= set(SCREENSHOTS)
        for name in SCREENSHOTS:
            assert screenshot_codes(name).shape[0] > 200, name


    def test_gui_material_panels_show_the_material_values(gui_report):
        """The user's Principled material before converting; after Convert the coefficients
        carried from it, for a New Blinn-Phong material the API's defaults; both with the three
        terms on, Blinn-Phong and Classic units selected."""
        before = screenshot_codes("00-material-before")
        assert any(np.abs(np.array(colour) - srgb_codes(USER_BASE_COLOR)).max() <= TOLERANCE_SWATCH_CODES
                   for colour in swatch_colours(before)), swatch_colours(before)
        for name, coefficients in (("01-material-panel", CONVERTED_COEFFICIENTS),
                                   ("10-new-material-panel", DEFAULT_COEFFICIENTS)):
            codes = screenshot_codes(name)
            colours = swatch_colours(codes)
            expected = [srgb_codes(value) for value in coefficients]
            assert contains_in_order(colours, expected), (name, colours)
            fills = widget_fills(codes)[-3:]  # Terms, Specular Model, Light Units: the panel's last rows
            assert np.abs(np.array(fills) - (1.0, 0.5, 0.5)).max() <= TOLERANCE_FILL, (name, fills)


    def test_gui_viewport_highlight_follows_the_moved_light(gui_report):
        """The key light's highlight where the lecture's model puts it (n = h on the sphere),
        before and after the light moves; the sphere itself stays where it was."""
        before, after = (screenshot_codes(name) for name in ("02-viewport", "03-viewport-light-moved"))
        sphere = red_sphere(before)
        assert np.mean(sphere ^ red_sphere(after)) < SHARE_SILHOUETTE_CHANGED
        rows, columns = np.nonzero(sphere)
        centre = np.array([(columns.min() + columns.max() + 1) / 2, (rows.min() + rows.max() + 1) / 2])
        radius = (columns.max() - columns.min() + rows.max() - rows.min() + 2) / 4
        whiteness = after.min(axis=-1) - before.min(axis=-1)  # a highlight adds white
        for sign, key in ((-1, "viewport_geometry_before"), (1, "viewport_geometry_after")):
            change = sign * whiteness
            highlight = sphere & (change > change[sphere].max() / 2)
            rows, columns = np.nonzero(highlight)
            measured = np.array([(columns.mean() - centre[0]) / radius, (centre[1] - rows.mean()) / radius])
            expected = highlight_on_image(gui_report[key])
            assert np.abs(measured - expected).max() <= TOLERANCE_HIGHLIGHT_RADII, (key, measured, expected)


    def test_gui_color_pass_panels_show_its_settings(gui_report):
        """Before the pass: no slider on the Render tab; with it, in the Render tab and the
        compositor's sidebar: Severity full (Deuteranopia at 1.0), Split Position at 0.5."""
        assert widget_fills(screenshot_codes("05-render-before")) == []
        for name in ("06-color-pass-panel", "07-compositor-sidebar"):
            fills = widget_fills(screenshot_codes(name))[-2:]  # the lowest: the pass's two sliders
            assert np.abs(np.array(fills) - (1.0, 0.5)).max() <= TOLERANCE_FILL, (name, fills)


    def test_gui_put_back_panel_equals_the_panel_before(gui_report):
        """After Switch Back to Original and Remove Color Pass the Material tab is the one
        before Convert, pixel for pixel, but for the material's preview icon (re-rendered)."""
        before, put_back = (screenshot_codes(name) for name in ("00-material-before", "12-put-back"))
        assert before.shape == put_back.shape
        rows, columns = np.nonzero(np.any(before != put_back, axis=-1))
        if len(rows):
            assert rows.max() - rows.min() < ICON_PIXELS and columns.max() - columns.min() < ICON_PIXELS, (
                rows.min(), rows.max(), columns.min(), columns.max())


    def test_gui_viewport_shows_the_pass_live_deutan_olive_right_of_the_split(gui_report):
        """The viewport (Cycles, Rendered, camera view) with the pass added from the UI
        (Show in Viewport on by default), Deuteranopia and the split at 0.5: left of the split
        the strips' own colours, right of it both strips one olive, the sRGB codes of the deutan
        model (addon/maths/cvd.py, Viénot 1999) of their colours under the Standard view (the
        scene's own here, so no view transform comes first). The red and green have equal
        luminance for a deuteranope, whose luminance is carried by the L cones (and S): they
        differ only in M-cone response, so the model shows them alike (as Rec.709 luminance
        twins, red (0.8, 0, 0) and green (0, 0.238, 0), its olives differ by 19 codes)."""
        original, live = (screenshot_codes(name) for name in ("13-viewport-original", "14-viewport-pass-live"))
        colours = gui_report["deutan_colours"]
        strips = strip_masks(original, colours)
        frame = camera_frame(strips)
        split = (frame[2] + frame[3]) / 2  # the compositor's split at 0.5 of the camera frame
        columns = np.arange(original.shape[1])
        left, right = columns < split - SPLIT_MARGIN, columns > split + SPLIT_MARGIN
        olives = [srgb_codes(np.clip(cvd.simulate_linear(np.array(colours[name]), "DEUTAN"), 0.0, 1.0))
                  for name in ("red", "green")]
        assert np.array_equal(olives[0], olives[1]), olives  # the model: one olive
        for name, mask in strips.items():
            assert mask[:, left].sum() > STRIP_MIN_PIXELS and mask[:, right].sum() > STRIP_MIN_PIXELS, name
            own = np.abs(live[mask & left] - srgb_codes(colours[name])).max()
            olive = np.abs(live[mask & right] - olives[0]).max()
            assert own <= TOLERANCE_VIEWPORT_CODES and olive <= TOLERANCE_VIEWPORT_CODES, (name, own, olive)


    def test_gui_viewport_shows_the_split_divider_and_labels(gui_report):
        """The live viewport's split: through the strips, the divider's dark column and, right
        of it, its light one (node_groups/color_pass.DIVIDER_CODES), at the split; below the
        strips, in the frame's bottom band, the labels' white ink left and right of the split
        (the Add button turns Split Labels on), which the viewport without the pass has not."""
        original, live = (screenshot_codes(name) for name in ("13-viewport-original", "14-viewport-pass-live"))
        strips = strip_masks(original, gui_report["deutan_colours"])
        top, bottom, first, last = camera_frame(strips)
        rows = strips["red"].any(axis=1) | strips["green"].any(axis=1)
        dark, light = DIVIDER_CODES
        darks = [column for column in range(first, last - 1) if np.all(np.abs(live[rows, column] - dark)
                 <= TOLERANCE_VIEWPORT_CODES) and np.all(np.abs(live[rows, column + 1] - light) <= TOLERANCE_VIEWPORT_CODES)]
        split = (first + last) / 2
        assert len(darks) == 1 and abs(darks[0] + 1 - split) <= SPLIT_MARGIN, (darks, split)
        for side in (slice(first, darks[0]), slice(darks[0] + 2, last)):
            white = [np.all(codes[bottom:, side] == 255, axis=-1) for codes in (live, original)]
            ink = (white[0] & ~white[1]).sum()
            assert ink > LABEL_MIN_INK_PIXELS, (side, ink)


    def test_gui_viewport_split_labels_are_in_full_view_clear_of_the_toolbar(gui_report):
        """In the default layout (the toolbar shown, drawn over the view's top left) both labels
        are in full view: at the camera frame's bottom corners the live shot's pixels are the
        labels' bitmaps (addon/maths/split_labels.label_image of the UI's words, scaled by the
        font scale of the frame's width), white ink and black outline to the code. What the
        toolbar covers (the pixels the shot with it shows differently from the shot without it,
        View > Toolbar off, all inside its region's rectangle, read from the regions' sizes, or in
        the headers, whose tool settings show the active tool while the toolbar is off) misses
        the left label's rectangle, though it reaches into the frame's top-left corner, where
        the labels used to be drawn. (The region itself is the view's full height and mostly
        transparent: its rectangle alone says nothing.)"""
        original, live = (screenshot_codes(name) for name in ("13-viewport-original", "14-viewport-pass-live"))
        top, bottom, first, last = camera_frame(strip_masks(original, gui_report["deutan_colours"]))
        left_edge, right_edge = first - FRAME_EDGE, last + FRAME_EDGE  # the strips span the frame's width
        width = right_edge - left_edge
        resolution_x, resolution_y = gui_report["camera_resolution"]
        frame_top = (top + bottom) / 2 - width * resolution_y / resolution_x / 2  # the strips straddle its middle
        frame_bottom = frame_top + width * resolution_y / resolution_x
        scale = split_labels.font_scale(width)
        labels = [split_labels.label_image(text) for text in SPLIT_LABEL_TEXTS]
        margin = split_labels.MARGIN * scale
        height = labels[0].shape[0] * scale
        lefts = (left_edge + margin, right_edge - margin - labels[1].shape[1] * scale)
        boxes = [label_in_shot(live, label, scale, left, round(frame_bottom) - margin - height)
                 for label, left in zip(labels, lefts)]
        assert None not in boxes, (boxes, lefts, frame_bottom, scale)
        assert gui_report["viewport_toolbar_shown"]
        changed = np.any(live != screenshot_codes("14-viewport-pass-live-no-toolbar"), axis=-1)
        covered, outside = np.zeros_like(changed), changed.copy()
        for kind in ("TOOLS", "HEADER", "TOOL_HEADER"):
            left, top_row, right, bottom_row = region_in_shot(gui_report["viewport_regions"], kind)
            outside[top_row:bottom_row, left:right] = False
            if kind == "TOOLS":
                covered[top_row:bottom_row, left:right] = changed[top_row:bottom_row, left:right]
        assert covered.any() and not outside.any(), (covered.sum(), np.argwhere(outside)[:5].tolist())
        label_left, label_top, label_right, label_bottom = boxes[0]
        assert not covered[label_top:label_bottom, label_left:label_right].any()
        top_left = round(frame_top) + margin
        assert covered[top_left:top_left + height, lefts[0]:lefts[0] + labels[0].shape[1] * scale].any(), (
            "the toolbar reaches into the frame's top-left corner")


    def test_gui_viewport_material_preview_keeps_its_background_right_of_the_split(gui_report):
        """Material Preview draws its background transparent; the pass keeps the alpha (it
        used to make it opaque black): the background above the strips is the same right of
        the split, where the pass processes it, as left of it, and not black."""
        original = screenshot_codes("13-viewport-original")
        top, _bottom, first, last = camera_frame(strip_masks(original, gui_report["deutan_colours"]))
        codes = screenshot_codes("14-viewport-material-preview")
        band = codes[top - BACKGROUND_GAP - BACKGROUND_ROWS:top - BACKGROUND_GAP]
        split, inset = (first + last) / 2, (last - first) // 10  # inset: clear of the toolbar
        columns = np.arange(codes.shape[1])
        left = band[:, (columns > first + inset) & (columns < split - SPLIT_MARGIN)]
        right = band[:, (columns > split + SPLIT_MARGIN) & (columns < last - inset)]
        assert left.min() > BLACK_CODES and np.abs(right - left[:, :1]).max() <= TOLERANCE_VIEWPORT_CODES, (
            left.min(), left.max(), right.min(), right.max())


    def test_gui_viewport_without_the_pass_shows_its_original_pixels(gui_report):
        """Show in Viewport off, and after Remove Color Pass: the camera frame's pixels are the
        viewport's before the pass; every 3D view of every workspace has its own setting back
        (checked in the run), and the view that no longer shows the active pass says so in its
        header (whose pixels changed)."""
        original = screenshot_codes("13-viewport-original")
        top, bottom, first, last = camera_frame(strip_masks(original, gui_report["deutan_colours"]))
        for name in ("15-viewport-pass-hidden", "18-viewport-removed"):
            codes = screenshot_codes(name)
            assert np.abs(codes[top:bottom, first:last] - original[top:bottom, first:last]).max() <= \
                TOLERANCE_VIEWPORT_CODES, name
        assert gui_report["header_note"] == "Color pass not shown: viewport compositor off"
        assert np.any(screenshot_codes("16-viewport-header-note") != screenshot_codes("13-viewport-header"))


    def test_gui_legibility_panel_runs_the_check_with_progress_and_apply_undoes_exactly(gui_report):
        """Check Legibility from its button (the modal check): the panel's bar was seen while it
        ran, its fraction increasing, the shot of it differs from the panel before and after;
        the result lists the pair with its Apply buttons (the panel differs from the one before
        the check, and is not blank); Apply sets the Blinn-Phong Diffuse to the fix's value,
        Ctrl+Z puts both materials back exactly, Ctrl+Shift+Z applies it again, the check run
        again finds nothing confusable, and Esc stops a third one (the last result kept)."""
        for samples in gui_report["legibility_progress"]:
            assert samples, gui_report["legibility_progress"]  # the bar was seen in each check
            fractions = [done for done, _text in samples]
            assert fractions == sorted(fractions) and all(0.0 <= done < 1.0 for done in fractions), samples
        done, _text = gui_report["legibility_running_progress"]  # what the bar said in the shot
        assert 0.0 <= done < 1.0
        before, shot, panel = (screenshot_codes(name) for name in ("30-legibility-before", "30-legibility-running",
                                                                   "30-legibility-panel"))
        for codes in (shot, panel):
            assert changed_pixels(codes, before) > PANEL_CHANGED_PIXELS
            assert len(np.unique(codes.reshape(-1, 3), axis=0)) > PANEL_MIN_COLOURS  # text, icons: not blank
        assert changed_pixels(shot, panel) > PANEL_CHANGED_PIXELS
        assert gui_report["legibility_changed_pixels"] > PANEL_CHANGED_PIXELS
        fix = gui_report["legibility_fix"]
        undo = gui_report["legibility_undo"]
        material = fix["apply"]["material"]
        assert undo["applied"][material][:3] == fix["apply"]["to"] != undo["before"][material][:3]
        assert undo["undone"] == undo["before"] and undo["redone"] == undo["applied"]
        assert gui_report["undo"]["Apply Fix (legibility)"] is True
        assert gui_report["legibility_recheck"] == {"confusable": False, "fixes": []}
        assert gui_report["legibility_escaped"] == {"stopped": True, "result kept": True, "render settings": True}


# -- reading the screenshots ---------------------------------------------------------------------------
# Blender's default theme (5.2): a slider's fill and a selected button ("item", #4772B3) and a
# slider's or unselected button's inside ("inner", #545454).
THEME_ITEM = (71, 114, 179)
THEME_INNER = (84, 84, 84)
USER_BASE_COLOR = (0.2, 0.4, 0.8)  # drive_ui.build_scene's Principled material
DEFAULT_COEFFICIENTS = ((0.1, 0.1, 0.1), (1.0, 1.0, 1.0), (0.8, 0.8, 0.8), (0.5, 0.5, 0.5), (0.0, 0.0, 0.0))
CONVERTED_COEFFICIENTS = (tuple(c / 4 for c in USER_BASE_COLOR), (1.0, 1.0, 1.0), USER_BASE_COLOR, (0.16,) * 3,
                          (0.0, 0.0, 0.0))
"""What Convert carries from that Principled material (README, Converting a material): ka = kd / 4,
Ia from the preferences, kd = Base Color, ks = 0.04 (p + 2) / 8 = 0.16 at roughness 0.5 (p = 30), no emission."""
# Colour swatches are drawn as the piecewise sRGB codes of their values: measured 0 codes.
TOLERANCE_SWATCH_CODES = 1
# A slider's or a two-button row's fill against its value: the fill's rounded end leaves it up
# to 2.5 pixels short of half of 225 (measured 0.489-0.493 for 0.5).
TOLERANCE_FILL = 0.015
SWATCH_MIN_ROWS = 15  # a swatch is 19 rows tall at the default UI scale
ICON_PIXELS = 20  # a list row's preview icon: 16 x 16 at the default UI scale
# The viewport's key-light highlight (the centroid of where it adds or takes away white) against
# the closed form, in sphere radii: measured 0.014 (the viewport's 2 samples, AgX).
TOLERANCE_HIGHLIGHT_RADII = 0.05
SHARE_SILHOUETTE_CHANGED = 0.01  # the sphere's outline in the two shots (measured 0.003: noise)
# The viewport's codes of flat emissive strips (2 samples, no dither, Standard view) against the
# sRGB codes of their values and of the deutan model's: measured 0 codes, with the pass live and
# without it; 1 allows the display's rounding of a value at a code's edge.
TOLERANCE_VIEWPORT_CODES = 1
SPLIT_MARGIN = 3  # pixels either side of the split line left out
# The compositor's domain starts a row inside the camera border Blender draws (measured: the
# strip's top row, 211, unprocessed); the frame's outermost pixels are left out.
FRAME_EDGE = 2
BACKGROUND_ROWS = 20  # rows of background above the strips read in Material Preview,
BACKGROUND_GAP = 10  # this far above them (EEVEE's filter blurs the strip's edge over 2 rows)
BLACK_CODES = 20  # the viewport's background (theme grey, 63) is well above: black it is not
LABEL_MIN_INK_PIXELS = 50  # a label's white ink: 3x5 glyphs at 2 to 4 pixels a font pixel, hundreds of pixels
STRIP_MIN_PIXELS = 10000  # each strip covers about 180 000 pixels on either side of the split


PANEL_CHANGED_PIXELS = 1000  # a line of the panel's text is thousands of pixels
PANEL_MIN_COLOURS = 20  # anti-aliased text on the theme's greys: hundreds of colours; a blank editor a few


def changed_pixels(a, b):
    return int(np.any(a != b, axis=-1).sum()) if a.shape == b.shape else a.shape[0] * a.shape[1]


def screenshot_codes(name):
    """A screenshot's 8-bit codes (H, W, 3), row 0 at the top."""
    image = bpy.data.images.load(str(OUT / f"{name}.png"), check_existing=False)
    try:
        width, height = image.size
        pixels = np.empty(width * height * image.channels, dtype=np.float32)
        image.pixels.foreach_get(pixels)
    finally:
        bpy.data.images.remove(image)
    return np.round(pixels.reshape(height, width, -1)[::-1, :, :3] * 255).astype(int)


def srgb_codes(linear):
    linear = np.asarray(linear, dtype=float)
    encoded = np.where(linear <= 0.0031308, 12.92 * linear, 1.055 * linear ** (1 / 2.4) - 0.055)
    return np.floor(255 * encoded + 0.5)


def swatch_colours(codes):
    """Colours of the value column's flat fields top to bottom (runs of at least
    SWATCH_MIN_ROWS identical pixels down the column two thirds across the editor)."""
    column = codes[:, codes.shape[1] * 2 // 3]
    colours, start = [], 0
    for row in range(1, len(column) + 1):
        if row == len(column) or np.any(column[row] != column[start]):
            if row - start >= SWATCH_MIN_ROWS:
                colours.append(tuple(int(c) for c in column[start]))
            start = row
    return colours


def contains_in_order(colours, expected):
    """Whether the expected colours appear among colours, consecutively and in this order."""
    for first in range(len(colours) - len(expected) + 1):
        if all(np.abs(np.array(colours[first + i]) - wanted).max() <= TOLERANCE_SWATCH_CODES
               for i, wanted in enumerate(expected)):
            return True
    return False


def widget_fills(codes):
    """For each row of widgets holding the theme's item colour (a slider's fill, a selected
    button), top to bottom: how much of the widget is filled, read two rows below the band's
    top (above the text): the fill's width over the fill's and the inner part's after it."""
    item = np.all(codes == THEME_ITEM, axis=-1)
    inner = np.all(codes == THEME_INNER, axis=-1)
    rows = np.nonzero(item.sum(axis=1) > 20)[0]
    fills = []
    for band in np.split(rows, np.nonzero(np.diff(rows) > 1)[0] + 1) if len(rows) else []:
        row = band[0] + 2
        filled = np.nonzero(item[row])[0]
        start, end = filled.min(), filled.max()
        rest = np.nonzero(inner[row, end + 1:])[0]
        # the inner part must follow the fill (allowing the fill's anti-aliased edge)
        widget_end = end + 1 + rest.max() if len(rest) and rest.min() <= 3 else end
        fills.append((end - start + 1) / (widget_end - start + 1))
    return fills


def strip_masks(codes, colours):
    """{"red", "green"}: where the viewport shows the strip's own colour, inside the camera
    frame but for FRAME_EDGE pixels along its border."""
    strips = {name: np.all(np.abs(codes - srgb_codes(colours[name])) <= TOLERANCE_VIEWPORT_CODES, axis=-1)
              for name in ("red", "green")}
    top, bottom, first, last = camera_frame(strips)
    inside = np.zeros(codes.shape[:2], dtype=bool)
    inside[top + FRAME_EDGE:bottom - FRAME_EDGE, first + FRAME_EDGE:last - FRAME_EDGE] = True
    return {name: mask & inside for name, mask in strips.items()}


def camera_frame(strips):
    """(top, bottom, first, last) rows and columns (end exclusive) of the strips' pixels: the
    camera frame, which the viewport compositor processes."""
    rows, columns = np.nonzero(strips["red"] | strips["green"])
    return rows.min(), rows.max() + 1, columns.min(), columns.max() + 1


SPLIT_LABEL_TEXTS = ("Normal Vision", "Deuteranopia, Viénot 1999")  # the README's words for the pass shown
LABEL_REACH = 4  # pixels the labels are searched for around where the frame's measured edges put them


def label_in_shot(codes, label, scale, left, top, reach=LABEL_REACH):
    """(left, top, right, bottom) of the place within reach pixels of (left, top) where the shot
    shows the label (RGBA, row 0 top) drawn scale pixels a font pixel: its ink and outline to
    TOLERANCE_VIEWPORT_CODES of their codes; None if it is nowhere there (covered, or moved)."""
    bitmap = np.kron(label, np.ones((scale, scale, 1)))
    drawn = bitmap[..., 3] == 1.0
    expected = np.round(bitmap[..., :3] * 255)
    rows, columns = drawn.shape
    for dy in range(-reach, reach + 1):
        for dx in range(-reach, reach + 1):
            y, x = top + dy, left + dx
            window = codes[y:y + rows, x:x + columns]
            if y >= 0 and x >= 0 and window.shape[:2] == drawn.shape and \
                    np.abs(window[drawn] - expected[drawn]).max() <= TOLERANCE_VIEWPORT_CODES:
                return x, y, x + columns, y + rows
    return None


def region_in_shot(regions, kind):
    """(left, top, right, bottom) of the 3D view's region of that type in the shot of its WINDOW
    region (row 0 top; Blender's region y counts from the window's bottom)."""
    window_x, window_y, _width, window_height = regions["WINDOW"]
    x, y, width, height = regions[kind]
    top = window_y + window_height - (y + height)
    return x - window_x, top, x - window_x + width, top + height


def red_sphere(codes):
    """The viewport's red Plastic sphere (Rendered shading), without the header and toolbar."""
    mask = (codes[..., 0] > 25) & (codes[..., 0] > codes[..., 1] + 15)
    mask[:70] = False
    mask[:, :70] = False
    return mask


def highlight_on_image(geometry):
    """Where (n.h)^p peaks on the sphere seen by the camera, relative to the sphere's image
    centre in sphere image radii (x right, y up): n = h = normalize(v + l), found by iterating."""
    matrix = np.array(geometry["camera"])
    camera, right, up, backward = matrix[:3, 3], matrix[:3, 0], matrix[:3, 1], matrix[:3, 2]
    centre, radius = np.array(geometry["sphere_centre"]), geometry["sphere_radius"]
    light = np.array(geometry["key_light"])
    normal = unit(camera - centre)
    for _ in range(100):
        point = centre + radius * normal
        normal = unit(unit(camera - point) + unit(light - point))
    point = centre + radius * normal

    def image_plane(position):
        offset = position - camera
        depth = -offset @ backward
        return np.array([offset @ right, offset @ up]) / depth

    distance = np.linalg.norm(centre - camera)
    radius_on_plane = radius / math.sqrt(distance ** 2 - radius ** 2)  # the silhouette's
    return (image_plane(point) - image_plane(centre)) / radius_on_plane


def unit(vector):
    return vector / np.linalg.norm(vector)


def test_gui_is_run_by_make_test():
    """On every Blender: `make test` runs the 5.2 suite, whose default TESTS include this file."""
    makefile = (ROOT / "Makefile").read_text()
    assert "for version in 4.5 5.0 5.2" in makefile
    assert "\nTESTS ?= tests $(addprefix --ignore=,$(PLAIN_TESTS))\n" in makefile
    assert "\nPLAIN_TESTS := tests/maths tests/unit\n" in makefile  # only the bpy-free folders are left out
    assert (ROOT / "tests" / "gui" / "drive_ui.py").exists()
