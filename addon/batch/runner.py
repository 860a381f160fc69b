"""The batch command: render a grid of variants of a .blend (or of the built-in demo scene).

    blender -c shading_lab render (--blend FILE | --demo) --out DIR [--vary KEY=V1,V2...]...
    api.batch(["render", ...]) -> exit code          (the same entry point, from Python)

The grid is the cartesian product of the --vary axes, in the order given (the last axis
varies fastest; --frames is a last axis "frame"). Each variant is one PNG named
``<slug>-<hash>.png``: the slug spells its parameters, the hash (8 hex digits) covers
everything that decides its pixels (the source file's content, scene, resolution, samples,
materials and parameters), so a re-run skips exactly the variants already rendered with the
same settings, whatever the grid around them. ``--part K/N`` renders variants i with
i % N == K-1 (0-based, grid order): N processes or machines split one grid, and a final
``--sheet-only`` (same arguments) checks that every variant is there and draws the sheet.

Written into --out, always through a hidden temporary name and a rename, so an interrupted
run never leaves a partial file under a real name:
    <id>.png              each variant
    <id>.blend            with --save-blend: the variant's scene, farm-ready (renders without
                          the add-on: single frame, output next to the file)
    manifest.json         every variant: index, id, parameters, label, files, status, cell
                          (manifest-part-K-of-N.json for a part)
    sheet.png             the labelled contact sheet (whole runs and --sheet-only)

Exit codes: 0 done; 1 failure (missing file, a render that wrote nothing, variants missing
for --sheet-only); 2 bad arguments; 128 + signal number when interrupted (SIGINT 130,
SIGTERM 143). SIGINT/SIGTERM stop the run after the render in progress (Blender runs no
Python during a render, so it cannot be cut short; the finished render is kept); a second
signal while Python runs stops at once. Temporary files are removed on the way out.
"""

import argparse
import hashlib
import itertools
import json
import os
import re
import signal
import sys
import threading
import time

PROG = "blender -c shading_lab"
FORMAT = "shading_lab.batch/1"

# -- the axes --------------------------------------------------------------------------------


class _Parse:
    """Parsers of one --vary value token; each raises ValueError with a readable reason."""

    @staticmethod
    def real(token):
        try:
            return float(token)
        except ValueError:
            raise ValueError("expected a number") from None

    @staticmethod
    def integer(token):
        try:
            return int(token)
        except ValueError:
            raise ValueError("expected a whole number") from None

    @staticmethod
    def color(token):
        parts = token.split(":")
        if len(parts) not in (1, 3):
            raise ValueError("expected a grey level or R:G:B (scene-linear, e.g. 0.8:0.1:0.1)")
        values = tuple(_Parse.real(part) for part in parts)
        return values * 3 if len(values) == 1 else values

    @staticmethod
    def choice(token):
        return token.upper()

    @staticmethod
    def flag(token):
        lowered = token.lower()
        if lowered in ("on", "true", "yes", "1"):
            return True
        if lowered in ("off", "false", "no", "0"):
            return False
        raise ValueError("expected on or off")

    @staticmethod
    def terms(token):
        return () if token.lower() == "none" else tuple(sorted(part.upper() for part in token.split("+")))

    @staticmethod
    def optional_choice(token):
        return None if token.lower() == "none" else token.upper()

    @staticmethod
    def optional_real(token):
        return None if token.lower() == "none" else _Parse.real(token)


