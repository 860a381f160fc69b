"""The Blinn-Phong group in EEVEE against the same scene in Cycles, pixel by pixel.

EEVEE renders in a fresh Blender process (tests/scripts/eevee_render.py: it can abort the
process where EGL is missing), all cases in one call; the scenes are built by that script's
``build``, here for Cycles (exact settings, one sample at each pixel centre) and there for
EEVEE (``exact_eevee``: one TAA sample, filter 0, high-quality normals). Pixels next to a
silhouette are left out: there the two engines may cover a pixel by different surfaces.

Where the difference comes from (docs/eevee.md): EEVEE's film is half float and, on Mesa
llvmpipe, rounds toward zero (relative error up to 2^-10), and its positions and normals differ
from Cycles' by about 1e-4. So the test allows the film's one half ulp relative plus
TOLERANCE_BEYOND_FILM: what the measured positions and normals add to it, which losing High
Quality Normals exceeds in every case.
"""

import json
import sys

import bpy
import numpy as np
import pytest

import helpers

sys.path.insert(0, str(helpers.SCRIPTS))
import eevee_render  # noqa: E402

HALF_FILM_RELATIVE = 2.0**-10
"""What the film alone may cost: one half-float ulp relative (llvmpipe rounds toward zero)."""

TOLERANCE_BEYOND_FILM = 2.5e-4
"""max over the compared pixels of |EEVEE - Cycles| - HALF_FILM_RELATIVE |Cycles|, every case
(p <= 32, L up to 4.3): what EEVEE's positions and normals add to its film. Measured at most
1.2e-4 (coloured-lights, the same on 4.5.17, 5.0.1 and 5.2.2; each case in docs/eevee.md), so
a 2x margin. With High Quality Normals off it measures 5.3e-4 (many-lights) to 7.3e-3: that
loss fails every case."""

SILHOUETTE_JUMP = 0.3
"""A neighbour whose Cycles position is further than this (world units) is across an edge."""
SILHOUETTE_MARGIN = 1
"""Pixels within this many pixels of an edge are not compared."""

CASE_NAMES = list(eevee_render.CASES)


class _Report:
    """Prints the measured errors after the test session (pytest calls this plugin's hook)."""

    def __init__(self):
        self.lines = []

    def pytest_terminal_summary(self, terminalreporter):
        if self.lines:
            terminalreporter.section("EEVEE against Cycles")
            for line in self.lines:
                terminalreporter.write_line(line)


@pytest.fixture(scope="module")
def report(request):
    plugin = _Report()
    request.config.pluginmanager.register(plugin, "shading-lab-eevee-report")
    yield plugin.lines
    # stays registered: the summary is written after the module finishes


def render_in_eevee(tmp_path_factory, *args):
    """(output folder, report) of one EEVEE process rendering the cases args name, or None and
    the reason it failed."""
    out = tmp_path_factory.mktemp("eevee")
    try:
        helpers.run_blender("eevee_render.py", out, *args, timeout=900)
    except Exception as error:  # noqa: BLE001 - each test fails with it (never a skip)
        return None, f"EEVEE could not render in a fresh process: {error}"
    return out, json.loads((out / "report.json").read_text())


@pytest.fixture(scope="module")
def eevee_renders(tmp_path_factory):
    return render_in_eevee(tmp_path_factory, *CASE_NAMES)


LOW_QUALITY_NORMALS_CASE = "coloured-lights"
"""Every light type at once; without High Quality Normals it measures 7.3e-3 beyond the film."""


@pytest.fixture(scope="module")
def eevee_low_quality_normals_render(tmp_path_factory):
    return render_in_eevee(tmp_path_factory, "--low-quality-normals", LOW_QUALITY_NORMALS_CASE)


