"""Material colours from reflectance spectra and metamers through the API (addon/scene/reflectance.py,
addon/api.py), on each Blender's own numpy and bundled colour-science; the maths itself is tested
against colour-science in tests/maths/test_reflectance.py and test_metamers.py."""

import json
import math

import bpy
import numpy as np
import pytest

import bad_input
import helpers
from conftest import extension_module

colour_science = extension_module("addon.maths.colour_science")
srgb_colour_space = extension_module("addon.maths.srgb_colour_space")
scene_spectral = extension_module("addon.scene.spectral")
materials = extension_module("addon.scene.materials")
material_params = extension_module("addon.params.material")

OHTA = "ColorChecker N Ohta"
CMFS = "CIE 1931 2 Degree Standard Observer"
TOLERANCE_EXACT = 1e-6  # the bound; measured 2e-15 (float64 sums in a different order)
TOLERANCE_FLOAT32 = 1e-6  # colour sockets hold float32: 0.5 ulp of values <= 2 is 1.2e-7
TOLERANCE_DELTA_E = 1e-9  # one implementation, two call paths; measured 0


@pytest.fixture(scope="module")
def colour():
    return colour_science.import_colour()


def colour_science_color(colour, patch, illuminant):
    """kd by colour-science's own integration at 1 nm: the XYZ of the patch and of the perfect
    white under the illuminant, each turned into linear Rec.709 (IEC's matrix), divided."""
    shape = colour.SpectralShape(380, 780, 1)
    cmfs = colour.MSDS_CMFS[CMFS].copy().trim(shape)
    light = colour.SDS_ILLUMINANTS[illuminant].copy().interpolate(shape, interpolator=colour.LinearInterpolator)
    sd = colour.SDS_COLOURCHECKERS[OHTA][patch].copy().interpolate(shape, interpolator=colour.LinearInterpolator)
    xyz = colour.sd_to_XYZ(sd, cmfs, light, method="Integration") / 100
    white = colour.sd_to_XYZ(colour.sd_ones(shape), cmfs, light, method="Integration") / 100
    matrix = srgb_colour_space.XYZ_TO_LINEAR_SRGB
    return (matrix @ xyz) / (matrix @ white)


def blinn_phong(api, scene, name="Spectral"):
    return api.blinn_phong_material(name, scene=scene, diffuse=(0.2, 0.3, 0.4), specular=(0.5, 0.5, 0.5),
                                    ambient=(0.1, 0.1, 0.1))


def socket(material, keyword):
    """The value of the group input that blinn_phong_material's keyword sets, as RGB."""
    (name,) = material_params.socket_values(**{keyword: (0.0, 0.0, 0.0)})
    return tuple(materials.group_node(material).inputs[name].default_value)[:3]


def material_state(material):
    return helpers.dump_tree(material.node_tree), {k: v for k, v in material.items() if k != "cycles"}


# -- reflectance_color -------------------------------------------------------------------------
@pytest.mark.parametrize("illuminant", ["D65", "A", "FL2"])
@pytest.mark.parametrize("patch", ["dark skin", "foliage", "orange", "purple"])
def test_reflectance_color_is_colour_sciences_integration(api, colour, patch, illuminant):
    ours = api.reflectance_color(f"{OHTA}/{patch}", illuminant=illuminant)
    np.testing.assert_allclose(ours, colour_science_color(colour, patch, illuminant), rtol=0, atol=TOLERANCE_EXACT)


@pytest.mark.parametrize("illuminant", ["D65", "A", "FL2", 4000.0, ([400, 500, 700], [0.2, 1.0, 0.6])])
def test_white_reflectance_is_one_under_every_illuminant(api, illuminant):
    white = ([360.0, 830.0], [1.0, 1.0])
    np.testing.assert_allclose(api.reflectance_color(white, illuminant=illuminant), (1, 1, 1), rtol=0,
                               atol=TOLERANCE_EXACT)


# -- material_color_from_spectrum ----------------------------------------------------------------
@pytest.mark.parametrize("term, keyword", [("DIFFUSE", "diffuse"), ("SPECULAR", "specular"), ("AMBIENT", "ambient")])
def test_material_color_sets_the_term_and_remembers_the_spectra(api, colour, scene, term, keyword):
    material = blinn_phong(api, scene)
    others = {name: socket(material, name) for name in ("diffuse", "specular", "ambient") if name != keyword}
    color = api.material_color_from_spectrum(material, reflectance=f"{OHTA}/foliage", illuminant="A", term=term)
    assert color == api.reflectance_color(f"{OHTA}/foliage", illuminant="A")  # in gamut: nothing clipped
    np.testing.assert_allclose(socket(material, keyword), color, rtol=0, atol=TOLERANCE_FLOAT32)
    assert {name: socket(material, name) for name in others} == others
    record = json.loads(material[scene_spectral.SPECTRUM_KEY])[term]
    sd = colour.SDS_COLOURCHECKERS[OHTA]["foliage"]
    assert record["reflectance"]["source"] == f"{OHTA}/foliage"
    np.testing.assert_array_equal(record["reflectance"]["wavelengths"], sd.wavelengths)
    np.testing.assert_array_equal(record["reflectance"]["values"], sd.values)
    assert record["illuminant"]["source"] == "A"
    np.testing.assert_array_equal(record["illuminant"]["values"], colour.SDS_ILLUMINANTS["A"].values)


