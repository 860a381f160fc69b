"""The batch command's contact sheet: variant images in a grid, each labelled with its
parameters in a tiny built-in 3x5 bitmap font, composed with numpy and written as an 8-bit
RGB PNG by png_io (no Pillow, no Blender image).

Images are uint8 arrays H x W x 3 with row 0 at the TOP.
"""

import math

import numpy as np

# -- font ---------------------------------------------------------------------------------------
_GLYPHS = {
    "A": (".#.", "#.#", "###", "#.#", "#.#"), "B": ("##.", "#.#", "##.", "#.#", "##."),
    "C": (".##", "#..", "#..", "#..", ".##"), "D": ("##.", "#.#", "#.#", "#.#", "##."),
    "E": ("###", "#..", "##.", "#..", "###"), "F": ("###", "#..", "##.", "#..", "#.."),
    "G": (".##", "#..", "#.#", "#.#", ".##"), "H": ("#.#", "#.#", "###", "#.#", "#.#"),
    "I": ("###", ".#.", ".#.", ".#.", "###"), "J": ("..#", "..#", "..#", "#.#", ".#."),
    "K": ("#.#", "#.#", "##.", "#.#", "#.#"), "L": ("#..", "#..", "#..", "#..", "###"),
    "M": ("#.#", "###", "###", "#.#", "#.#"), "N": ("##.", "#.#", "#.#", "#.#", "#.#"),
    "O": (".#.", "#.#", "#.#", "#.#", ".#."), "P": ("##.", "#.#", "##.", "#..", "#.."),
    "Q": (".#.", "#.#", "#.#", "###", ".##"), "R": ("##.", "#.#", "##.", "#.#", "#.#"),
    "S": (".##", "#..", ".#.", "..#", "##."), "T": ("###", ".#.", ".#.", ".#.", ".#."),
    "U": ("#.#", "#.#", "#.#", "#.#", "###"), "V": ("#.#", "#.#", "#.#", "#.#", ".#."),
    "W": ("#.#", "#.#", "###", "###", "#.#"), "X": ("#.#", "#.#", ".#.", "#.#", "#.#"),
    "Y": ("#.#", "#.#", ".#.", ".#.", ".#."), "Z": ("###", "..#", ".#.", "#..", "###"),
    "0": ("###", "#.#", "#.#", "#.#", "###"), "1": (".#.", "##.", ".#.", ".#.", "###"),
    "2": ("##.", "..#", ".#.", "#..", "###"), "3": ("##.", "..#", ".#.", "..#", "##."),
    "4": ("#.#", "#.#", "###", "..#", "..#"), "5": ("###", "#..", "##.", "..#", "##."),
    "6": (".##", "#..", "###", "#.#", "###"), "7": ("###", "..#", ".#.", ".#.", ".#."),
    "8": ("###", "#.#", "###", "#.#", "###"), "9": ("###", "#.#", "###", "..#", "##."),
    " ": ("...", "...", "...", "...", "..."), ".": ("...", "...", "...", "...", ".#."),
    ",": ("...", "...", "...", ".#.", "#.."), ":": ("...", ".#.", "...", ".#.", "..."),
    "=": ("...", "###", "...", "###", "..."), "-": ("...", "...", "###", "...", "..."),
    "+": ("...", ".#.", "###", ".#.", "..."), "_": ("...", "...", "...", "...", "###"),
    "/": ("..#", "..#", ".#.", "#..", "#.."), "#": ("#.#", "###", "#.#", "###", "#.#"),
    "(": (".#.", "#..", "#..", "#..", ".#."), ")": (".#.", "..#", "..#", "..#", ".#."),
    "[": ("##.", "#..", "#..", "#..", "##."), "]": (".##", "..#", "..#", "..#", ".##"),
    "%": ("#.#", "..#", ".#.", "#..", "#.#"), "?": ("##.", "..#", ".#.", "...", ".#."),
    "É": ("..#", "###", "##.", "#..", "###"),  # Viénot: the accent above a four-row E
}
# Lower-case letters a plot's labels need (the coordinates x, y and the unit nm); text_mask
# draws them only when asked, so labels written before keep their upper-case look.
_LOWER_CASE_GLYPHS = {
    "x": ("...", "...", "#.#", ".#.", "#.#"), "y": ("...", "#.#", "#.#", ".#.", "#.."),
    "n": ("...", "...", "##.", "#.#", "#.#"), "m": ("...", "...", "###", "###", "#.#"),
}
GLYPH_WIDTH, GLYPH_HEIGHT = 3, 5
ADVANCE, LINE_HEIGHT = GLYPH_WIDTH + 1, GLYPH_HEIGHT + 2
FONT = {char: np.array([[c == "#" for c in row] for row in rows], dtype=bool) for char, rows in _GLYPHS.items()}
"""Each character as a 5 x 3 boolean mask; lower case is drawn as upper case (but the letters
of LOWER_CASE with lower_case=True), anything else as '?'."""
LOWER_CASE = {char: np.array([[c == "#" for c in row] for row in rows], dtype=bool)
              for char, rows in _LOWER_CASE_GLYPHS.items()}


