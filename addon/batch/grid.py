"""The batch grid, without Blender: the --vary axes and their value parsers, the other
options' parsers, the variants of a grid (cartesian product, last axis fastest) with their
ids (a slug of the parameters and a hash of everything that decides the pixels), a --part
share, and the manifest's data."""

import argparse
import hashlib
import itertools
import json
import os
import re

from ..params import color_pass as pass_params
from ..params import material as material_params
from ..params import parameter

FORMAT = "shading_lab.batch/1"

# -- the axes --------------------------------------------------------------------------------


class Parse:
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
        values = tuple(Parse.real(part) for part in parts)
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
        return None if token.lower() == "none" else Parse.real(token)

    @staticmethod
    def illuminant(token):
        """A temperature in kelvin if it is a number, else a name as colour-science spells it."""
        try:
            return float(token)
        except ValueError:
            return token


PARSERS = {  # how a --vary token becomes a value of each kind of parameter (addon/params/parameter.py)
    parameter.COLOR: Parse.color, parameter.REAL: Parse.real, parameter.INTEGER: Parse.integer,
    parameter.FLAG: Parse.flag, parameter.CHOICE: Parse.choice, parameter.TERMS: Parse.terms,
}
OPTIONAL_PARSERS = {parameter.CHOICE: Parse.optional_choice, parameter.REAL: Parse.optional_real}


def _axes(rows):
    return {row.keyword: ((OPTIONAL_PARSERS if row.optional else PARSERS)[row.kind], row.help) for row in rows}


MATERIAL_AXES = _axes(material_params.MATERIAL)
PASS_AXES = _axes(pass_params.COLOR_PASS)
ILLUMINANT_AXES = {"illuminant": (Parse.illuminant, "the lamps' spectrum: a key of colour.SDS_ILLUMINANTS as "
                                                    "spelled there (D65, A, FL2...) or a blackbody temperature in K; "
                                                    "every light gets its colour and every coefficient set from a "
                                                    "reflectance spectrum is re-evaluated under it")}
FRAME_AXES = {"frame": (Parse.integer, "a frame number (or use --frames)")}
AXES = {**MATERIAL_AXES, **PASS_AXES, **ILLUMINANT_AXES, **FRAME_AXES}


class UsageError(Exception):
    """Bad arguments: exit code 2."""


class BatchError(Exception):
    """The batch cannot go on (missing file, failed render...): exit code 1."""



def parse_frames(token):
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


def parse_resolution(token):
    match = re.fullmatch(r"(\d+)x(\d+)", token)
    if not match or not all(0 < int(v) <= 65536 for v in match.groups()):
        raise argparse.ArgumentTypeError(f"{token!r}: expected WIDTHxHEIGHT, e.g. 320x180")
    return int(match.group(1)), int(match.group(2))


def parse_part(token):
    match = re.fullmatch(r"(\d+)/(\d+)", token)
    if not match or not 1 <= int(match.group(1)) <= int(match.group(2)):
        raise argparse.ArgumentTypeError(f"{token!r}: expected K/N with 1 <= K <= N, e.g. 2/3")
    return int(match.group(1)), int(match.group(2))


def parse_positive(token):
    try:
        value = int(token)
    except ValueError:
        value = 0
    if value <= 0:
        raise argparse.ArgumentTypeError(f"{token!r}: expected a whole number > 0")
    return value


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


