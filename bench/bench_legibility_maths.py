"""Benchmark: the bpy-free legibility maths of issue 14 at the issue's size.

A 1920x1080 display-linear image with 20 regions (a 4 x 5 grid of shaded colours with a
background band) goes through regions.region_statistics, legibility.legibility_report (190
pairs under normal vision and PROTAN, DEUTAN, TRITAN) and legibility_fixes.suggest_fixes (one
suggestion per confusable pair). Goal: statistics plus report at most 1 s (the issue allows the
whole check the render's time plus 1 s); wall and CPU seconds are both reported because the
machine is shared.
"""

import importlib
import pathlib
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import common  # noqa: E402

NAME = "legibility_maths"
SIZE = (1920, 1080)
GRID = (4, 5)
GOALS = {"statistics_plus_report_s_max": 1.0}


def test_image(width, height):
    """A shaded colour per tile of the grid (labels 1..20) and a background band (label 0)."""
    rng = np.random.default_rng(14)
    rows, columns = np.mgrid[0:height, 0:width]
    labels = 1 + (rows * GRID[0] // height) * GRID[1] + columns * GRID[1] // width
    labels[:height // 20] = 0
    albedo = rng.uniform(0.05, 0.95, (GRID[0] * GRID[1] + 1, 3))
    shading = rng.uniform(0.3, 1.0, (height, width, 1))
    return albedo[labels] * shading, labels.astype(np.int32)


def timed(function, repeats):
    wall, cpu = [], []
    for _ in range(repeats):
        start_wall, start_cpu = time.perf_counter(), time.process_time()
        result = function()
        wall.append(time.perf_counter() - start_wall)
        cpu.append(time.process_time() - start_cpu)
    return result, {"wall_s": common.summary(wall), "cpu_s": common.summary(cpu)}


def run(quick):
    common.load_extension()
    legibility = importlib.import_module(f"{common.PACKAGE}.addon.maths.legibility")
    fixes = importlib.import_module(f"{common.PACKAGE}.addon.maths.legibility_fixes")
    regions = importlib.import_module(f"{common.PACKAGE}.addon.maths.regions")
    repeats = 3 if quick else 10
    image, labels = test_image(*SIZE)
    names = {label: f"Region {label}" for label in range(1, GRID[0] * GRID[1] + 1)}
    legibility.legibility_report(regions.region_statistics(image[:8, :8], labels[:8, :8], names))  # imports
    found, statistics = timed(lambda: regions.region_statistics(image, labels, names), repeats)
    report, report_time = timed(lambda: legibility.legibility_report(found), repeats)
    suggestions, fix_time = timed(lambda: fixes.suggest_fixes(report), 1 if quick else 3)
    total_wall = statistics["wall_s"]["median"] + report_time["wall_s"]["median"]
    total_cpu = statistics["cpu_s"]["median"] + report_time["cpu_s"]["median"]
    return {
        "settings": {"image": list(SIZE), "regions": len(names), "pairs": len(report["pairs"]),
                     "deficiencies": report["settings"]["deficiencies"], "repeats": repeats},
        "region_statistics": statistics,
        "legibility_report": report_time,
        "suggest_fixes": {**fix_time, "confusable_pairs": len(suggestions)},
        "statistics_plus_report_s": {"wall": total_wall, "cpu": total_cpu},
        "goals": GOALS,
        "meets_goals": {"statistics_plus_report": total_wall <= GOALS["statistics_plus_report_s_max"]},
    }


if __name__ == "__main__":
    common.main(NAME, run)
