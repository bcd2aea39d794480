# Build, package, demo and check the AxleBoxBearing FMU. GNU make.
#   make venv   Python environment in .venv (re-run when requirements.txt changes)
#   make fmu    release library + packager -> target/fmu/AxleBoxBearing.fmu
#   make demo   simulate the default experiment with fmpy -> results/demo.csv, results/demo.png
#   make test   everything CI checks (see .ci/run)
#   make test-valgrind  memcheck over a full lifecycle of the packaged library (C driver)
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

.PHONY: venv fmu demo test test-valgrind clean distclean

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
	cargo test --release --features panic-test --test panic_containment --test fmi2_api -- panic
	$(MAKE) fmu
	$(MAKE) venv
	$(VENV_PYTHON) -m pytest -q tests/python
	$(MAKE) test-valgrind

VALGRIND_DIR := target/valgrind

# The C driver loads the library extracted from the packaged FMU with dlopen.
test-valgrind: fmu venv
	mkdir -p $(VALGRIND_DIR)
	gcc -std=c99 -Wall -Wextra -Werror -O1 -g -o $(VALGRIND_DIR)/lifecycle_driver \
		tests/c/lifecycle_driver.c -ldl
	$(VENV_PYTHON) -c 'import sys, zipfile; open(sys.argv[2], "wb").write(zipfile.ZipFile(sys.argv[1]).read("binaries/linux64/AxleBoxBearing.so"))' \
		$(FMU) $(VALGRIND_DIR)/AxleBoxBearing.so
	valgrind --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite --quiet \
		--keep-debuginfo=yes --suppressions=tests/c/valgrind.supp \
		$(VALGRIND_DIR)/lifecycle_driver $(CURDIR)/$(VALGRIND_DIR)/AxleBoxBearing.so \
		"$$(grep -o 'guid="[^"]*"' $(MODEL_DESCRIPTION) | head -1 | cut -d'"' -f2)"

clean:
	cargo clean
	rm -rf results .pytest_cache
	find examples tests -name __pycache__ -type d -prune -exec rm -rf {} +

distclean: clean
	rm -rf $(VENV)
