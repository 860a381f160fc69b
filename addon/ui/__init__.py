"""The user interface layer: operators, panels, menus, properties, preferences, presets, handlers, registration."""
