# refguard: two commands do all set-up on a fresh machine.
#   make demo   -> builds .venv, runs the simulated UF850 demo (writes out/demo)
#   make test   -> builds .venv, runs the CI test subset
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
export MUJOCO_GL ?= egl

.PHONY: demo test test-all bench serve venv clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[sim,dev,ray,rerun,serve]'
	touch $(STAMP)

venv: $(STAMP)

demo: $(STAMP)
	$(VENV)/bin/refguard demo --out out/demo

test: $(STAMP)
	$(PY) -m pytest -q -m "not slow" -n 2

test-all: $(STAMP)
	$(PY) -m pytest -q -n 2

bench: $(STAMP)
	$(VENV)/bin/refguard bench perf

serve: $(STAMP)
	$(VENV)/bin/refguard serve

clean:
	rm -rf $(VENV) out .pytest_cache
