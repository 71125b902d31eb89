# gridnav: the two commands of the README, and what they need.
#   make run   - install what is missing, then run the canonical scenario into out/
#   make test  - install what is missing, then the C++ tests (ctest) and the Python tests (pytest)
#   make sanitize - the C++ tests and a subset of the Python tests on a build with AddressSanitizer
#                and UndefinedBehaviorSanitizer (build/asan-cpp, build/asan-py); any report fails it
#   make bench - the benchmarks (not part of the tests)
#   make report - install what is missing, then write the report (report.md, report.html) into report/
# Everything installs itself: Debian packages with apt-get, Python packages with pip into .venv.

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
JOBS   ?= 2
APT_PACKAGES := libeigen3-dev liboctomap-dev libompl-dev doctest-dev ompl-demos
SUDO   := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
# pybind11 builds against the headers of the Python it builds for; Debian ships them apart
# (python3.X-dev, which python3-dev depends on).
export PYTHON_HEADERS_CHECK := import os, sys, sysconfig; sys.exit(not os.path.exists(os.path.join(sysconfig.get_paths()["include"], "Python.h")))

.PHONY: run test sanitize bench report deps cpp-test py-test stubs clean
.DEFAULT_GOAL := run

run: $(VENV)/.installed
	$(VENV)/bin/gridnav run --out out

test: cpp-test py-test

# The assignment's questions answered from gridnav's own runs (a few minutes; it quotes docs/performance.json).
report: $(VENV)/.installed
	$(VENV)/bin/gridnav report --out report

deps: build/.apt-done

