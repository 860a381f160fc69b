"""The scene layer, Blender glue below the API: groups, lights, materials, the colour pass, spectra, chromaticity, demo, comparison."""
