"""The command's output on stdout after Blender's own (no bpy).

Blender prints its version line ("Blender 5.2.2 LTS") with C's stdio when it starts; piped, that
line waits in C's buffer and comes out when Blender exits, after whatever Python printed (a
report on stdout would be followed by it). :func:`print_last` flushes C's buffer first, so
Blender's lines come before and the printed text is the last thing on stdout.
"""

import ctypes
import sys


def _c_runtime():
    """The C library whose stdio Blender prints with: the process's own (Linux, macOS), or the
    Universal C Runtime (Windows)."""
    return ctypes.CDLL("ucrtbase") if sys.platform == "win32" else ctypes.CDLL(None)


def print_last(text: str) -> None:
    """Print text to stdout after everything Blender has printed so far."""
    sys.stdout.flush()
    _c_runtime().fflush(None)  # NULL: every C output stream
    print(text, flush=True)
