"""
sRGB, Gamma and the Display-Pass Contract
=========================================

Defines the *IEC 61966-2-1* sRGB transfer functions, pure power-law gammas,
storage quantisation, the code values shown by the *Shading Lab* display pass
and a few facts about quantising dark values:

-   :func:`srgb_encode`, :func:`srgb_decode`
-   :func:`gamma_encode`, :func:`gamma_decode`
-   :func:`quantize`
-   :func:`display_code`, :func:`display_linear`, :func:`code8`
-   :func:`lightness_cie1976`, :func:`codes_below_lightness`,
    :func:`max_lightness_step`

All functions take scalars or arrays and compute in float64. Scalars come
back as :class:`numpy.float64`, arrays as :class:`numpy.ndarray`.

References
----------
-   :cite:`IEC1999` : International Electrotechnical Commission. (1999).
    IEC 61966-2-1:1999 - Multimedia systems and equipment - Colour measurement
    and management - Part 2-1: Colour management - Default RGB colour space -
    sRGB.
-   :cite:`CIE2004` : CIE. (2004). CIE 15:2004 Colorimetry, 3rd edition,
    section 8.2.1.1 (CIE 1976 lightness L*).
"""

from __future__ import annotations

import numpy as np

from .checks import as_float_array, choice, describe, integer, real

__all__ = [
    "SRGB_LINEAR_THRESHOLD",
    "SRGB_ENCODED_THRESHOLD",
    "MAX_STORAGE_BITS",
    "CIE_EPSILON",
    "CIE_KAPPA",
    "ENCODINGS",
    "STORAGE_ENCODINGS",
    "srgb_encode",
    "srgb_decode",
    "gamma_encode",
    "gamma_decode",
    "quantize",
    "display_code",
    "display_linear",
    "code8",
    "lightness_cie1976",
    "codes_below_lightness",
    "max_lightness_step",
]

SRGB_LINEAR_SLOPE = 12.92
SRGB_LINEAR_THRESHOLD = 0.0031308
# The standard prints 0.04045; the exact image of the linear segment's end
# (0.040449936) makes decode invert encode there, as colour-science does.
SRGB_ENCODED_THRESHOLD = SRGB_LINEAR_THRESHOLD * SRGB_LINEAR_SLOPE
SRGB_EXPONENT = 2.4
SRGB_OFFSET = 0.055

MAX_STORAGE_BITS = 16

ENCODINGS = ("SRGB", "GAMMA", "LINEAR", "DOUBLE", "DIFFERENCE")
STORAGE_ENCODINGS = ("LINEAR", "SRGB")

CIE_EPSILON = (6 / 29) ** 3
CIE_KAPPA = (29 / 3) ** 3


def _unwrap(array: np.ndarray):
    """Return 0-d arrays as numpy scalars, other arrays unchanged."""
    return array[()]


def _round_half_up(values: np.ndarray) -> np.ndarray:
    # numpy.round rounds half to even; a node graph does floor(v + 0.5).
    return np.floor(values + 0.5)


def srgb_encode(x):
    """
    Encode linear values with the piecewise *sRGB* inverse EOTF.

    Parameters
    ----------
    x
        Linear values, nominally in [0, 1]. Values at or below the threshold
        0.0031308 (negatives included) use the linear segment 12.92 x; values
        above 1 continue the power segment.

    Returns
    -------
    :class:`numpy.float64` or :class:`numpy.ndarray`
        Encoded values V.

    References
    ----------
    :cite:`IEC1999`

    Examples
    --------
    >>> float(srgb_encode(0.18))  # doctest: +ELLIPSIS
    0.4613561...
    """

    x = as_float_array(x, "x")
    power = np.power(np.maximum(x, SRGB_LINEAR_THRESHOLD), 1 / SRGB_EXPONENT)
    # 1.055 p - 0.055, written so that 1 encodes to exactly 1.
    encoded = np.where(
        x <= SRGB_LINEAR_THRESHOLD,
        x * SRGB_LINEAR_SLOPE,
        power + SRGB_OFFSET * (power - 1),
    )
    return _unwrap(encoded)


def srgb_decode(v):
    """
    Decode *sRGB* encoded values to linear values (the *sRGB* EOTF).

    Parameters
    ----------
    v
        Encoded values, nominally in [0, 1]. Values at or below
        :data:`SRGB_ENCODED_THRESHOLD` (negatives included) use the linear
        segment v / 12.92; values above 1 continue the power segment.

    Returns
    -------
    :class:`numpy.float64` or :class:`numpy.ndarray`
        Linear values.

    References
    ----------
    :cite:`IEC1999`

    Examples
    --------
    >>> float(srgb_decode(1 / 255))  # doctest: +ELLIPSIS
    0.0003035...
    """

    v = as_float_array(v, "v")
    base = (np.maximum(v, SRGB_ENCODED_THRESHOLD) + SRGB_OFFSET) / (1 + SRGB_OFFSET)
    decoded = np.where(
        v <= SRGB_ENCODED_THRESHOLD,
        v / SRGB_LINEAR_SLOPE,
        np.power(base, SRGB_EXPONENT),
    )
    return _unwrap(decoded)