def text_size(lines, scale=1):
    """(width, height) in pixels of the lines drawn by text_mask."""
    columns = max((len(line) for line in lines), default=0)
    return max(0, columns * ADVANCE - 1) * scale, max(0, len(lines) * LINE_HEIGHT - 2) * scale


def text_mask(lines, scale=1, lower_case=False):
    """A boolean mask (row 0 top) of the lines, left-aligned, each glyph scaled by scale;
    lower_case: the letters of LOWER_CASE as they are."""
    width, height = text_size(lines, scale)
    mask = np.zeros((height // scale, width // scale), dtype=bool)
    for row, line in enumerate(lines):
        for column, char in enumerate(line):
            glyph = LOWER_CASE[char] if lower_case and char in LOWER_CASE else FONT.get(char.upper(), FONT["?"])
            y, x = row * LINE_HEIGHT, column * ADVANCE
            mask[y:y + GLYPH_HEIGHT, x:x + GLYPH_WIDTH] |= glyph
    return np.kron(mask, np.ones((scale, scale), dtype=bool)) if scale > 1 else mask


# -- images -------------------------------------------------------------------------------------
def downscale(image, max_width):
    """Shrink by the smallest whole factor that makes the width at most max_width (box filter)."""
    height, width = image.shape[:2]
    factor = max(1, math.ceil(width / max_width)) if max_width else 1
    if factor == 1:
        return image
    height, width = height // factor * factor, width // factor * factor
    blocks = image[:height, :width].astype(np.float64).reshape(height // factor, factor, width // factor, factor, -1)
    return np.rint(blocks.mean(axis=(1, 3))).astype(np.uint8)


BACKGROUND = (40, 40, 40)
INK = (235, 235, 235)
MISSING = (120, 30, 30)
MARGIN = 4


def layout(tile_size, labels, columns, scale=1):
    """Cells of the sheet: (sheet width, height, [(x, y) of each tile], [(x, y) of each label]).

    Every cell is as wide as the widest of the tiles and labels, and as tall as a tile plus
    the tallest label; cells fill rows of `columns` left to right, top to bottom."""
    tile_width, tile_height = tile_size
    sizes = [text_size(lines, scale) for lines in labels]
    cell_width = max([tile_width] + [w for w, _ in sizes])
    label_height = max([h for _, h in sizes] + [0])
    cell_height = tile_height + MARGIN + label_height
    rows = math.ceil(len(labels) / columns) if labels else 0
    width = MARGIN + columns * (cell_width + MARGIN)
    height = MARGIN + rows * (cell_height + MARGIN)
    tiles, texts = [], []
    for index in range(len(labels)):
        row, column = divmod(index, columns)
        x, y = MARGIN + column * (cell_width + MARGIN), MARGIN + row * (cell_height + MARGIN)
        tiles.append((x + (cell_width - tile_width) // 2, y))
        texts.append((x, y + tile_height + MARGIN))
    return width, height, tiles, texts


def compose(tiles, labels, columns, *, scale=1):
    """The contact sheet (uint8 H x W x 3) of equally sized tiles (None: a missing variant)
    and their labels (lists of lines); also the cells as returned by layout()."""
    size = next((tile.shape[1], tile.shape[0]) for tile in tiles if tile is not None)
    width, height, tile_xy, text_xy = layout(size, labels, columns, scale)
    sheet = np.empty((height, width, 3), dtype=np.uint8)
    sheet[:] = BACKGROUND
    for tile, lines, (x, y), (tx, ty) in zip(tiles, labels, tile_xy, text_xy):
        if tile is None:
            sheet[y:y + size[1], x:x + size[0]] = MISSING
        else:
            if (tile.shape[1], tile.shape[0]) != size:
                raise ValueError(f"a tile is {tile.shape[1]}x{tile.shape[0]}, the others {size[0]}x{size[1]}")
            sheet[y:y + size[1], x:x + size[0]] = tile[..., :3]
        mask = text_mask(lines, scale)
        region = sheet[ty:ty + mask.shape[0], tx:tx + mask.shape[1]]
        region[mask] = INK
    return sheet, (tile_xy, text_xy, size)
