"""The Blender side of Shading Lab in layers, each a folder (docs/architecture.md): ui/ on top,
then api.py (the scripting facade), batch/, scene/, compat.py (Blender version differences)
and maths/ (numpy only) at the bottom."""
