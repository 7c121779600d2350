# s25d: two commands on a fresh machine.
#   make run   creates .venv, installs s25d, opens the editor on samples/bunny.s25d
#   make test  creates .venv with the test extras and runs the whole suite
#   make lint  ruff and mypy (installed with the test extras)
#   make test-engines  runs the game-engine tests (installs Godot 3 first)
#   make test-inkscape  installs Inkscape and runs the tests that run it (optional)
PYTHON ?= python3
VENV ?= .venv
PY := $(VENV)/bin/python
PIP := $(PY) -m pip --disable-pip-version-check -q

.PHONY: run test lint test-slow test-engines test-inkscape bench sysdeps sysdeps-inkscape inkscape-fixtures samples clean

$(VENV)/.installed: pyproject.toml setup.py
	$(PYTHON) -m venv $(VENV)
	$(PIP) install -e .
	touch $@

$(VENV)/.test-installed: $(VENV)/.installed pyproject.toml setup.py
	$(PIP) install -e '.[test]'
	touch $@

sysdeps:
	@bash tools/sysdeps.sh

sysdeps-inkscape:
	@bash tools/sysdeps.sh inkscape

run: $(VENV)/.installed
	@bash tools/sysdeps.sh run
	$(VENV)/bin/s25d edit samples/bunny.s25d

test: sysdeps $(VENV)/.test-installed
	S25D_GL_DEBUG=1 $(PY) -m pytest

# ruff over the source, the tests and the tools; mypy over app/s25d and the built-in effects (settings in pyproject.toml).
lint: $(VENV)/.test-installed
	$(VENV)/bin/ruff check .
	$(VENV)/bin/mypy

test-slow: sysdeps $(VENV)/.test-installed
	S25D_GL_DEBUG=1 $(PY) -m pytest -m slow

# A real engine: Godot 3 (Debian's godot3, installed by sysdeps for this target only) lights a baked cell.
test-engines: $(VENV)/.test-installed
	@bash tools/sysdeps.sh engines
	S25D_GL_DEBUG=1 $(PY) -m pytest -m engine tests/engines

test-inkscape: sysdeps-inkscape $(VENV)/.test-installed
	S25D_GL_DEBUG=1 $(PY) -m pytest -m inkscape

inkscape-fixtures: sysdeps-inkscape $(VENV)/.installed
	$(PY) tools/make_inkscape_fixtures.py

bench: $(VENV)/.installed
	$(VENV)/bin/s25d bench

samples: $(VENV)/.installed
	$(PY) samples/build_samples.py

clean:
	rm -rf $(VENV) build *.egg-info app/*.egg-info
