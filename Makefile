# SPDX-License-Identifier: GPL-3.0-or-later
# glossa — the front door. The real build is CMake; this file names the jobs.
#
#   make deps      install missing Debian packages (idempotent, quiet when all is there) and the
#                  VocalTractLab speaker's venv (PyPI's vocaltractlab-cython, GPL-3.0)
#   make           build every program (Release: -O2, warnings on)
#   make test      build, then run the C++ unit tests and the bats tests through ctest
#   make asan      the same suite under AddressSanitizer + UndefinedBehaviorSanitizer (the
#                  tests labelled system aside)
#   make fuzz      every fuzz target FUZZ_SECONDS (default 180; or FUZZ_CPU_SECONDS of CPU) on its
#                  kept corpus (clang, libFuzzer)
#   make fuzz-ci   every fuzz target for a few seconds on a throw-away corpus: a regression shows
#   make bench     benchmarks against the reference tools (SPTK), as ratios, into docs/bench.tsv
#                  and docs/bench.md (BENCH=NAME: bench/NAME.bench only)
#   make demo      the paper's experiment on the built-in (synthetic) corpus: recipes/mandarin/run.sh
#   make format    lay out every C++ file as .clang-format says (clang-format 14)
#   make format-check  fail, naming the files, if any C++ file is not laid out so
#   make install   install programs, libraries (static, shared), headers, the CMake and pkg-config
#                  packages and docs under PREFIX (default /usr/local)
#   make sdist     the Python module's source distribution (glossa-tongue) in dist/, knowing its revision
#   make wheel     its wheel, repaired by auditwheel to carry the shared libraries it needs, in dist/
#   make clean     remove the build trees

PREFIX ?= /usr/local
BUILD  ?= build
JOBS   ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=
# The Makefile's builds are full builds: every component on, and a missing dependency is an
# error at configure time (make deps installs them all). cmake alone turns off what it lacks.
FULL = -DGLOSSA_MESH=ON -DGLOSSA_SPEAKER=ON -DGLOSSA_VIEWER=ON -DGLOSSA_PYTHON=ON

.PHONY: all deps build test asan fuzz-build fuzz fuzz-ci bench demo format format-check install sdist wheel clean

all: build

deps:
	@./scripts/install-deps.sh
	@./recipes/utils/vtl_python.sh >/dev/null

$(BUILD)/build.ninja:
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=$(PREFIX) $(FULL) $(CMAKE_FLAGS) >/dev/null

build: $(BUILD)/build.ninja
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# Line tables only (-g1): a sanitizer's report names file and line, and the full debug
# information of CGAL's templates would cost a fifth of the build. The tests labelled system
# (the build and installed package, the job schedulers, the browser, the VocalTractLab venv)
# check what a sanitizer does not change, so make test runs them and make asan does not.
SAN_DEBUG = -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG"
build-asan/build.ninja:
	@cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGLOSSA_SANITIZE=ON $(SAN_DEBUG) $(FULL) >/dev/null

asan: build-asan/build.ninja
	@cmake --build build-asan -j $(JOBS)
	@cd build-asan && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) --label-exclude system

FUZZ_SECONDS ?= 180
build-fuzz/build.ninja:
	@CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo $(SAN_DEBUG) -DGLOSSA_FUZZ=ON >/dev/null

fuzz-build: build build-fuzz/build.ninja
	@cmake --build build-fuzz -j $(JOBS)

fuzz: fuzz-build
	@./fuzz/run.sh $(if $(FUZZ_CPU_SECONDS),--cpu-seconds $(FUZZ_CPU_SECONDS),--seconds $(FUZZ_SECONDS)) --jobs $(JOBS)

fuzz-ci: fuzz-build
	@./fuzz/run.sh --seconds 5 --jobs $(JOBS) --ci

bench: build
	@cmake --build $(BUILD) -j $(JOBS) --target arap_frames mlpg_call
	@./bench/run.sh $(BUILD) $(BENCH)

# Everything goes to exp/demo; Table 1 is printed and kept in exp/demo/results.md.
demo: build
	@./recipes/mandarin/run.sh --exp exp/demo --nj $(JOBS)
	@echo "demo: results in exp/demo/results.md, animations in exp/demo/anim/"

# The C++ sources git knows (the viewer's npm packages aside).
CXX_SOURCES = $(shell git ls-files '*.cc' '*.h' '*.c' ':!viewer' 2>/dev/null)
CLANG_FORMAT ?= clang-format-14

format:
	@$(CLANG_FORMAT) -i $(CXX_SOURCES)

format-check:
	@$(CLANG_FORMAT) --dry-run --Werror $(CXX_SOURCES) 2>&1 | grep -oE '^[^ :]+:[0-9]+:[0-9]+: (warning|error)' | cut -d: -f1,2 | sort -u -t: -k1,1 | \
	  awk '{ print "format-check: " $$0 " is not laid out as .clang-format says (make format)"; bad = 1 } END { exit bad }'

# Only what is installed is built (not the tests, the fuzz replays or the bench helpers).
install: $(BUILD)/build.ninja
	@cmake --build $(BUILD) -j $(JOBS) --target installable
	@cmake --install $(BUILD) --prefix $(PREFIX)

# The Python packaging tools, in a venv of their own (PyPI's build, auditwheel, patchelf).
PYPKG = $(BUILD)/pypkg
$(PYPKG)/bin/python:
	@python3 -m venv $(PYPKG) && $(PYPKG)/bin/pip install -q build auditwheel patchelf

sdist: $(PYPKG)/bin/python
	@git describe --always --dirty --abbrev=12 --exclude='*' > REVISION
	@$(PYPKG)/bin/python -m build --sdist --outdir dist . > $(BUILD)/sdist.log 2>&1 || { rm -f REVISION; tail -20 $(BUILD)/sdist.log; exit 1; }
	@rm -f REVISION
	@ls dist/*.tar.gz

wheel: $(PYPKG)/bin/python
	@git describe --always --dirty --abbrev=12 --exclude='*' > REVISION
	@$(PYPKG)/bin/python -m build --wheel --outdir $(BUILD)/wheel . > $(BUILD)/wheel.log 2>&1 || { rm -f REVISION; tail -20 $(BUILD)/wheel.log; exit 1; }
	@rm -f REVISION
	@PATH=$(abspath $(PYPKG))/bin:$$PATH $(PYPKG)/bin/auditwheel repair --wheel-dir dist $$(ls -t $(BUILD)/wheel/*.whl | head -1)

clean:
	@rm -rf $(BUILD) build-asan build-fuzz
