"""What one row of a parameter table declares, and the checks and conversions every consumer
shares (bpy-free: plain data, checked with addon/maths/checks.py)."""

from __future__ import annotations

import dataclasses
import math
from typing import Any

from ..maths import checks

COLOR = "COLOR"          # a scene-linear RGB triple (a COLOR socket: RGB and alpha 1)
REAL = "REAL"            # a finite real in [minimum, maximum] (or above minimum)
INTEGER = "INTEGER"      # an integer in [minimum, maximum]
FLAG = "FLAG"            # True or False
CHOICE = "CHOICE"        # one identifier of items (or of choices)
TERMS = "TERMS"          # a collection of identifiers of items (each item its own socket)
KINDS = (COLOR, REAL, INTEGER, FLAG, CHOICE, TERMS)


@dataclasses.dataclass(frozen=True)
class Item:
    """One value of an enum parameter: Blender's EnumProperty item (identifier, label,
    description); for TERMS also the boolean group input that shows this term."""

    identifier: str
    label: str
    description: str
    socket: str | None = None


@dataclasses.dataclass(frozen=True)
class Parameter:
    """One keyword of the API, declared once; every consumer reads it from here.

    keyword: the API keyword, the batch axis, the preference and the scene property name.
    kind: one of :data:`KINDS`; minimum, maximum, above_minimum, below_maximum: what the
    check allows (REAL: [minimum, maximum], the ends left out when above / below are set).
    default: the API's default. optional: None is allowed too (and is the UI item ``NONE``).
    label, tooltip: the UI's text (tooltip is also the group input's description).
    cli_help: the batch help's text for the axis (enums: made from the identifiers).
    items: the enum's values; choices: the allowed identifiers in the maths' own order, when
    the maths defines them (the error message lists them in that order).
    socket: the Blinn-Phong group input the keyword sets (material parameters); socket_on:
    the CHOICE identifier that sets that boolean input True. group_panel: the input's panel in
    the group's interface. draw: how the material panel draws it ("color", "slider",
    "toggles", "either_or", "option").
    ui_options: extra keywords of the Blender property the UI makes (soft ranges, subtype).
    preference: the add-on preferences hold a default for it.
    preset_exclusion: why material presets do not store it (empty: they do).
    """

    keyword: str
    kind: str
    default: Any
    label: str
    tooltip: str
    cli_help: str = ""
    minimum: float | None = None
    maximum: float | None = None
    above_minimum: bool = False
    below_maximum: bool = False
    optional: bool = False
    items: tuple[Item, ...] = ()
    choices: tuple[str, ...] = ()
    socket: str | None = None
    socket_on: str | None = None
    group_panel: str | None = None
    draw: str | None = None
    ui_options: dict = dataclasses.field(default_factory=dict)
    preference: bool = False
    preset_exclusion: str = ""

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"kind={self.kind!r}: expected one of {', '.join(KINDS)}")

    @property
    def allowed(self) -> tuple[str, ...]:
        """The identifiers the check accepts (besides None for an optional parameter)."""
        return self.choices or tuple(item.identifier for item in self.items if item.identifier != NONE)

    @property
    def help(self) -> str:
        """The batch CLI's text for this axis."""
        if self.cli_help:
            return self.cli_help
        names = (["none"] if self.optional else []) + list(self.allowed)
        return ", ".join(names[:-1]) + " or " + names[-1]

    @property
    def off_on(self) -> tuple[Item, Item]:
        """A CHOICE that sets one boolean input: (the item that sets it False, the one that sets it True)."""
        off, on = sorted(self.items, key=lambda item: item.identifier == self.socket_on)
        return off, on

    @property
    def sockets(self) -> tuple[str, ...]:
        """Every group input this keyword sets."""
        if self.kind == TERMS:
            return tuple(item.socket for item in self.items)
        return (self.socket,) if self.socket else ()

    def check(self, value):
        """The value normalised, or ValueError ``keyword=repr(value): what is allowed``."""
        if self.optional and value is None:
            return None
        name = self.keyword
        if self.kind == COLOR:
            return checks.color(value, name)
        if self.kind == FLAG:
            return checks.flag(value, name)
        if self.kind == CHOICE:
            return checks.choice(value, name, self.allowed)
        if self.kind == INTEGER:
            return checks.integer(value, name, self.minimum, self.maximum)
        if self.kind == TERMS:
            return _terms(value, name, self.allowed)
        minimum = -math.inf if self.minimum is None else self.minimum
        maximum = math.inf if self.maximum is None or self.below_maximum else self.maximum
        checked = checks.real(value, name, minimum=minimum, maximum=maximum, above_minimum=self.above_minimum)
        if self.below_maximum and checked >= self.maximum:
            raise ValueError(f"{name}={checks.describe(value)}: expected {self.help.replace('none', 'None', 1)}")
        return checked

    def socket_values(self, value) -> dict:
        """{group input: value} for a checked value (material parameters)."""
        if self.kind == COLOR:
            return {self.socket: (*value, 1.0)}
        if self.kind == CHOICE:
            return {self.socket: value == self.socket_on}
        if self.kind == TERMS:
            return {item.socket: item.identifier in value for item in self.items}
        return {self.socket: value}


NONE = "NONE"
"""The UI's item for None (an optional parameter off)."""


def _terms(value, name, allowed) -> set:
    try:
        chosen = None if isinstance(value, str) else set(value)
    except TypeError:
        chosen = None
    if chosen is None or not chosen <= set(allowed):
        raise ValueError(f"{name}={checks.describe(value)}: expected a collection of {', '.join(map(repr, allowed))}")
    return chosen


def by_keyword(rows) -> dict:
    return {row.keyword: row for row in rows}


def enum_items(row) -> tuple:
    """Blender's EnumProperty items of a CHOICE row."""
    return tuple((item.identifier, item.label, item.description) for item in row.items)