def away_from_silhouettes(probes, jump=SILHOUETTE_JUMP, margin=SILHOUETTE_MARGIN):
    """The hit pixels whose 8 neighbours hit too, on the same surface (no position jump),
    shrunk by margin more pixels."""
    hit, position = probes["hit"], probes["Position"]
    height, width = hit.shape
    padded_hit = np.pad(hit, 1, constant_values=False)
    padded_position = np.pad(position, ((1, 1), (1, 1), (0, 0)), mode="edge")
    edge = np.zeros_like(hit)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            window = (slice(1 + dy, 1 + dy + height), slice(1 + dx, 1 + dx + width))
            edge |= padded_hit[window] != hit
            edge |= np.linalg.norm(padded_position[window] - position, axis=-1) > jump
    for _ in range(margin):
        padded = np.pad(edge, 1)
        edge = np.logical_or.reduce([padded[1 + dy:1 + dy + height, 1 + dx:1 + dx + width]
                                     for dy in (-1, 0, 1) for dx in (-1, 0, 1)])
    return hit & ~edge


def test_eevee_process_uses_the_engine_id_of_this_blender(sl, eevee_renders):
    out, result = eevee_renders
    if out is None:
        pytest.fail(result)
    assert result["version"] == bpy.app.version_string
    assert result["engine"] == helpers.EEVEE_ENGINE


def compare_with_cycles(api, scene, renders, case):
    """(max |EEVEE - Cycles|, that less one half ulp of Cycles, relative error, Cycles max,
    pixels compared) for CASE on the pixels away from silhouettes."""
    out, result = renders
    if out is None:
        pytest.fail(result)
    eevee_render.build(api, scene, case)
    cycles, _ = helpers.render(scene, f"eevee-cycles-{case}")
    probes = helpers.probe(scene, f"eevee-cycles-{case}")
    compared = away_from_silhouettes(probes)
    assert compared.sum() > 0.4 * compared.size, "most of the frame should be away from silhouettes"
    eevee = helpers.load_pixels(out / f"{case}.exr")
    assert eevee.shape == cycles.shape
    reference = cycles[..., :3][compared].astype(np.float64)
    assert reference.max() > 0.05, "the Cycles render should not be black"
    error = np.abs(eevee[..., :3][compared] - reference)
    return (float(error.max()), float((error - HALF_FILM_RELATIVE * np.abs(reference)).max()),
            float((error / np.maximum(np.abs(reference), 0.05)).max()), float(reference.max()), int(compared.sum()))


@pytest.mark.parametrize("case", CASE_NAMES)
def test_eevee_matches_cycles(api, scene, eevee_renders, report, record_property, case):
    worst, film_bound, relative, cycles_max, pixels = compare_with_cycles(api, scene, eevee_renders, case)
    record_property("eevee_max_error", worst)
    record_property("eevee_beyond_film", film_bound)
    report.append(f"{case:20s} max |EEVEE - Cycles| {worst:.2e}  (relative {relative:.1e}, beyond one "
                  f"half ulp {max(film_bound, 0.0):.1e}; {pixels} pixels, Cycles max "
                  f"{cycles_max:.2f}, EEVEE render {eevee_renders[1]['times'][case]:.1f} s)")
    assert film_bound <= TOLERANCE_BEYOND_FILM, (
        f"{case}: max |EEVEE - Cycles| - one half ulp = {film_bound:.3g} > {TOLERANCE_BEYOND_FILM} on "
        f"{pixels} pixels away from silhouettes (max |EEVEE - Cycles| {worst:.3g})")


def test_eevee_without_high_quality_normals_exceeds_the_tolerance(api, scene, eevee_low_quality_normals_render,
                                                                 report):
    """README: EEVEE's 10-bit packed normals add 5e-4 to 7e-3 unless High Quality Normals is
    on; so the tolerance that every case meets with them fails without them."""
    worst, film_bound, _relative, _cycles_max, _pixels = compare_with_cycles(
        api, scene, eevee_low_quality_normals_render, LOW_QUALITY_NORMALS_CASE)
    report.append(f"{LOW_QUALITY_NORMALS_CASE} without High Quality Normals: max |EEVEE - Cycles| {worst:.2e}, "
                  f"beyond one half ulp {film_bound:.1e}")
    assert film_bound > TOLERANCE_BEYOND_FILM, (
        f"without High Quality Normals the error beyond the film is {film_bound:.3g}, within the tolerance")
