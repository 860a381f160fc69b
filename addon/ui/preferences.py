"""Add-on preferences: the defaults of materials and colour passes made from the UI.

The scripting API keeps its own documented defaults; these only seed what the UI's buttons
make (New Blinn-Phong Material, Convert to Blinn-Phong, Add Color Pass).
"""

import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, FloatVectorProperty, IntProperty

from ..scene import color_pass, materials
from ..maths import srgb

ADDON_PACKAGE = __package__.rsplit(".", 2)[0]
"""The extension's package (``bl_ext.<repo>.shading_lab``): the preferences' bl_idname."""

DEFICIENCY_ITEMS = (
    ("NONE", "Normal Vision", "No colour-vision deficiency"),
    ("PROTAN", "Protanopia", "Missing or weak long-wavelength (L) cones"),
    ("DEUTAN", "Deuteranopia", "Missing or weak medium-wavelength (M) cones"),
    ("TRITAN", "Tritanopia", "Missing or weak short-wavelength (S) cones"),
    ("ACHROMAT", "Achromatopsia", "No colour vision: Rec.709 luminance only"),
)
METHOD_ITEMS = (
    ("AUTO", "Automatic", "Brettel for tritanopia, Machado below full severity, Viénot otherwise"),
    ("VIENOT1999", "Viénot 1999", "One 3x3 matrix (protanopia and deuteranopia only)"),
    ("BRETTEL1997", "Brettel 1997", "Two half-planes, each with its own matrix"),
    ("MACHADO2009", "Machado 2009", "Matrices interpolated by severity"),
)
ENCODING_ITEMS = (
    ("SRGB", "sRGB", "The correct piecewise sRGB encoding"),
    ("GAMMA", "Gamma", "A plain power law x^(1/gamma)"),
    ("LINEAR", "Linear (Not Encoded)", "The classic mistake: linear values shown without encoding"),
    ("DOUBLE", "Double (Encoded Twice)", "The classic mistake: values encoded twice"),
    ("DIFFERENCE", "Difference", "|sRGB(x) - x^(1/gamma)| times the difference gain"),
)
STORAGE_ENCODING_ITEMS = (
    ("SRGB", "sRGB", "Store sRGB-encoded codes (fine steps in the darks)"),
    ("LINEAR", "Linear", "Store linear codes (visible banding in the darks)"),
)
SPECULAR_MODEL_ITEMS = (
    ("BLINN_PHONG", "Blinn-Phong", "(n·h)^p with the halfway vector h"),
    ("PHONG", "Phong", "(r·v)^p with the mirrored light direction r"),
)
UNITS_ITEMS = (
    ("CLASSIC", "Classic", "Unitless intensity I and attenuation 1 / (k0 + k1 d + k2 d²)"),
    ("PHYSICAL", "Physical", "Blender's light power in W (sun: W/m²) and inverse-square falloff"),
)
assert {item[0] for item in ENCODING_ITEMS} == set(srgb.ENCODINGS)
assert {item[0] for item in STORAGE_ENCODING_ITEMS} == set(srgb.STORAGE_ENCODINGS)


def _color(name, key, description):
    return FloatVectorProperty(name=name, description=description, subtype="COLOR", size=3, min=0.0,
                               soft_max=1.0, default=materials.DEFAULTS[key])


