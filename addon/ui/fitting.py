"""Text that fits the region it is drawn in: whether a property split would cut a label (then
the label goes inside or above its button), and messages wrapped to the region's width, drawn
as tight rows (Blender's layouts cut text where it does not fit; they do not wrap it)."""

import textwrap

import blf

SPLIT_LABEL_SHARE = 0.4
"""The share of a row a property split gives its label (Blender's UI_ITEM_PROP_SEP_DIVIDE), after
the decorator column."""
DECORATOR_WIDTH = 20
LABEL_PADDING = 6
"""Pixels (at UI scale 1) of a split row's decorator column and of its label's own margin."""
PANEL_PADDING = 55
"""Pixels of a region's width (at UI scale 1) a panel's row does not get: the sidebar's tabs,
the panel's margins and the scroll bar (measured on 5.2.2's 3D view sidebar: a 291 px region
has 236 px rows, whose split labels show 80 px of text)."""
WIDGET_POINTS = 11
"""The size of Blender's widget font at UI scale 1 (its default style's widget.points)."""


def ui_scale(context) -> float:
    return context.preferences.system.ui_scale or 1.0  # 0 in background mode (no window)


def text_width(context, text) -> float:
    """The pixels text takes in the region's widget font."""
    blf.size(0, WIDGET_POINTS * ui_scale(context))
    return blf.dimensions(0, text)[0]


def row_width(context) -> float | None:
    """The pixels a panel's row has in the context's region (None: no region, e.g. a script)."""
    region = getattr(context, "region", None)
    return None if region is None else region.width - PANEL_PADDING * ui_scale(context)


def split_label_width(context, row) -> float:
    """The pixels of text a property split's label shows in a row of row pixels."""
    scale = ui_scale(context)
    return SPLIT_LABEL_SHARE * (row - DECORATOR_WIDTH * scale) - LABEL_PADDING * scale


def is_narrow(context, labels) -> bool:
    """Whether a property split would cut one of these labels in the context's region."""
    width = row_width(context)
    return width is not None and max(text_width(context, label) for label in labels) > split_label_width(context,
                                                                                                         width)


def field(layout, data, name, *, narrow, text=None, **keywords):
    """A property with its label: in a property split, or (narrow) with the label inside its
    button, or above it for a menu or a color, whose own label would take a third of the row."""
    if narrow and text != "":
        prop = data.bl_rna.properties[name]
        if prop.type == "ENUM" or getattr(prop, "is_array", False):
            layout.label(text=prop.name if text is None else text)
            text = ""
    layout.prop(data, name, **({} if text is None else {"text": text}), **keywords)


REFUSAL_ROW_SCALE = 0.7
"""The refusal box's row height (of a normal row): the lines of one message, read together."""
ICON_WIDTH = 20
"""Pixels of a row (at UI scale 1) the refusal's first line gives its icon."""
WRAP_WIDTH = 48
"""Characters a wrapped line has where no region says how wide it is (a script's draw)."""


def draw_refusal(box, context, text, *, width=None):
    """Why a change is not applied: the message wrapped to the row's width (default: the
    region's), as tight rows."""
    column = box.column(align=True)
    column.scale_y = REFUSAL_ROW_SCALE
    for index, line in enumerate(wrap(context, text, indent=ICON_WIDTH, width=width)):
        column.label(text=line, icon="ERROR" if index == 0 else "BLANK1")


def draw_wrapped(layout, context, text, *, width=None):
    """A note wrapped to the row's width (default: the region's), as tight rows."""
    column = layout.column(align=True)
    column.scale_y = REFUSAL_ROW_SCALE
    for line in wrap(context, text, width=width):
        column.label(text=line)


def wrap(context, text, *, indent=0, width=None):
    """text in lines that fit a row of width pixels (default: a row of the context's region),
    after indent pixels."""
    width = row_width(context) if width is None else width
    if width is None:
        return textwrap.wrap(text, WRAP_WIDTH) or [text]
    width -= indent * ui_scale(context)
    characters = max(1, int(len(text) * width / max(text_width(context, text), 1.0)))
    lines = textwrap.wrap(text, characters) or [text]
    while characters > 1 and any(text_width(context, line) > width for line in lines):
        characters -= 1
        lines = textwrap.wrap(text, characters)
    return lines
