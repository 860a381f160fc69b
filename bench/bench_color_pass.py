"""Benchmarks 4 and 5: the colour pass in the compositor against numpy.

A fixed float image (an Image node, the scene has nothing to render) goes through the
compositor with and without the pass, rendered side by side in rotating order; the pass's
added time (median with - median without) is compared with numpy applying the same
operation to the same pixels in-process (addon/maths: srgb.display_linear, cvd.simulate_linear).
Goals: the pass adds at most 3x numpy's time (each encoding set-up and each CVD method), its
cost grows linearly with the pixel count (1 to 8 MP), and Brettel costs at most 2x Viénot.
"""

import importlib
import pathlib
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import common  # noqa: E402

NAME = "color_pass"
FULL_HD = (1920, 1080)
SIZES = ((1366, 768), (1920, 1080), (2732, 1536), (3840, 2160))  # about 1, 2, 4 and 8 MP
PASSES = {  # name: api.color_pass keywords
    "srgb": {},
    "gamma_5bit_srgb_storage": dict(encoding="GAMMA", storage_bits=5, storage_encoding="SRGB"),
    "difference": dict(encoding="DIFFERENCE"),
    "vienot": dict(deficiency="DEUTAN", method="VIENOT1999"),
    "brettel": dict(deficiency="TRITAN", method="BRETTEL1997"),
    "machado": dict(deficiency="PROTAN", severity=0.6, method="MACHADO2009"),
}
GOALS = {"pass_over_numpy_max": 3.0, "brettel_over_vienot_max": 2.0, "scaling_r_squared_min": 0.98}


def test_image(width, height):
    """Linear values covering [0, 1.2] in every channel, different per channel."""
    rng = np.random.default_rng(3)
    return rng.uniform(0.0, 1.2, size=(height, width, 3)).astype(np.float32)


def compositor_scene(api, pixels):
    """A scene whose compositor shows an Image node of pixels (nothing in the scene renders)."""
    compat = importlib.import_module(f"{common.PACKAGE}.addon.compat")
    scene = common.empty_scene()
    height, width = pixels.shape[:2]
    common.render_settings(scene, width, height, samples=1)
    scene.render.use_compositing = True
    common.scenes.add_camera(scene)
    image = common.bpy.data.images.new("Bench image", width, height, float_buffer=True)
    image.pixels.foreach_set(np.concatenate([pixels, np.ones((height, width, 1), np.float32)], axis=-1)[::-1].ravel())
    tree, _state = compat.new_compositor(scene)
    source = tree.nodes.new("CompositorNodeImage")
    source.image = image
    output = compat.output_socket(tree)
    tree.links.new(source.outputs["Image"], output)
    for node in [n for n in tree.nodes if n.bl_idname == "CompositorNodeRLayers"]:
        tree.nodes.remove(node)
    return scene


def numpy_seconds(settings, pixels, repeats):
    """Median time of numpy applying the same pass to the same pixels (float64, like addon/maths)."""
    srgb = importlib.import_module(f"{common.PACKAGE}.addon.maths.srgb")
    cvd = importlib.import_module(f"{common.PACKAGE}.addon.maths.cvd")
    display = {key: settings[key] for key in ("encoding", "storage_bits", "storage_encoding") if key in settings}
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        x = np.clip(pixels.astype(np.float64), 0.0, 1.0)
        if "deficiency" in settings:
            x = np.clip(cvd.simulate_linear(x, settings["deficiency"], settings.get("severity", 1.0),
                                            settings["method"]), 0.0, 1.0)
        srgb.display_linear(x, **display)
        times.append(time.perf_counter() - start)
    return common.median(times)


def pass_seconds(api, scene, settings, repeats):
    """(median render time with the pass, without it, their difference) for one scene."""
    def prepare(with_pass):
        if with_pass:
            api.color_pass(scene, **settings)
        else:
            api.remove_color_pass(scene)
        return scene

    times, errors, _warm = common.side_by_side(scene, {"with": True, "without": False}, repeats, prepare)
    added = common.median(times["with"]) - common.median(times["without"])
    return {"with_s": common.median(times["with"]), "without_s": common.median(times["without"]), "added_s": added,
            "errors": errors["with"] + errors["without"]}


def run(quick=False):
    api = common.load_extension()
    repeats = 2 if quick else 4
    pixels = test_image(*FULL_HD)
    scene = compositor_scene(api, pixels)
    modes = {}
    for name, settings in PASSES.items():
        measured = pass_seconds(api, scene, settings, repeats)
        measured["numpy_s"] = numpy_seconds(settings, pixels, repeats + 1)
        measured["pass_over_numpy"] = measured["added_s"] / measured["numpy_s"]
        modes[name] = measured
        print(f"{name}: pass adds {measured['added_s'] * 1000:.0f} ms, numpy {measured['numpy_s'] * 1000:.0f} ms, "
              f"ratio {measured['pass_over_numpy']:.2f}", flush=True)
    scaling = {}
    for width, height in (SIZES[:2] + SIZES[3:] if quick else SIZES):
        scene = compositor_scene(api, test_image(width, height))
        measured = pass_seconds(api, scene, PASSES["gamma_5bit_srgb_storage"], repeats)
        scaling[f"{width}x{height}"] = {"megapixels": width * height / 1e6, **measured}
    fit = common.linear_fit([s["megapixels"] for s in scaling.values()], [s["added_s"] for s in scaling.values()])
    brettel_over_vienot = modes["brettel"]["added_s"] / modes["vienot"]["added_s"]
    return {
        "settings": {"image": list(FULL_HD), "repeats": repeats, "compositor": "CPU",
                     "numpy": "float64, addon/maths (srgb.display_linear, cvd.simulate_linear)"},
        "modes": modes,
        "brettel_over_vienot": brettel_over_vienot,
        "scaling": scaling,
        "scaling_fit": {"seconds_per_megapixel": fit["slope_s_per_light"], "intercept_s": fit["intercept_s"],
                        "r_squared": fit["r_squared"], "max_relative_deviation": fit["max_relative_deviation"]},
        "goals": GOALS,
        "meets_goals": {
            "pass_over_numpy": all(m["pass_over_numpy"] <= GOALS["pass_over_numpy_max"] for m in modes.values()),
            "brettel_over_vienot": brettel_over_vienot <= GOALS["brettel_over_vienot_max"],
            "scaling_linear": fit["r_squared"] >= GOALS["scaling_r_squared_min"],
        },
    }


if __name__ == "__main__":
    common.main(NAME, run)