MATERIAL_AXES = {
    "shininess": (_Parse.real, "Blinn-Phong exponent p >= 0, e.g. 8,32,128"),
    "diffuse": (_Parse.color, "kd, a grey level or R:G:B"),
    "specular": (_Parse.color, "ks, a grey level or R:G:B"),
    "ambient": (_Parse.color, "ka, a grey level or R:G:B"),
    "ambient_light": (_Parse.color, "Ia, a grey level or R:G:B"),
    "emission": (_Parse.color, "a grey level or R:G:B"),
    "units": (_Parse.choice, "CLASSIC or PHYSICAL"),
    "specular_model": (_Parse.choice, "BLINN_PHONG or PHONG"),
    "shading_space": (_Parse.choice, "LINEAR or GAMMA"),
    "viewer": (_Parse.choice, "LOCAL or INFINITE"),
    "gate_specular": (_Parse.flag, "on or off"),
    "normalize": (_Parse.flag, "on or off"),
    "two_sided": (_Parse.flag, "on or off"),
    "terms": (_Parse.terms, "terms joined by +, e.g. AMBIENT+DIFFUSE, or none"),
}
PASS_AXES = {
    "encoding": (_Parse.choice, "SRGB, GAMMA, LINEAR, DOUBLE or DIFFERENCE"),
    "gamma": (_Parse.real, "the GAMMA/DIFFERENCE exponent, > 0"),
    "difference_gain": (_Parse.real, ">= 0"),
    "storage_bits": (_Parse.integer, "0 (off) to 16"),
    "storage_encoding": (_Parse.choice, "LINEAR or SRGB"),
    "deficiency": (_Parse.optional_choice, "none, PROTAN, DEUTAN, TRITAN or ACHROMAT"),
    "severity": (_Parse.real, "0 to 1"),
    "method": (_Parse.choice, "AUTO, VIENOT1999, BRETTEL1997 or MACHADO2009"),
    "compare": (_Parse.optional_real, "none or a split position in (0, 1)"),
}
FRAME_AXES = {"frame": (_Parse.integer, "a frame number (or use --frames)")}
AXES = {**MATERIAL_AXES, **PASS_AXES, **FRAME_AXES}


class UsageError(Exception):
    """Bad arguments: exit code 2."""


class BatchError(Exception):
    """The batch cannot go on (missing file, failed render...): exit code 1."""


class Interrupted(Exception):
    def __init__(self, signum):
        super().__init__(signum)
        self.signum = signum


def _frames(token):
    frames = []
    for part in token.split(","):
        match = re.fullmatch(r"\s*(-?\d+)\s*(?:-\s*(-?\d+)\s*)?", part)
        if not match:
            raise argparse.ArgumentTypeError(f"{token!r}: expected frames like 1,10 or 1-4")
        first, last = int(match.group(1)), int(match.group(2) or match.group(1))
        if last < first:
            raise argparse.ArgumentTypeError(f"{part!r}: a range must go up")
        frames.extend(str(frame) for frame in range(first, last + 1))
    return ",".join(frames)


def _resolution(token):
    match = re.fullmatch(r"(\d+)x(\d+)", token)
    if not match or not all(0 < int(v) <= 65536 for v in match.groups()):
        raise argparse.ArgumentTypeError(f"{token!r}: expected WIDTHxHEIGHT, e.g. 320x180")
    return int(match.group(1)), int(match.group(2))


def _part(token):
    match = re.fullmatch(r"(\d+)/(\d+)", token)
    if not match or not 1 <= int(match.group(1)) <= int(match.group(2)):
        raise argparse.ArgumentTypeError(f"{token!r}: expected K/N with 1 <= K <= N, e.g. 2/3")
    return int(match.group(1)), int(match.group(2))


def _positive(token):
    try:
        value = int(token)
    except ValueError:
        value = 0
    if value <= 0:
        raise argparse.ArgumentTypeError(f"{token!r}: expected a whole number > 0")
    return value


