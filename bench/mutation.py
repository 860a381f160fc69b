"""Mutation testing of the modules where a wrong constant or operator is a wrong picture.

    python3 bench/mutation.py [--blender 5.0|4.5] [--module PATH ...] [--sample N --seed S]
                              [--jobs J] [--work DIR] [--report-only]

For each module (MODULES: the numpy references in addon/maths, addon/compat.py and the node-group
specs of the colour pass and the Blinn-Phong group) cosmic-ray makes every mutant of the focused
operator set (OPERATORS_LEFT_OUT says what is left out and why), applies each one in turn to a
scratch copy of this checkout and runs the tests that cover the module on the chosen Blender;
a mutant is killed when they fail. Surviving mutants are either equivalent (EQUIVALENT: the
picture cannot change, with the reason) or a gap in the tests. Writes
bench/results/mutation.json and bench/results/mutation.md; a run of some modules replaces
only their entries. Not part of the test command: the full run takes hours on two cores.

cosmic-ray (pinned in bench/requirements-mutation.txt) is installed into .venv-mutation, made
if missing; this script re-runs itself with that Python. The test processes run under nice.
"""

import argparse
import concurrent.futures
import datetime
import glob
import importlib
import json
import os
import pathlib
import random
import re
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
import time

BENCH = pathlib.Path(__file__).resolve().parent
ROOT = BENCH.parent
VENV = ROOT / ".venv-mutation"
REQUIREMENTS = BENCH / "requirements-mutation.txt"
RESULTS = BENCH / "results"
BLENDERS = {"5.0": ROOT / ".venv" / "bin" / "python", "4.5": ROOT / ".venv-4.5" / "bin" / "python"}
NICENESS = 15
TIMEOUT_MARK = "mutation.py: the tests timed out"

FAST_BLINN_PHONG = "not many_lights"
"""test_many_lights takes 27 of test_blinn_phong.py's 37 s, and the other tests render the same
per-light graph (one light at a time, and three in test_three_coloured_lights_and_factors)."""
MODULES = {
    # module: the pytest arguments that cover it, fastest-failing first (-x stops at the first
    # failure, so a killed mutant costs little; a survivor costs the whole list). A glob that
    # matches nothing is left out, so tests other branches add can be named before they land.
    "addon/maths/srgb.py": ["tests/maths/test_srgb.py", "tests/maths/test_cvd.py",
                            "tests/maths/test_chromaticity.py", "tests/maths/test_spectral.py"],
    "addon/maths/srgb_colour_space.py": ["tests/maths/test_cvd.py", "tests/maths/test_chromaticity.py",
                                         "tests/maths/test_spectral.py", "tests/maths/test_legibility.py"],
    "addon/maths/cone_model.py": ["tests/maths/test_cvd.py"],
    "addon/maths/cvd.py": ["tests/maths/test_cvd.py"],
    "addon/maths/spectra.py": ["tests/maths/test_spectral.py", "tests/test_spectral_api.py"],
    "addon/maths/spectral.py": ["tests/maths/test_spectral.py", "tests/test_spectral_api.py"],
    "addon/maths/chromaticity.py": ["tests/maths/test_chromaticity.py"],
    "addon/maths/chromaticity_diagram.py": ["tests/maths/test_chromaticity.py"],
    # a Blender test first: the extension it enables brings the bundled colour-science tests/maths needs there
    "addon/maths/checks.py": ["tests/test_api_errors.py", "tests/maths"],
    "addon/maths/colour_science.py": ["tests/test_colour_science.py", "tests/maths/test_srgb.py",
                                      "tests/maths/test_cvd.py"],
    "addon/compat.py": ["tests/test_color_pass_views.py", "tests/test_color_pass_setup.py", "tests/test_color_pass.py",
                        "tests/test_ui.py"],
    "node_groups/srgb.py": ["tests/test_node_groups.py", "tests/test_color_pass.py"],
    "node_groups/color_pass.py": ["tests/test_color_pass.py", "tests/test_cvd_pass.py",
                                  "tests/test_color_pass_views.py"],
    "tests/blinn_phong_reference.py": ["tests/maths/test_blinn_phong_anchors.py", "tests/maths/test_blinn_phong_opengl.py",
                                       "tests/test_blinn_phong.py", "-k", FAST_BLINN_PHONG],
    "node_groups/blinn_phong.py": ["tests/test_blinn_phong.py", "tests/test_node_groups.py", "tests/test_ui.py",
                                   "-k", FAST_BLINN_PHONG],
}

IN_ONE_PROCESS = ("addon/maths/srgb.py", "addon/maths/srgb_colour_space.py", "addon/maths/cone_model.py",
                  "addon/maths/cvd.py", "addon/maths/spectra.py", "addon/maths/spectral.py",
                  "addon/maths/chromaticity.py", "addon/maths/chromaticity_diagram.py")
"""bpy-free references: their mutants run in one long-lived test process (--serve) that, before
each mutant, forgets every test module and re-runs every addon.maths module in place (so the
add-on's references to them see the mutant as well). A fresh process per mutant spends about 3 s
starting Blender and the extension; the tests themselves take 0.1-2 s."""

PLAIN_PYTHON = ROOT / ".venv-plain" / "bin" / "python"
BPY_FREE_TESTS = (("tests", "maths"), ("tests", "unit"))
"""A module whose tests all lie in these folders is tested on plain CPython (make test-plain's
venv, no Blender), whichever --blender is chosen; its results are filed under that Blender."""

OPERATORS_LEFT_OUT = (
    # (regular expression on cosmic-ray's operator name, why)
    (r"core/ReplaceBinaryOperator_\w+_(LShift|RShift|FloorDiv|Mod|BitXor)$",
     "shift, floor division, modulo, xor: on the floats and float arrays these modules compute "
     "with they raise TypeError at once, so they would only inflate the score"),
    (r"core/ReplaceBinaryOperator_(Add|Sub|Mul|Div|Pow)_(BitAnd|BitOr)$",
     "arithmetic to bitwise: the same TypeError on floats"),
    (r"core/ReplaceComparisonOperator_(Eq|NotEq|Lt|LtE|Gt|GtE)_(Is|IsNot)$",
     "a number comparison made an identity test: not a mistake a person makes in this code"),
    (r"core/ReplaceUnaryOperator_USub_(Invert|Not|UAdd)$",
     "~x and not x on floats raise or give booleans; +x is the same mutant as deleting the minus"),
)

