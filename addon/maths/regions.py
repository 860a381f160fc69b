"""
Regions of an Image
===================

Finds each region of an image (a render's material or object, from an index
or Cryptomatte pass) and its representative colour, for :mod:`legibility`:

-   :func:`region_statistics`

Definitions
-----------
-   *Representative colour*: the per-channel median of the region's pixels in
    linear RGB (:data:`REPRESENTATIVE_STATISTIC`); the legibility check takes
    it of the render's scene-linear pixels and then shows it through the
    view transform (display-linear). Under shading, a region of one albedo
    has pixels s * albedo, and the per-channel median is median(s) * albedo:
    the colour of a real pixel of the region, with its hue, so its display
    colour is that pixel's. A median ignores the minorities that pull a
    mean: specular highlights, and anti-aliased edge pixels blended with the
    neighbours. It is unchanged by any per-channel monotone encoding (the
    same in linear light, in sRGB codes, or after a view transform that acts
    on each channel alone, such as Standard) and stays in the range of the
    pixels.
"""

from __future__ import annotations

import numpy as np

from .checks import as_float_array, describe

__all__ = ["REPRESENTATIVE_STATISTIC", "MAX_REGIONS", "region_statistics"]

REPRESENTATIVE_STATISTIC = "MEDIAN_LINEAR_RGB"
MAX_REGIONS = 2**16 - 2  # region codes are 16-bit, one code for "no region"


def region_statistics(image, labels, names) -> list:
    """
    Return each region's pixel count and representative colour.

    Parameters
    ----------
    image
        Linear RGB, shape (H, W, 3) (the check's: scene-linear).
    labels
        Integer label map, shape (H, W), e.g. a render's index pass.
    names
        Mapping of label to region name; pixels whose label is not a key
        (the background) belong to no region.

    Returns
    -------
    list
        One dict per entry of ``names``, in its order: ``"name"``,
        ``"label"``, ``"pixel_count"`` and ``"color"``, the per-channel
        median in linear RGB (a list of 3 floats), or None for a region with
        no visible pixel.

    Examples
    --------
    >>> image = np.array([[[0.2, 0.1, 0.0], [0.4, 0.2, 0.0], [1.0, 1.0, 1.0]]])
    >>> region_statistics(image, np.array([[1, 1, 1]]), {1: "Red"})[0]["color"]
    [0.4, 0.2, 0.0]
    """

    image = np.asarray(image)
    if image.dtype not in (np.float32, np.float64):  # a render's float32 is read as it is
        image = as_float_array(image, "image")
    if image.ndim != 3 or image.shape[-1] != 3:
        raise ValueError(f"image has shape {image.shape}: expected shape (H, W, 3)")
    label_map = np.asarray(labels)
    if label_map.dtype.kind not in "iu":
        raise ValueError(f"labels has dtype {label_map.dtype}: expected integers")
    if label_map.shape != image.shape[:-1]:
        raise ValueError(f"labels has shape {label_map.shape}: expected the image's "
                         f"{image.shape[:-1]}")
    if (not hasattr(names, "items") or len(names) > MAX_REGIONS
            or not all(isinstance(label, (int, np.integer)) for label in names)):
        raise ValueError(f"names={describe(names)}: expected a mapping of integer label to "
                         f"name, at most {MAX_REGIONS} entries")
    keys = np.array(sorted(names), dtype=np.int64)
    flat_labels = label_map.reshape(-1)
    # One stable sort by region (radix on 16-bit codes) instead of one
    # boolean gather of the whole image per region.
    if not len(keys):
        return []
    position = np.minimum(np.searchsorted(keys, flat_labels), len(keys) - 1)
    in_region = keys[position] == flat_labels
    codes = np.where(in_region, position, len(keys)).astype(np.uint16)
    order = np.argsort(codes, kind="stable")
    counts = np.bincount(codes, minlength=len(keys) + 1)[:-1]
    ends = np.cumsum(counts)
    flat = image.reshape(-1, 3)
    by_region = [np.take(flat[:, channel], order[:ends[-1]]) for channel in range(3)]
    statistics = {}
    for key, count, end in zip(keys.tolist(), counts.tolist(), ends.tolist()):
        statistics[key] = (count, [_median(channel[end - count:end]) for channel in by_region] if count else None)
    return [{"name": name, "label": int(label), "pixel_count": statistics[label][0],
             "color": statistics[label][1]} for label, name in names.items()]


def _median(values) -> float:
    """np.median of the values in float64, from a partition of the values in their own type."""
    middle = len(values) // 2
    if len(values) % 2:
        return float(np.partition(values, middle)[middle])
    low, high = np.partition(values, (middle - 1, middle))[middle - 1:middle + 1]
    return (float(low) + float(high)) / 2