def test_each_term_keeps_its_own_record(api, scene):
    material = blinn_phong(api, scene)
    api.material_color_from_spectrum(material, reflectance=f"{OHTA}/orange")
    api.material_color_from_spectrum(material, reflectance=([400, 700], [0.3, 0.6]), illuminant=3000, term="SPECULAR")
    records = json.loads(material[scene_spectral.SPECTRUM_KEY])
    assert records["DIFFUSE"]["reflectance"]["source"] == f"{OHTA}/orange"
    assert records["DIFFUSE"]["illuminant"]["source"] == "D65"
    assert records["SPECULAR"]["reflectance"] == {"source": None, "wavelengths": [400.0, 700.0], "values": [0.3, 0.6]}
    assert records["SPECULAR"]["illuminant"]["source"] == 3000


def test_out_of_gamut_components_are_clipped_to_zero(api, scene):
    """A reflectance at 1 only from 520 to 540 nm reflects a green outside Rec.709: its red and
    blue are negative, and the material gets them as 0; the green is kept."""
    narrow = ([380, 519, 520, 540, 541, 780], [0, 0, 1, 1, 0, 0])
    exact = api.reflectance_color(narrow)
    assert exact[0] < 0 and exact[2] < 0 and exact[1] > 0
    material = blinn_phong(api, scene)
    color = api.material_color_from_spectrum(material, reflectance=narrow)
    assert color == (0.0, exact[1], 0.0)
    np.testing.assert_allclose(socket(material, "diffuse"), color, rtol=0, atol=TOLERANCE_FLOAT32)


def test_a_light_from_a_spectrum_remembers_it(api, colour, scene):
    light = helpers.add_stage_light(scene, "SUN")
    api.light_color_from_spectrum(light, illuminant="FL2", scale="Y")
    record = json.loads(light.data[scene_spectral.SPECTRUM_KEY])
    assert record["source"] == {"illuminant": "FL2"} and record["scale"] == "Y"
    np.testing.assert_array_equal(record["wavelengths"], colour.SDS_ILLUMINANTS["FL2"].wavelengths)
    np.testing.assert_array_equal(record["values"], colour.SDS_ILLUMINANTS["FL2"].values)
    api.light_color_from_spectrum(light, temperature=2856)
    record = json.loads(light.data[scene_spectral.SPECTRUM_KEY])
    assert record["source"] == {"temperature": 2856}
    np.testing.assert_allclose(record["values"], colour.sd_blackbody(2856, colour.SpectralShape(360, 830, 1)).values,
                               rtol=1e-12)


def test_rendered_sphere_is_the_spectral_product(api, colour, scene):
    """A sphere (and the plane behind it) with the spectral kd of a patch under a sun whose colour is illuminant A's renders
    the Blinn-Phong model to float32 (helpers' tolerance), and kd * I is colour-science's colour of
    the reflected light R(l) S(l) at the light's scale (MAX: rgb(S) / max rgb(S))."""
    helpers.stage(scene)
    light = helpers.add_stage_light(scene, "SUN")
    light_color = api.light_color_from_spectrum(light, illuminant="A")
    keywords = dict(terms=("DIFFUSE",))
    material = helpers.make(api, scene, **keywords)
    kd = api.material_color_from_spectrum(material, reflectance=f"{OHTA}/dark skin", illuminant="A")
    helpers.assert_matches_reference(scene, keywords | {"diffuse": kd}, "spectral-kd")
    matrix = srgb_colour_space.XYZ_TO_LINEAR_SRGB
    shape = colour.SpectralShape(380, 780, 1)
    cmfs = colour.MSDS_CMFS[CMFS].copy().trim(shape)
    sd_a = colour.SDS_ILLUMINANTS["A"].copy().trim(shape)
    sd = colour.SDS_COLOURCHECKERS[OHTA]["dark skin"].copy().interpolate(shape, interpolator=colour.LinearInterpolator)
    reflected = matrix @ (colour.sd_to_XYZ(sd, cmfs, sd_a, method="Integration") / 100)
    light_rgb = matrix @ (colour.sd_to_XYZ(colour.sd_ones(shape), cmfs, sd_a, method="Integration") / 100)
    np.testing.assert_allclose(np.array(kd) * light_color, reflected / light_rgb.max(), rtol=0, atol=TOLERANCE_EXACT)
    assert math.isclose(max(light_color), 1.0)