EQUIVALENT = (
    # Survivors whose output cannot differ, found by reading each survivor: (module, which
    # mutants, why). "which" holds any of: "mutated": the mutated line as cosmic-ray writes it
    # (whitespace ignored); "original": a regular expression the original line matches;
    # "definition": the enclosing function or class; "operator": a regular expression cosmic-ray's
    # whole operator name (without "core/") matches; "blender": only in that Blender's results.
    # A changed line no longer matches, so its mutants count as survivors again until someone
    # reads them.
    # addon/maths/chromaticity.py, read and checked by kill-chroma (diagram and public outputs identical)
    ("addon/maths/chromaticity.py", {"mutated": 'if xyz.ndim <= 0 or xyz.shape[-1] != 3:'},
     'ndim is never negative: <= 0 is == 0'),
    ("addon/maths/chromaticity.py", {"mutated": 'return np.where(total > 0, xyz[..., :2] / np.where(total >= 0, total, 1.0), np.nan)'},
     'the outer np.where(total > 0, ..., nan) discards every quotient the inner guard touches; errstate silences the division'),
    ("addon/maths/chromaticity.py", {"mutated": 'return np.where(total > 0, xyz[..., :2] / np.where(total != 0, total, 1.0), np.nan)'},
     'the outer np.where(total > 0, ..., nan) discards every quotient the inner guard touches; errstate silences the division'),
    ("addon/maths/chromaticity.py", {"mutated": 'return np.where(total > 0, xyz[..., :2] / np.where(total > -1, total, 1.0), np.nan)'},
     'the outer np.where(total > 0, ..., nan) discards every quotient the inner guard touches; errstate silences the division'),
    ("addon/maths/chromaticity.py", {"mutated": 'return np.where(total > 0, xyz[..., :2] / np.where(total > 0, total, 2.0), np.nan)'},
     'the outer np.where(total > 0, ..., nan) discards every quotient the inner guard touches; errstate silences the division'),
    ("addon/maths/chromaticity.py", {"mutated": 'return np.where(total > 0, xyz[..., :2] / np.where(total > 0, total, 0.0), np.nan)'},
     'the outer np.where(total > 0, ..., nan) discards every quotient the inner guard touches; errstate silences the division'),
    ("addon/maths/chromaticity.py", {"mutated": 'if pixels.ndim <= 0 or pixels.shape[-1] not in (3, 4):'},
     'ndim is never negative: <= 0 is == 0'),
    ("addon/maths/chromaticity.py", {"mutated": 'return srgb_decode(rgb) if transfer >= "SRGB" else rgb'},
     "transfer is SRGB or LINEAR (choice checked) and 'LINEAR' >= 'SRGB' is False: the same branch"),
    ("addon/maths/chromaticity.py", {"mutated": 'if rgb.ndim <= 0 or rgb.shape[-1] != 3:'},
     'ndim is never negative: <= 0 is == 0'),
    ("addon/maths/chromaticity.py", {"mutated": 'rgb = rgb.reshape(- 2, 3)'},
     'reshape(-2, n) is reshape(-1, n) in numpy 1.26.4 (4.5, 5.0) and 2.4.6 (5.2)'),
    ("addon/maths/chromaticity.py", {"mutated": 'keep = np.all(np.isfinite(rgb), axis=1)'},
     'the array is 2-d here: axis=1 is axis=-1'),
    ("addon/maths/chromaticity.py", {"mutated": 'if alpha.shape[ -1] != rgb.shape[0]:'},
     'alpha is 1-d after reshape(-1): shape[-1] is shape[0]'),
    ("addon/maths/chromaticity.py", {"mutated": 'xy = xyz_to_xy(np.where(keep[:, None], rgb, 1.0) @ LINEAR_SRGB_TO_XYZ.T)'},
     'the filled rows are those keep drops at the end; the fill only keeps NaN out of the product'),
    ("addon/maths/chromaticity.py", {"mutated": 'xy = xyz_to_xy(np.where(keep[:, None], rgb, -1.0) @ LINEAR_SRGB_TO_XYZ.T)'},
     'the filled rows are those keep drops at the end; the fill only keeps NaN out of the product'),
    ("addon/maths/chromaticity.py", {"mutated": 'keep &= np.all(np.isfinite(xy), axis=1)'},
     'the array is 2-d here: axis=1 is axis=-1'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'offsets = [(dr, dc) for dr in range(-reach, reach + 2) for dc in range(-reach, reach + 1)'},
     'reach = floor(radius), so (reach + 1)^2 > radius^2: the extra offsets are never within the radius'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'offsets = [(dr, dc) for dr in range(-reach, reach + 1) for dc in range(-reach, reach + 2)'},
     'reach = floor(radius), so (reach + 1)^2 > radius^2: the extra offsets are never within the radius'),
    ("addon/maths/chromaticity.py", {"mutated": 'if dr * dr + dc * dc <= radius * radius] or [( 1, 0)]'},
     'offsets hold (0, 0) whenever radius >= 0, which every caller passes: the fallback runs only for draw_disc(radius < 0)'),
    ("addon/maths/chromaticity.py", {"mutated": 'if dr * dr + dc * dc <= radius * radius] or [( -1, 0)]'},
     'offsets hold (0, 0) whenever radius >= 0, which every caller passes: the fallback runs only for draw_disc(radius < 0)'),
    ("addon/maths/chromaticity.py", {"mutated": 'if dr * dr + dc * dc <= radius * radius] or [(0, 1)]'},
     'offsets hold (0, 0) whenever radius >= 0, which every caller passes: the fallback runs only for draw_disc(radius < 0)'),
    ("addon/maths/chromaticity.py", {"mutated": 'if dr * dr + dc * dc <= radius * radius] or [(0, -1)]'},
     'offsets hold (0, 0) whenever radius >= 0, which every caller passes: the fallback runs only for draw_disc(radius < 0)'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'r, c = rows - dr, columns + dc'},
     "the disc's offsets are symmetric: negating dr or dc gives the same set"),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'r, c = rows + dr, columns - dc'},
     "the disc's offsets are symmetric: negating dr or dc gives the same set"),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'inside = (r >= 0) * (r < height) & (c >= 0) & (c < width)'},
     'on boolean arrays * is & (and binds at least as tightly)'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'inside = (r >= 0) & (r < height) * (c >= 0) & (c < width)'},
     'on boolean arrays * is & (and binds at least as tightly)'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'inside = (r >= 0) & (r < height) & (c >= 0) * (c < width)'},
     'on boolean arrays * is & (and binds at least as tightly)'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'def draw_polyline(canvas, frame: Frame, xy, color, *, width: float = 2.0, closed: bool = False) -> None:'},
     'default width 2.0 or 0.0 vs 1.0: the stamp radius max(0, (width - 1) / 2) is under 1 for all, the sampled pixel only'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'def draw_polyline(canvas, frame: Frame, xy, color, *, width: float = 0.0, closed: bool = False) -> None:'},
     'default width 2.0 or 0.0 vs 1.0: the stamp radius max(0, (width - 1) / 2) is under 1 for all, the sampled pixel only'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'points = frame.to_pixel(np.asarray(xy, dtype=np.float64).reshape(- 2, 2))'},
     'reshape(-2, n) is reshape(-1, n) in numpy 1.26.4 (4.5, 5.0) and 2.4.6 (5.2)'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'points = np.concatenate([points, points[: 2]])'},
     'closing with the first two points draws the first segment again, identically'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'samples = [points[: 2]]'},
     "the second vertex is also the first segment's last sample"),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'steps = max( 2, int(np.ceil(np.abs(end - start).max() * 4)))'},
     'a second sample only on segments under 1/4 pixel (the locus past 700 nm); same pixels in every diagram and random polyline tried'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 't = np.arange( 0, steps + 1)[:, None] / steps'},
     "the added t = 0 sample is the segment's start: the previous segment's last sample or the first vertex, both drawn"),
    ("addon/maths/chromaticity_diagram.py", {"mutated": '_stamp(canvas, samples[:, 1], samples[:, 0], color, max( -1.0, (width - 1) / 2))'},
     'differs only for width < 1, where the negative radius falls back to the same single pixel'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'vertices = frame.to_pixel(np.asarray(xy, dtype=np.float64).reshape(- 2, 2))'},
     'reshape(-2, n) is reshape(-1, n) in numpy 1.26.4 (4.5, 5.0) and 2.4.6 (5.2)'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'start, end = vertices, np.roll(vertices, 1, axis=0)'},
     'the same edges traversed the other way: the same crossings'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'mask[row] = (np.sum(x[None, :] >= centres[:, None], axis=1) % 2) == 1'},
     'a row crosses an even number of edges, so count(x >= centre) and count(x < centre) have the same parity'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'mask[row] = (np.sum(x[None, :] < centres[:, None], axis=1) % 2) >= 1'},
     'count % 2 is 0 or 1: >= 1 is == 1'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'rgb = rgb / np.maximum(rgb.max(axis=1, keepdims=True), 1e-12) * brightness'},
     'x is 1-d and rgb 2-d: axis=1 is axis=-1'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'rgb = rgb / np.maximum(rgb.max(axis=-1, keepdims=True), 1.000000000001) * brightness'},
     "a Y = 1 colour's largest component is >= 1 (clipping negatives only raises it): max(m, 1 + 1e-12) is m within 1e-12, max(m, -1) is m"),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'rgb = rgb / np.maximum(rgb.max(axis=-1, keepdims=True), -0.999999999999) * brightness'},
     "a Y = 1 colour's largest component is >= 1 (clipping negatives only raises it): max(m, 1 + 1e-12) is m within 1e-12, max(m, -1) is m"),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'rows, columns = frame.pixel_index(np.asarray(xy, dtype=np.float64).reshape(- 2, 2))'},
     'reshape(-2, n) is reshape(-1, n) in numpy 1.26.4 (4.5, 5.0) and 2.4.6 (5.2)'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'inside = (rows >= 0) * (rows < frame.height) & (columns >= 0) & (columns < frame.width)'},
     'on boolean arrays * is & (and binds at least as tightly)'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'inside = (rows >= 0) & (rows < frame.height) * (columns >= 0) & (columns < frame.width)'},
     'on boolean arrays * is & (and binds at least as tightly)'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'inside = (rows >= 0) & (rows < frame.height) & (columns >= 0) * (columns < frame.width)'},
     'on boolean arrays * is & (and binds at least as tightly)'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'def diagram(rgb=None, alpha=None, *, color_space: str = "sRGB", frame: Frame + None = None) -> np.ndarray:'},
     'annotations are never evaluated (from __future__ import annotations)'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'def diagram(rgb=None, alpha=None, *, color_space: str = "sRGB", frame: Frame & None = None) -> np.ndarray:'},
     'annotations are never evaluated (from __future__ import annotations)'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'def diagram(rgb=None, alpha=None, *, color_space: str = "sRGB", frame: Frame / None = None) -> np.ndarray:'},
     'annotations are never evaluated (from __future__ import annotations)'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'def diagram(rgb=None, alpha=None, *, color_space: str = "sRGB", frame: Frame * None = None) -> np.ndarray:'},
     'annotations are never evaluated (from __future__ import annotations)'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'def diagram(rgb=None, alpha=None, *, color_space: str = "sRGB", frame: Frame ** None = None) -> np.ndarray:'},
     'annotations are never evaluated (from __future__ import annotations)'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'def diagram(rgb=None, alpha=None, *, color_space: str = "sRGB", frame: Frame - None = None) -> np.ndarray:'},
     'annotations are never evaluated (from __future__ import annotations)'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'draw_polyline(canvas, frame, locus, COLORS["locus"], width= 1.0, closed=True)'},
     'width 1.0 and 2.0 stamp the same single pixel (radius (2 - 1) / 2 = 0.5 < 1)'),
    ("addon/maths/chromaticity_diagram.py", {"mutated": 'draw_polyline(canvas, frame, gamut_triangle_xy(color_space), COLORS["gamut"], width= 1.0, closed=True)'},
     'width 1.0 and 2.0 stamp the same single pixel (radius (2 - 1) / 2 = 0.5 < 1)'),
    ("addon/maths/cone_model.py", {"original": r"^\[0\.0, 0\.0, 0\.01608\],$"},
     "scaling the S-cone row of the LMS matrix cancels through its inverse (every output within 7.6e-15)"),
    ("addon/maths/checks.py", {"mutated": "if array.ndim <= 0 or array.shape[-1] != size:"}, "ndim is never negative"),
    ("addon/maths/cvd.py", {"original": r"^use = \(\"method='BRETTEL1997'", "operator": "ReplaceComparisonOperator_Eq_(GtE|LtE)"},
     "only TRITAN reaches this message (ACHROMAT returns earlier)"),
    ("addon/maths/cvd.py", {"mutated": "blue = LMS_FROM_LINEAR_RGB @ [0.0, 0.0, 2.0]"}, "twice blue spans the same plane"),
    ("addon/maths/cvd.py", {"mutated": "yellow = LMS_FROM_LINEAR_RGB @ [1.0, 1.0, 1.0]"},
     "white spans the same plane with blue as yellow does"),
    ("addon/maths/cvd.py", {"mutated": "yellow = LMS_FROM_LINEAR_RGB @ [1.0, 1.0, -1.0]"},
     "yellow minus blue spans the same plane with blue"),
    ("addon/maths/cvd.py", {"mutated": "if np.dot(separation_lms, anchor_1) <= 0:"}, "the anchor never lies on the separation plane"),
    ("addon/maths/cvd.py", {"mutated": 'if deficiency >= "TRITAN":'}, 'of PROTAN, DEUTAN and TRITAN only TRITAN is >= "TRITAN"'),
    ("addon/maths/cvd.py", {"mutated": 'return "MACHADO2009" if severity != 1 else "VIENOT1999"'},
     "severity is checked to lie in [0, 1]"),
    ("addon/maths/cvd.py", {"mutated": "on_side_1 = (rgb @ separation_normal > 0)[..., np.newaxis]"},
     "Brettel's two matrices agree on the separation plane"),
    ("addon/maths/cvd.py", {"mutated": 'if resolved >= "VIENOT1999":'},
     'only VIENOT1999 and LUMINANCE reach it, and "LUMINANCE" < "VIENOT1999"'),
    ("addon/maths/cvd.py", {"original": r"^return code8\(srgb_encode\(np\.clip\(linear, 0\.0, 1\.0\)\)\)", "operator": "NumberReplacer"},
     "code8 clips the encoded value to [0, 1] again"),
    ("addon/compat.py", {"blender": "4.5", "original": r"^IS_5 = bpy\.app\.version >= \(5, 0, 0\)$",
                         "operator": "ReplaceComparisonOperator_GtE_(Eq|Gt)"}, "false on 4.5 either way"),
    ("addon/compat.py", {"blender": "5.0", "mutated": "IS_5 = bpy.app.version > (5, 0, 0)"},
     "differs only on Blender 5.0.0 itself; the supported 5.0 is 5.0.1"),
    ("addon/compat.py", {"blender": "5.0", "mutated": "if material.node_tree is not None:"},
     "on 5.x every material has a tree and Material.use_nodes does nothing"),
    ("addon/compat.py", {"blender": "5.0", "mutated": "return active[ -1].inputs[0] if active else None"},
     "on 5.x only one Group Output is ever is_active_output"),
    ("addon/compat.py", {"blender": "4.5", "mutated": 'tree.links.new(layers.outputs["Image"], output.inputs[ -1])'},
     "4.5's Composite node has only its Image input"),
    ("addon/compat.py", {"blender": "5.0", "definition": "material_uses_nodes", "mutated": "if not IS_5:"},
     "the value only feeds set_material_uses_nodes, which does nothing on 5.x"),
    ("node_groups/blinn_phong.py", {"original": r'^Socket\("Specular Color", "COLOR", \(0\.0, 0\.0, 0\.0, 1\.0\)'},
     "an input of the hidden light and lights groups, always linked from ks"),
    ("node_groups/blinn_phong.py", {"mutated": 'Socket("Diffuse", "COLOR", (0.8, 0.8, 0.8, 0.0), description="kd: diffuse (Lambert) coefficient",'}, "a colour's alpha is never used"),
    ("node_groups/blinn_phong.py", {"mutated": 'Socket("Emission", "COLOR", (0.0, 0.0, 0.0, 0.0), description="Emitted colour added to L",'}, "a colour's alpha is never used"),
    ("node_groups/color_pass.py", {"mutated": 'if encoding >= "LINEAR":'},
     'only LINEAR, GAMMA and DIFFERENCE reach it, and only LINEAR is >= "LINEAR"'),
    ("node_groups/color_pass.py", {"original": r"^version=1,$"},
     "compared only for equality with what the same code stored: a change rebuilds the group once, keeping values and links"),
    ("node_groups/color_pass.py", {"original": r'^inputs=\(Socket\("Image", "COLOR", \(0\.0, 0\.0, 0\.0, 1\.0\)'},
     "the pass always links Render Layers' image into it; the default shows only in a group added by hand with "
     "nothing linked, and no value is promised for it"),
    ("node_groups/srgb.py", {"original": r"^version=1,$"},
     "compared only for equality with what the same code stored: a change rebuilds the group once, keeping values and links"),
    ("node_groups/srgb.py", {"original": r'^inputs=\(Socket\("Color", "COLOR", \(0\.5, 0\.5, 0\.5, 1\.0\)'},
     "the default of a hand-added node with nothing linked; no value is promised for it"),
    ("addon/maths/spectra.py", {"mutated": "if wavelengths.ndim > 1 or wavelengths.shape != values.shape or wavelengths.size < 2:"},
     "a 0-D array has size 1, so size < 2 refuses it with the same message"),
    ("addon/maths/spectral.py", {"mutated": "if not xyz[0] > 0:"},
     "x-bar and y-bar are > 0 at every nm of 360-830 and the values are >= 0, so X > 0 exactly when Y > 0"),
    ("addon/maths/spectral.py", {"mutated": "if not xyz[1] != 0:"}, "Y >= 0: the values are checked >= 0 and finite"),
    ("addon/maths/spectral.py", {"mutated": "if xyz.ndim <= 0 or xyz.shape[-1] != 3:"}, "ndim is never negative"),
    ("addon/maths/spectral.py", {"mutated": 'if scale <= "MAX":'},
     'scale is checked to be MAX or Y first, and "Y" > "MAX"'),
    ("addon/maths/spectral.py", {"mutated": "outside = (values < 0) + (values > maximum)"},
     "both operands are boolean arrays, and numpy's + of two boolean arrays is their logical or"),
    ("addon/maths/cvd.py", {"definition": "_check_deficiency", "operator": "ReplaceBinaryOperator_Mul_Div",
                            "original": r"^def _check_deficiency\(deficiency, method: str, modelled: tuple, \*,"},
     "keyword-only made positional-or-keyword: the one caller passing method_is_a_parameter "
     "(resolve_method) passes it by keyword"),
    ("addon/maths/chromaticity.py",
     {"mutated": 'raise ValueError(f"alpha has {alpha.shape[ -1]} values: expected one a pixel ({rgb.shape[0]})")'},
     "alpha is 1-d after reshape(-1): shape[-1] is shape[0]"),
    ("addon/maths/chromaticity.py", {"mutated": "if frame.x_range[0] <= tick < frame.x_range[1]:"},
     "a grid line at the range's start is the same segment as the axis drawn over it later"),
    ("addon/maths/chromaticity.py", {"mutated": "if frame.y_range[0] <= tick < frame.y_range[1]:"},
     "a grid line at the range's start is the same segment as the axis drawn over it later"),
    ("addon/maths/srgb.py", {"mutated": "codes = np.arange(3**bits) / (2**bits - 1)"},
     "the extra codes lie above L* 100, and both callers count only codes below a limit <= 100"),
    ("addon/maths/srgb.py", {"definition": "max_lightness_step", "original": r"^def max_lightness_step"},
     "the largest step is always at a code darker than L* 49 (checked for every bit depth 1-16, both "
     "encodings), so a default of 49 or 51 gives the same"),
    ("addon/maths/checks.py", {"original": r"^def real\(value, name: str, minimum=-np.inf"},
     "every caller of real() passes a minimum"),
    ("addon/maths/colour_science.py", {"mutated": 'if type(sys.modules[name]).__name__ <= "MagicMock":'},
     "the modules colour-science's import adds are of the types MagicMock, module, colour, algebra, io and "
     "utilities; all but MagicMock sort after it"),
    ("addon/maths/chromaticity.py", {"mutated": 'alpha = as_float_array(alpha, "alpha").reshape(-2)'},
     "numpy 1.26 (what Blender ships) takes any negative size as the unknown one"),
    ("addon/maths/chromaticity_diagram.py", {"mutated": "steps = max(0, int(np.ceil(np.abs(end - start).max() * 4)))"},
     "steps is 0 only for a zero-length segment, whose one sample (its end) is its start, already drawn"),
    ("addon/maths/chromaticity_diagram.py", {"mutated": "occupied = counts != 0"},
     "counts come from np.bincount: never negative"),
    ("tests/blinn_phong_reference.py", {"definition": "Light"},
     "a default of the reference's Light, which only tests build: tests/helpers.py reference_light passes every "
     "field, and the anchors pass location and spot_size wherever they are read (light_intensity takes the "
     "direction to the light, not its location)"),
    ("tests/blinn_phong_reference.py", {"definition": "Options", "original": r"^camera_axis:"},
     "an unused default: tests/helpers.py reference_options always sets the camera's axis"),
    ("tests/blinn_phong_reference.py", {"mutated": 'gamma = options.shading_space <= "GAMMA"'},
     'the only shading spaces are GAMMA and LINEAR, and "LINEAR" > "GAMMA"'),
    ("node_groups/color_pass.py", {"definition": "_quantize", "operator": "ReplaceComparisonOperator_Eq_GtE"},
     'the only storage encodings are SRGB and LINEAR, and "LINEAR" < "SRGB"'),
    ("node_groups/color_pass.py", {"definition": "_shown", "original": r"^if encoding == ",
                                   "operator": "ReplaceComparisonOperator_Eq_GtE"},
     "the encoding is one of the five, tested in the order SRGB, DOUBLE, LINEAR, GAMMA (DIFFERENCE last): "
     "of the encodings still left at each test only the one named is >= it"),
    ("addon/maths/srgb.py", {"definition": "quantize", "mutated": "if bits <= 0:"},
     "bits is checked to be an integer >= 0 first"),
    ("addon/maths/srgb.py", {"mutated": 'if storage_encoding <= "LINEAR":'},
     'storage_encoding is checked to be SRGB or LINEAR first, and "SRGB" > "LINEAR"'),
    ("addon/maths/srgb.py", {"mutated": 'linear = codes if storage_encoding <= "LINEAR" else srgb_decode(codes)'},
     'storage_encoding is checked to be SRGB or LINEAR first, and "SRGB" > "LINEAR"'),
    ("addon/maths/srgb.py", {"definition": "display_code", "original": r"^if encoding == ", "operator":
                             "ReplaceComparisonOperator_Eq_GtE"},
     "encoding is checked first and tested in the order SRGB, GAMMA, LINEAR, DOUBLE, DIFFERENCE: of the "
     "encodings still left at each test only the one named is >= it"),
    ("addon/maths/srgb.py", {"mutated": "return _unwrap(np.clip(difference, -1.0, 1.0))"},
     "difference is an absolute value times a gain checked >= 0: never negative"),
    ("addon/maths/srgb.py", {"mutated": "return int(codes) if codes.ndim <= 0 else codes"},
     "ndim is never negative"),
    ("addon/maths/srgb.py",
     {"mutated": "return _unwrap(np.where(y >= CIE_EPSILON, cube_root, CIE_KAPPA * y))"},
     "at y = (6/29)^3 both pieces give L* = 8 (116 * 6/29 - 16 = (29/3)^3 (6/29)^3)"),
    ("addon/maths/srgb.py", {"definition": "display_code", "original": r"^def display_code\(x, \*,",
                             "operator": "ReplaceBinaryOperator_Mul_Div"},
     "keyword-only made positional-or-keyword: every caller passes them by keyword"),
    ("addon/maths/cvd.py", {"definition": "resolve_method", "mutated": 'if deficiency <= "ACHROMAT":'},
     'deficiency is checked against PROTAN, DEUTAN, TRITAN, ACHROMAT first: only "ACHROMAT" <= "ACHROMAT"'),
    ("addon/maths/cvd.py", {"definition": "resolve_method", "mutated": 'if method > "AUTO":'},
     'method is checked against AUTO, VIENOT1999, BRETTEL1997, MACHADO2009 first: all but AUTO are > "AUTO"'),
    ("addon/maths/cvd.py", {"definition": "resolve_method", "mutated": 'if method >= "VIENOT1999":'},
     'method is checked against AUTO, VIENOT1999, BRETTEL1997, MACHADO2009 first: only VIENOT1999 >= "VIENOT1999"'),
    ("addon/maths/cvd.py", {"definition": "simulation_parameters", "mutated": 'if resolved <= "BRETTEL1997":'},
     'resolved is MACHADO2009 (returned before), BRETTEL1997, VIENOT1999 or the luminance method: '
     'only BRETTEL1997 <= "BRETTEL1997"'),
    ("addon/compat.py", {"original": r"^IS_5 = bpy\.app\.version >= \(5, 0, 0\)$",
                         "mutated": "IS_5 = bpy.app.version >= (5, -1, 0)"},
     "no Blender version lies between (5, -1, 0) and (5, 0, 0)"),
    ("addon/compat.py", {"original": r"^(layers|output)\.location = "},
     "where a node sits in the compositor editor: no pixel changes"),
    ("addon/compat.py", {"blender": "5.0", "definition": "view_unsupported_reason",
                         "original": r'view_settings\["(look|view_transform)"\]'},
     "4.5's refusals, after `if IS_5: return None`: never run on 5.x (the 4.5 run scores them)"),
    ("addon/compat.py", {"blender": "5.0", "definition": "split_node_settings",
                         "original": r'^return \{"Image": right, "Image_001": left\}, \{"axis": "X", "factor": round'},
     "4.5's Split node (an integer percentage): never run on 5.x (the 4.5 run scores it)"),
    ("node_groups/blinn_phong.py",
     {"original": r'^Socket\("(Type|Axis|Intensity|Attenuation|Power|Exposure|Diffuse Factor|Specular Factor|Visible)", '},
     "a default, minimum or maximum of a per-light group input that _light_drivers drives on every light node"),
    ("node_groups/blinn_phong.py", {"original": r"hide_value=True", "operator": "ReplaceTrueWithFalse"},
     "hide_value only hides the socket's value field in the node editor: no pixel changes"),
    ("addon/compat.py", {"blender": "4.5", "definition": "remove_compositor",
                         "original": r"compositing_node_group == tree|tree is not None and tree\.users == 0"},
     "5.x's compositor group removal, inside `if IS_5`: never run on 4.5 (the 5.0 run scores it)"),
    ("node_groups/color_pass.py",
     {"original": r"^def _color_pass_graph\(g, \*,", "operator": "ReplaceBinaryOperator_Mul_Div"},
     "keyword-only made positional-or-keyword: the builder passes every parameter by keyword"),
)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--blender", choices=sorted(BLENDERS), default="5.0",
                        help="the Blender whose Python runs the tests (default 5.0: .venv)")
    parser.add_argument("--module", nargs="*", choices=sorted(MODULES), help="only these modules")
    parser.add_argument("--sample", type=int, help="run only N randomly chosen mutants per module")
    parser.add_argument("--seed", type=int, default=0, help="the sample's random seed")
    parser.add_argument("--jobs", type=int, default=1, help="modules run at the same time")
    parser.add_argument("--work", type=pathlib.Path, default=pathlib.Path(tempfile.gettempdir()) / "mutation-work",
                        help="scratch folder for the copies of the checkout (never the checkout itself)")
    parser.add_argument("--results", type=pathlib.Path, default=RESULTS)
    parser.add_argument("--fresh-processes", action="store_true",
                        help="a new Blender process for every mutant, also for IN_ONE_PROCESS modules (to check them)")
    parser.add_argument("--resume", action="store_true",
                        help="go on with the modules' sessions in --work where an earlier run stopped")
    parser.add_argument("--report-only", action="store_true", help="rewrite mutation.md from mutation.json")
    parser.add_argument("--run-tests", nargs=argparse.REMAINDER, help=argparse.SUPPRESS)
    parser.add_argument("--serve", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.run_tests is not None:
        return run_tests(args.run_tests)
    if args.serve:
        return serve(args.serve)
    enter_venv()
    if os.nice(0) < NICENESS:
        os.nice(NICENESS - os.nice(0))
    results_file = args.results / "mutation.json"
    results = json.loads(results_file.read_text()) if results_file.exists() else {}
    if args.report_only:
        for modules in results.values():
            for result in modules.values():
                apply_equivalents(result)
        results_file.write_text(json.dumps(results, indent=1) + "\n")
    if not args.report_only:
        modules = args.module or list(MODULES)
        pythons = {module: test_python(module, args.blender) for module in modules}
        for python in set(pythons.values()):
            if not python.exists():
                sys.exit(f"{python} is missing (make setup builds the venvs)")
        work = args.work.resolve()
        if work == ROOT or ROOT in work.parents:
            sys.exit(f"--work {work} is inside the checkout; it must be a scratch folder")
        failed = []
        with concurrent.futures.ThreadPoolExecutor(max(1, args.jobs)) as pool:
            runs = {pool.submit(run_module, module, pythons[module], args.blender, work, args.sample, args.seed,
                                not args.fresh_processes and module in IN_ONE_PROCESS, args.resume): module
                    for module in modules}
            for run in concurrent.futures.as_completed(runs):
                try:
                    results = save_result(results_file, args.blender, runs[run], run.result())
                except Exception as error:  # the other modules' results are still worth having
                    failed.append(runs[run])
                    print(f"{runs[run]}: {error}", file=sys.stderr)
        if failed:
            print(f"failed: {' '.join(failed)}", file=sys.stderr)
    (args.results / "mutation.md").write_text(report(results))
    print((args.results / "mutation.md").read_text())
    return 1 if not args.report_only and failed else 0


def test_python(module, blender):
    """The Python that runs a module's tests: plain CPython when they need no Blender."""
    arguments = MODULES[module]
    paths = [a for a, before in zip(arguments, ["", *arguments]) if not a.startswith("-") and before != "-k"]
    if all(pathlib.PurePath(path).parts[:2] in BPY_FREE_TESTS for path in paths):
        return PLAIN_PYTHON
    return BLENDERS[blender]


def save_result(results_file, blender, module, result):
    """Put one module's result into the results file (read afresh and locked: another run of this
    script may be writing other modules' results)."""
    import fcntl

    results_file.parent.mkdir(parents=True, exist_ok=True)
    with open(results_file.with_suffix(".lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        results = json.loads(results_file.read_text()) if results_file.exists() else {}
        results.setdefault(blender, {})[module] = result
        results_file.write_text(json.dumps(results, indent=1) + "\n")
    return results


def enter_venv():
    """Make .venv-mutation with the pinned tool if it is missing or stale, and re-run in it."""
    python = VENV / "bin" / "python"
    stamp = VENV / "requirements.txt"
    if not python.exists() or not stamp.exists() or stamp.read_text() != REQUIREMENTS.read_text():
        subprocess.run([sys.executable, "-m", "venv", str(VENV)], check=True)
        subprocess.run([str(python), "-m", "pip", "install", "--quiet", "-r", str(REQUIREMENTS)], check=True)
        shutil.copyfile(REQUIREMENTS, stamp)
    if pathlib.Path(sys.prefix).resolve() != VENV.resolve():
        os.execv(str(python), [str(python), __file__, *sys.argv[1:]])


def run_tests(argv):
    """The test command cosmic-ray runs for each mutant: pytest on the Blender's Python with its
    own temporary folder (removed even when the tests hang and are killed) and timeout; with a
    server socket, pytest in that server's process instead."""
    python, timeout, server, *pytest_args = argv
    if server != "-":
        return run_tests_in_server(python, float(timeout), pathlib.Path(server), pytest_args)
    scratch = tempfile.mkdtemp(prefix="mutant-")
    command = [python, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", *pytest_args]
    process = subprocess.Popen(command, env=dict(os.environ, TMPDIR=scratch), stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True, start_new_session=True)
    try:
        output, _ = process.communicate(timeout=float(timeout))
        code = process.returncode
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        output, _ = process.communicate()
        output += f"\n{TIMEOUT_MARK} after {timeout} s\n"
        code = 124
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    print("\n".join(output.splitlines()[-30:]))
    return code


def run_tests_in_server(python, timeout, socket_path, pytest_args):
    """Send the pytest arguments to the --serve process of this scratch tree (started if it is not
    running); kill it when the tests time out (the next mutant starts a new one)."""
    import socket

    pid_file = socket_path.with_suffix(".pid")
    if not socket_path.exists():
        log = open(socket_path.with_suffix(".log"), "a")
        server = subprocess.Popen([python, __file__, "--serve", str(socket_path)], stdout=log, stderr=log,
                                  env=dict(os.environ, PYTHONDONTWRITEBYTECODE="1"), start_new_session=True)
        pid_file.write_text(str(server.pid))
        deadline = time.monotonic() + 300
        while not socket_path.exists():
            if server.poll() is not None or time.monotonic() > deadline:
                print(f"mutation.py: the test server did not start (see {log.name})")
                return 2
            time.sleep(0.1)
    client = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    client.settimeout(timeout)
    try:
        client.connect(str(socket_path))
        client.sendall(json.dumps(pytest_args).encode() + b"\n")
        answer = client.makefile("rb").readline()
    except (TimeoutError, socket.timeout):
        stop_server(socket_path)
        print(f"{TIMEOUT_MARK} after {timeout} s")
        return 124
    except OSError as error:  # the server died on this mutant (or earlier): start afresh next time
        stop_server(socket_path)
        print(f"mutation.py: the test server failed: {error}")
        return 2
    finally:
        client.close()
    if not answer:
        stop_server(socket_path)
        print("mutation.py: the test server closed the connection (crashed on this mutant)")
        return 2
    code, output = json.loads(answer)
    print(output)
    return code


def stop_server(socket_path):
    pid_file = socket_path.with_suffix(".pid")
    if pid_file.exists():
        try:
            os.killpg(int(pid_file.read_text()), signal.SIGKILL)
        except ProcessLookupError:
            pass
        pid_file.unlink()
    socket_path.unlink(missing_ok=True)


def serve(socket_path):
    """Run pytest in this (Blender) process for each request on the socket: one JSON list of
    pytest arguments a line; answers [exit code, the output's last lines]. Before each run the
    test modules are forgotten and the addon.maths modules re-run (reload_maths), so all come afresh from the files as cosmic-ray left them."""
    import contextlib
    import io
    import socket

    import pytest

    sys.dont_write_bytecode = True
    tests = (pathlib.Path.cwd() / "tests").resolve()
    kept = {"conftest", "extension_loader", "scratch", "blender_session", "checkout_package"}  # Blender stays up
    listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    listener.bind(socket_path)
    listener.listen(1)
    while True:
        connection, _ = listener.accept()
        with connection:
            arguments = json.loads(connection.makefile("rb").readline())
            for name, module in list(sys.modules.items()):
                file = getattr(module, "__file__", None) or ""
                folder = pathlib.Path(file).parent
                if name not in kept and folder.is_relative_to(tests):
                    del sys.modules[name]
            importlib.invalidate_caches()
            output = io.StringIO()
            with contextlib.redirect_stdout(output), contextlib.redirect_stderr(output):
                try:
                    reload_maths()
                    code = int(pytest.main(["-x", "-q", "-p", "no:cacheprovider", *arguments]))
                except BaseException as error:  # noqa: B036 (a mutant may raise anything, SystemExit too)
                    print(f"mutation.py: pytest raised {error!r}")
                    code = 3
            answer = [code, "\n".join(output.getvalue().splitlines()[-30:])]
            connection.sendall(json.dumps(answer).encode() + b"\n")


MATHS_IMPORT_ORDER = ("checks", "colour_science", "srgb", "srgb_colour_space", "spectra", "spectral", "cone_model",
                      "cvd", "chromaticity", "chromaticity_diagram")
"""addon/maths modules, each after the ones it imports names from."""


def reload_maths():
    """Re-run every addon.maths module the process has imported, in place, in each copy of the
    package (the tests' ``shading_lab``, the extension's ``bl_ext...shading_lab``): the add-on's
    own references (``from .maths import srgb``) then see the mutant too."""
    packages = {}
    for name, module in list(sys.modules.items()):
        if ".addon.maths." in name:
            package, _, leaf = name.rpartition(".")
            packages.setdefault(package, {})[leaf] = module
    for loaded in packages.values():
        for name in MATHS_IMPORT_ORDER:
            if name in loaded:
                importlib.reload(loaded[name])


def scratch_copy(work):
    """A copy of the checkout's files (tracked and new, as they are in the work tree) in work."""
    if work.exists():
        shutil.rmtree(work)
    listed = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                            cwd=ROOT, capture_output=True, check=True).stdout.decode().split("\0")
    wheels = [str(path.relative_to(ROOT)) for path in (ROOT / "wheels").glob("*")]
    for name in filter(None, listed + wheels):
        source = ROOT / name
        if source.is_file():
            target = work / name
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source, target)
    return work


def test_arguments(tree, module):
    arguments = []
    for pattern in MODULES[module]:
        matches = sorted(glob.glob(pattern, root_dir=tree)) if "*" in pattern else [pattern]
        arguments += matches
    return arguments


def run_module(module, python, blender, work, sample, seed, in_one_process, resume):
    from cosmic_ray.work_db import WorkDB, use_db
    from cosmic_ray.work_item import WorkerOutcome

    slug = module.replace("/", "_").removesuffix(".py")
    folder = work / blender / slug
    server = str(folder / "server.sock") if in_one_process else "-"
    cosmic_ray = str(VENV / "bin" / "cosmic-ray")
    config, session, state = folder / "cosmic-ray.toml", folder / "session.sqlite", folder / "state.json"
    resumed = resume and state.exists()
    if resumed:
        stated = json.loads(state.read_text())
        print(f"{module}: resuming the session in {folder}", flush=True)
    else:
        stated = start_session(module, python, folder, server, sample, seed)
    tree = folder / "tree"
    tests, timeout, baseline_seconds = stated["tests"], stated["timeout"], stated["clean_run_seconds"]
    generated, kept, chosen = stated["generated"], stated["after_operator_filter"], stated["run"]
    started = time.monotonic()
    try:
        subprocess.run([cosmic_ray, "exec", str(config), str(session)], cwd=tree, check=True)
    finally:
        if server != "-":
            stop_server(pathlib.Path(server))
    seconds = time.monotonic() - started
    source = (tree / module).read_text().splitlines()
    mutants = []
    with use_db(str(session), WorkDB.Mode.open) as db:
        for item, result in db.completed_work_items:
            if result.worker_outcome == WorkerOutcome.SKIPPED:
                continue
            mutation = item.mutations[0]
            mutants.append(classify(module, source, mutation, result))
    mutants.sort(key=lambda m: (m["line"], m["column"], m["operator"], m["occurrence"]))
    return apply_equivalents({
        "module": module, "blender": blender, "tests": tests,
        "date": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "checkout": checkout_state(), "in_one_process": server != "-",
        "generated": generated, "after_operator_filter": kept, "run": chosen,
        "sample": stated["sample"], "seed": stated["seed"],
        "counts": {"killed": sum(m["outcome"] == "killed" for m in mutants)}, "score": None,
        "clean_run_seconds": baseline_seconds, "timeout_seconds": timeout,
        "seconds": None if resumed else round(seconds),
        "seconds_per_mutant": None if resumed else round(seconds / max(1, chosen), 2),
        "mutants": [m for m in mutants if m["outcome"] != "killed"],
    })


def start_session(module, python, folder, server, sample, seed):
    """A fresh scratch copy, the clean run that sets the timeout, and a cosmic-ray session holding
    the mutants to run (the others marked skipped). Returns what run_module needs (state.json)."""
    from cosmic_ray.work_db import WorkDB, use_db
    from cosmic_ray.work_item import WorkerOutcome, WorkResult

    tree = scratch_copy(folder / "tree")
    tests = test_arguments(tree, module)
    test_command = [sys.executable, __file__, "--run-tests", str(python)]
    if server != "-":  # start the server: the clean run below then times the tests alone
        subprocess.run(test_command + ["1800", server, "--collect-only", *tests], cwd=tree, capture_output=True)
    started = time.monotonic()
    baseline = subprocess.run(test_command + ["1800", server, *tests], cwd=tree, capture_output=True, text=True,
                              env=dict(os.environ, PYTHONDONTWRITEBYTECODE="1"))
    baseline_seconds = time.monotonic() - started
    if baseline.returncode != 0:
        raise RuntimeError(f"{module}: the unmutated tests fail:\n{baseline.stdout[-3000:]}")
    # a mutant may slow the tests down (a loop or an exponent), not hang them: 3x the clean run
    timeout = round(3 * baseline_seconds + 10)
    command = shlex.join(test_command + [str(timeout), server, *tests])
    config, session = folder / "cosmic-ray.toml", folder / "session.sqlite"
    config.write_text(
        "[cosmic-ray]\n"
        f"module-path = {json.dumps(module)}\n"
        f"timeout = {timeout + 60}\n"
        "excluded-modules = []\n"
        f"test-command = {json.dumps(command)}\n"
        "[cosmic-ray.distributor]\nname = \"local\"\n")
    session.unlink(missing_ok=True)
    subprocess.run([str(VENV / "bin" / "cosmic-ray"), "init", str(config), str(session)], cwd=tree, check=True)
    left_out = [re.compile(pattern) for pattern, _why in OPERATORS_LEFT_OUT]
    with use_db(str(session), WorkDB.Mode.open) as db:
        items = list(db.work_items)
        kept = [item for item in items if not any(p.match(item.mutations[0].operator_name) for p in left_out)]
        chosen = random.Random(seed).sample(kept, sample) if sample and sample < len(kept) else kept
        kept_ids = {item.job_id for item in kept}
        chosen_ids = {item.job_id for item in chosen}
        for item in items:
            if item.job_id not in chosen_ids:
                reason = "not in the sample" if item.job_id in kept_ids else "operator left out"
                db.set_result(item.job_id, WorkResult(output=reason, worker_outcome=WorkerOutcome.SKIPPED))
    stated = {"tests": tests, "timeout": timeout, "clean_run_seconds": round(baseline_seconds, 1),
              "generated": len(items), "after_operator_filter": len(kept), "run": len(chosen),
              "sample": sample if sample and sample < len(kept) else None, "seed": seed if sample else None}
    (folder / "state.json").write_text(json.dumps(stated))
    print(f"{module}: {len(items)} mutants, {len(kept)} after the operator filter, running {len(chosen)} "
          f"(tests: {' '.join(tests)}; clean run {baseline_seconds:.1f} s, timeout {timeout} s)", flush=True)
    return stated


def classify(module, source, mutation, result):
    from cosmic_ray.work_item import TestOutcome

    line, column = mutation.start_pos
    original = source[line - 1].strip()
    removed = [text[1:].strip() for text in (result.diff or "").splitlines()
               if text.startswith("-") and not text.startswith("---")]
    added = [text[1:].strip() for text in (result.diff or "").splitlines()
             if text.startswith("+") and not text.startswith("+++")]
    mutant = {"line": line, "column": column, "operator": mutation.operator_name.removeprefix("core/"),
              "occurrence": mutation.occurrence, "definition": mutation.definition_name,
              "original": " / ".join(removed) or original, "mutated": " / ".join(added)}
    if result.test_outcome == TestOutcome.INCOMPETENT:
        mutant["outcome"] = "incompetent"
    elif result.test_outcome == TestOutcome.KILLED:
        timed_out = TIMEOUT_MARK in (result.output or "") or (result.output or "") == "timeout"
        mutant["outcome"] = "timeout" if timed_out else "killed"
    else:
        mutant["outcome"] = "survived"
    return mutant


def names(which, mutant, blender):
    """Whether an EQUIVALENT entry's "which" names this mutant."""
    return (("blender" not in which or which["blender"] == blender)
            and ("mutated" not in which or "".join(which["mutated"].split()) == "".join(mutant["mutated"].split()))
            and ("original" not in which or re.search(which["original"], mutant["original"]))
            and ("definition" not in which or which["definition"] == mutant["definition"])
            and ("operator" not in which or re.fullmatch(which["operator"], mutant["operator"])))


def apply_equivalents(result):
    """Mark the survivors EQUIVALENT names (and unmark those it no longer names); recount."""
    for mutant in result["mutants"]:
        if mutant["outcome"] in ("survived", "equivalent"):
            why = next((why for path, which, why in EQUIVALENT
                        if path == result["module"] and names(which, mutant, result["blender"])), None)
            mutant["outcome"] = "equivalent" if why else "survived"
            mutant.pop("why", None)
            if why:
                mutant["why"] = why
    counts = result["counts"]
    for outcome in ("timeout", "survived", "equivalent", "incompetent"):
        counts[outcome] = sum(m["outcome"] == outcome for m in result["mutants"])
    detected = counts["killed"] + counts["timeout"]
    scored = detected + counts["survived"]
    result["score"] = detected / scored if scored else None
    return result


def checkout_state():
    commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True)
    dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=ROOT,
                           capture_output=True, text=True).stdout.strip()
    return commit.stdout.strip() + (" + uncommitted changes" if dirty else "")


