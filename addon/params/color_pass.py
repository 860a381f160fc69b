"""The colour pass's parameters: the keywords of api.color_pass, in the API's order. The
identifiers are kept by saved scenes (the pass's JSON record) and users' scripts."""

from ..maths import cvd, daltonize, srgb
from .parameter import CHOICE, FLAG, INTEGER, NONE, REAL, Item, Parameter, by_keyword

COLOR_PASS = (
    Parameter("encoding", CHOICE, "SRGB", "Encoding", "How the display codes are made from display-linear values",
              items=(Item("SRGB", "sRGB", "The correct piecewise sRGB encoding"),
                     Item("GAMMA", "Gamma", "A plain power law x^(1/gamma)"),
                     Item("LINEAR", "Linear (Not Encoded)",
                          "The classic mistake: linear values shown without encoding"),
                     Item("DOUBLE", "Double (Encoded Twice)", "The classic mistake: values encoded twice"),
                     Item("DIFFERENCE", "Difference", "|sRGB(x) - x^(1/gamma)| times the difference gain")),
              choices=srgb.ENCODINGS, preference=True),
    Parameter("gamma", REAL, 2.2, "Gamma", "The exponent of the Gamma encoding", "the GAMMA/DIFFERENCE exponent, > 0",
              minimum=0.0, above_minimum=True,
              ui_options={"min": 0.1, "max": 10.0, "soft_max": 4.0, "step": 10, "precision": 2}, preference=True),
    Parameter("difference_gain", REAL, 10.0, "Difference Gain",
              "How much the difference view magnifies |sRGB(x) - x^(1/gamma)|", ">= 0", minimum=0.0,
              ui_options={"min": 0.0, "soft_max": 50.0, "precision": 1}),
    Parameter("storage_bits", INTEGER, 0, "Storage Bits", "Quantize the stored values to this many bits (0: off)",
              f"0 (off) to {srgb.MAX_STORAGE_BITS}", minimum=0, maximum=srgb.MAX_STORAGE_BITS,
              ui_options={"min": 0, "max": srgb.MAX_STORAGE_BITS}, preference=True),
    Parameter("storage_encoding", CHOICE, "SRGB", "Storage Encoding", "How the quantized values are stored",
              items=(Item("SRGB", "sRGB", "Store sRGB-encoded codes (fine steps in the darks)"),
                     Item("LINEAR", "Linear", "Store linear codes (visible banding in the darks)")),
              choices=srgb.STORAGE_ENCODINGS, preference=True),
    Parameter("compare", REAL, None, "Split Position", "Where the split is, as a fraction of the width",
              "none or a split position in (0, 1)", minimum=0.0, maximum=1.0, above_minimum=True,
              below_maximum=True, optional=True, ui_options={"min": 0.01, "max": 0.99, "subtype": "FACTOR"}),
    Parameter("deficiency", CHOICE, None, "Deficiency", "The colour-vision deficiency to simulate", optional=True,
              items=(Item(NONE, "Normal Vision", "No colour-vision deficiency"),
                     Item("PROTAN", "Protanopia", "Missing or weak long-wavelength (L) cones"),
                     Item("DEUTAN", "Deuteranopia", "Missing or weak medium-wavelength (M) cones"),
                     Item("TRITAN", "Tritanopia", "Missing or weak short-wavelength (S) cones"),
                     Item("ACHROMAT", "Achromatopsia", "No colour vision: Rec.709 luminance only")),
              choices=cvd.DEFICIENCIES, preference=True),
    Parameter("severity", REAL, 1.0, "Severity", "0: normal vision, 1: dichromacy", "0 to 1",
              minimum=0.0, maximum=1.0, ui_options={"min": 0.0, "max": 1.0, "subtype": "FACTOR"}, preference=True),
    Parameter("method", CHOICE, "AUTO", "Method", "The simulation model (see the README)",
              items=(Item("AUTO", "Automatic", "Brettel for tritanopia, Machado below full severity, Viénot otherwise"),
                     Item("VIENOT1999", "Viénot 1999", "One 3x3 matrix (protanopia and deuteranopia only)"),
                     Item("BRETTEL1997", "Brettel 1997", "Two half-planes, each with its own matrix"),
                     Item("MACHADO2009", "Machado 2009", "Matrices interpolated by severity")),
              choices=cvd.METHODS, preference=True),
    Parameter("split_labels", FLAG, False, "Split Labels",
              "Name each side of the split in the image (off: clean output); the UI turns it on for new passes",
              "on or off (names on the split's sides)"),
    Parameter("daltonize", FLAG, False, "Daltonize",
              "Show the render corrected for the chosen deficiency instead of simulated (Fidaner et al. 2005: "
              "the differences that deficiency loses moved into colours it still sees)",
              "on or off (the deficiency corrected instead of simulated)"),
)
BY_KEYWORD = by_keyword(COLOR_PASS)
DEFAULTS = {row.keyword: row.default for row in COLOR_PASS}

