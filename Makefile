# Build, package, demo and check the AxleBoxBearing FMU. GNU make.
#   make venv   Python environment in .venv (re-run when requirements.txt changes)
#   make fmu    release library + packager -> target/fmu/AxleBoxBearing.fmu
#   make demo   simulate the default experiment with fmpy -> results/demo.csv, results/demo.png
#   make test   everything CI checks (see .ci/run)
#   make test-valgrind  memcheck over a full lifecycle of the packaged library (C driver)
#   make bench  speed and memory figures (machine described, medians of repetitions), then the
#               fmpy end-to-end run; ~2 min. `make accuracy`: accuracy-cost study, ~2 min.
#               `make profile`: callgrind of 0.02 s healthy -> results/callgrind.out;
#               `make profile-abi`: instruction counts of the C-ABI overhead per doStep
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

.PHONY: shim venv fmu demo test test-valgrind bench accuracy profile profile-abi clean distclean

# The bench executable cargo built (its file name carries a hash).
BENCH_EXE = $$(cargo bench --bench bench --no-run --message-format=json 2>/dev/null \
	| $(PYTHON) -c 'import json,sys; print([m["executable"] for m in map(json.loads, sys.stdin) if m.get("executable") and m["target"]["name"] == "bench"][0])')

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

demo: venv fmu shim
	$(VENV_PYTHON) examples/demo.py

# The C-variadic logger every test driver gives the FMU (tests/c/logger_shim.c).
SHIM := target/shim/liblogger_shim.so
shim: $(SHIM)
$(SHIM): tests/c/logger_shim.c
	mkdir -p $(dir $(SHIM))
	gcc -std=c99 -Wall -Wextra -Werror -O1 -g -shared -fPIC -o $@ $<

test: shim
	cargo fmt --all -- --check
	cargo clippy --workspace --all-targets -- -D warnings
	cargo test --release --workspace
	# The fast tests once more in the dev profile, where the debug_assert!s run.
	cargo test --workspace --lib --test fmi2_api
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
		"$$(grep -o 'guid="[^"]*"' $(MODEL_DESCRIPTION) | sed -n 1p | cut -d'"' -f2)"

bench: shim fmu venv
	cargo bench --bench bench
	$(VENV_PYTHON) benches/fmpy_e2e.py $(FMU) 3

accuracy: shim
	cargo bench --bench bench -- --accuracy

profile: shim
	cargo bench --bench bench --no-run
	mkdir -p results
	valgrind --tool=callgrind --callgrind-out-file=results/callgrind.out \
		--collect-atstart=no '--toggle-collect=*Model*advance_with*' \
		$(BENCH_EXE) --profile-only 2>&1 | tee results/callgrind.log
	callgrind_annotate results/callgrind.out | sed -n 1,40p
	@awk '/RHS evaluations/ { for (i = 1; i < NF; i++) if ($$(i+1) == "RHS") rhs = $$i } \
		/Collected :/ { ir = $$NF } \
		END { if (rhs > 0) printf "== %.0f instructions per right-hand side (%d evaluations)\n", ir / rhs, rhs }' \
		results/callgrind.log

# Instructions of doStep + GetReal through the C ABI vs Model::advance + outputs(), 1/10/100
# substeps per doStep (2000 substeps each): overhead = (abi_loop − direct_loop) / doSteps.
profile-abi: shim
	cargo bench --bench bench --no-run
	mkdir -p results
	for s in 1 10 100; do \
		valgrind --tool=callgrind --callgrind-out-file=results/callgrind-abi-$$s.out \
			--collect-atstart=no '--toggle-collect=*abi_loop*' '--toggle-collect=*direct_loop*' \
			$(BENCH_EXE) --abi-instructions $$s > /dev/null 2>&1; \
		echo "$$s substeps per doStep ($$((2000 / s)) doSteps):"; \
		callgrind_annotate --inclusive=yes results/callgrind-abi-$$s.out | grep -E '(abi_loop|direct_loop) \['; \
	done

clean:
	cargo clean
	rm -rf results .pytest_cache
	find examples tests -name __pycache__ -type d -prune -exec rm -rf {} +

distclean: clean
	rm -rf $(VENV)
