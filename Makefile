# Build, package, demo and check the AxleBoxBearing FMU. GNU make.
#   make venv   Python environment in .venv (re-run when requirements.txt changes)
#   make fmu    release library + packager -> target/fmu/AxleBoxBearing.fmu
#   make demo   simulate the default experiment with fmpy -> results/demo.csv, results/demo.png
#   make test   everything CI checks (see .ci/run)
#   make clean  build outputs and results (keeps .venv; `make distclean` removes it too)

SHELL := bash
.SHELLFLAGS := -eu -o pipefail -c

PYTHON ?= python3
VENV := .venv
VENV_PYTHON := $(VENV)/bin/python
VENV_STAMP := $(VENV)/.requirements-installed

LIBRARY := target/release/libaxle_box_bearing.so
MODEL_DESCRIPTION := modelDescription/modelDescription.xml
FMU := target/fmu/AxleBoxBearing.fmu

.PHONY: venv fmu demo test clean distclean

venv: $(VENV_STAMP)

$(VENV_STAMP): requirements.txt constraints.txt
	test -x $(VENV_PYTHON) || $(PYTHON) -m venv $(VENV)
	$(VENV_PYTHON) -m pip install --disable-pip-version-check --quiet -r requirements.txt -c constraints.txt
	touch $@

# Always delegated to cargo, which knows when nothing changed.
fmu:
	cargo build --release -p axle_box_bearing
	cargo run --release -p fmu-packaging -- \
		--library $(LIBRARY) \
		--model-description $(MODEL_DESCRIPTION) \
		--output $(FMU)

demo: venv fmu
	$(VENV_PYTHON) examples/demo.py

test:
	cargo fmt --all -- --check
	cargo clippy --workspace --all-targets -- -D warnings
	cargo test --release --workspace
	$(MAKE) fmu
	$(MAKE) venv
	$(VENV_PYTHON) -m pytest -q tests/python

clean:
	cargo clean
	rm -rf results .pytest_cache
	find examples tests -name __pycache__ -type d -prune -exec rm -rf {} +

distclean: clean
	rm -rf $(VENV)
