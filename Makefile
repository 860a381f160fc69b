# Shading Lab's two commands (see README):
#   make figures   renders the example figures into out/
#   make test      checks the layers (make lint), runs the bpy-free tests on plain CPython, then the suite on Blender 4.5.17, 5.0.1 and 5.2.x
# Both set up whatever is missing first, and are safe to re-run. While developing:
#   make test-5.0 TESTS="tests/test_blinn_phong.py -k sun"     (also test-4.5, test-5.2)
#   make test-plain                                            (tests/maths, tests/unit: no Blender)

SHELL := /bin/bash
PYTHON ?= python3
# Bpy-free tests: plain CPython in .venv-plain (requirements-plain.txt), once; the Blender runs skip them.
PLAIN_TESTS := tests/maths tests/unit
TESTS ?= tests $(addprefix --ignore=,$(PLAIN_TESTS))
PYTEST_ARGS ?= -q -ra
COLOUR_WHEEL := wheels/colour_science-0.4.7-py3-none-any.whl
SID_ROOT ?= /opt/sid
SID_SITE := $(SID_ROOT)/opt/site

.PHONY: figures lint test test-plain test-4.5 test-5.0 test-5.2 setup build clean-out sid system-packages

# bpy links X11 and GL libraries; EEVEE renders headless through EGL and Mesa llvmpipe.
SYSTEM_PACKAGES := libx11-6 libxrender1 libxfixes3 libxi6 libxext6 libxkbcommon0 libsm6 libice6 libgl1 \
  libegl1 libegl-mesa0 libgl1-mesa-dri libgbm1 libopengl0

figures: system-packages .venv/.ready
	.venv/bin/python examples/lecture_figures.py --out out

test: lint .venv-plain/.ready system-packages .venv/.ready .venv-4.5/.ready sid $(SID_SITE)/.ready
	@status=0; \
	echo "=== plain CPython (no Blender) ==="; \
	$(MAKE) --no-print-directory test-plain || status=1; \
	for version in 4.5 5.0 5.2; do \
	  echo "=== Blender $$version ==="; \
	  $(MAKE) --no-print-directory test-$$version || status=1; \
	done; \
	exit $$status

# The layers (docs/architecture.md): import-linter's contracts in pyproject.toml, lazy imports included.
lint: .venv-plain/.ready
	.venv-plain/bin/python tests/tools/lint_imports.py --lint-imports .venv-plain/bin/lint-imports

setup: .venv-plain/.ready system-packages .venv/.ready .venv-4.5/.ready sid $(SID_SITE)/.ready

system-packages:
	@missing=$$(for p in $(SYSTEM_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing $$missing"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing >/dev/null; \
	fi

$(COLOUR_WHEEL):
	mkdir -p wheels
	$(PYTHON) -m pip download --quiet --no-deps --only-binary=:all: -d wheels colour-science==0.4.7

.venv/.ready: requirements-dev.txt $(COLOUR_WHEEL)
	@# the wheel is a prerequisite: the extension loaded from the checkout bundles it
	$(PYTHON) -m venv .venv
	.venv/bin/pip install --quiet bpy==5.0.1 -r requirements-dev.txt
	touch $@

.venv-4.5/.ready: requirements-dev.txt $(COLOUR_WHEEL)
	$(PYTHON) -m venv .venv-4.5
	.venv-4.5/bin/pip install --quiet bpy==4.5.17 -r requirements-dev.txt
	touch $@

# Plain CPython for the bpy-free tests; --no-deps: requirements-plain.txt pins every package (it says why).
.venv-plain/.ready: requirements-plain.txt
	$(PYTHON) -m venv .venv-plain
	.venv-plain/bin/pip install --quiet --no-deps -r requirements-plain.txt
	touch $@

# Debian sid chroot with Blender 5.2 (the script returns at once when it is ready).
sid:
	@SID_ROOT=$(SID_ROOT) bash .ci/setup-blender-5.2.sh

# Pure-Python test packages for the chroot's Blender (its pip cannot reach the index).
# colour-science is not among them: tests use the copy the extension bundles.
$(SID_SITE)/.ready: .venv/.ready | sid
	mkdir -p $(SID_SITE)
	.venv/bin/pip install --quiet --no-deps --target $(SID_SITE) daltonlens==0.1.5 PyOpenGL==4.0.0
	touch $@

test-plain: .venv-plain/.ready
	.venv-plain/bin/python -m pytest $(PYTEST_ARGS) $(wildcard $(PLAIN_TESTS))

test-4.5: system-packages .venv-4.5/.ready
	.venv-4.5/bin/python -m pytest $(PYTEST_ARGS) $(TESTS)

test-5.0: system-packages .venv/.ready
	.venv/bin/python -m pytest $(PYTEST_ARGS) $(TESTS)

test-5.2: sid $(SID_SITE)/.ready
	SID_ROOT=$(SID_ROOT) bash .ci/blender-5.2.sh tests/run_in_blender.py $(PYTEST_ARGS) $(TESTS)

build: .venv/.ready
	.venv/bin/python tests/tools/build_extension.py --out dist

clean-out:
	rm -rf out
