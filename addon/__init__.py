"""The Blender side of Shading Lab: API, operators, panels, properties and handlers."""
