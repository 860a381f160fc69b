"""The batch command's arguments: argparse, and the help that documents every option and axis."""

import argparse

from ..maths import cvd, legibility
from .grid import (FRAME_AXES, ILLUMINANT_AXES, MATERIAL_AXES, PASS_AXES, parse_frames, parse_part, parse_positive,
                   parse_resolution)

PROG = "blender -c shading_lab"


def _axes_help():
    lines = ["--vary keys (values separated by commas):"]
    for title, axes in (("material parameters (every Shading Lab Blinn-Phong material, or --materials)",
                         MATERIAL_AXES), ("colour pass (api.color_pass)", PASS_AXES),
                        ("lamps (every light, and every coefficient set from a reflectance spectrum)", ILLUMINANT_AXES),
                        ("frames", FRAME_AXES)):
        lines.append(f"  {title}:")
        lines.extend(f"    {key:<17} {text}" for key, (_, text) in axes.items())
    return "\n".join(lines)


EXAMPLES = """outputs in --out: <id>.png per variant (<id> = parameters + a hash of the settings),
sheet.png, manifest.json (a part: manifest-part-K-of-N.json), <id>.blend with --save-blend;
files are written under a hidden .partial-* name, then renamed.

examples:
  blender -c shading_lab render --demo --out out/grid --vary shininess=8,32,128 \\
      --vary deficiency=none,DEUTAN --resolution 320x180 --samples 8
  blender -c shading_lab render --blend scene.blend --out out/grid --vary encoding=SRGB,GAMMA \\
      --frames 1,10 --part 1/2          (and --part 2/2 elsewhere, then --sheet-only)
  .venv/bin/python examples/batch_render.py render --demo --out out/grid --vary shininess=8,64

exit codes: 0 done, 1 failure (missing file, failed render, --sheet-only with variants
missing), 2 bad arguments, 130 SIGINT / 143 SIGTERM (interrupted: finished variants kept,
nothing partial left; re-run the same command to go on)."""


def build_parser(prog=PROG):
    """(the command's parser, its `render` subparser)."""
    top = argparse.ArgumentParser(
        prog=prog, formatter_class=argparse.RawDescriptionHelpFormatter,
        description="Shading Lab's command line (from Python: api.batch([\"render\", ...]) returns the exit "
                    "code). Its subcommands, render and check (`check --help`), and every option render takes:")
    subcommands = top.add_subparsers(dest="command", metavar="COMMAND", required=True)
    render = subcommands.add_parser(
        "render", formatter_class=argparse.RawDescriptionHelpFormatter, help="render a grid of variants",
        description="Render a grid of variants of a .blend or of the demo scene: one PNG per variant, "
                    "a labelled contact sheet (sheet.png) and manifest.json. Re-running skips variants "
                    "already rendered; --part splits the grid between processes or machines.",
        epilog=_axes_help() + "\n\n" + EXAMPLES)
    source = render.add_argument_group("source (one of)").add_mutually_exclusive_group(required=True)
    source.add_argument("--blend", metavar="FILE", help="the .blend to render (never modified)")
    source.add_argument("--demo", action="store_true", help="the built-in demo scene (three spheres, three lights)")
    render.add_argument("--out", metavar="DIR", required=True, help="output folder (made if missing)")
    grid = render.add_argument_group("grid")
    grid.add_argument("--vary", metavar="KEY=V1,V2,...", action="append", default=[],
                      help="an axis of the grid (repeatable; keys below)")
    grid.add_argument("--frames", metavar="LIST", type=parse_frames,
                      help="frames to render, e.g. 1,10 or 1-4 (the grid's last axis 'frame')")
    grid.add_argument("--materials", metavar="NAME", nargs="+",
                      help="apply material parameters to these materials only (default: every Shading Lab "
                           "Blinn-Phong material of the scene)")
    settings = render.add_argument_group("render settings")
    settings.add_argument("--scene", metavar="NAME", help="the scene to render (default: the file's active scene)")
    settings.add_argument("--resolution", metavar="WxH", type=parse_resolution,
                          help="render size in pixels, e.g. 320x180 (default: the scene's)")
    settings.add_argument("--samples", metavar="N", type=parse_positive,
                          help="Cycles samples, or EEVEE render samples (default: the scene's)")
    runs = render.add_argument_group("runs")
    runs.add_argument("--part", metavar="K/N", type=parse_part,
                      help="render only share K of N: variants i (0-based) with i %% N == K-1; writes "
                           "manifest-part-K-of-N.json and no sheet")
    runs.add_argument("--sheet-only", action="store_true",
                      help="render nothing: check every variant is rendered, write manifest.json and sheet.png")
    runs.add_argument("--save-blend", action="store_true",
                      help="also save each variant's scene as <id>.blend, renderable without the add-on")
    runs.add_argument("--columns", metavar="N", type=parse_positive,
                      help="contact sheet columns (default: the number of values of the last axis)")
    runs.add_argument("--thumb-width", metavar="PX", type=parse_positive, default=320,
                      help="shrink sheet tiles wider than this by a whole factor (default: 320)")
    top.epilog = render.format_help()
    top.subcommand_parsers = {"render": render, "check": _add_check(subcommands)}
    return top, render