# apt-get only when a package is missing, so that a machine that has them needs no network.
build/.apt-done:
	@missing=""; for p in $(APT_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if ! $(PYTHON) -c 'import ensurepip, venv' >/dev/null 2>&1; then missing="$$missing python3-venv"; fi; \
	if ! $(PYTHON) -c "$$PYTHON_HEADERS_CHECK" >/dev/null 2>&1; then \
	  missing="$$missing python$$($(PYTHON) -c 'import sys; print("%d.%d" % sys.version_info[:2])')-dev"; fi; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq $$missing; \
	fi
	@mkdir -p build && touch $@

# The package is rebuilt whenever a source file changes, or a file it ships (gridnav report's inputs).
SOURCES := CMakeLists.txt pyproject.toml $(shell find cpp python -type f 2>/dev/null) docs/performance.json \
           data/carmen/intel-corrected.log.gz
$(VENV)/.installed: build/.apt-done $(SOURCES)
	[ -x $(PY) ] || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q ".[test]"
	touch $@

build/cpp/.configured: build/.apt-done CMakeLists.txt
	cmake -S . -B build/cpp -DGRIDNAV_BUILD_TESTS=ON -DCMAKE_BUILD_TYPE=Release
	touch $@

cpp-test: build/cpp/.configured
	cmake --build build/cpp -j$(JOBS)
	cd build/cpp && ctest --output-on-failure

py-test: $(VENV)/.installed
	$(PY) -m pytest -q

# make sanitize: the same sources built with -fsanitize=address,undefined (CMake's GRIDNAV_SANITIZE),
# in their own build directories. -O1 keeps the instrumented tests fast, -g1 gives the reports file and
# line, and without NDEBUG Eigen's own index checks are on too.
SANITIZE_CXX     ?= g++
SANITIZE_DEFINES := GRIDNAV_SANITIZE=ON CMAKE_CXX_COMPILER=$(SANITIZE_CXX)
SANITIZE_OPT     := -O1 -g1
SANITIZE_SITE    := build/asan-py/site
# The Python tests of the C++ underneath: mapping and ray casting, the planners, the motion models'
# curves, and the readers whose data goes through the core. Python itself is not instrumented, so the
# compiler's libasan must be loaded first (LD_PRELOAD), and libstdc++ with it, or ASan cannot intercept
# C++ throws (python does not link libstdc++). detect_leaks=0: CPython keeps its interned objects and
# arenas until exit by design, and LeakSanitizer would report those, not gridnav's; the C++ tests run
# with leak checks.
SANITIZE_PYTESTS := tests/test_api.py tests/test_scan_inserter.py tests/test_canonical_mapping.py \
                    tests/test_planners.py tests/test_core_planning_api.py tests/test_planning.py \
                    tests/test_carmen_reader.py tests/test_carmen_mapping.py tests/test_ros_bag.py \
                    tests/test_ros_map.py tests/test_saved_map.py tests/test_concurrency.py tests/test_motion_models.py
SANITIZE_UBSAN   := print_stacktrace=1:halt_on_error=1
SANITIZE_PYENV    = PYTHONPATH=$(SANITIZE_SITE) ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=$(SANITIZE_UBSAN) \
  LD_PRELOAD="$$($(SANITIZE_CXX) -print-file-name=libasan.so) $$($(SANITIZE_CXX) -print-file-name=libstdc++.so)"

build/asan-cpp/.configured: build/.apt-done CMakeLists.txt Makefile
	cmake -S . -B build/asan-cpp -DGRIDNAV_BUILD_TESTS=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo $(addprefix -D,$(SANITIZE_DEFINES)) \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$(SANITIZE_OPT)"
	touch $@

# --capture=sys: pytest leaves file descriptor 2 alone, so that a sanitizer's report (written there
# just before it aborts the process) is seen.
sanitize: build/asan-cpp/.configured $(VENV)/.installed
	cmake --build build/asan-cpp -j$(JOBS)
	cd build/asan-cpp && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=$(SANITIZE_UBSAN) ctest --output-on-failure
	$(PY) -m pip install -q scikit-build-core pybind11
	$(PY) -m pip install -q --no-deps --no-build-isolation --upgrade --target $(SANITIZE_SITE) \
	  -Cbuild-dir=build/asan-py/build -Ccmake.build-type=RelWithDebInfo $(addprefix -Ccmake.define.,$(SANITIZE_DEFINES)) \
	  "-Ccmake.define.CMAKE_CXX_FLAGS_RELWITHDEBINFO=$(SANITIZE_OPT)" .
	$(SANITIZE_PYENV) $(PY) -c \
	  'import gridnav._core as c, sys; sys.exit(0 if "$(SANITIZE_SITE)" in c.__file__ else "not the sanitized build: " + c.__file__)'
	$(SANITIZE_PYENV) $(PY) -m pytest -q -p no:cacheprovider --capture=sys $(SANITIZE_PYTESTS)

# What only the benchmark executables need (header-only): nlohmann-json writes their JSON lines,
# CLI11 parses their command lines. Installed like APT_PACKAGES, only when one is missing.
BENCH_APT_PACKAGES := nlohmann-json3-dev libcli11-dev

build/.bench-apt-done:
	@missing=""; for p in $(BENCH_APT_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages for the benchmarks:$$missing"; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq $$missing; \
	fi
	@mkdir -p build && touch $@

# The benchmarks have their own build directory, so that gridnav_bench is not built by `make test`.
build/bench/.configured: build/.apt-done build/.bench-apt-done CMakeLists.txt
	cmake -S . -B build/bench -DGRIDNAV_BUILD_BENCHMARKS=ON -DCMAKE_BUILD_TYPE=Release
	touch $@

# The planning section's Python peers (benchmarks/requirements-peers.txt) go into the same venv, but
# only for the benchmarks: they are not dependencies of gridnav.
bench: $(VENV)/.installed build/bench/.configured
	$(PY) -m pip install -q -r benchmarks/requirements-peers.txt
	cmake --build build/bench -j$(JOBS) --target gridnav_bench gridnav_plan_bench
	$(PY) benchmarks/run_all.py --bench-exe build/bench/gridnav_bench --plan-bench-exe build/bench/gridnav_plan_bench

# Regenerate python/gridnav/_core.pyi after changing the bindings (tests/test_stubs.py checks it).
stubs: $(VENV)/.installed
	$(PY) -m pip install -q pybind11-stubgen
	$(VENV)/bin/pybind11-stubgen gridnav._core -o build/stubs
	cp build/stubs/gridnav/_core.pyi python/gridnav/_core.pyi

clean:
	rm -rf build $(VENV) out