ANOMALY_LABELS = {"PROTAN": "Protanomaly", "DEUTAN": "Deuteranomaly", "TRITAN": "Tritanomaly",
                  "ACHROMAT": "Achromatopsia"}
"""Each deficiency's name below full severity (anomalous trichromacy)."""


def item_label(keyword, identifier):
    """The UI's label of one item of an enum row (e.g. "Deuteranopia" for deficiency DEUTAN)."""
    return next(item.label for item in BY_KEYWORD[keyword].items if item.identifier == identifier)


DALTONIZED_PREFIX = "Daltonized for "
"""The split's right label starts with it when the pass daltonizes ("Daltonized for Deuteranopia, ...")."""


def check_daltonize(settings: dict):
    """ValueError ``daltonize=True: ...`` when the pass is to daltonize a deficiency the
    correction cannot take (none, or achromatopsia)."""
    if not settings["daltonize"]:
        return
    deficiency = settings["deficiency"]
    choose = "choose deficiency=" + ", ".join(map(repr, daltonize.DALTONIZE_DEFICIENCIES[:-1])) + \
        f" or {daltonize.DALTONIZE_DEFICIENCIES[-1]!r}"
    if deficiency is None:
        raise ValueError(f"daltonize=True: deficiency=None has nothing to correct; {choose}")
    if deficiency not in daltonize.DALTONIZE_DEFICIENCIES:
        raise ValueError(f"daltonize=True: deficiency={deficiency!r} leaves no colour to move the lost "
                         f"differences into; {choose}")


def split_label_texts(settings: dict) -> tuple:
    """The split's labels in the UI's words: ("Normal Vision", what the right side shows),
    e.g. "Deuteranopia, Viénot 1999", "Protanomaly 60 %, Machado 2009, Gamma 2.2 encoding" or,
    daltonizing, "Daltonized for Deuteranopia, Viénot 1999"."""
    parts = []
    deficiency, severity = settings["deficiency"], settings["severity"]
    if deficiency is not None:
        name = item_label("deficiency", deficiency) if severity == 1.0 else \
            f"{ANOMALY_LABELS[deficiency]} {100 * severity:g} %"
        if settings["daltonize"]:
            name = DALTONIZED_PREFIX + name
        method = cvd.resolve_method(deficiency, severity, settings["method"])
        parts += [name] + [item.label for item in BY_KEYWORD["method"].items if item.identifier == method]
    encoding = settings["encoding"]
    if encoding == "GAMMA":
        parts.append(f"{item_label('encoding', encoding)} {settings['gamma']:g} encoding")
    elif encoding == "DIFFERENCE":
        parts.append(f"{item_label('encoding', encoding)} (gamma {settings['gamma']:g}, "
                     f"gain {settings['difference_gain']:g})")
    elif encoding != "SRGB" or not parts:
        parts.append(item_label("encoding", encoding) + (" encoding" if encoding == "SRGB" else ""))
    if settings["storage_bits"]:
        parts.append(f"{settings['storage_bits']}-bit {item_label('storage_encoding', settings['storage_encoding'])} "
                     "storage")
    return item_label("deficiency", NONE), ", ".join(parts)
