"""api.cvd_sheet: one labelled panel per deficiency, equal to what the colour pass renders,
and the scene's own pass (or none) put back."""


import numpy as np
import pytest

import bad_input
import helpers
from conftest import extension_module

sheet = extension_module("addon.maths.sheet")
png_io = extension_module("addon.maths.png_io")

SIZE = (40, 24)


def colourful_scene(api, scene):
    helpers.exact_cycles(scene, *SIZE)
    helpers.add_camera(scene, (0.0, 0.0, 6.0), ortho_scale=4.0)
    for x, colour in ((-1.2, (0.8, 0.1, 0.1)), (0.0, (0.1, 0.7, 0.1)), (1.2, (0.1, 0.2, 0.9))):
        helpers.add_sphere(scene, api.blinn_phong_material(scene=scene, diffuse=colour), location=(x, 0.0, 0.0),
                           radius=0.55)
    helpers.add_light(scene, "SUN", rotation=(0.3, 0.4, 0.0))


def panel(api, scene, name, **settings):
    api.color_pass(scene, **settings)
    pixels, _ = helpers.render_codes(scene, name)
    api.remove_color_pass(scene)
    return np.floor(pixels * 255 + 0.5).astype(np.uint8)


def test_panels_equal_the_pass_and_the_scene_is_restored(api, scene, tmp_path):
    colourful_scene(api, scene)
    deficiencies = (None, "PROTAN", "DEUTAN", "TRITAN")
    expected = [panel(api, scene, f"sheet-panel-{d}", deficiency=d) for d in deficiencies]
    before = helpers.dump_compositing(scene)
    render_settings = helpers.dump_rna(scene.render.image_settings), scene.render.filepath
    path = api.cvd_sheet(scene, str(tmp_path / "cvd.png"), deficiencies=deficiencies)
    assert helpers.dump_compositing(scene) == before
    assert (helpers.dump_rna(scene.render.image_settings), scene.render.filepath) == render_settings
    image = png_io.read_png(path)
    labels = [["Normal vision"], ["Protanopia", "VIENOT1999"], ["Deuteranopia", "VIENOT1999"],
              ["Tritanopia", "BRETTEL1997"]]
    _, _, tiles, texts = sheet.layout(SIZE, labels, columns=4)
    for (x, y), (tx, ty), tile, lines in zip(tiles, texts, expected, labels):
        assert np.array_equal(image[y:y + SIZE[1], x:x + SIZE[0]], tile)
        mask = sheet.text_mask(lines)
        assert np.all(image[ty:ty + mask.shape[0], tx:tx + mask.shape[1]][mask] == sheet.INK)
    assert not np.array_equal(expected[0], expected[2]), "deuteranopia should change the colours"


def test_an_active_pass_is_kept(api, scene, tmp_path):
    colourful_scene(api, scene)
    api.color_pass(scene, encoding="GAMMA", storage_bits=6)
    before = helpers.dump_compositing(scene)
    api.cvd_sheet(scene, str(tmp_path / "cvd.png"), deficiencies=("DEUTAN",), severity=0.5)
    assert helpers.dump_compositing(scene) == before


@pytest.mark.parametrize("keywords,param,value", [
    (dict(deficiencies="PROTAN"), "deficiencies", "PROTAN"),
    (dict(deficiencies=("BLUE",)), "deficiencies[0]", "BLUE"),
    (dict(deficiencies=()), "deficiencies", ()), (dict(severity=2.0), "severity", 2.0),
    (dict(method="FAST"), "method", "FAST"),
    (dict(deficiencies=("TRITAN",), method="VIENOT1999"), "method", "VIENOT1999"),
])
def test_bad_input_changes_nothing(api, scene, tmp_path, keywords, param, value):
    colourful_scene(api, scene)
    before = helpers.dump_compositing(scene)
    with pytest.raises(ValueError, match=bad_input.named(param, value)):
        api.cvd_sheet(scene, str(tmp_path / "cvd.png"), **keywords)
    for path, allowed in [(tmp_path / "cvd.jpg", "expected a path ending in .png"),
                          (tmp_path / "missing" / "cvd.png", "does not exist")]:
        with pytest.raises(ValueError, match=bad_input.named("filepath", str(path), allowed)):
            api.cvd_sheet(scene, str(path))
    assert helpers.dump_compositing(scene) == before
    assert not list(tmp_path.iterdir())