def gamma_encode(x, gamma):
    """
    Encode linear values with a pure power law, V = x^(1 / gamma).

    Parameters
    ----------
    x
        Linear values; negative values give 0.
    gamma
        Display gamma, a finite real number > 0, e.g. 2.2.

    Returns
    -------
    :class:`numpy.float64` or :class:`numpy.ndarray`
        Encoded values.

    References
    ----------
    :cite:`IEC1999` (annex: the 2.2 power law that sRGB approximates)
    """

    x = as_float_array(x, "x")
    gamma = real(gamma, "gamma", 0.0, above_minimum=True)
    return _unwrap(np.power(np.maximum(x, 0.0), 1 / gamma))


def gamma_decode(v, gamma):
    """
    Decode power-law encoded values, x = V^gamma.

    Parameters
    ----------
    v
        Encoded values; negative values give 0.
    gamma
        Display gamma, a finite real number > 0, e.g. 2.2.

    Returns
    -------
    :class:`numpy.float64` or :class:`numpy.ndarray`
        Linear values.
    """

    v = as_float_array(v, "v")
    gamma = real(gamma, "gamma", 0.0, above_minimum=True)
    return _unwrap(np.power(np.maximum(v, 0.0), gamma))


def quantize(x, bits, storage_encoding):
    """
    Round linear values to the codes of an N-bit storage and decode them.

    With M = 2^N - 1 and rounding half up, round(v) = floor(v + 0.5) (what a
    node graph computes; :func:`numpy.round` would round half to even):

    -   *LINEAR* storage: q = round(x M) / M
    -   *SRGB* storage: q = srgb_decode(round(srgb_encode(x) M) / M)

    Parameters
    ----------
    x
        Linear values, clipped to [0, 1] before quantising.
    bits
        Storage bit depth N, an integer in [0, 16]; 0 turns quantisation off
        and returns ``x`` unchanged (not clipped).
    storage_encoding
        How the codes are stored, one of :data:`STORAGE_ENCODINGS`.

    Returns
    -------
    :class:`numpy.float64` or :class:`numpy.ndarray`
        Quantised linear values; quantising them again changes nothing.

    Examples
    --------
    >>> float(quantize(0.5, 8, "LINEAR")) == 128 / 255
    True
    """

    x = as_float_array(x, "x")
    bits = integer(bits, "bits", 0, MAX_STORAGE_BITS)
    storage_encoding = choice(
        storage_encoding, "storage_encoding", STORAGE_ENCODINGS
    )
    if bits == 0:
        return _unwrap(x)
    levels = 2**bits - 1
    x = np.clip(x, 0.0, 1.0)
    if storage_encoding == "LINEAR":
        return _unwrap(_round_half_up(x * levels) / levels)
    return srgb_decode(_round_half_up(srgb_encode(x) * levels) / levels)


def display_code(x, *, encoding="SRGB", gamma=2.2, difference_gain=10.0,
                 storage_bits=0, storage_encoding="SRGB"):
    """
    Return the display code value (0..1, before 8-bit rounding) that the
    display pass shows for display-linear values.

    ``x`` is clipped to [0, 1], quantised with :func:`quantize` to q, then:

    -   *SRGB*: srgb_encode(q), the correct encoding.
    -   *GAMMA*: q^(1 / gamma).
    -   *LINEAR*: q, i.e. the encoding forgotten.
    -   *DOUBLE*: srgb_encode(srgb_encode(q)), the encoding applied twice.
    -   *DIFFERENCE*: clip(|srgb_encode(q) - q^(1 / gamma)| difference_gain,
        0, 1), where sRGB and the power law disagree.

    Parameters
    ----------
    x
        Display-linear values.
    encoding
        One of :data:`ENCODINGS`.
    gamma
        Power-law gamma for *GAMMA* and *DIFFERENCE*, a finite real > 0.
    difference_gain
        Amplification for *DIFFERENCE*, a finite real >= 0.
    storage_bits
        Storage bit depth, an integer in [0, 16]; 0 is no quantisation.
    storage_encoding
        Storage encoding, one of :data:`STORAGE_ENCODINGS`.

    Returns
    -------
    :class:`numpy.float64` or :class:`numpy.ndarray`
        Display code values in [0, 1].

    References
    ----------
    :cite:`IEC1999`
    """

    x = np.clip(as_float_array(x, "x"), 0.0, 1.0)
    encoding = choice(encoding, "encoding", ENCODINGS)
    gamma = real(gamma, "gamma", 0.0, above_minimum=True)
    difference_gain = real(difference_gain, "difference_gain", 0.0)
    integer(storage_bits, "storage_bits", 0, MAX_STORAGE_BITS)
    choice(storage_encoding, "storage_encoding", STORAGE_ENCODINGS)

    q = quantize(x, storage_bits, storage_encoding)
    if encoding == "SRGB":
        return srgb_encode(q)
    if encoding == "GAMMA":
        return gamma_encode(q, gamma)
    if encoding == "LINEAR":
        return q
    if encoding == "DOUBLE":
        return srgb_encode(srgb_encode(q))
    difference = np.abs(srgb_encode(q) - gamma_encode(q, gamma)) * difference_gain
    return _unwrap(np.clip(difference, 0.0, 1.0))


