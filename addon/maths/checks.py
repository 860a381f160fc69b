"""Input checks shared by the maths modules, the API and the operators. Each returns the
value normalised or raises ValueError naming the parameter and the value it got, as
``name=repr(value)``, and what is allowed. No bpy import: datablocks are checked by their attributes."""

import math
import numbers
import reprlib

import numpy as np


def describe(value) -> str:
    return reprlib.repr(value)


def as_float_array(value, name: str) -> np.ndarray:
    """Return ``value`` as a float64 array or raise a ValueError naming it."""
    try:
        array = np.asarray(value)
    except (TypeError, ValueError):
        array = None
    if array is None or array.dtype.kind not in "biuf":
        raise ValueError(
            f"{name}={describe(value)}: expected a real number or an array of real numbers"
        )
    return array.astype(np.float64)


def choice(value, name: str, allowed: tuple) -> str:
    if not isinstance(value, str) or value not in allowed:
        raise ValueError(
            f"{name}={describe(value)}: expected one of {', '.join(allowed)}"
        )
    return value


def real(value, name: str, minimum=-np.inf, maximum=np.inf, *,
                above_minimum=False) -> float:
    """Return ``value`` as a float if it is a finite real in the interval."""
    is_real = isinstance(value, numbers.Real) and not isinstance(value, bool)
    if is_real and math.isfinite(value) and value <= maximum and (
        value > minimum if above_minimum else value >= minimum
    ):
        return float(value)
    if np.isinf(maximum):
        interval = f"{'>' if above_minimum else '>='} {minimum:g}"
    else:
        interval = f"in {'(' if above_minimum else '['}{minimum:g}, {maximum:g}]"
    raise ValueError(
        f"{name}={describe(value)}: expected a finite real number {interval}"
    )


def integer(value, name: str, minimum: int, maximum: int) -> int:
    is_integer = isinstance(value, numbers.Integral) and not isinstance(value, bool)
    if is_integer and minimum <= value <= maximum:
        return int(value)
    raise ValueError(
        f"{name}={describe(value)}: expected an integer in [{minimum}, {maximum}]"
    )


def flag(value, name: str) -> bool:
    if not isinstance(value, bool):
        raise ValueError(f"{name}={describe(value)}: expected True or False")
    return value


def color(value, name: str) -> tuple:
    """A scene-linear RGB triple of finite, non-negative numbers."""
    try:
        components = tuple(value)
    except TypeError:
        components = None
    if components is None or isinstance(value, str) or len(components) != 3 or not all(
            isinstance(c, numbers.Real) and not isinstance(c, bool) and math.isfinite(c) and c >= 0
            for c in components):
        raise ValueError(f"{name}={describe(value)}: expected an RGB triple of 3 finite, "
                         "non-negative numbers")
    return tuple(float(c) for c in components)


def attenuation(**constants) -> dict:
    """The attenuation constants of 1 / (constant + linear d + quadratic d^2), each a finite
    real >= 0, not all 0 (1 / 0 has no value)."""
    checked = {name: real(value, name, minimum=0.0) for name, value in constants.items()}
    if not any(checked.values()):
        spelled = ", ".join(f"{name}={value!r}" for name, value in constants.items())
        raise ValueError(f"{spelled}: expected at least one attenuation constant > 0")
    return checked


def editable(datablock, name: str):
    """A datablock that can be changed: not None, not linked from a library."""
    if datablock is None:
        raise ValueError(f"{name}=None: expected a datablock")
    library = getattr(datablock, "library", None)
    if library is not None:
        raise ValueError(f"{name}={datablock.name!r} is linked from library {library.filepath!r}: "
                         "make it local first")
    return datablock


def check_last_axis(array: np.ndarray, name: str, size: int) -> None:
    """Refuse an array whose last axis is not of ``size`` (or that has none)."""
    if array.ndim == 0 or array.shape[-1] != size:
        raise ValueError(
            f"{name} has shape {array.shape}: expected shape (..., {size})"
        )
