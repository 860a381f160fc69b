"""Bpy-free colour maths for Shading Lab: sRGB/gamma encodings, colour-vision-deficiency simulation, light colours, reflectance colours, metamers and colour matching."""
