"""Node groups of Shading Lab, each defined once as a declarative spec (see builder.py)."""