CHECK_EXAMPLES = """outputs in --out: legibility.json and its figure legibility.png (with --frames:
legibility-frame-<N>.json and .png per frame), written under a hidden .partial-* name, then
renamed; --json also prints the report to stdout, last, after Blender's own lines
(its version; from the first line that is "{" to the end; with --frames:
{"<frame>": report, ...}).

examples:
  blender -c shading_lab check --blend figure.blend --out out/check
  blender -c shading_lab check --blend shot.blend --frames 1,50,100 --deficiencies DEUTAN,PROTAN --json

exit codes: 0 legible (no pair confusable), 3 some pair is confusable for some deficiency
(a pipeline gates on it), 1 failure (missing file, no camera, an engine other than Cycles),
2 bad arguments."""
CONFUSABLE_EXIT = 3


def parse_deficiencies(token):
    names = tuple(name.strip() for name in token.split(","))
    try:
        return legibility.check_deficiencies(names)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{token!r}: expected distinct names from {', '.join(cvd.DEFICIENCIES)}, "
                                         "separated by commas") from None


def _add_check(subcommands):
    check = subcommands.add_parser(
        "check", formatter_class=argparse.RawDescriptionHelpFormatter,
        help="the legibility check: which materials become confusable for colour-blind viewers",
        description="Render a .blend once per frame with Cycles and report which pairs of its materials "
                    "(or objects) are clearly distinct in normal vision and confusable for a deficiency "
                    "(api.legibility_report; README, 'Legibility check').",
        epilog=CHECK_EXAMPLES)
    check.set_defaults(demo=False)
    check.add_argument("--blend", metavar="FILE", required=True, help="the .blend to check (never modified)")
    check.add_argument("--scene", metavar="NAME", help="the scene to check (default: the file's active scene)")
    check.add_argument("--frames", metavar="LIST", type=parse_frames,
                       help="frames to check, e.g. 1,10 or 1-4 (default: the file's current frame)")
    check.add_argument("--out", metavar="DIR", default=".", help="output folder (made if missing; default: .)")
    check.add_argument("--json", action="store_true", help="also print the report as JSON to stdout")
    check.add_argument("--fixes", action="store_true",
                       help="suggest a fix for each confusable pair (\"fixes\" in the report; about 0.3 s a pair)")
    measure = check.add_argument_group("the check (api.legibility_report's keywords)")
    measure.add_argument("--deficiencies", metavar="LIST", type=parse_deficiencies,
                         default=("PROTAN", "DEUTAN", "TRITAN"),
                         help=f"comma-separated, of {', '.join(cvd.DEFICIENCIES)} (default: PROTAN,DEUTAN,TRITAN)")
    measure.add_argument("--severity", metavar="S", type=float, default=1.0, help="0..1 (default: 1)")
    measure.add_argument("--method", choices=cvd.METHODS, default="AUTO", help="simulation model (default: AUTO)")
    measure.add_argument("--by", choices=("MATERIAL", "OBJECT"), default="MATERIAL",
                         help="regions: one per material or per object (default: MATERIAL)")
    measure.add_argument("--min-pixels", metavar="N", type=int, default=legibility.DEFAULT_MIN_PIXELS,
                         help=f"smaller regions are reported TOO_SMALL (default: {legibility.DEFAULT_MIN_PIXELS})")
    measure.add_argument("--threshold", metavar="DE", type=float, default=legibility.CONFUSABLE_DELTA_E,
                         help="confusable below this CIEDE2000 under the deficiency "
                              f"(default: {legibility.CONFUSABLE_DELTA_E:g})")
    measure.add_argument("--distinct-at", metavar="DE", type=float, default=legibility.DISTINCT_DELTA_E,
                         help="distinct from this CIEDE2000 in normal vision "
                              f"(default: {legibility.DISTINCT_DELTA_E:g})")
    return check


