"""
Cryptomatte
===========

Reads which object or material each pixel shows from a render's Cryptomatte
passes :cite:`Friedman2015` (EEVEE's only per-object pass; Cycles has them
too), for :mod:`regions`:

-   :func:`manifest_ids`: the pixel id of each name of a layer's manifest.
-   :func:`rank_channels`: a layer's (id, coverage) channel pairs, by rank.
-   :func:`dominant_ids`: each pixel's id of highest coverage.
-   :func:`label_map`: those ids as integer region labels.

Definitions
-----------
-   A Cryptomatte *layer* (e.g. ``"ViewLayer.CryptoObject"``) is stored as
    RGBA images ``<layer>00``, ``<layer>01``... each holding two *ranks*:
    the id of one name in R (B) and the fraction of the pixel it covers in G
    (A). A pixel lists the names it shows, most coverage first.
-   An *id* is the 32-bit MurmurHash3_x86_32 (seed 0) of the name's UTF-8
    bytes, stored as the bits of a float32 whose exponent is moved into
    [1, 254] (no denormal, infinity or NaN). The header attribute
    ``cryptomatte/<key>/manifest`` maps each name to the hash as 8 hex digits
    (the hash before that move, which :func:`float_id_bits` applies).
-   The *dominant id* of a pixel is the id of its rank of highest coverage:
    an anti-aliased edge pixel belongs to the surface that covers most of it
    (its colour is a blend, which the region's median then outvotes).

References
----------
-   :cite:`Friedman2015` : Friedman, J., & Jones, A. C. (2015). Fully
    Automatic ID Mattes with Support for Motion Blur and Transparency.
    SIGGRAPH 2015 Posters; the Cryptomatte specification 1.2.0 (Psyop).
"""

from __future__ import annotations

import json
import re

import numpy as np

__all__ = ["float_id_bits", "manifest_ids", "rank_channels", "dominant_ids", "label_map"]

EXPONENT_MASK = 0xFF << 23


def float_id_bits(hashes) -> np.ndarray:
    """The uint32 bits of the float ids of 32-bit name hashes: the exponent
    clamped to [1, 254], sign and mantissa kept (the specification's
    conversion; ids already converted are unchanged)."""
    hashes = np.asarray(hashes, dtype=np.uint32)
    exponent = np.clip((hashes & EXPONENT_MASK) >> 23, 1, 254).astype(np.uint32)
    return (hashes & ~np.uint32(EXPONENT_MASK)) | (exponent << 23)


def manifest_ids(manifest: str) -> dict:
    """{name: uint32 bits of its float id} from a manifest's JSON
    (``{"name": "8 hex digits"}``)."""
    hashes = json.loads(manifest)
    if not isinstance(hashes, dict) or not all(isinstance(value, str) for value in hashes.values()):
        raise ValueError(f"manifest={manifest[:80]!r}: expected a JSON object of name to hex hash")
    bits = float_id_bits([int(value, 16) for value in hashes.values()])
    return dict(zip(hashes, bits.tolist()))


def rank_channels(channel_names, layer: str) -> list:
    """[(id channel, coverage channel)] of ``layer``'s ranks, rank 0 first,
    from the channel names of a multilayer file (e.g.
    ``"ViewLayer.CryptoObject00.r"``; R/G/B/A in either case)."""
    pattern = re.compile(re.escape(layer) + r"(\d\d)\.([rgbaRGBA])$")
    found = {}
    for name in channel_names:
        match = pattern.match(name)
        if match:
            found[(int(match[1]), "rgba".index(match[2].lower()))] = name
    ranks = []
    for level in sorted({level for level, _channel in found}):
        for first in (0, 2):
            pair = (found.get((level, first)), found.get((level, first + 1)))
            if None not in pair:
                ranks.append(pair)
    return ranks


def dominant_ids(ids, coverages) -> tuple:
    """(uint32 id bits, coverage) of each pixel's rank of highest coverage;
    ``ids`` and ``coverages`` are sequences of float32 images, one per rank
    (as :func:`rank_channels` orders them). The first rank wins a tie."""
    ids = np.stack([np.asarray(image, dtype=np.float32) for image in ids]).view(np.uint32)
    coverages = np.stack([np.asarray(image, dtype=np.float32) for image in coverages])
    best = np.argmax(coverages, axis=0)[None]
    return np.take_along_axis(ids, best, 0)[0], np.take_along_axis(coverages, best, 0)[0]


def label_map(ids, coverage, labels_by_id: dict) -> np.ndarray:
    """Integer labels (int64) of the pixels whose dominant id is a key of
    ``labels_by_id`` ({uint32 id bits: label}) with coverage above 0; 0
    elsewhere (the background and every other name)."""
    ids = np.asarray(ids, dtype=np.uint32)
    keys = np.array(sorted(labels_by_id), dtype=np.uint32)
    labels = np.zeros(ids.shape, dtype=np.int64)
    if not len(keys):
        return labels
    position = np.minimum(np.searchsorted(keys, ids), len(keys) - 1)
    found = (keys[position] == ids) & (np.asarray(coverage) > 0)
    values = np.array([labels_by_id[key] for key in keys.tolist()], dtype=np.int64)
    labels[found] = values[position[found]]
    return labels
