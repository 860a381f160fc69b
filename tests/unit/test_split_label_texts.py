"""The split labels' words (addon/params/color_pass.split_label_texts), as the issue and the UI
spell them, typed here by hand."""

import pytest

from shading_lab.addon.params import color_pass


@pytest.mark.parametrize("settings, right", [
    (dict(deficiency="DEUTAN", method="VIENOT1999"), "Deuteranopia, Viénot 1999"),
    (dict(deficiency="PROTAN", severity=0.6), "Protanomaly 60 %, Machado 2009"),
    (dict(deficiency="TRITAN"), "Tritanopia, Brettel 1997"),
    (dict(deficiency="ACHROMAT"), "Achromatopsia"),
    (dict(deficiency="DEUTAN", method="VIENOT1999", daltonize=True), "Daltonized for Deuteranopia, Viénot 1999"),
    (dict(deficiency="PROTAN", severity=0.6, daltonize=True, storage_bits=5),
     "Daltonized for Protanomaly 60 %, Machado 2009, 5-bit sRGB storage"),
    (dict(encoding="GAMMA"), "Gamma 2.2 encoding"),
    (dict(encoding="DIFFERENCE", gamma=1.8, difference_gain=5.0), "Difference (gamma 1.8, gain 5)"),
    (dict(encoding="LINEAR", storage_bits=5, storage_encoding="LINEAR"), "Linear (Not Encoded), 5-bit Linear storage"),
    (dict(), "sRGB encoding"),
])
def test_the_labels_are_the_uis_words(settings, right):
    assert color_pass.split_label_texts(dict(color_pass.DEFAULTS, **settings)) == ("Normal Vision", right)
