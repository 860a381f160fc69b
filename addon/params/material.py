"""The Blinn-Phong material's parameters: the keywords of api.blinn_phong_material, in the
API's order (its TypeError lists them so). Each sets inputs of the "Shading Lab Blinn-Phong"
group; their names and the identifiers of the choices are kept by saved files and users'
scripts: never rename them."""

from .parameter import CHOICE, COLOR, FLAG, REAL, TERMS, Item, Parameter, by_keyword

SHININESS_UI_MAX = 1024.0
"""The UI's range for p (Blender Internal's hardness went to 511); scripts may set any p >= 0."""

_GREY_OR_RGB = "a grey level or R:G:B"
_ON_OFF = "on or off"
_LIGHTS_NOT_LOOK = ("a property of the scene's lights and camera, not of a material's look (and the "
                    "presets 0.2.0 shipped and users saved do not set it)")

MATERIAL = (
    Parameter("ambient", COLOR, (0.1, 0.1, 0.1), "Ambient (ka)", "ka: ambient reflection coefficient",
              f"ka, {_GREY_OR_RGB}", socket="Ambient", group_panel="Material", draw="color", preference=True),
    Parameter("ambient_light", COLOR, (1.0, 1.0, 1.0), "Ambient Light (Ia)", "Ia: ambient light intensity",
              f"Ia, {_GREY_OR_RGB}", socket="Ambient Light", group_panel="Material", draw="color",
              preference=True),
    Parameter("diffuse", COLOR, (0.8, 0.8, 0.8), "Diffuse (kd)", "kd: diffuse (Lambert) coefficient",
              f"kd, {_GREY_OR_RGB}", socket="Diffuse", group_panel="Material", draw="color", preference=True),
    Parameter("specular", COLOR, (0.5, 0.5, 0.5), "Specular (ks)", "ks: specular coefficient",
              f"ks, {_GREY_OR_RGB}", socket="Specular", group_panel="Material", draw="color", preference=True),
    Parameter("shininess", REAL, 32.0, "Shininess (p)", "p: Phong exponent (0 gives a constant highlight)",
              "Blinn-Phong exponent p >= 0, e.g. 8,32,128", minimum=0.0, socket="Shininess",
              group_panel="Material", draw="slider", ui_options={"soft_max": SHININESS_UI_MAX}, preference=True),
    Parameter("emission", COLOR, (0.0, 0.0, 0.0), "Emission", "Emitted colour added to L", _GREY_OR_RGB,
              socket="Emission", group_panel="Material", draw="color"),
    Parameter("units", CHOICE, "CLASSIC", "Light Units",
              "Light intensity from Blender's Watts, exposure and inverse-square falloff",
              items=(Item("CLASSIC", "Classic", "Unitless intensity I and attenuation 1 / (k0 + k1 d + k2 d²)"),
                     Item("PHYSICAL", "Physical (W)",
                          "Blender's light power in W (sun: W/m²) and inverse-square falloff")),
              socket="Physical Units", socket_on="PHYSICAL", group_panel="Options", draw="either_or",
              preference=True, preset_exclusion=_LIGHTS_NOT_LOOK),
    Parameter("specular_model", CHOICE, "BLINN_PHONG", "Specular Model",
              "Phong (r.v)^p instead of Blinn-Phong (n.h)^p",
              items=(Item("BLINN_PHONG", "Blinn-Phong", "(n·h)^p with the halfway vector h"),
                     Item("PHONG", "Phong", "(r·v)^p with the mirrored light direction r")),
              socket="Phong", socket_on="PHONG", group_panel="Options", draw="either_or", preference=True),
    Parameter("gate_specular", FLAG, False, "Gate Specular (n·l > 0)", "No highlight where n.l <= 0 (OpenGL)",
              _ON_OFF, socket="Gate Specular", group_panel="Options", draw="option", preference=True),
    Parameter("normalize", FLAG, False, "Energy Normalization",
              "Energy-normalised lobe: (p + 8) / (8 pi) Blinn-Phong, (p + 2) / (2 pi) Phong",
              _ON_OFF, socket="Normalize", group_panel="Options", draw="option", preference=True),
    Parameter("shading_space", CHOICE, "LINEAR", "Shade in Gamma Space (Mistake)",
              "The classic mistake: shade sRGB-encoded colours and show the result as if encoded",
              items=(Item("LINEAR", "Linear", "Shade scene-linear colours (correct)"),
                     Item("GAMMA", "Gamma", "Shade sRGB-encoded colours (the classic mistake)")),
              socket="Gamma Space", socket_on="GAMMA", group_panel="Options", draw="option"),
    Parameter("viewer", CHOICE, "LOCAL", "Infinite Viewer",
              "v is the scene camera's +Z axis, the same at every point, instead of the direction "
              "from each point to the camera",
              items=(Item("LOCAL", "Local", "v points from each shaded point to the camera"),
                     Item("INFINITE", "Infinite", "v is the camera's +Z axis everywhere")),
              socket="Infinite Viewer", socket_on="INFINITE", group_panel="Options", draw="option",
              preset_exclusion=_LIGHTS_NOT_LOOK),
    Parameter("two_sided", FLAG, True, "Two-Sided",
              "On: back faces are shaded with the normal facing the viewer. Off: OpenGL's one-sided "
              "lighting: back faces are shaded with the front face's normal, so lights on the far side "
              "light them", _ON_OFF, socket="Two-Sided", group_panel="Options", draw="option",
              preset_exclusion="a property of the mesh (open or closed), not of a material's look (and "
                               "the presets 0.2.0 shipped and users saved do not set it)"),
    Parameter("terms", TERMS, ("AMBIENT", "DIFFUSE", "SPECULAR"), "Terms", "Which terms of the model are shown",
              "terms joined by +, e.g. AMBIENT+DIFFUSE, or none",
              items=(Item("AMBIENT", "Ambient", "Show the ambient term ka Ia", socket="Use Ambient"),
                     Item("DIFFUSE", "Diffuse", "Show the diffuse term", socket="Use Diffuse"),
                     Item("SPECULAR", "Specular", "Show the specular term", socket="Use Specular")),
              group_panel="Terms", draw="toggles"),
)
BY_KEYWORD = by_keyword(MATERIAL)
DEFAULTS = {row.keyword: row.default for row in MATERIAL}
GROUP_PANELS = ("Material", "Terms", "Options")
"""The panels of the group's interface, in order."""


def socket_values(**keywords) -> dict:
    """Check API keywords; return {group input: value}.

    Raises ValueError naming the first bad keyword (and TypeError for an unknown one).
    """
    unknown = set(keywords) - set(BY_KEYWORD)
    if unknown:
        raise TypeError(f"unknown keyword argument(s) {', '.join(map(repr, sorted(unknown)))}; "
                        f"the keywords are {', '.join(BY_KEYWORD)}")
    values = {}
    for key, value in keywords.items():
        row = BY_KEYWORD[key]
        values.update(row.socket_values(row.check(value)))
    return values


def by_socket() -> dict:
    """{group input: the row that sets it}."""
    return {socket: row for row in MATERIAL for socket in row.sockets}
