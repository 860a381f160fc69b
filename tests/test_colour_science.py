"""colour-science as the extension bundles it, on each Blender's own numpy.

The bundled release (0.4.7, the only one whose declared requirements are numpy alone) declares
numpy >= 2, while Blender 4.5 and 5.0 ship numpy 1.26 (5.2: 2.x). These tests read every
colour-science name the extension uses, on this Blender's numpy, against published values, and
again in a process where SciPy, Matplotlib, imageio, typing_extensions and pandas cannot be
imported: the extension needs none of them.
"""

import importlib
import importlib.abc
import json
import re
import sys
import tomllib
import warnings
import zipfile

import bpy
import numpy as np
import pytest

import extension_loader
import helpers
from conftest import extension_module

colour_science = extension_module("addon.maths.colour_science")
spectral = extension_module("addon.maths.spectral")
cvd = extension_module("addon.maths.cvd")
reflectance = extension_module("addon.maths.reflectance")
metamers = extension_module("addon.maths.metamers")
colour_matching = extension_module("addon.maths.colour_matching")
closest_light = extension_module("addon.maths.closest_light")
srgb = extension_module("addon.maths.srgb")
legibility = extension_module("addon.maths.legibility")
legibility_fixes = extension_module("addon.maths.legibility_fixes")

ROOT = extension_loader.ROOT
# Every colour-science name the extension reads (as import_colour().NAME in addon/).
USES = ("MSDS_CMFS", "SDS_ILLUMINANTS", "blindness.CVD_MATRICES_MACHADO2010", "SDS_COLOURCHECKERS",
        "RGB_COLOURSPACES", "XYZ_to_Lab", "Lab_to_XYZ", "delta_E", "XYZ_to_sd", "difference.XYZ_to_metamerism_index")
# The numpy each supported Blender ships: 4.5 and 5.0 pin 1.26, 5.1+ have 2.x.
NUMPY_MAJOR = 1 if bpy.app.version < (5, 1, 0) else 2

# CIE 1931 2 degree observer, CIE 15:2004 table T.4 (1 nm); illuminants A and D65, tables
# T.1 and T.3 (normalised to 100 at 560 nm); Machado et al. (2009), table of severity 1.0.
CIE_1931_CMFS = {475: (0.1421, 0.1126, 1.0419), 555: (0.512050, 1.0, 0.00575), 700: (0.011359, 0.004102, 0.0)}
ILLUMINANT_A = {300: 0.930483, 560: 100.0, 780: 241.675}
ILLUMINANT_D65 = {300: 0.0341, 560: 100.0, 780: 63.3828}
MACHADO_2009_SEVERITY_1 = {
    "Protanomaly": [[0.152286, 1.052583, -0.204868], [0.114503, 0.786281, 0.099216], [-0.003882, -0.048116, 1.051998]],
    "Deuteranomaly": [[0.367322, 0.860646, -0.227968], [0.280085, 0.672501, 0.047413], [-0.011820, 0.042940, 0.968881]],
    "Tritanomaly": [[1.255528, -0.076749, -0.178779], [-0.078411, 0.930809, 0.147602], [0.004733, 0.691367, 0.303900]],
}
# The ColorChecker's sRGB codes as X-Rite publishes them (D65): Ohta's 1997 reflectances give
# them within 5 codes (measured: dark skin's blue, 63 against 68).
COLORCHECKER_SRGB8 = {"dark skin": (115, 82, 68), "light skin": (194, 150, 130), "blue sky": (98, 122, 157),
                      "foliage": (87, 108, 67), "orange": (214, 126, 44), "white 9.5 (.05 D)": (243, 243, 242),
                      "black 2 (1.5 D)": (52, 52, 52)}
COLORCHECKER_CODES = 5
# CIEDE2000 test pairs 1, 7 and 17 of Sharma, Wu & Dalal (2005), table 1, to 4 decimals.
SHARMA_2005_PAIRS = [((50.0, 2.6772, -79.7751), (50.0, 0.0, -82.7485), 2.0425),
                     ((50.0, 0.0, 0.0), (50.0, -1.0, 2.0), 2.3669),
                     ((50.0, 2.5, 0.0), (73.0, 25.0, -18.0), 27.1492)]
