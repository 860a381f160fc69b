"""The bad-input contract (README, "Scripting"): a ValueError whose message names the
parameter at fault and its value as ``name=repr(value)``, then says what is allowed."""

import inspect
import re


def named(param, value, allowed=""):
    """A regex for the message: ``param=repr(value)``, then (if given) the regex ``allowed``."""
    return re.escape(f"{param}={value!r}") + (f".*{allowed}" if allowed else "")


def named_argument(function, args, kwargs, param, allowed=""):
    """:func:`named` for the value ``param`` has in the call ``function(*args, **kwargs)``."""
    return named(param, inspect.signature(function).bind(*args, **kwargs).arguments[param], allowed)


OF_KIND = {  # a value each kind of parameter (addon/params/parameter.py KINDS) refuses
    "COLOR": (1.0, 0.0), "REAL": "high", "INTEGER": 1.5, "FLAG": "on", "CHOICE": "NOT_AN_ITEM", "TERMS": "AMBIENT",
}
