"""Input checks shared by the API and the operators: each raises ValueError naming the
parameter, the value it got and what is allowed."""

import math
from collections.abc import Iterable


def describe(value) -> str:
    return repr(value)


def choice(name: str, value, allowed: Iterable[str]) -> str:
    allowed = tuple(allowed)
    if not isinstance(value, str) or value not in allowed:
        raise ValueError(f"{name}={describe(value)}: expected one of {', '.join(map(repr, allowed))}")
    return value


def real(name: str, value, *, minimum: float = -math.inf, maximum: float = math.inf,
         exclusive_minimum: bool = False) -> float:
    """A finite real number in [minimum, maximum] (or (minimum, maximum] when exclusive_minimum)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ValueError(f"{name}={describe(value)}: expected a finite number")
    low_ok = value > minimum if exclusive_minimum else value >= minimum
    if not low_ok or value > maximum:
        low = "(" if exclusive_minimum else "["
        raise ValueError(f"{name}={describe(value)}: expected a number in {low}{minimum}, {maximum}]")
    return float(value)


def flag(name: str, value) -> bool:
    if not isinstance(value, bool):
        raise ValueError(f"{name}={describe(value)}: expected True or False")
    return value


def color(name: str, value) -> tuple[float, float, float]:
    """A scene-linear RGB triple of finite, non-negative numbers."""
    try:
        components = tuple(value)
    except TypeError:
        raise ValueError(f"{name}={describe(value)}: expected an RGB triple of 3 numbers") from None
    if len(components) != 3:
        raise ValueError(f"{name}={describe(value)}: expected an RGB triple of 3 numbers, got {len(components)}")
    for component in components:
        if (isinstance(component, bool) or not isinstance(component, (int, float))
                or not math.isfinite(component) or component < 0):
            raise ValueError(f"{name}={describe(value)}: expected 3 finite, non-negative numbers")
    return tuple(float(c) for c in components)


def editable(name: str, datablock):
    """A datablock that can be changed (not linked from a library)."""
    if datablock is None:
        raise ValueError(f"{name}=None: expected a datablock")
    if getattr(datablock, "library", None) is not None:
        raise ValueError(f"{name}={datablock.name!r} is linked from library "
                         f"{datablock.library.filepath!r}: make it local first")
    return datablock
