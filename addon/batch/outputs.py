"""The batch command's files besides the renders: manifest JSON and the contact sheet, each
written atomically."""

import json
import os

from ..maths import png_io, sheet
from .grid import variant_files


def write_json(path, data):
    png_io.write_atomic(path, (json.dumps(data, indent=2) + "\n").encode())


def write_sheet(args, axes, variants, out):
    """Compose sheet.png; return the cell of each variant {index: {tile: [x, y, w, h], label: [x, y]}}."""
    tiles = [sheet.downscale(png_io.read_png(variant_files(v, out, False)[0]), args.thumb_width) for v in variants]
    columns = args.columns or (len(axes[-1][1]) if axes and len(axes[-1][1]) > 1 else
                               max(1, round(len(variants) ** 0.5)))
    columns = min(columns, len(variants))
    scale = 2 if tiles[0].shape[1] >= 240 else 1
    image, (tile_xy, text_xy, size) = sheet.compose(tiles, [v["label"] for v in variants], columns, scale=scale)
    png_io.write_atomic(os.path.join(out, "sheet.png"), png_io.png_bytes(image))
    return {v["index"]: {"tile": [*tile_xy[i], *size], "label": list(text_xy[i]), "font_scale": scale}
            for i, v in enumerate(variants)}


