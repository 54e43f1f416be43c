PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: venv constraints browser infinigen repro test test-fast test-stage lint bench clean repro-full

venv: $(STAMP)

# constraints.txt: the exact versions that built dvc.lock (several libraries write output bytes).
$(STAMP): pyproject.toml constraints.txt
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -c constraints.txt -e '.[test]'
	touch $(STAMP)

# After a deliberate upgrade (then rebuild, and commit the new dvc.lock with it).
constraints: venv
	{ sed -n '/^#/p' constraints.txt; $(BIN)/pip freeze --exclude-editable; } > constraints.txt.tmp
	mv constraints.txt.tmp constraints.txt

repro: venv infinigen
	PATH="$(abspath $(BIN)):$$PATH" $(BIN)/dvc repro

# Everything (CI), on TEST_WORKERS processes (pytest-xdist). --dist loadgroup: the tests of one
# file run on one worker (tests/conftest.py groups them, so a module's fixtures are built once),
# and the files marked with one xdist_group (the Ray ones) share a worker, one after another.
# test-fast leaves out the tests marked slow (end-to-end stage runs, DVC, Ray): the inner loop,
# under a minute on 2 cores (one process a core).
TEST_WORKERS ?= 2
test: venv browser infinigen
	PATH="$(abspath $(BIN)):$$PATH" $(BIN)/python -m pytest -q -n $(TEST_WORKERS) \
	  --dist loadgroup --durations=15

test-fast: venv
	PATH="$(abspath $(BIN)):$$PATH" $(BIN)/python -m pytest -q -m "not slow" -n auto

# One stage's tests, or one shared layer's: make test-stage S=layout (S: a folder of tests/, see
# docs/development.md).
test-stage: venv
	@test -n "$(S)" && test -d "tests/$(S)" || { echo "make test-stage: S must name a folder of \
	tests/: $$(cd tests && ls -d */ | tr -d / | grep -v __pycache__ | tr '\n' ' ')"; exit 2; }
	PATH="$(abspath $(BIN)):$$PATH" $(BIN)/python -m pytest -q tests/$(S)

# Headless Chromium and its WebDriver for tests/pictures/test_site.py, from Debian (installed once; as
# root, as CI runs). Without them that test skips and says why.
browser:
	@command -v chromium >/dev/null && command -v chromedriver >/dev/null || \
	  (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq \
	    chromium chromium-driver) || \
	  echo "make browser: could not install chromium and chromium-driver; the browser test will skip"

# Infinigen's venv (requirements-infinigen.txt: bpy 4.2, numpy<2, ...; about 2.3 GB), built once
# per machine in $$DIVSCENE_INFINIGEN_VENV or ~/.cache/divscene/infinigen-<sha of the
# requirements>, shared by every clone. Where it cannot be built: one line, and the assets
# stage builds from the other libraries (pipeline/assets/factories.py).
infinigen: venv
	@$(BIN)/python -m pipeline.assets.factories build || true

lint: venv
	$(BIN)/ruff check .

bench: venv
	$(BIN)/python -m bench.run

clean:
	rm -rf artifacts .dvc/tmp

# The paper-scale build: params-full.yaml (4,614 houses split 4,506 / 27 / 81, about 23,000
# episodes; `make bench` projects its wall time on this machine), an overlay of the keys that
# differ. DVC reads the stages' params from params.yaml only, so your params.yaml with the
# overlay merged in (pipeline/profile.py) is written over it for the run and yours is put back
# on exit, whether the run succeeds, fails or is stopped with Ctrl-C (`dvc exp run -S`
# would also leave params.yaml changed, and record an experiment). After a SIGKILL your file
# is still in .cache/params.user.yaml: the next `make repro-full` keeps that copy (it never
# overwrites it), resumes the build and then restores it. Afterwards dvc.lock and artifacts/
# hold the full-scale build, and `make repro` rebuilds the default one over it.
repro-full: venv infinigen
	@set -e; mkdir -p .cache; \
	test -f .cache/params.user.yaml || cp params.yaml .cache/params.user.yaml; \
	trap 'mv -f .cache/params.user.yaml params.yaml' EXIT; trap 'exit 130' INT TERM HUP; \
	$(BIN)/python -m pipeline.profile .cache/params.user.yaml params-full.yaml \
	  > .cache/params.full.yaml; \
	cp .cache/params.full.yaml params.yaml; \
	PATH="$(abspath $(BIN)):$$PATH" $(BIN)/dvc repro