def _axes_help():
    lines = ["--vary keys (values separated by commas):"]
    for title, axes in (("material parameters (every Shading Lab Blinn-Phong material, or --materials)",
                         MATERIAL_AXES), ("colour pass (api.color_pass)", PASS_AXES), ("frames", FRAME_AXES)):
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
                    "code). Its one subcommand, render, and every option it takes:")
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
    grid.add_argument("--frames", metavar="LIST", type=_frames,
                      help="frames to render, e.g. 1,10 or 1-4 (the grid's last axis 'frame')")
    grid.add_argument("--materials", metavar="NAME", nargs="+",
                      help="apply material parameters to these materials only (default: every Shading Lab "
                           "Blinn-Phong material of the scene)")
    settings = render.add_argument_group("render settings")
    settings.add_argument("--scene", metavar="NAME", help="the scene to render (default: the file's active scene)")
    settings.add_argument("--resolution", metavar="WxH", type=_resolution,
                          help="render size in pixels, e.g. 320x180 (default: the scene's)")
    settings.add_argument("--samples", metavar="N", type=_positive,
                          help="Cycles samples, or EEVEE render samples (default: the scene's)")
    runs = render.add_argument_group("runs")
    runs.add_argument("--part", metavar="K/N", type=_part,
                      help="render only share K of N: variants i (0-based) with i %% N == K-1; writes "
                           "manifest-part-K-of-N.json and no sheet")
    runs.add_argument("--sheet-only", action="store_true",
                      help="render nothing: check every variant is rendered, write manifest.json and sheet.png")
    runs.add_argument("--save-blend", action="store_true",
                      help="also save each variant's scene as <id>.blend, renderable without the add-on")
    runs.add_argument("--columns", metavar="N", type=_positive,
                      help="contact sheet columns (default: the number of values of the last axis)")
    runs.add_argument("--thumb-width", metavar="PX", type=_positive, default=320,
                      help="shrink sheet tiles wider than this by a whole factor (default: 320)")
    top.epilog = render.format_help()
    return top, render


# -- the grid --------------------------------------------------------------------------------
def parse_axes(vary, frames):
    """[(key, [(token, value), ...]), ...] from the --vary and --frames arguments."""
    axes = []
    specs = list(vary) + ([f"frame={frames}"] if frames else [])
    for spec in specs:
        key, equals, tokens = spec.partition("=")
        key = key.strip().lower()
        if not equals or not tokens.strip():
            raise UsageError(f"--vary {spec!r}: expected KEY=V1,V2,... (e.g. shininess=8,32)")
        if key not in AXES:
            raise UsageError(f"--vary {spec!r}: unknown key {key!r}; allowed: {', '.join(AXES)}")
        if any(key == existing for existing, _ in axes):
            raise UsageError(f"--vary {spec!r}: {key!r} is already an axis" +
                             (" (--frames makes the axis 'frame')" if key == "frame" else ""))
        parser = AXES[key][0]
        values = []
        for token in (t.strip() for t in tokens.split(",")):
            try:
                if not token:
                    raise ValueError("empty value")
                value = parser(token)
            except ValueError as error:
                raise UsageError(f"--vary {key}={token!r}: {error} ({AXES[key][1]})") from None
            if any(value == v for _, v in values):
                raise UsageError(f"--vary {key}: {token!r} is given twice")
            values.append((token, value))
        axes.append((key, values))
    return axes


def validate(axes):
    """Check every value (and every combination of colour pass values) with the API's own
    checks, before anything renders."""
    from ..scene import color_pass, materials

    for key, values in axes:
        if key in MATERIAL_AXES:
            for token, value in values:
                try:
                    materials.socket_values(**{key: value})
                except ValueError as error:
                    raise UsageError(f"--vary {key}={token}: {error}") from None
    pass_axes = [(key, values) for key, values in axes if key in PASS_AXES]
    for combination in itertools.product(*(values for _, values in pass_axes)):
        settings = dict(color_pass.DEFAULTS)
        settings.update({key: value for (key, _), (_, value) in zip(pass_axes, combination)})
        try:
            color_pass.check_settings(settings)
        except ValueError as error:
            spelled = " ".join(f"{key}={token}" for (key, _), (token, _) in zip(pass_axes, combination))
            raise UsageError(f"--vary {spelled}: {error}") from None


