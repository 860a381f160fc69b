"""colour-science, imported lazily and without side effects on the host process.

Enabling the add-on must not import it (it takes about 0.3 s); the functions that need it
call :func:`import_colour`.
"""

import sys
import warnings

import numpy as np


def import_colour():
    """
    Import colour-science lazily, undoing what its import does to the host
    process (Blender): warnings about missing optional packages, legacy
    numpy print options and the MagicMock stand-ins it registers for missing
    SciPy and Matplotlib modules.
    """

    if "colour" in sys.modules:
        return sys.modules["colour"]
    print_options = np.get_printoptions()
    modules_before = set(sys.modules)
    try:
        with warnings.catch_warnings():
            warnings.filterwarnings("ignore", module=r"colour\.")
            import colour
    except ImportError as error:
        raise ImportError(
            "this needs colour-science, which the Shading Lab extension bundles "
            "(outside Blender: pip install colour-science)"
        ) from error
    finally:
        np.set_printoptions(**print_options)
    # colour-science registers MagicMock modules for SciPy and Matplotlib when they are
    # missing; left there, another add-on's "import matplotlib" would get a mock.
    for name in set(sys.modules) - modules_before:
        if type(sys.modules[name]).__name__ == "MagicMock":
            del sys.modules[name]
    return colour
