"""Run the test suite inside a Blender binary:

    blender -b --factory-startup --python-exit-code 1 -P tests/run_in_blender.py -- [pytest args]

The supported binary is Blender 5.2 LTS; anything else fails at once with a clear message.
"""

import sys

import bpy
import pytest

SUPPORTED_SERIES = (5, 2)

if tuple(bpy.app.version[:2]) != SUPPORTED_SERIES:
    sys.exit(f"run_in_blender.py: this Blender is {bpy.app.version_string}; the suite's binary "
             f"target is {SUPPORTED_SERIES[0]}.{SUPPORTED_SERIES[1]}.x LTS (did Debian sid move on?)")

arguments = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
sys.exit(pytest.main(["-p", "no:cacheprovider", *arguments]))
