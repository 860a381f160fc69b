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

import itertools
import os
import signal
import sys
import threading
import time

import bpy

from .. import compat
from ..scene import color_pass, demo, materials
from . import check as check_command
from ..scene import reflectance as scene_reflectance
from ..maths import reflectance as reflectance_maths
from .arguments import PROG, build_parser
from .grid import (ILLUMINANT_AXES, MATERIAL_AXES, PASS_AXES, BatchError, UsageError, is_done, make_grid, manifest, parse_axes,
                   share, variant_files)
from .outputs import write_json, write_sheet
from ..params import material as material_params


class Interrupted(Exception):
    def __init__(self, signum):
        super().__init__(signum)
        self.signum = signum



def _check_value(key, value):
    if key in MATERIAL_AXES:
        material_params.socket_values(**{key: value})
    elif key in ILLUMINANT_AXES:
        reflectance_maths.illuminant_source(value)


def validate(axes):
    """Check every value (and every combination of colour pass values) with the API's own
    checks, before anything renders."""
    for key, values in axes:
        for token, value in values:
            try:
                _check_value(key, value)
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


# -- the scene ---------------------------------------------------------------------------------
def open_source(args):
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
    parameters = variant["parameters"]
    material_values = {k: tuple(v) if isinstance(v, list) else v for k, v in parameters.items() if k in MATERIAL_AXES}
    for material in targets if material_values else ():
        materials.update(material, material_values)
    if "illuminant" in parameters:
        scene_reflectance.relight(scene, parameters["illuminant"])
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
    temporary = interrupts.track(_temporary(os.path.dirname(path), os.path.basename(path)))
    scene.render.filepath = temporary
    bpy.ops.render.render(write_still=True, scene=scene.name)
    if not os.path.isfile(temporary):
        raise BatchError(f"the render of {os.path.basename(path)} wrote no file")
    os.replace(temporary, path)  # a finished render is kept, even when a stop was asked during it
    interrupts.temporary.discard(temporary)


def save_variant_blend(scene, path, variant, interrupts):
    """Save the variant as a copy, farm-ready: one frame, its output next to the file."""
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


# -- the command -------------------------------------------------------------------------------
def main(argv, prog=PROG) -> int:
    """Run the command line argv (the arguments after `blender -c shading_lab`); return the exit code."""
    argv = list(argv)
    top, _render_parser = build_parser(prog)
    try:
        args = top.parse_args(argv)
    except SystemExit as exit_:  # argparse: --help (0) or a usage error (2), already printed
        return exit_.code if isinstance(exit_.code, int) else 2
    render_parser = top.subcommand_parsers[args.command]  # the subcommand's, for its messages
    try:
        return _check(args) if args.command == "check" else _render(args, argv[1:])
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


def _source_and_out(args) -> str:
    """Check --blend exists and make --out; return --out's absolute path."""
    if args.blend is not None and not os.path.isfile(args.blend):
        raise BatchError(f"--blend {args.blend}: no such file ({os.path.abspath(args.blend)})")
    out = os.path.abspath(args.out)
    if os.path.exists(out) and not os.path.isdir(out):
        raise BatchError(f"--out {args.out}: exists and is not a folder")
    os.makedirs(out, exist_ok=True)
    return out


def _headless():
    if not bpy.app.background:
        raise BatchError("the batch command runs headless (blender -c shading_lab, or blender -b): "
                         "it opens files and would replace the one open here")


def _check(args):
    _source_and_out(args)
    _headless()
    return check_command.run(open_source(args), args)


def _render(args, argv):
    axes = parse_axes(args.vary, args.frames)
    if args.sheet_only and args.part:
        raise UsageError("--sheet-only assembles the whole grid: drop --part")
    if args.materials and not any(key in MATERIAL_AXES for key, _ in axes):
        raise UsageError("--materials given but no material parameter is varied")
    validate(axes)
    out = _source_and_out(args)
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

    _headless()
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
