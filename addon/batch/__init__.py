"""The batch command (`blender -c shading_lab render ...`, api.batch): runner.main is its entry point."""
