"""Each material and colour pass parameter declared once: keyword, check, default, range, group
input, UI label and tooltip, batch help, enum items. The API, the node group interface, the
batch axes, the preferences, the scene properties, the presets and the panels read these
tables (bpy-free: imports addon/maths only). Adding a switch: one row in material.py, plus
its graph in node_groups/blinn_phong.py."""
