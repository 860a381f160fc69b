"""Shading Lab's public scripting API (``bl_ext.<repo>.shading_lab.api``).

The functions are defined in addon/api.py; this module is their stable public address.
"""

from .addon.api import *  # noqa: F401,F403
from .addon.api import __all__  # noqa: F401