class SHADING_LAB_AddonPreferences(bpy.types.AddonPreferences):
    """Defaults for the materials and colour passes the Shading Lab UI makes."""

    bl_idname = ADDON_PACKAGE

    ambient: _color("Ambient (ka)", "ambient", "Ambient reflection coefficient ka of new materials")
    ambient_light: _color("Ambient Light (Ia)", "ambient_light", "Ambient light intensity Ia of new materials")
    diffuse: _color("Diffuse (kd)", "diffuse", "Diffuse coefficient kd of new materials")
    specular: _color("Specular (ks)", "specular", "Specular coefficient ks of new materials")
    shininess: FloatProperty(name="Shininess (p)", description="Phong exponent p of new materials", min=0.0,
                             soft_max=256.0, default=materials.DEFAULTS["shininess"])
    specular_model: EnumProperty(name="Specular Model", items=SPECULAR_MODEL_ITEMS, default="BLINN_PHONG")
    units: EnumProperty(name="Light Units", items=UNITS_ITEMS, default="CLASSIC")
    gate_specular: BoolProperty(name="Gate Specular", description="No highlight where n·l <= 0 (OpenGL)",
                                default=False)
    normalize: BoolProperty(name="Energy Normalization", default=False,
                            description="Multiply the specular term by (p + 8) / (8π) for Blinn-Phong, "
                                        "(p + 2) / (2π) for Phong")

    encoding: EnumProperty(name="Encoding", items=ENCODING_ITEMS, default=color_pass.DEFAULTS["encoding"])
    gamma: FloatProperty(name="Gamma", min=0.1, soft_max=4.0, default=color_pass.DEFAULTS["gamma"])
    storage_bits: IntProperty(name="Storage Bits", description="Quantize to this many bits (0: off)", min=0,
                              max=srgb.MAX_STORAGE_BITS, default=color_pass.DEFAULTS["storage_bits"])
    storage_encoding: EnumProperty(name="Storage Encoding", items=STORAGE_ENCODING_ITEMS,
                                   default=color_pass.DEFAULTS["storage_encoding"])
    deficiency: EnumProperty(name="Deficiency", items=DEFICIENCY_ITEMS, default="NONE")
    severity: FloatProperty(name="Severity", min=0.0, max=1.0, subtype="FACTOR",
                            default=color_pass.DEFAULTS["severity"])
    method: EnumProperty(name="Method", items=METHOD_ITEMS, default=color_pass.DEFAULTS["method"])
    use_compare: BoolProperty(name="Comparison Split", description="Show the image without the pass on the left",
                              default=False)

    def draw(self, _context):
        layout = self.layout
        layout.use_property_split = True
        split = layout.split()
        column = split.column(heading="New Materials")
        for key in ("ambient", "ambient_light", "diffuse", "specular", "shininess", "specular_model", "units",
                    "gate_specular", "normalize"):
            column.prop(self, key)
        column = split.column(heading="New Color Passes")
        for key in ("encoding", "gamma", "storage_bits", "storage_encoding", "deficiency", "severity", "method",
                    "use_compare"):
            column.prop(self, key)

    # -- what the operators use ----------------------------------------------------------------
    def material_keywords(self) -> dict:
        return {
            "ambient": tuple(self.ambient), "ambient_light": tuple(self.ambient_light),
            "diffuse": tuple(self.diffuse), "specular": tuple(self.specular), "shininess": self.shininess,
            "specular_model": self.specular_model, "units": self.units, "gate_specular": self.gate_specular,
            "normalize": self.normalize,
        }

    def pass_settings(self) -> dict:
        return dict(color_pass.DEFAULTS, encoding=self.encoding, gamma=self.gamma, storage_bits=self.storage_bits,
                    storage_encoding=self.storage_encoding,
                    deficiency=None if self.deficiency == "NONE" else self.deficiency,
                    severity=self.severity, method=self.method, compare=0.5 if self.use_compare else None)


def get(context):
    """The add-on's preferences, or None when it was registered without being enabled."""
    addon = context.preferences.addons.get(ADDON_PACKAGE)
    return addon.preferences if addon is not None else None


def material_keywords(context) -> dict:
    prefs = get(context)
    return prefs.material_keywords() if prefs is not None else {}


def pass_settings(context) -> dict:
    prefs = get(context)
    return prefs.pass_settings() if prefs is not None else dict(color_pass.DEFAULTS)


CLASSES = (SHADING_LAB_AddonPreferences,)