def report(results):
    lines = [
        "# Mutation testing",
        "",
        "Written by `bench/mutation.py` (cosmic-ray 8.7.0; `python3 bench/mutation.py` re-runs it). A mutant is "
        "one small change to a module (a number, an arithmetic or comparison operator, a boolean, a loop "
        "that runs zero times...); it is killed when the module's tests fail on it. Score = (killed + "
        "timed out) / (killed + timed out + survived); equivalent mutants (the picture cannot change) "
        "are not scored. Left out before the run (not scored either):",
        "",
    ]
    lines += [f"- `{pattern}`: {why}" for pattern, why in OPERATORS_LEFT_OUT]
    for blender, modules in sorted(results.items()):
        lines += ["", f"## Blender {blender}", "",
                  "| module | mutants (after the filter) | run | killed | timeout | survived | equivalent "
                  "| score | time (per mutant) | tests |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        for module in sorted(modules):
            r = modules[module]
            c = r["counts"]
            run = f"{r['run']} (sample, seed {r['seed']})" if r["sample"] else f"{r['run']} (all)"
            score = f"{100 * r['score']:.1f} %" if r["score"] is not None else "-"
            took = f"{r['seconds']} s ({r['seconds_per_mutant']} s)" if r["seconds"] is not None else "(resumed)"
            lines.append(f"| {module} | {r['generated']} ({r['after_operator_filter']}) | {run} | {c['killed']} "
                         f"| {c['timeout']} | {c['survived']} | {c['equivalent']} | {score} "
                         f"| {took} | {' '.join(r['tests'])} |")
        for module in sorted(modules):
            r = modules[module]
            survivors = [m for m in r["mutants"] if m["outcome"] == "survived"]
            equivalents = [m for m in r["mutants"] if m["outcome"] == "equivalent"]
            if not survivors and not equivalents:
                continue
            lines += ["", f"### {module} ({r['date']}, {r['checkout']})", ""]
            if survivors:
                lines += [f"Survivors (gaps in the tests): {len(survivors)}", ""]
                lines += [f"- {module}:{m['line']} ({m['definition'] or 'module level'}) {m['operator']}: "
                          f"`{m['original']}` -> `{m['mutated']}`" for m in survivors]
            if equivalents:
                lines += ["", f"Equivalent: {len(equivalents)}", ""]
                lines += [f"- {module}:{m['line']} {m['operator']}: `{m['original']}` -> `{m['mutated']}`: "
                          f"{m['why']}" for m in equivalents]
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    sys.exit(main())
