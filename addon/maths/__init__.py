"""Bpy-free colour maths for Shading Lab: sRGB/gamma encodings and colour-vision-deficiency simulation."""