def display_linear(x, **display_settings):
    """
    Return the scene-linear value the compositor must output so that
    Blender's *Standard* view transform (the *sRGB* encoding) writes
    :func:`display_code`, i.e. srgb_decode(display_code(x, ...)).

    Parameters
    ----------
    x
        Display-linear values.
    display_settings
        The keyword arguments of :func:`display_code`.

    Returns
    -------
    :class:`numpy.float64` or :class:`numpy.ndarray`
        Scene-linear values in [0, 1].
    """

    return srgb_decode(display_code(x, **display_settings))


def code8(v):
    """
    Return the 8-bit code floor(255 v + 0.5) of display code values.

    Parameters
    ----------
    v
        Display code values; clipped to [0, 1], NaN is refused.

    Returns
    -------
    :class:`int` or :class:`numpy.ndarray` of int64
        Codes in [0, 255].
    """

    values = as_float_array(v, "v")
    if np.isnan(values).any():
        raise ValueError(f"v={describe(v)}: expected no NaN")
    codes = _round_half_up(255 * np.clip(values, 0.0, 1.0)).astype(np.int64)
    return int(codes) if codes.ndim == 0 else codes


def lightness_cie1976(y):
    """
    Return CIE 1976 lightness L* = 116 f(Y) - 16 of relative luminance Y,
    with f(t) = t^(1/3) above (6/29)^3 and the linear part
    L* = (29/3)^3 Y below.

    Parameters
    ----------
    y
        Relative luminance, Y = 1 for the white point.

    Returns
    -------
    :class:`numpy.float64` or :class:`numpy.ndarray`
        Lightness L* in [0, 100] for Y in [0, 1].

    References
    ----------
    :cite:`CIE2004`
    """

    y = as_float_array(y, "y")
    cube_root = 116 * np.cbrt(y) - 16
    return _unwrap(np.where(y > CIE_EPSILON, cube_root, CIE_KAPPA * y))


def _storage_lightness(bits, storage_encoding) -> np.ndarray:
    """Return L* of every code of an N-bit storage, in code order."""
    bits = integer(bits, "bits", 1, MAX_STORAGE_BITS)
    storage_encoding = choice(
        storage_encoding, "storage_encoding", STORAGE_ENCODINGS
    )
    codes = np.arange(2**bits) / (2**bits - 1)
    linear = codes if storage_encoding == "LINEAR" else srgb_decode(codes)
    return lightness_cie1976(linear)


def codes_below_lightness(bits, storage_encoding, lightness=50.0) -> int:
    """
    Count the codes of an N-bit storage whose linear value Y has L* strictly
    below ``lightness``; code 0 (black) counts.

    Parameters
    ----------
    bits
        Storage bit depth, an integer in [1, 16].
    storage_encoding
        One of :data:`STORAGE_ENCODINGS`.
    lightness
        L* limit, a finite real in (0, 100].

    Returns
    -------
    int
        Number of codes, e.g. 47 for 8-bit *LINEAR* and 119 for 8-bit *SRGB*
        below L* = 50.

    References
    ----------
    :cite:`CIE2004`, :cite:`IEC1999`
    """

    lightness = real(lightness, "lightness", 0.0, 100.0, above_minimum=True)
    below = _storage_lightness(bits, storage_encoding) < lightness
    return int(np.count_nonzero(below))


def max_lightness_step(bits, storage_encoding, below=50.0) -> float:
    """
    Return the largest Delta L* between neighbouring codes k, k + 1 of an
    N-bit storage, over the codes k whose L* is below ``below`` (the step
    leaving that range included).

    Parameters
    ----------
    bits
        Storage bit depth, an integer in [1, 16].
    storage_encoding
        One of :data:`STORAGE_ENCODINGS`.
    below
        L* limit, a finite real in (0, 100].

    Returns
    -------
    float
        Largest step, e.g. 3.54 (code 0 to 1) for 8-bit *LINEAR* and 0.51
        for 8-bit *SRGB* below L* = 50.

    References
    ----------
    :cite:`CIE2004`, :cite:`IEC1999`
    """

    below = real(below, "below", 0.0, 100.0, above_minimum=True)
    lightness = _storage_lightness(bits, storage_encoding)
    starts_below = lightness[:-1] < below
    return float(np.diff(lightness)[starts_below].max())
