"""Validate the extension and build its platform zips with Blender's own tools.

    build_extension.py [--out DIR]      (run by the bpy venv's Python or inside Blender)

Uses bl_pkg's command line (the same code as `blender --command extension build`).
"""

import argparse
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]


def extension_cli(*arguments) -> int:
    import bpy  # noqa: F401  (puts Blender's bundled add-ons, bl_pkg among them, on sys.path)
    import addon_utils  # noqa: F401

    try:
        from bl_pkg import bl_extension_cli
    except ImportError:  # a Blender binary keeps bl_pkg among its core add-ons
        sys.path.extend(addon_utils.paths())
        from bl_pkg import bl_extension_cli
    return bl_extension_cli.cli_extension_handler(list(arguments))


def validate() -> int:
    return extension_cli("validate", str(ROOT))


def build(out_dir) -> list[pathlib.Path]:
    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    status = extension_cli("build", "--source-dir", str(ROOT), "--output-dir", str(out_dir), "--split-platforms")
    if status != 0:
        raise RuntimeError(f"extension build failed with status {status}")
    return sorted(out_dir.glob("shading_lab-*.zip"))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", default=str(ROOT / "dist"), help="output folder (default: dist/)")
    args = parser.parse_args(argv)
    if validate() != 0:
        return 1
    for path in build(args.out):
        print(path)
    return 0


if __name__ == "__main__":
    arguments = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else sys.argv[1:]
    sys.exit(main(arguments))
