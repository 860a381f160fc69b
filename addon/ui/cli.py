"""`blender -c shading_lab ...`: Shading Lab's command line, registered while the add-on is
enabled (bpy.utils.register_cli_command, Blender 4.2+). The command itself is batch.runner.main;
it is imported on first use so that enabling the add-on stays cheap."""

import bpy

COMMAND_ID = "shading_lab"

_handle = None


def execute(argv) -> int:
    """The command's callback: the arguments after `-c shading_lab`; returns the exit code."""
    from ..batch import runner

    return runner.main(argv)


def register():
    global _handle
    if _handle is None:
        _handle = bpy.utils.register_cli_command(COMMAND_ID, execute)


def unregister():
    global _handle
    if _handle is not None:
        bpy.utils.unregister_cli_command(_handle)
        _handle = None