# Which colour.XYZ_to_sd methods run without SciPy (Jakob 2019 and Meng 2015 optimise with it).
RECOVERY_WITHOUT_SCIPY = {"Jakob 2019": "ImportError", "Mallett 2019": "ok", "Meng 2015": "ImportError",
                          "Otsu 2018": "ok", "Smits 1999": "ok"}


@pytest.fixture(scope="module")
def colour():
    return colour_science.import_colour()


def bundled_wheel():
    manifest = tomllib.loads((ROOT / "blender_manifest.toml").read_text())
    (wheel,) = manifest["wheels"]
    return wheel


@pytest.fixture
def without_colour():
    """sys.modules without colour-science and what its import adds, put back exactly afterwards."""
    saved = dict(sys.modules)
    for name in saved:
        if name.split(".")[0] in ("colour", "scipy", "matplotlib"):
            del sys.modules[name]
    yield
    for name in set(sys.modules) - set(saved):
        del sys.modules[name]
    sys.modules.update(saved)


class RefuseColour(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name == "colour":
            raise ModuleNotFoundError("No module named 'colour'", name=name)


def test_a_fresh_import_keeps_colour_science_and_drops_its_stand_in_modules(without_colour):
    """colour-science registers MagicMock modules for SciPy and Matplotlib where they are missing (as
    in Blender); after import_colour another add-on's import of them must not get a mock."""
    before = set(sys.modules)
    colour = colour_science.import_colour()
    assert sys.modules["colour"] is colour and "colour.colorimetry" in set(sys.modules) - before
    assert not [name for name, module in sys.modules.items() if type(module).__name__ == "MagicMock"]
    assert colour_science.import_colour() is colour


def test_without_colour_science_the_error_says_how_to_get_it(without_colour, monkeypatch):
    monkeypatch.setattr(sys, "meta_path", [RefuseColour(), *sys.meta_path])
    with pytest.raises(ImportError, match="this needs colour-science, which the Shading Lab extension bundles"):
        colour_science.import_colour()


def test_the_extension_reads_only_the_names_tested_here():
    found, calls = set(), 0
    for path in (ROOT / "addon").rglob("*.py"):
        text = path.read_text()
        calls += text.count("import_colour()") - text.count("def import_colour()")
        found |= set(re.findall(r"import_colour\(\)\.([\w.]+)", text))
        if path.name != "colour_science.py":
            assert not re.search(r"^\s*(import colour|from colour)\b", text, re.M), f"{path} imports colour itself"
    assert calls == len(re.findall(r"import_colour\(\)\.", "".join(
        p.read_text() for p in (ROOT / "addon").rglob("*.py")))), "every use reads a name at once"
    assert found == set(USES)


def test_the_bundled_copy_runs_on_this_blenders_numpy(colour):
    version = re.fullmatch(r"\./wheels/colour_science-([\d.]+)-py3-none-any\.whl", bundled_wheel()).group(1)
    assert colour.__version__ == version
    assert colour.__file__.startswith(bpy.utils.user_resource("EXTENSIONS", path=".local")), colour.__file__
    assert int(np.__version__.split(".")[0]) == NUMPY_MAJOR, np.__version__
    print(f"Blender {bpy.app.version_string}: colour-science {colour.__version__} on numpy {np.__version__}")


def test_the_bundled_wheel_declares_numpy_2_alone():
    """What the README says 0.4.7 declares: numpy >= 2 and nothing else outside its extras (so
    on 4.5 and 5.0, numpy 1.26, it runs against its own declaration)."""
    with zipfile.ZipFile(ROOT / bundled_wheel()) as wheel:
        metadata = wheel.read(next(name for name in wheel.namelist() if name.endswith(".dist-info/METADATA")))
    requirements = [line.split(":", 1)[1].strip() for line in metadata.decode().splitlines()
                    if line.startswith("Requires-Dist:") and "extra ==" not in line]
    assert requirements == ["numpy<3,>=2.0.0"]


def test_cmfs(colour):
    cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]
    assert (cmfs.shape.start, cmfs.shape.end, cmfs.shape.interval) == (360, 830, 1)
    assert cmfs.values.shape == (471, 3) and cmfs.values.dtype == np.float64
    for wavelength, row in CIE_1931_CMFS.items():
        np.testing.assert_allclose(cmfs.values[cmfs.wavelengths == wavelength][0], row, rtol=0, atol=5e-7)
        # cmfs[wavelength] (what addon/maths/cvd.py reads) interpolates: the table's value, measured
        # within 6.7e-16 of it
        np.testing.assert_allclose(cmfs[wavelength], row, rtol=0, atol=5e-7)


