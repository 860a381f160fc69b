"""The render pass that tells which material or object each pixel shows, for the legibility
check: Cycles' Material or Object Index pass, EEVEE's Cryptomatte Material or Object pass.

Cycles keeps its index pass: one exact integer per pixel (the surface its first sample hit),
one channel to write and read, and the check's results for Cycles stay what they were. EEVEE
has no index passes; its Cryptomatte ids are read through the layer's manifest (the names
Blender hashed, addon/maths/cryptomatte.py), each pixel going to its id of most coverage.

Each pass is a small object: the settings it changes (for the caller to put back), how it
enables them, the EXR channels it needs and the label map (0: no region) it reads from the file.
"""

import json

import numpy as np

from .. import compat
from ..maths import cryptomatte, exr_io

CRYPTOMATTE_LAYERS = {"MATERIAL": "CryptoMaterial", "OBJECT": "CryptoObject"}
"""The Cryptomatte layers' names in a multilayer EXR, after the view layer's name and a dot."""


class IndexPass:
    """Cycles: each region's datablock gets pass_index = its label for the render."""

    def __init__(self, view_layer, by, ids):
        self.view_layer, self.ids = view_layer, ids
        self.use_pass = "use_pass_material_index" if by == "MATERIAL" else "use_pass_object_index"
        self.channel = f"{view_layer.name}.{compat.INDEX_PASS_CHANNELS[by]}"

    def settings(self):
        return [(self.view_layer, self.use_pass)] + [(datablock, "pass_index") for datablock in self.ids]

    def enable(self):
        setattr(self.view_layer, self.use_pass, True)
        for label, datablock in enumerate(self.ids, start=1):
            datablock.pass_index = label

    def channels(self):
        return [self.channel]

    def labels(self, channels, _path):
        return np.rint(channels[self.channel]).astype(np.int64)


CHECK_DEPTH = 2
"""The Cryptomatte levels (ranks) the check renders: the fewest Blender offers, one RGBA image
of two ranks. A pixel's label is its id of most coverage, which the ranks, sorted by coverage,
hold first; the default 6 would make EEVEE's file of a 1080p render twice as large to save and
read for ranks the check does not use."""


class CryptomattePass:
    """EEVEE: the view layer's Cryptomatte pass; ids to labels through its manifest."""

    def __init__(self, view_layer, by, ids):
        self.view_layer, self.ids = view_layer, ids
        self.use_pass = f"use_pass_cryptomatte_{by.lower()}"
        self.layer = f"{view_layer.name}.{CRYPTOMATTE_LAYERS[by]}"

    def settings(self):
        return [(self.view_layer, self.use_pass), (self.view_layer, "pass_cryptomatte_depth")]

    def enable(self):
        setattr(self.view_layer, self.use_pass, True)
        self.view_layer.pass_cryptomatte_depth = CHECK_DEPTH

    def channels(self):
        levels = (self.view_layer.pass_cryptomatte_depth + 1) // 2  # two ranks per RGBA image
        return [f"{self.layer}{level:02d}.{channel}" for level in range(levels) for channel in "rgba"]

    def labels(self, channels, path):
        ranks = cryptomatte.rank_channels(channels, self.layer)
        if not ranks:
            raise RuntimeError(f"the render wrote no Cryptomatte layer {self.layer!r}")
        ids, coverage = cryptomatte.dominant_ids([channels[id_] for id_, _ in ranks],
                                                 [channels[cover] for _, cover in ranks])
        manifest = self._manifest(exr_io.read_exr_strings(path))
        labels_by_id = {manifest[datablock.name]: label for label, datablock in enumerate(self.ids, start=1)
                        if datablock.name in manifest}  # a name not in it was not rendered
        return cryptomatte.label_map(ids, coverage, labels_by_id)

    def _manifest(self, strings):
        for name, value in strings.items():
            if name.startswith("cryptomatte/") and name.endswith("/name") and value == self.layer:
                return cryptomatte.manifest_ids(strings.get(name[:-len("name")] + "manifest", json.dumps({})))
        raise RuntimeError(f"the render wrote no Cryptomatte manifest for {self.layer!r}")


PASSES = {"CYCLES": IndexPass, compat.EEVEE_ENGINE: CryptomattePass}
"""The region pass of each engine the check renders with."""
