# armtraj — top-level entry points. Every target installs what is missing first.
SHELL := /bin/bash
BUILD ?= build
JOBS ?= 2
DEBS := cmake g++ make pkg-config libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev \
        libfmt-dev libgtest-dev libbenchmark-dev liborocos-kdl-dev gnuplot-nox clang libfuzzer-14-dev \
        clang-format python3 git liburdfdom-dev pybind11-dev python3-pybind11 python3-pytest python3-numpy python3-matplotlib python3-pip python3-hypothesis \
        libfcl-dev libassimp-dev libompl-dev libboost-dev coinor-libclp-dev libjs-three libjs-chart.js chromium python3-pil
WERROR ?= $(if $(CI),ON,OFF)

FUZZ_SECONDS ?= 60

PYTHON ?= /usr/bin/python3

.PHONY: deps build demo test test-asan fuzz fuzz-build fuzz-smoke style format bench docs clean python uninstall-python soak \
        viewer-screenshot

# One dpkg-query for every package; apt-get runs only when something is missing.
deps:
	@missing=$$(dpkg-query -W -f='$${db:Status-Abbrev} $${Package}\n' $(DEBS) 2>/dev/null | \
	  awk '$$1 == "ii" { print $$2 }' | sort | comm -13 - <(printf '%s\n' $(DEBS) | sort) | tr '\n' ' '); \
	if [ -n "$$missing" ]; then \
	  echo "installing: $$missing"; \
	  export DEBIAN_FRONTEND=noninteractive; \
	  apt-get update -qq && apt-get install -y -qq --no-install-recommends $$missing >/dev/null || \
	    { echo "error: apt-get could not install: $$missing" >&2; exit 1; }; \
	fi

build: deps
	cmake --preset release -DARMTRAJ_WERROR=$(WERROR) >/dev/null
	cmake --build --preset release -j$(JOBS)

demo: build
	./$(BUILD)/release/apps/armtraj plan
	./$(BUILD)/release/apps/armtraj plan --method smooth --out results/paper_task_smooth

test: build
	$(MAKE) --no-print-directory style
	ctest --preset release -j$(JOBS)
	$(MAKE) --no-print-directory test-asan
	$(MAKE) --no-print-directory fuzz-smoke

# The README's screenshot of the viewer, made by its browser test (headless Chromium) on the paper task.
viewer-screenshot: build
	ARMTRAJ_VIEWER_SCREENSHOT=$(CURDIR)/docs/images/viewer.png $(PYTHON) tests/viewer/browser_test.py \
	  $(BUILD)/release/apps/armtraj /usr/bin/chromium

test-asan: deps
	cmake --preset asan -DARMTRAJ_WERROR=$(WERROR) >/dev/null
	cmake --build --preset asan -j$(JOBS)
	ctest --preset asan -j$(JOBS)

# The Python package (built by `make build` as build/release/python/armtraj), installed for Debian's python3 into
# its site folder for local packages (/usr/local/lib/python3.11/dist-packages) with package metadata
# (armtraj-<version>.dist-info: `pip show armtraj` lists it): `import armtraj` from anywhere. `make uninstall-python`
# removes exactly the files it installed.
PYTHON_SITE = $$($(PYTHON) -c 'import sysconfig; print(sysconfig.get_path("platlib"))')
python: build
	@$(PYTHON) python/install_package.py install $(BUILD)/release/python/armtraj "$(PYTHON_SITE)"
	@cd / && $(PYTHON) -c "import armtraj; print('armtraj', armtraj.__version__, 'importable from', armtraj.__file__)"

uninstall-python:
	@$(PYTHON) python/install_package.py uninstall "$(PYTHON_SITE)"

# clang-format (.clang-format) and at most 120 bytes per line: checked by `make test`, applied by `make format`.
style: deps
	python3 tests/check_style.py
	python3 tests/check_layers.py

format: deps
	git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

# libFuzzer harnesses (task files, robot files, command line) under ASan+UBSan, built with clang.
fuzz-build: deps
	cmake --preset fuzz >/dev/null
	cmake --build --preset fuzz -j$(JOBS)

# Each harness for FUZZ_SECONDS (default 60) on a temporary copy of fuzz/corpus.
fuzz: fuzz-build
	fuzz/run.sh $(FUZZ_SECONDS)

# The smoke run of `make test`: 20 s per harness.
fuzz-smoke: fuzz-build
	fuzz/run.sh 20

