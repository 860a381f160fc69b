"""Bpy-free unit tests (a package, so that its conftest is imported as unit.conftest and does not shadow tests/conftest.py)."""