def _slug(text):
    return re.sub(r"[^A-Za-z0-9.+]+", "-", text).strip("-")


def _jsonable(value):
    return list(value) if isinstance(value, tuple) else value


def file_digest(path):
    digest = hashlib.sha1()
    with open(path, "rb") as file:
        for block in iter(lambda: file.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def make_grid(args, axes):
    """Every variant, in grid order: dicts with index, id, parameters, tokens, label."""
    base = {
        "source": "demo" if args.demo else file_digest(args.blend),
        "scene": args.scene,
        "resolution": list(args.resolution) if args.resolution else None,
        "samples": args.samples,
        "materials": sorted(args.materials) if args.materials else None,
    }
    variants = []
    for index, combination in enumerate(itertools.product(*(values for _, values in axes))):
        parameters = {key: _jsonable(value) for (key, _), (_, value) in zip(axes, combination)}
        tokens = {key: token for (key, _), (token, _) in zip(axes, combination)}
        digest = hashlib.sha1(json.dumps({"format": FORMAT, **base, "parameters": parameters},
                                         sort_keys=True).encode()).hexdigest()[:8]
        slug = _slug("_".join(f"{key}-{token}" for key, token in tokens.items()))[:80] or "base"
        variants.append({
            "index": index, "id": f"{slug}-{digest}", "parameters": parameters, "tokens": tokens,
            "label": [f"[{index}]"] + [f"{key}={token}" for key, token in tokens.items()],
        })
    return base, variants


def share(variants, part):
    if part is None:
        return list(variants)
    k, n = part
    return [variant for variant in variants if variant["index"] % n == k - 1]


# -- the scene ---------------------------------------------------------------------------------
def open_source(args):
    import bpy

    from ..scene import demo

    if args.demo:
        bpy.ops.wm.read_homefile(use_factory_startup=True, use_empty=True)
        scene = demo.build_demo_scene(bpy.context.scene)
    else:
        bpy.ops.wm.open_mainfile(filepath=os.path.abspath(args.blend), load_ui=False)
        scene = bpy.context.scene
    if args.scene is not None:
        scene = bpy.data.scenes.get(args.scene)
        if scene is None:
            raise BatchError(f"--scene {args.scene!r}: no such scene in {args.blend} "
                             f"(scenes: {', '.join(s.name for s in bpy.data.scenes)})")
        for window in bpy.context.window_manager.windows:  # the scene a saved copy opens with
            window.scene = scene
    if scene.camera is None:
        raise BatchError(f"scene {scene.name!r} has no camera to render from")
    return scene


def target_materials(scene, names):
    import bpy

    from ..scene import materials

    if names:
        found = []
        for name in names:
            material = bpy.data.materials.get(name)
            if material is None:
                raise BatchError(f"--materials {name!r}: no such material")
            if materials.group_node(material) is None:
                raise BatchError(f"--materials {name!r} is not a Shading Lab Blinn-Phong material")
            found.append(material)
        return found
    used = {slot.material for obj in scene.objects for slot in getattr(obj, "material_slots", ())
            if slot.material is not None}
    found = sorted((m for m in used if materials.group_node(m) is not None), key=lambda m: m.name)
    if not found:
        raise BatchError(f"scene {scene.name!r} has no Shading Lab Blinn-Phong material to vary")
    return found


def configure(scene, args):
    from .. import compat

    render = scene.render
    if args.resolution:
        render.resolution_x, render.resolution_y = args.resolution
        render.resolution_percentage = 100
    if args.samples:
        if render.engine == "CYCLES":
            scene.cycles.samples = args.samples
        elif hasattr(scene, "eevee"):
            scene.eevee.taa_render_samples = args.samples
    settings = render.image_settings
    compat.set_still_image_output(settings)
    settings.file_format = "PNG"
    settings.color_mode = "RGB"
    settings.color_depth = "8"
    render.use_file_extension = True


def apply_variant(scene, variant, targets, base_pass):
    from ..scene import color_pass, materials

    parameters = variant["parameters"]
    material_values = {k: tuple(v) if isinstance(v, list) else v for k, v in parameters.items() if k in MATERIAL_AXES}
    for material in targets if material_values else ():
        materials.update(material, material_values)
    pass_values = {k: v for k, v in parameters.items() if k in PASS_AXES}
    if pass_values:
        color_pass.apply(scene, base_pass | pass_values)
    if "frame" in parameters:
        # Evaluate first: a frame change on a scene not evaluated yet (just built or opened)
        # runs the light drivers before the lights' transforms exist, and the render keeps that.
        for view_layer in scene.view_layers:
            view_layer.update()
        scene.frame_set(parameters["frame"])


# -- interrupts --------------------------------------------------------------------------------
class Interrupts:
    """SIGINT/SIGTERM: the first asks to stop after the current step, a second stops at once.
    Temporary files registered with track() are removed on the way out either way."""

    SIGNALS = tuple(s for s in (getattr(signal, "SIGINT", None), getattr(signal, "SIGTERM", None)) if s)

    def __init__(self):
        self.signum = None
        self.temporary = set()
        self.previous = {}

    def __enter__(self):
        if threading.current_thread() is threading.main_thread():
            for signum in self.SIGNALS:
                self.previous[signum] = signal.getsignal(signum)
                signal.signal(signum, self._handler)
        return self

    def __exit__(self, *_):
        self.cleanup()
        for signum, handler in self.previous.items():
            signal.signal(signum, handler if handler is not None else signal.SIG_DFL)
        return False

    def _handler(self, signum, _frame):
        if self.signum is not None:
            self.cleanup()
            print(f"shading_lab: {signal.Signals(signum).name} again: stopping now", file=sys.stderr, flush=True)
            os._exit(128 + signum)
        self.signum = signum
        print(f"shading_lab: {signal.Signals(signum).name}: stopping after the current render "
              "(finished variants are kept)", file=sys.stderr, flush=True)

    def check(self):
        if self.signum is not None:
            raise Interrupted(self.signum)

    def track(self, path):
        self.temporary.add(path)
        return path

    def cleanup(self):
        for path in list(self.temporary):
            try:
                os.remove(path)
            except FileNotFoundError:
                pass
            self.temporary.discard(path)


def _temporary(out, name):
    return os.path.join(out, f".partial-{os.getpid()}-{name}")


def render_variant(scene, path, interrupts):
    import bpy

    temporary = interrupts.track(_temporary(os.path.dirname(path), os.path.basename(path)))
    scene.render.filepath = temporary
    bpy.ops.render.render(write_still=True, scene=scene.name)
    if not os.path.isfile(temporary):
        raise BatchError(f"the render of {os.path.basename(path)} wrote no file")
    os.replace(temporary, path)  # a finished render is kept, even when a stop was asked during it
    interrupts.temporary.discard(temporary)


def save_variant_blend(scene, path, variant, interrupts):
    """Save the variant as a copy, farm-ready: one frame, its output next to the file."""
    import bpy

    render = scene.render
    saved = (render.filepath, scene.frame_start, scene.frame_end)
    frame = scene.frame_current
    render.filepath = "//" + variant["id"]
    scene.frame_start = scene.frame_end = frame
    temporary = interrupts.track(_temporary(os.path.dirname(path), os.path.basename(path)))
    try:
        bpy.ops.wm.save_as_mainfile(filepath=temporary, copy=True, compress=True, relative_remap=True)
        os.replace(temporary, path)
        interrupts.temporary.discard(temporary)
    finally:
        render.filepath, scene.frame_start, scene.frame_end = saved


class Progress:
    def __init__(self, total, already):
        self.total, self.done, self.rendered = total, already, 0
        self.start = time.perf_counter()

    def step(self, label):
        self.done += 1
        self.rendered += 1
        elapsed = time.perf_counter() - self.start
        each = elapsed / self.rendered
        eta = each * (self.total - self.done)
        print(f"shading_lab render: {self.done}/{self.total} done, {1 / each if each else 0:.2f} variants/s, "
              f"ETA {_duration(eta)}: {' '.join(label)}", file=sys.stderr, flush=True)


def _duration(seconds):
    seconds = round(seconds)
    return f"{seconds // 3600}:{seconds // 60 % 60:02d}:{seconds % 60:02d}"


# -- outputs -----------------------------------------------------------------------------------
def variant_files(variant, out, save_blend):
    png = os.path.join(out, variant["id"] + ".png")
    return png, (os.path.join(out, variant["id"] + ".blend") if save_blend else None)


def is_done(variant, out, save_blend):
    return all(path is None or os.path.isfile(path) for path in variant_files(variant, out, save_blend))


def manifest(args, argv, base, axes, variants, out, *, cells=None, sheet=None):
    entries = []
    for variant in variants:
        png, blend = variant_files(variant, out, args.save_blend)
        entry = {key: variant[key] for key in ("index", "id", "parameters", "label")}
        entry["file"] = os.path.basename(png)
        entry["blend"] = os.path.basename(blend) if blend else None
        entry["status"] = "done" if is_done(variant, out, args.save_blend) else "missing"
        if cells is not None:
            entry["sheet_cell"] = cells[variant["index"]]
        entries.append(entry)
    return {
        "format": FORMAT,
        "command": ["render", *argv],
        "source": {"demo": bool(args.demo), "blend": os.path.abspath(args.blend) if args.blend else None,
                   "sha1": None if args.demo else base["source"], "scene": args.scene},
        "settings": {key: base[key] for key in ("resolution", "samples", "materials")},
        "axes": [{"key": key, "values": [token for token, _ in values]} for key, values in axes],
        "part": list(args.part) if args.part else None,
        "total": len(variants) if args.part is None else None,
        "variants": entries,
        "sheet": sheet,
    }


def write_json(path, data):
    from ..maths import png_io

    png_io.write_atomic(path, (json.dumps(data, indent=2) + "\n").encode())


def write_sheet(args, axes, variants, out):
    """Compose sheet.png; return the cell of each variant {index: {tile: [x, y, w, h], label: [x, y]}}."""
    from ..maths import png_io, sheet

    tiles = [sheet.downscale(png_io.read_png(variant_files(v, out, False)[0]), args.thumb_width) for v in variants]
    columns = args.columns or (len(axes[-1][1]) if axes and len(axes[-1][1]) > 1 else
                               max(1, round(len(variants) ** 0.5)))
    columns = min(columns, len(variants))
    scale = 2 if tiles[0].shape[1] >= 240 else 1
    image, (tile_xy, text_xy, size) = sheet.compose(tiles, [v["label"] for v in variants], columns, scale=scale)
    png_io.write_atomic(os.path.join(out, "sheet.png"), png_io.png_bytes(image))
    return {v["index"]: {"tile": [*tile_xy[i], *size], "label": list(text_xy[i]), "font_scale": scale}
            for i, v in enumerate(variants)}


# -- the command -------------------------------------------------------------------------------
def main(argv, prog=PROG) -> int:
    """Run the command line argv (the arguments after `blender -c shading_lab`); return the exit code."""
    argv = list(argv)
    top, render_parser = build_parser(prog)
    try:
        args = top.parse_args(argv)
    except SystemExit as exit_:  # argparse: --help (0) or a usage error (2), already printed
        return exit_.code if isinstance(exit_.code, int) else 2
    try:
        return _render(args, argv[1:])
    except UsageError as error:
        render_parser.print_usage(sys.stderr)
        print(f"{render_parser.prog}: error: {error}", file=sys.stderr)
        return 2
    except BatchError as error:
        print(f"{render_parser.prog}: error: {error}", file=sys.stderr)
        return 1
    except (Interrupted, KeyboardInterrupt) as interrupt:
        signum = getattr(interrupt, "signum", signal.SIGINT)
        name = signal.Signals(signum).name
        print(f"{render_parser.prog}: interrupted by {name}; finished variants are kept, re-run to go on",
              file=sys.stderr)
        return 128 + signum


def _render(args, argv):
    axes = parse_axes(args.vary, args.frames)
    if args.sheet_only and args.part:
        raise UsageError("--sheet-only assembles the whole grid: drop --part")
    if args.materials and not any(key in MATERIAL_AXES for key, _ in axes):
        raise UsageError("--materials given but no material parameter is varied")
    validate(axes)
    if args.blend is not None and not os.path.isfile(args.blend):
        raise BatchError(f"--blend {args.blend}: no such file ({os.path.abspath(args.blend)})")
    out = os.path.abspath(args.out)
    if os.path.exists(out) and not os.path.isdir(out):
        raise BatchError(f"--out {args.out}: exists and is not a folder")
    os.makedirs(out, exist_ok=True)
    base, variants = make_grid(args, axes)

    if args.sheet_only:
        missing = [v for v in variants if not is_done(v, out, args.save_blend)]
        if missing:
            raise BatchError(f"{len(missing)} of {len(variants)} variants are not rendered yet in {out}: "
                             + ", ".join(v["id"] for v in missing[:5]) + (" ..." if len(missing) > 5 else ""))
        cells = write_sheet(args, axes, variants, out)
        write_json(os.path.join(out, "manifest.json"),
                   manifest(args, argv, base, axes, variants, out, cells=cells, sheet="sheet.png"))
        print(f"shading_lab render: sheet of {len(variants)} variants: {os.path.join(out, 'sheet.png')}",
              file=sys.stderr)
        return 0

    import bpy

    if not bpy.app.background:
        raise BatchError("the batch command runs headless (blender -c shading_lab, or blender -b): "
                         "it opens files and would replace the one open here")
    mine = share(variants, args.part)
    todo = [v for v in mine if not is_done(v, out, args.save_blend)]
    part = f" (part {args.part[0]}/{args.part[1]})" if args.part else ""
    print(f"shading_lab render: {len(variants)} variants in the grid, {len(mine)} in this run{part}, "
          f"{len(mine) - len(todo)} already done", file=sys.stderr, flush=True)
    with Interrupts() as interrupts:
        if todo:
            scene = open_source(args)
            needs_materials = any(key in MATERIAL_AXES for key, _ in axes)
            targets = target_materials(scene, args.materials) if needs_materials else []
            from ..scene import color_pass

            record = color_pass.state(scene)
            base_pass = dict(record["settings"]) if record else dict(color_pass.DEFAULTS)
            configure(scene, args)
            progress = Progress(len(mine), len(mine) - len(todo))
            for variant in todo:
                interrupts.check()
                png, blend = variant_files(variant, out, args.save_blend)
                apply_variant(scene, variant, targets, base_pass)
                if not os.path.isfile(png):
                    render_variant(scene, png, interrupts)
                if blend and not os.path.isfile(blend):
                    save_variant_blend(scene, blend, variant, interrupts)
                progress.step(variant["label"])
        interrupts.check()
        if args.part:
            k, n = args.part
            path = os.path.join(out, f"manifest-part-{k}-of-{n}.json")
            write_json(path, manifest(args, argv, base, axes, mine, out))
            print(f"shading_lab render: part {k}/{n} done; when every part is, run the same command with "
                  "--sheet-only instead of --part", file=sys.stderr)
            return 0
        cells = write_sheet(args, axes, variants, out)
        write_json(os.path.join(out, "manifest.json"),
                   manifest(args, argv, base, axes, variants, out, cells=cells, sheet="sheet.png"))
    print(f"shading_lab render: done: {os.path.join(out, 'sheet.png')}", file=sys.stderr)
    return 0