# The long run of the state-to-state solver: SOAK_CASES random cases (default 10^7) in JOBS shards, then the
# torque study over every method (SOAK_TORQUE random torque-limited tasks, default 1,000, in JOBS shards), the
# solver's optimality against a brute force (SOAK_OPTIMALITY pairs, default 10^6), the online generator's random
# episodes (SOAK_ONLINE, default 10^6), each in JOBS shards, the
# results-folder signal/race loops (SOAK_SIGNALS, SOAK_RACES), then the Hypothesis properties of the Python API with
# SOAK_HYPOTHESIS examples each (7 properties: 10,500 examples). `make test` runs the first 10^5 cases, 6 torque
# tasks, 10^4 optimality pairs, 10^4 online episodes, 40 signals, 10 race rounds and 60 examples per property.
SOAK_CASES ?= 10000000
SOAK_TORQUE ?= 1000
SOAK_ONLINE ?= 1000000
SOAK_OPTIMALITY ?= 1000000
SOAK_SIGNALS ?= 1000
SOAK_RACES ?= 200
SOAK_HYPOTHESIS ?= 1500
soak: build
	@per=$$(( ($(SOAK_CASES) + $(JOBS) - 1) / $(JOBS) )); pids=""; \
	for k in $$(seq 0 $$(( $(JOBS) - 1 ))); do \
	  ./$(BUILD)/release/tests/armtraj_soak_jerk $$(( k * per )) $$per & pids="$$pids $$!"; \
	done; fail=0; for p in $$pids; do wait $$p || fail=1; done; exit $$fail
	@per=$$(( ($(SOAK_TORQUE) + $(JOBS) - 1) / $(JOBS) )); pids=""; \
	for k in $$(seq 0 $$(( $(JOBS) - 1 ))); do \
	  ./$(BUILD)/release/tests/armtraj_soak_torque $$(( k * per )) $$per & pids="$$pids $$!"; \
	done; fail=0; for p in $$pids; do wait $$p || fail=1; done; exit $$fail
	@per=$$(( ($(SOAK_OPTIMALITY) + $(JOBS) - 1) / $(JOBS) )); pids=""; \
	for k in $$(seq 0 $$(( $(JOBS) - 1 ))); do \
	  ./$(BUILD)/release/tests/armtraj_soak_optimality $$(( k * per )) $$per & pids="$$pids $$!"; \
	done; fail=0; for p in $$pids; do wait $$p || fail=1; done; exit $$fail
	@per=$$(( ($(SOAK_ONLINE) + $(JOBS) - 1) / $(JOBS) )); pids=""; \
	for k in $$(seq 0 $$(( $(JOBS) - 1 ))); do \
	  ./$(BUILD)/release/tests/armtraj_soak_online $$(( k * per )) $$per & pids="$$pids $$!"; \
	done; fail=0; for p in $$pids; do wait $$p || fail=1; done; exit $$fail
	tests/soak/output_folders.sh $(SOAK_SIGNALS) $(SOAK_RACES)
	cd python/tests && ARMTRAJ_HYPOTHESIS_EXAMPLES=$(SOAK_HYPOTHESIS) PYTHONPATH=$(CURDIR)/$(BUILD)/release/python \
	  ARMTRAJ_SOURCE_DIR=$(CURDIR) ARMTRAJ_CLI=$(CURDIR)/$(BUILD)/release/apps/armtraj \
	  $(PYTHON) -m pytest -q -p no:cacheprovider test_robustness.py

bench: build
	./$(BUILD)/release/bench/armtraj_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

# Regenerates the committed report and figures under docs/ (all produced by the program).
docs: build
	./$(BUILD)/release/apps/armtraj experiment --quiet --out $(BUILD)/docs-experiment
	cd $(BUILD)/docs-experiment && cp report.md *.csv *.png $(CURDIR)/docs/experiment/
	rm -f docs/experiment/runs.csv docs/experiment/smooth_vs_353.csv
	./$(BUILD)/release/apps/armtraj plan --quiet --out $(BUILD)/docs-plan
	./$(BUILD)/release/apps/armtraj plan --quiet --method smooth --out $(BUILD)/docs-smooth
	mkdir -p docs/images
	cp $(BUILD)/docs-plan/velocities.png docs/images/paper_task_velocities.png
	cp $(BUILD)/docs-plan/path3d.png docs/images/paper_task_path3d.png
	cp $(BUILD)/docs-smooth/accelerations.png docs/images/smooth_accelerations.png
	./$(BUILD)/release/apps/armtraj workspace --quiet --out $(BUILD)/docs-ws
	cp $(BUILD)/docs-ws/workspace.png docs/images/workspace.png
	rm -f docs/images/python_velocities.png
	PYTHONPATH=$(BUILD)/release/python $(PYTHON) examples/python/plan_paper_task.py --out docs/images/python_velocities.png

clean:
	rm -rf $(BUILD)
