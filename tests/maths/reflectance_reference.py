"""colour-science's own integration of reflectances under illuminants, for the tests of
addon/maths/reflectance.py and metamers.py."""

import math
import warnings

OHTA = "ColorChecker N Ohta"


def as_sd(colour, wavelengths, values, shape):
    """A spectral distribution interpolated linearly onto ``shape``."""
    with warnings.catch_warnings():  # colour-science's note that irregular data has no single interval
        warnings.filterwarnings("ignore", "\".*\" spectral distribution is not uniform")
        sd = colour.SpectralDistribution(dict(zip(wavelengths, values)), interpolator=colour.LinearInterpolator)
        return sd.interpolate(shape, interpolator=colour.LinearInterpolator)


def colour_spectrum(colour, source):
    """A spectrum as colour-science gives it: an illuminant name, a temperature or a pair."""
    if isinstance(source, str):
        sd = colour.SDS_ILLUMINANTS[source]
        return sd.wavelengths, sd.values
    if isinstance(source, (int, float)):
        sd = colour.sd_blackbody(source, colour.SpectralShape(360, 830, 1))
        return sd.wavelengths, sd.values
    return source


def colour_reflectance_xyz(colour, reflectance_pair, illuminant_pair):
    """colour-science's XYZ (Y of the white = 1) of a reflectance under an illuminant, both
    interpolated linearly onto the CIE 1931 observer's whole nanometres they share."""
    cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]
    start = max(math.ceil(reflectance_pair[0][0]), math.ceil(illuminant_pair[0][0]), cmfs.shape.start)
    end = min(math.floor(reflectance_pair[0][-1]), math.floor(illuminant_pair[0][-1]), cmfs.shape.end)
    shape = colour.SpectralShape(start, end, 1)
    sd_r = as_sd(colour, *reflectance_pair, shape)
    sd_s = as_sd(colour, *illuminant_pair, shape)
    trimmed = cmfs.copy().trim(shape)
    xyz = colour.sd_to_XYZ(sd_r, trimmed, illuminant=sd_s, method="Integration") / 100
    white = colour.sd_to_XYZ(colour.sd_ones(shape), trimmed, illuminant=sd_s, method="Integration") / 100
    return xyz, white


def patch(colour, checker, name):
    sd = colour.SDS_COLOURCHECKERS[checker][name]
    return sd.wavelengths, sd.values
