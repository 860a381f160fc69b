"""Render the lecture figures from a base commit and from this checkout, and compare them pixel
by pixel (behaviour unchanged by a refactoring: every figure renders with Cycles at a fixed
seed, so each must be identical up to the noise between two processes, NOISE below).

    compare_figures.py [--base 96145be] [--python .venv/bin/python] [--only NAME...] [--keep DIR]

The base is checked out with `git worktree add --detach` into a temporary folder (removed
afterwards); each tree renders `examples/lecture_figures.py --out DIR` in a fresh process with
its own Blender user folder. Prints one line per figure (size, pixels that differ, largest
difference in codes) and exits 1 if any figure differs by more than NOISE or is missing.
"""

import argparse
import os
import pathlib
import subprocess
import sys
import tempfile
import time

import numpy as np
from PIL import Image

ROOT = pathlib.Path(__file__).resolve().parents[2]

NOISE_PIXELS, NOISE_CODES = 1, 1
"""What two processes rendering the same figures with the same code may differ by, per figure:
Cycles' float results vary by about 1 ULP between processes (docs: a pixel in 70 in EXR), which
rarely flips an 8-bit rounding. Measured on 5.0.1: two full runs against 96145be each differed
in one pixel by one code of one figure (coloured_lights, then split_comparison; each identical in
the other run, and coloured_lights identical rendered alone), the contact sheet inheriting it; a
full run of this checkout against itself (--base HEAD) was identical."""


def render(tree, out, python, only):
    env = dict(os.environ, BLENDER_USER_RESOURCES=tempfile.mkdtemp(prefix="shading-lab-figures-user-"))
    command = [python, str(tree / "examples" / "lecture_figures.py"), "--out", str(out)]
    if only:
        command += ["--only", *only]
    start = time.perf_counter()
    subprocess.run(command, cwd=tree, env=env, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def compare(base_dir, new_dir):
    """[(name, size, differing pixels, largest difference in codes)]; None fields: missing."""
    names = sorted({p.name for p in base_dir.glob("*.png")} | {p.name for p in new_dir.glob("*.png")})
    rows = []
    for name in names:
        paths = base_dir / name, new_dir / name
        if not all(path.is_file() for path in paths):
            rows.append((name, None, None, None))
            continue
        base, new = (np.asarray(Image.open(path).convert("RGBA"), dtype=np.int16) for path in paths)
        if base.shape != new.shape:
            rows.append((name, f"{base.shape[1]}x{base.shape[0]} vs {new.shape[1]}x{new.shape[0]}", None, None))
            continue
        difference = np.abs(base - new)
        rows.append((name, f"{base.shape[1]}x{base.shape[0]}", int(np.count_nonzero(difference.any(axis=2))),
                     int(difference.max())))
    return rows


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--base", default="96145be", help="the commit to compare with (default: 96145be, 0.2.0's tree)")
    parser.add_argument("--python", default=str(ROOT / ".venv" / "bin" / "python"),
                        help="the Python with bpy that renders (default: .venv/bin/python)")
    parser.add_argument("--only", nargs="*", help="compare only these figures (lecture_figures.py --only)")
    parser.add_argument("--keep", help="render into this folder (base/ and new/) and keep it")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="shading-lab-compare-") as scratch:
        folder = pathlib.Path(args.keep or scratch)
        worktree = pathlib.Path(scratch) / "base-tree"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "--quiet", str(worktree), args.base],
                       check=True)
        try:
            (worktree / "wheels").symlink_to(ROOT / "wheels", target_is_directory=True)  # not in git
            seconds_base = render(worktree, folder / "base", args.python, args.only)
            seconds_new = render(ROOT, folder / "new", args.python, args.only)
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(worktree)], check=True)
        rows = compare(folder / "base", folder / "new")
    print(f"base {args.base}: {seconds_base:.0f} s; this checkout: {seconds_new:.0f} s")
    print(f"{'figure':<28} {'size':>10} {'pixels differing':>17} {'max |diff| (codes)':>19}")
    for name, size, differing, largest in rows:
        print(f"{name:<28} {size or 'missing':>10} {'' if differing is None else differing:>17} "
              f"{'' if largest is None else largest:>19}")
    identical = bool(rows) and all(differing == 0 for _, _, differing, _ in rows)
    within_noise = bool(rows) and all(differing is not None and differing <= NOISE_PIXELS and largest <= NOISE_CODES
                                      for _, _, differing, largest in rows)
    print("all identical" if identical else
          f"identical up to the noise between processes (<= {NOISE_PIXELS} pixel by <= {NOISE_CODES} code)"
          if within_noise else "DIFFERENT")
    return 0 if within_noise else 1


if __name__ == "__main__":
    sys.exit(main())
