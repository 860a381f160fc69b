"""addon/batch/console.py: text printed with print_last comes after what C's stdio holds (as
Blender's version line, printed with printf when it starts and buffered while stdout is a pipe)."""

import os
import subprocess
import sys
import textwrap


def test_print_last_follows_what_c_stdio_has_buffered():
    script = textwrap.dedent("""
        import ctypes
        from shading_lab.addon.batch import console
        ctypes.CDLL(None).printf(b"Blender 9.9 LTS\\n")  # held in C's buffer: stdout is a pipe
        console.print_last('{"confusable": true}')
    """)
    # without PYTHONUNBUFFERED, which would unbuffer C's stdio too
    environment = {key: value for key, value in os.environ.items() if key != "PYTHONUNBUFFERED"}
    environment["PYTHONPATH"] = os.pathsep.join(sys.path)
    result = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=environment,
                            timeout=60, check=True)
    assert result.stdout == 'Blender 9.9 LTS\n{"confusable": true}\n'
