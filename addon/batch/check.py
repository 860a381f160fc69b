"""The batch legibility check: `blender -c shading_lab check --blend FILE [--frames ...]
[--out DIR] [--json]` (and api.batch(["check", ...])). One report per frame (api.legibility_report),
written as JSON with its figure (PNG) into --out; the exit code says whether any pair is confusable, so a pipeline
can gate on it (arguments.CHECK_EXAMPLES lists the codes)."""

import json
import os
import sys

from ..scene import legibility as legibility_check
from . import console
from .arguments import CONFUSABLE_EXIT
from .grid import BatchError, UsageError


def report_name(frame, extension) -> str:
    """legibility.EXT, or legibility-frame-N.EXT for a frame given with --frames."""
    return f"legibility{extension}" if frame is None else f"legibility-frame-{frame}{extension}"


def run(scene, args) -> int:
    """Check each frame of scene as args say; return 0 (legible) or CONFUSABLE_EXIT."""
    out = os.path.abspath(args.out)
    frames = [int(frame) for frame in args.frames.split(",")] if args.frames else [None]
    reports = {}
    for frame in frames:
        if frame is not None:
            scene.frame_set(frame)
        try:
            report = legibility_check.report(
                scene, deficiencies=args.deficiencies, severity=args.severity, method=args.method, by=args.by,
                min_pixels=args.min_pixels, distinct_at=args.distinct_at, confusable_below=args.threshold,
                filepath=os.path.join(out, report_name(frame, ".json")),
                figure=os.path.join(out, report_name(frame, ".png")), fixes=args.fixes)
        except ValueError as error:
            name = str(error).split("=", 1)[0]
            if name.startswith("scene"):  # the file's fault (no camera, its engine), not the arguments'
                raise BatchError(str(error)) from None
            raise UsageError(str(error)) from None
        reports[scene.frame_current if frame is None else frame] = report
        verdict = "confusable" if report["confusable"] else "legible"
        print(f"shading_lab check: frame {scene.frame_current}: {verdict}, {len(report['pairs'])} pairs, "
              f"{sum(any(pair['confusable'].values()) for pair in report['pairs'])} confusable",
              file=sys.stderr, flush=True)
    if args.json:
        printed = reports[frames[0] if frames[0] is not None else scene.frame_current] if frames == [None] \
            else {str(frame): report for frame, report in reports.items()}
        console.print_last(json.dumps(printed, indent=2))
    return CONFUSABLE_EXIT if any(report["confusable"] for report in reports.values()) else 0