def test_illuminants(colour):
    illuminants = colour.SDS_ILLUMINANTS
    assert {"A", "D65", "D50", "FL2", "FL11", "LED-B3"} <= set(illuminants)
    for name, table in (("A", ILLUMINANT_A), ("D65", ILLUMINANT_D65)):
        sd = illuminants[name]
        assert (sd.shape.start, sd.shape.end, sd.shape.interval) == (300, 780, 5)
        for wavelength, value in table.items():
            assert sd.values[sd.wavelengths == wavelength][0] == pytest.approx(value, abs=5e-7)


def test_machado_2009_table(colour):
    tables = colour.blindness.CVD_MATRICES_MACHADO2010
    for name, published in MACHADO_2009_SEVERITY_1.items():
        assert sorted(tables[name]) == pytest.approx([i / 10 for i in range(11)])
        np.testing.assert_array_equal(tables[name][1.0], published)
        np.testing.assert_array_equal(tables[name][0.0], np.eye(3))


def test_colorchecker_reflectances(colour):
    for patch, codes in COLORCHECKER_SRGB8.items():
        kd = np.array(reflectance.reflectance_color(f"ColorChecker N Ohta/{patch}", "D65"))
        rgb = kd * np.array(spectral.light_color(illuminant="D65", scale="Y"))  # the reflected light
        assert np.abs(srgb.code8(srgb.srgb_encode(rgb)).astype(int) - codes).max() <= COLORCHECKER_CODES, patch
    assert len(colour.SDS_COLOURCHECKERS["ColorChecker N Ohta"]) == 24


def test_metamerism_index_definition(colour):
    """ISO 18314-4's multiplicative correction: a sample matching under the reference needs none
    (the index is CIEDE2000 under the test illuminant); one that is k times the standard under both
    illuminants has index 0."""
    white_t = np.array([1.0985, 1.0, 0.3558])
    std_r, std_t, spl_t = np.array([0.2, 0.18, 0.15]), np.array([0.25, 0.2, 0.05]), np.array([0.22, 0.21, 0.06])
    kwargs = {"correction": "Multiplicative", "method": "CIE 2000", "illuminant": colour.XYZ_to_xy(white_t)}
    index = colour.difference.XYZ_to_metamerism_index(spl_t, std_t, std_r, std_r, **kwargs)
    difference = colour.delta_E(colour.XYZ_to_Lab(std_t, kwargs["illuminant"]),
                                colour.XYZ_to_Lab(spl_t, kwargs["illuminant"]), method="CIE 2000")
    assert float(index) == pytest.approx(float(difference), abs=1e-12)
    assert float(colour.difference.XYZ_to_metamerism_index(1.3 * std_t, std_t, 1.3 * std_r, std_r, **kwargs)) == \
        pytest.approx(0.0, abs=1e-9)


def test_otsu_2018_recovers_the_xyz(colour):
    """Its reflectance gives back the XYZ it was made from (colour-science's ASTM E308 under D65):
    measured within 6.7e-5 for dark skin's XYZ."""
    xyz = np.array([0.11, 0.097, 0.06])
    with warnings.catch_warnings():  # its notes on the 380 - 730 nm, 10 nm shape it works at
        warnings.filterwarnings("ignore", module=r"colour\.")
        sd = colour.XYZ_to_sd(xyz, method="Otsu 2018")
        recovered = colour.sd_to_XYZ(sd, illuminant=colour.SDS_ILLUMINANTS["D65"]) / 100
    assert 0.0 <= sd.values.min() and sd.values.max() <= 1.0
    np.testing.assert_allclose(recovered, xyz, atol=1e-4)


