"""Published and hand-derived values for the colour references the render tests use, where the
other tests compare only with colour-science (which is also where some of these modules take
their data: the Machado table, the CMFS, the illuminants).

- sRGB (IEC 61966-2-1) at chosen points, for addon/maths/srgb.py (blinn_phong.py uses it too).
- Machado, Oliveira & Fernandes (2009): the matrices printed in the paper's table.
- CIE 15:2004: the spectral locus and the illuminants' chromaticities.
- Planck's law from the CODATA constants, and Wien's displacement law.
"""

import math

import numpy as np
import pytest


from shading_lab.addon.maths import srgb, cvd, spectral, chromaticity

# Formulas evaluated in float64 in the test: measured difference 0.
TOLERANCE_FLOAT64_POINT = 1e-15
# Machado's table is printed with 6 decimals.
TOLERANCE_MACHADO_PRINTED = 5e-7
# CIE 15:2004's locus is printed with 6 decimals; measured difference 7e-8.
TOLERANCE_LOCUS_PRINTED = 5e-7
# CIE 15:2004 prints illuminant chromaticities with 5 decimals, summed from the 5 nm tables; the
# module interpolates them linearly to 1 nm and sums there: measured 1.8e-5 (A), 1.3e-5 (D50),
# 1.6e-5 (D65) and 5.9e-5 (C).
TOLERANCE_ILLUMINANT_XY = {"A": 2e-5, "C": 7e-5, "D50": 2e-5, "D65": 2e-5}
# The module's c1 = 3.741771e-16 W m^2 (CIE, 7 digits) against 2 pi h c^2 from CODATA 2018
# (3.741771852e-16): measured relative difference 2.3e-7 at every point.
TOLERANCE_PLANCK_RELATIVE = 5e-7
WIEN_GRID_NM = 0.001

# IEC 61966-2-1: V = 1.055 L^(1/2.4) - 0.055 above 0.0031308, 12.92 L below.
SRGB_POINTS = [  # (linear, encoded)
    (0.0, 0.0),
    (0.0031308, 12.92 * 0.0031308),        # 0.040449936: the two segments meet here
    (0.18, 0.46135612950044164),           # mid grey
    (0.21404114048223255, 0.5),            # ((0.5 + 0.055) / 1.055)^2.4
    (0.5, 0.7353569830524495),
    (1.0, 1.0),
]
SRGB_CODES = {0.0031308: 10, 0.18: 118, 0.5: 188, 1.0: 255}  # round(255 V), no tie among them

# Machado et al. (2009), table of simulation matrices (linear RGB), severities 0.5 and 1.0.
MACHADO_PAPER = {
    ("PROTAN", 0.5): [[0.458064, 0.679578, -0.137642], [0.092785, 0.846313, 0.060902],
                      [-0.007494, -0.016807, 1.024301]],
    ("PROTAN", 1.0): [[0.152286, 1.052583, -0.204868], [0.114503, 0.786281, 0.099216],
                      [-0.003882, -0.048116, 1.051998]],
    ("DEUTAN", 0.5): [[0.547494, 0.607765, -0.155259], [0.181692, 0.781742, 0.036566],
                      [-0.010410, 0.027275, 0.983136]],
    ("DEUTAN", 1.0): [[0.367322, 0.860646, -0.227968], [0.280085, 0.672501, 0.047413],
                      [-0.011820, 0.042940, 0.968881]],
    ("TRITAN", 0.5): [[1.017277, 0.027029, -0.044306], [-0.006113, 0.958479, 0.047634],
                      [0.006379, 0.248708, 0.744913]],
    ("TRITAN", 1.0): [[1.255528, -0.076749, -0.178779], [-0.078411, 0.930809, 0.147602],
                      [0.004733, 0.691367, 0.303900]],
}

