"""The layers check (docs/architecture.md) is wired in: `make test` runs `make lint` first, and
the import-linter contract in pyproject.toml names every part of addon/ and node_groups/, so a
new folder or module cannot escape it."""

import pathlib
import re
import tomllib

ROOT = pathlib.Path(__file__).resolve().parents[2]
CONFIG = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["importlinter"]


def test_make_test_runs_the_layers_check_first():
    makefile = (ROOT / "Makefile").read_text()
    prerequisites = re.search(r"^test: (.*)$", makefile, re.M).group(1).split()
    assert prerequisites[0] == "lint"
    recipe = re.search(r"^lint: .*\n\t(.*)$", makefile, re.M).group(1)
    assert "tests/tools/lint_imports.py" in recipe and ".venv-plain/bin/lint-imports" in recipe


def test_the_layers_contract_names_every_part_of_the_extension():
    (layers,) = [c["layers"] for c in CONFIG["contracts"] if c["type"] == "layers"]
    named = {layer.strip("()").removeprefix("shading_lab.") for layer in layers}
    parts = {f"addon.{path.stem}" for path in (ROOT / "addon").iterdir()
             if path.name != "__init__.py" and (path.suffix == ".py" or (path / "__init__.py").exists())}
    assert parts | {"node_groups"} <= named
    assert layers.index("shading_lab.addon.ui") == 0 and layers[-1] == "shading_lab.addon.maths"
    assert layers.index("shading_lab.addon.api") < layers.index("shading_lab.addon.batch") \
        < layers.index("shading_lab.addon.scene") < layers.index("shading_lab.node_groups") \
        < layers.index("shading_lab.addon.compat")
