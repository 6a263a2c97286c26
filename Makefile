# The two commands of the README: `make serve` (build and serve the site) and
# `make test` (every test). Each sets up what it needs first; set-up steps are stamped
# so that running them again only redoes what changed.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
HOST ?= 127.0.0.1
PORT ?= 5173

.PHONY: serve test test-fast build setup update-goldens site-metrics lint format

serve: build
	npx vite preview --config site/vite.config.mjs --host $(HOST) --port $(PORT) --strictPort

build: node_modules/.installed site/public/stills/.made
	npx vite build --config site/vite.config.mjs

# Still images for browsers without WebGL2, rendered by the harness from the same shaders,
# and the article's figure of one ray's spans (the shaders' shadow map, the walk's twin).
STILL_SCENES := $(basename $(notdir $(wildcard scenes/*.json)))
SPANS_FIGURE_CODE := py_reference/spans_figure.py $(wildcard py_reference/reference/lib/shadow_walk*.py)
site/public/stills/.made: .stamps/system $(VENV)/.installed $(wildcard shaders/*.* shaders/lib/* scenes/*.json) \
		$(SPANS_FIGURE_CODE)
	@mkdir -p site/public/stills
	for s in $(STILL_SCENES); do $(PY) -m py_reference render scenes/$$s.json --size 960x540 --out site/public/stills/$$s.png; done
	$(PY) -m py_reference render scenes/window_wall.json --size 960x540 --stage occlusion --out site/public/stills/window_wall_occlusion.png
	$(PY) -m py_reference render scenes/window_wall.json --size 960x540 --set method=both --out site/public/stills/window_wall_fog.png
	$(PY) -m py_reference figure-spans scenes/window_wall.json --out site/public/stills/spans_ray.svg
	@touch $@

test: setup node_modules/.installed site/public/stills/.made lint
	$(PY) -m pytest

# A newcomer's minute: the shaders against their references and the core's rules, no
# browser and nothing marked slow (pyproject.toml's markers). `make test` stays the whole suite.
test-fast: setup node_modules/.installed
	$(PY) -m pytest -q -m "not browser and not slow"

# Style, checked by `make test`: ruff (lint and format, 120 columns, pyproject.toml) for the
# Python, prettier (.prettierrc.json) for the site's scripts and styles. `make format` fixes both.
PRETTIER_FILES := "site/**/*.{js,mjs,css}"
lint: setup node_modules/.installed
	$(VENV)/bin/ruff check .
	$(VENV)/bin/ruff format --check .
	npx prettier --check $(PRETTIER_FILES)

format: setup node_modules/.installed
	$(VENV)/bin/ruff check --fix .
	$(VENV)/bin/ruff format .
	npx prettier --write $(PRETTIER_FILES)

setup: .stamps/system $(VENV)/.installed

update-goldens: setup
	$(PY) -m py_reference goldens update

.stamps/system: tools/setup-system.sh
	bash tools/setup-system.sh
	@mkdir -p .stamps && touch $@

$(VENV)/.installed: pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[test]'
	@touch $@

node_modules/.installed: package.json package-lock.json
	npm ci --no-audit --no-fund
	@touch $@

site-metrics: setup node_modules/.installed site/public/stills/.made
	$(PY) tools/site_metrics.py $(if $(AGAINST),--against $(AGAINST))