# CIE 15:2004: chromaticities of the CIE 1931 2 degree spectral locus and of the illuminants.
LOCUS_XY = {450: (0.156641, 0.017705), 520: (0.074302, 0.833803), 700: (0.734690, 0.265310)}
ILLUMINANT_XY = {"A": (0.44757, 0.40745), "C": (0.31006, 0.31616), "D50": (0.34567, 0.35850),
                 "D65": (0.31271, 0.32902)}

PLANCK_H = 6.62607015e-34   # J s (CODATA 2018, exact)
LIGHT_SPEED = 299792458.0   # m / s (exact)
CIE_C2 = 1.4388e-2          # m K, CIE 15:2004's second radiation constant
WIEN_X = 4.965114231744277  # the root of x = 5 (1 - exp(-x)): the peak of Planck's law in wavelength


def test_srgb_at_chosen_points():
    linear, encoded = np.array(SRGB_POINTS).T
    np.testing.assert_allclose(srgb.srgb_encode(linear), encoded, rtol=0, atol=TOLERANCE_FLOAT64_POINT)
    np.testing.assert_allclose(srgb.srgb_decode(encoded), linear, rtol=0, atol=TOLERANCE_FLOAT64_POINT)
    np.testing.assert_array_equal(srgb.code8(srgb.srgb_encode(np.array(list(SRGB_CODES)))), list(SRGB_CODES.values()))


@pytest.mark.parametrize("deficiency, severity", list(MACHADO_PAPER))
def test_machado_matrices_are_the_papers(deficiency, severity):
    np.testing.assert_allclose(cvd.machado2009_matrix(deficiency, severity), MACHADO_PAPER[deficiency, severity],
                               rtol=0, atol=TOLERANCE_MACHADO_PRINTED)


@pytest.mark.parametrize("wavelength", list(LOCUS_XY))
def test_spectral_locus_is_cie_15s(wavelength):
    wavelengths, xy = chromaticity.spectral_locus_xy()
    np.testing.assert_allclose(xy[wavelengths == wavelength][0], LOCUS_XY[wavelength], rtol=0,
                               atol=TOLERANCE_LOCUS_PRINTED)


@pytest.mark.parametrize("name", list(ILLUMINANT_XY))
def test_illuminant_chromaticities_are_cie_15s(name):
    xyz = spectral.emitter_xyz(*spectral.illuminant_spectrum(name))
    np.testing.assert_allclose(chromaticity.xyz_to_xy(xyz), ILLUMINANT_XY[name], rtol=0,
                               atol=TOLERANCE_ILLUMINANT_XY[name])


def test_xyz_to_xy_by_hand():
    np.testing.assert_allclose(chromaticity.xyz_to_xy([1.0, 2.0, 1.0]), [0.25, 0.5], rtol=0, atol=TOLERANCE_FLOAT64_POINT)


@pytest.mark.parametrize("kelvin, wavelength", [(5000.0, 500.0), (2856.0, 600.0), (6500.0, 450.0)])
def test_blackbody_is_plancks_law(kelvin, wavelength):
    """L = 2 h c^2 / lambda^5 / (exp(c2 / (lambda T)) - 1), per nm."""
    metres = wavelength * 1e-9
    expected = 2 * PLANCK_H * LIGHT_SPEED**2 / metres**5 / math.expm1(CIE_C2 / (metres * kelvin)) * 1e-9
    _, values = spectral.blackbody_spectrum(kelvin, [wavelength])
    assert abs(values[0] / expected - 1) < TOLERANCE_PLANCK_RELATIVE


@pytest.mark.parametrize("kelvin", [5800.0, 7000.0])
def test_blackbody_peaks_where_wien_says(kelvin):
    peak = CIE_C2 / (WIEN_X * kelvin) * 1e9
    wavelengths = np.arange(peak - 5.0, peak + 5.0, WIEN_GRID_NM)
    _, values = spectral.blackbody_spectrum(kelvin, wavelengths)
    assert abs(wavelengths[np.argmax(values)] - peak) <= WIEN_GRID_NM