def test_srgb_matrix_is_iec_61966_2_1s(colour):
    published = [[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]]
    np.testing.assert_array_equal(colour.RGB_COLOURSPACES["sRGB"].matrix_RGB_to_XYZ, published)


def test_cielab_follows_cie_15_and_inverts(colour):
    white = np.array([0.3127 / 0.3290, 1.0, (1 - 0.3127 - 0.3290) / 0.3290])  # D65, Y = 1
    luminances = np.array([0.0, 0.001, 0.008856, 0.18, 0.5, 1.0])
    lab = colour.XYZ_to_Lab(luminances[:, None] * white, [0.3127, 0.3290])
    np.testing.assert_allclose(lab[:, 0], srgb.lightness_cie1976(luminances), rtol=0, atol=1e-9)
    np.testing.assert_allclose(lab[:, 1:], 0.0, rtol=0, atol=1e-9)
    xyz = np.random.default_rng(15).random((50, 3))
    np.testing.assert_allclose(colour.Lab_to_XYZ(colour.XYZ_to_Lab(xyz, [0.3127, 0.3290]), [0.3127, 0.3290]),
                               xyz, rtol=0, atol=1e-12)


def test_ciede2000_reproduces_sharma_2005(colour):
    for lab_1, lab_2, published in SHARMA_2005_PAIRS:
        assert float(colour.delta_E(lab_1, lab_2, method="CIE 2000")) == pytest.approx(published, abs=5e-5)


def test_the_same_results_without_scipy_and_other_optional_packages(colour):
    site = colour.__file__.rsplit("/colour/", 1)[0]
    result = helpers.run_blender("colour_without_optional_packages.py", site, ROOT / "addon" / "maths")
    report = json.loads(result.stdout.split("REPORT", 1)[1].splitlines()[0])
    assert report["colour"] == [colour.__version__, colour.__file__]
    assert report["illuminants"] == list(spectral.illuminant_names())
    # The same arithmetic on the same numpy: equal to the last bit.
    light_colors = [spectral.light_color(illuminant=name) for name in ("A", "D65", "FL2", "LED-B3")]
    assert report["light_colors"] == [list(rgb) for rgb in light_colors + [spectral.light_color(temperature=4000.0)]]
    assert report["machado"] == [cvd.machado2009_matrix(name, 0.55).tolist()
                                 for name in ("PROTAN", "DEUTAN", "TRITAN")]
    assert report["brettel"] == [[array.tolist() for array in cvd.brettel1997_parameters(name)]
                                 for name in ("PROTAN", "TRITAN")]
    assert report["recovery"] == RECOVERY_WITHOUT_SCIPY
    patch = "ColorChecker N Ohta/dark skin"
    assert report["reflectance_color"] == list(reflectance.reflectance_color(patch, "A"))
    black, otsu = (metamers.metamer(patch, method=method)[1] for method in ("BLACK", "OTSU2018"))
    assert report["metamers"] == [black.tolist(), otsu.tolist()]
    assert report["metamerism_index"] == metamers.metamerism_index(patch, metamers.metamer(patch))
    assert report["match_weights"] == colour_matching.match_weights(500).tolist()
    assert report["closest_lights"] == json.loads(json.dumps(closest_light.closest_lights()))
    colors = [[0.7, 0.4, 0.35], [0.45, 0.47, 0.35], [0.05, 0.1, 0.8]]  # as the script's
    assert report["legibility_delta_e"] == {vision: values.tolist() for vision, values in
                                            legibility.pairwise_measures(colors)[1].items()}
    assert report["legibility_fix"] == legibility_fixes.suggest_fix(colors[0], colors[1])
