"""Run the legibility check on tests/legibility_scenes.py's cases in EEVEE, in a fresh Blender
process (EEVEE can abort a process where EGL is missing, so the test suite never renders EEVEE
in its own process):

    legibility_eevee.py -- OUT_DIR CASE...

Writes OUT_DIR/report.json: the Blender version, the engine id (the tests' and the extension's),
and each case's legibility_scenes.run_case result.
"""

import json
import pathlib
import sys

import bpy

TESTS = pathlib.Path(__file__).resolve().parents[1]
for folder in (TESTS, TESTS.parent / "dev", TESTS / "scripts"):  # a Blender binary adds none of them
    if str(folder) not in sys.path:
        sys.path.insert(0, str(folder))

import eevee_render  # noqa: E402
import legibility_scenes  # noqa: E402


def main(argv):
    out_dir = pathlib.Path(argv[0])
    out_dir.mkdir(parents=True, exist_ok=True)
    api, engine = eevee_render.load_extension()
    import extension_loader
    results = {"version": bpy.app.version_string, "engine": engine,
               "compat_engine": extension_loader.extension_module("addon.compat").EEVEE_ENGINE, "cases": {}}
    for case in argv[1:]:
        results["cases"][case] = legibility_scenes.run_case(api, eevee_render.fresh_scene(), "EEVEE", case,
                                                            out_dir / f"{case}.json")
    (out_dir / "report.json").write_text(json.dumps(results, indent=1))


if __name__ == "__main__":
    main(sys.argv[sys.argv.index("--") + 1:])
