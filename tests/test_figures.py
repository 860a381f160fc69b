"""The README's main job: examples/lecture_figures.py writes every figure, the contact sheet and
index.html, and the figures show what the model says (key pixels checked)."""

import importlib
import pathlib
import sys

import numpy as np
import pytest
from PIL import Image

EXAMPLES = pathlib.Path(__file__).resolve().parents[1] / "examples"
TOLERANCE_CODES = 1


@pytest.fixture(scope="module")
def figures(tmp_path_factory):
    sys.path.insert(0, str(EXAMPLES))
    try:
        module = importlib.import_module("lecture_figures")
    finally:
        sys.path.remove(str(EXAMPLES))
    out = tmp_path_factory.mktemp("figures")
    assert module.main(["--out", str(out)]) == 0
    return module, out


def load(out, name):
    return np.asarray(Image.open(out / f"{name}.png").convert("RGB")).astype(int)


def panel(module, image, index, columns, size=None):
    """Panel index of a figure laid out by lecture_figures.figure (its own geometry)."""
    width, height = size or module.PANEL
    pad, label_h, caption_h = module.LAYOUT
    x = pad + (index % columns) * (width + pad)
    y = caption_h + (index // columns) * (height + label_h + pad)
    return image[y:y + height, x:x + width]


def srgb_code(linear):
    return np.floor(255 * np.where(linear <= 0.0031308, 12.92 * linear, 1.055 * linear ** (1 / 2.4) - 0.055) + 0.5)


def test_every_figure_sheet_and_index_are_written(figures):
    module, out = figures
    index = (out / "index.html").read_text()
    for name, _make in module.FIGURES:
        image = load(out, name)
        assert image.std() > 10, f"{name} looks blank"
        assert f'src="{name}.png"' in index
    assert load(out, "contact_sheet").shape[0] > 1000


def test_ambient_figure_unlit_side_is_ka_ia(figures):
    module, out = figures
    image = load(out, "ambient")
    centre = module.PANEL[0] // 2
    unlit = (centre, centre - 80)  # the sphere's left side, facing away from the light on the right
    without, with_ambient = (panel(module, image, i, 2) for i in (0, 1))
    assert np.all(without[unlit] == 0)
    assert np.all(np.abs(with_ambient[unlit] - srgb_code(0.1 * 1.0)) <= TOLERANCE_CODES)  # ka = 0.1, Ia = 1
    lit = (centre, centre + 80)
    assert with_ambient[lit][0] > with_ambient[unlit][0] + 50


def test_grey_ramp_rows_are_the_linear_and_encoded_codes(figures):
    module, out = figures
    image = load(out, "grey_ramp")
    size = module.RAMP_SIZE
    linear, encoded = (panel(module, image, i, 1, size) for i in (0, 1))
    values = np.round(np.arange(11) * 0.1, 1)
    centres = ((np.arange(11) + 0.5) * size[0] / 11).astype(int)
    row = size[1] // 2
    assert np.all(np.abs(linear[row, centres, 0] - np.floor(255 * values + 0.5)) <= TOLERANCE_CODES)
    assert np.all(np.abs(encoded[row, centres, 0] - srgb_code(values)) <= TOLERANCE_CODES)


def test_light_colour_swatches_are_the_computed_colours(figures):
    module, out = figures
    image = load(out, "light_spectra")
    swatches = panel(module, image, 1, 1, size=(560, 300))
    expected = {"Illuminant A (incandescent)": (255, 178, 100), "Blackbody 4000 K": (255, 211, 165),
                "Blackbody 4500 K": (255, 222, 188)}
    for index, (label, _source) in enumerate(module.LIGHT_SOURCES):
        if label in expected:
            assert tuple(swatches[6 + index * 28 + 11, 30]) == expected[label], label