BAD_MATERIAL_CALLS = [
    ({"reflectance": ([400, 500], [0.5, 1.5])}, "reflectance", r"in \[0, 1\]"),
    ({"reflectance": ([400, 500], [-0.1, 0.5])}, "reflectance", r"in \[0, 1\]"),
    ({"reflectance": ([500, 400], [0.5, 0.5])}, "reflectance", "strictly increasing"),
    ({"reflectance": f"{OHTA}/no such patch"}, "reflectance", "has no patch"),
    ({"reflectance": "No Checker/dark skin"}, "reflectance", "expected the path of an existing CSV file or a dataset"),
    ({"reflectance": f"{OHTA}/dark skin", "illuminant": "D99"}, "illuminant", "expected one of A, B, C"),
    ({"reflectance": f"{OHTA}/dark skin", "illuminant": -300.0}, "illuminant", "> 0"),
    ({"reflectance": f"{OHTA}/dark skin", "term": "EMISSION"}, "term", "expected one of DIFFUSE, SPECULAR, AMBIENT"),
]


@pytest.mark.parametrize("keywords, param, allowed", BAD_MATERIAL_CALLS)
def test_bad_material_calls_change_nothing(api, scene, keywords, param, allowed):
    material = blinn_phong(api, scene)
    api.material_color_from_spectrum(material, reflectance=f"{OHTA}/cyan")
    before = material_state(material)
    with pytest.raises(ValueError, match=bad_input.named(param, keywords[param], allowed)):
        api.material_color_from_spectrum(material, **keywords)
    assert material_state(material) == before


def test_a_material_without_blinn_phong_is_refused(api, scene):
    material = bpy.data.materials.new("Plain")
    with pytest.raises(ValueError, match="material='Plain' has no Shading Lab Blinn-Phong node"):
        api.material_color_from_spectrum(material, reflectance=f"{OHTA}/cyan")
    assert scene_spectral.SPECTRUM_KEY not in material


@pytest.mark.parametrize("function, keywords, param, allowed", [
    ("reflectance_color", {"reflectance": ([400, 500], [0.5, 2.0])}, "reflectance", r"in \[0, 1\]"),
    ("reflectance_color", {"reflectance": f"{OHTA}/dark skin", "illuminant": "D99"}, "illuminant", "expected one of"),
    ("metamer", {"reflectance": f"{OHTA}/dark skin", "method": "JAKOB2019"}, "method", "expected one of BLACK, OTSU2018"),
    ("metamer", {"reflectance": ([400, 500], [0.5, 0.4]), "test": "F2"}, "test", "expected one of"),
    ("metamerism_index", {"standard": f"{OHTA}/dark skin", "sample": ([400, 500], [0.5, 2.0])}, "sample",
     r"in \[0, 1\]"),
    ("metamerism_index", {"standard": f"{OHTA}/no patch", "sample": f"{OHTA}/cyan"}, "standard", "has no patch"),
    ("metamerism_index", {"standard": f"{OHTA}/cyan", "sample": f"{OHTA}/cyan", "reference": "D66"}, "reference",
     "expected one of"),
])
def test_bad_arguments_name_the_parameter(api, function, keywords, param, allowed):
    with pytest.raises(ValueError, match=bad_input.named(param, keywords[param], allowed)):
        getattr(api, function)(**keywords)


# -- Metamers ----------------------------------------------------------------------------------
@pytest.mark.parametrize("method", ["BLACK", "OTSU2018"])
def test_metamer_has_the_same_xyz_under_d65_and_a_different_one_under_a(api, colour, method):
    """Checked with colour-science's sd_to_XYZ on the metamer's own 1 nm wavelengths; the pair's
    metamerism index under A is colour-science's metamerism_index of the same XYZ."""
    wavelengths, values = api.metamer(f"{OHTA}/dark skin", method=method)
    assert isinstance(values, np.ndarray) and values.min() >= 0 and values.max() <= 1
    shape = colour.SpectralShape(wavelengths[0], wavelengths[-1], 1)
    cmfs = colour.MSDS_CMFS[CMFS].copy().trim(shape)
    original = colour.SDS_COLOURCHECKERS[OHTA]["dark skin"].copy().interpolate(
        shape, interpolator=colour.LinearInterpolator)
    sd = colour.SpectralDistribution(values, shape)

    def xyz(spectrum, illuminant):
        light = colour.SDS_ILLUMINANTS[illuminant].copy().trim(shape)
        return colour.sd_to_XYZ(spectrum, cmfs, light, method="Integration") / 100, \
            colour.sd_to_XYZ(colour.sd_ones(shape), cmfs, light, method="Integration") / 100

    (xyz_original, _), (xyz_metamer, _) = xyz(original, "D65"), xyz(sd, "D65")
    np.testing.assert_allclose(xyz_metamer, xyz_original, rtol=TOLERANCE_EXACT, atol=0)
    (std_t, white_t), (spl_t, _) = xyz(original, "A"), xyz(sd, "A")
    expected = colour.difference.XYZ_to_metamerism_index(
        spl_t, std_t, xyz_metamer, xyz_original, correction="Multiplicative", method="CIE 2000",
        illuminant=colour.XYZ_to_xy(white_t))
    ours = api.metamerism_index(f"{OHTA}/dark skin", (wavelengths, values), reference="D65", test="A")
    assert ours == pytest.approx(float(expected), abs=TOLERANCE_DELTA_E)
    assert ours > 1.0  # a metamer that does not differ under A would show nothing
