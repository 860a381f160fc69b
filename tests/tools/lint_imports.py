"""Check the layers with import-linter (the contracts in pyproject.toml's [tool.importlinter]).

    lint_imports.py [--lint-imports PATH]    (run by the Python of a venv holding import-linter)

import-linter (grimp) finds a package by its import name, and this checkout's folder is not
named shading_lab: a temporary folder holding a link shading_lab -> the checkout goes on
PYTHONPATH. Nothing is imported: grimp reads the sources, imports inside functions included.
"""

import argparse
import os
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--lint-imports", default=str(pathlib.Path(sys.executable).with_name("lint-imports")),
                        help="the lint-imports command (default: the one next to this Python)")
    parser.add_argument("--root", default=str(ROOT), help="the checkout to check (default: this one)")
    args = parser.parse_args(argv)
    root = pathlib.Path(args.root).resolve()
    with tempfile.TemporaryDirectory(prefix="shading-lab-lint-") as folder:
        (pathlib.Path(folder) / "shading_lab").symlink_to(root, target_is_directory=True)
        env = dict(os.environ, PYTHONPATH=os.pathsep.join(filter(None, [folder, os.environ.get("PYTHONPATH")])))
        return subprocess.call([os.path.abspath(args.lint_imports), "--no-cache", str(root / "pyproject.toml")],
                               cwd=folder, env=env)


if __name__ == "__main__":
    sys.exit(main())
