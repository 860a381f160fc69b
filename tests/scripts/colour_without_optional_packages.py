"""The extension's colour-science uses in a fresh process where SciPy, Matplotlib, imageio,
typing_extensions and pandas cannot be imported (as in Blender's own Python), the bundled
colour-science on sys.path; prints REPORT and the results as JSON:

    colour_without_optional_packages.py -- COLOUR_SITE_DIR ADDON_MATHS_DIR
"""

import importlib.abc
import json
import sys
import types

BLOCKED = ("scipy", "matplotlib", "imageio", "typing_extensions", "pandas")


class Blocker(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in BLOCKED:
            raise ImportError(f"{name} is blocked in this test")
        return None


site, maths_dir = sys.argv[sys.argv.index("--") + 1:][:2]
for name in list(sys.modules):
    if name.split(".")[0] in BLOCKED:
        del sys.modules[name]
sys.meta_path.insert(0, Blocker())
sys.path.insert(0, site)
package = types.ModuleType("maths")  # addon/maths alone, without bpy
package.__path__ = [maths_dir]
sys.modules["maths"] = package
from maths import closest_light, colour_matching, cvd, legibility, legibility_fixes, metamers, reflectance, spectral  # noqa: E402

import colour  # noqa: E402  (the bundled copy, imported by the calls above)

LEGIBILITY_COLORS = [[0.7, 0.4, 0.35], [0.45, 0.47, 0.35], [0.05, 0.1, 0.8]]
assert not [name for name in sys.modules if name.split(".")[0] in BLOCKED and sys.modules[name] is not None
            and type(sys.modules[name]).__name__ != "MagicMock"]
results = {
    "colour": [colour.__version__, colour.__file__],
    "light_colors": [spectral.light_color(illuminant=name) for name in ("A", "D65", "FL2", "LED-B3")]
    + [spectral.light_color(temperature=4000.0)],
    "illuminants": list(spectral.illuminant_names()),
    "machado": [cvd.machado2009_matrix(name, 0.55).tolist() for name in ("PROTAN", "DEUTAN", "TRITAN")],
    "brettel": [[array.tolist() for array in cvd.brettel1997_parameters(name)] for name in ("PROTAN", "TRITAN")],
    "reflectance_color": reflectance.reflectance_color("ColorChecker N Ohta/dark skin", "A"),
    "metamers": [metamers.metamer("ColorChecker N Ohta/dark skin", method=method)[1].tolist()
                 for method in ("BLACK", "OTSU2018")],
    "metamerism_index": metamers.metamerism_index("ColorChecker N Ohta/dark skin",
                                                  metamers.metamer("ColorChecker N Ohta/dark skin")),
    "match_weights": colour_matching.match_weights(500).tolist(),
    "closest_lights": list(closest_light.closest_lights()),
    # CIELAB, CIEDE2000 and the CIELAB inverse (legibility and its fix suggestions)
    "legibility_delta_e": {vision: values.tolist() for vision, values in
                           legibility.pairwise_measures(LEGIBILITY_COLORS)[1].items()},
    "legibility_fix": legibility_fixes.suggest_fix(LEGIBILITY_COLORS[0], LEGIBILITY_COLORS[1]),
    "recovery": {},
}
for method in ("Jakob 2019", "Mallett 2019", "Meng 2015", "Otsu 2018", "Smits 1999"):
    try:
        colour.XYZ_to_sd([0.11, 0.097, 0.06], method=method)
        results["recovery"][method] = "ok"
    except ImportError:
        results["recovery"][method] = "ImportError"
print("REPORT" + json.dumps(results))
