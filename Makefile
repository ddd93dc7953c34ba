# The two commands of the README:  `make demo`  and  `make test`.
# Each installs what it needs (scripts/install-deps.sh is idempotent), configures and builds.
SHELL     := /bin/bash
BUILD_DIR ?= build
JOBS      ?= $(shell nproc)
WERROR    := $(if $(CI),ON,OFF)
# The build without GL (SF_WITH_GL=OFF: no gl/, no EGL): `make test` builds its stylefocus too and
# checks that it renders what the full build's CPU backend renders (cli.BuildWithoutGl...).
NOGL_DIR  ?= build-nogl

.PHONY: all deps configure build build-nogl demo test bench clean

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Release -DSF_WARNINGS_AS_ERRORS=$(WERROR) \
	  -DSF_NOGL_BUILD_DIR=$(abspath $(NOGL_DIR)) >/dev/null
	@echo "configured $(BUILD_DIR)/ (Release, warnings as errors: $(WERROR))"

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

build-nogl: deps
	@cmake -S . -B $(NOGL_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Release -DSF_WITH_GL=OFF -DSF_BUILD_TESTS=OFF \
	  -DSF_BUILD_BENCH=OFF -DSF_WARNINGS_AS_ERRORS=$(WERROR) >/dev/null
	@cmake --build $(NOGL_DIR) -j $(JOBS) --target stylefocus

demo: build
	@bash scripts/demo.sh $(BUILD_DIR)

# After the run: the skipped tests with their reasons, then ctest's verdict again as the last line.
test: build build-nogl
	@set -o pipefail; ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS) --timeout 900 | tee $(BUILD_DIR)/ctest.out; rc=$$?; \
	  bash scripts/test-summary.sh $(BUILD_DIR); grep -E 'tests passed|tests failed' $(BUILD_DIR)/ctest.out | tail -1; exit $$rc

bench: build
	@bash scripts/bench.sh $(BUILD_DIR)

clean:
	@rm -rf $(BUILD_DIR) $(NOGL_DIR) out

# Fuzzing and sanitizers (scripts/fuzz.sh, scripts/test-sanitize.sh; clang, libFuzzer and the
# sanitizer runtimes come from scripts/install-fuzz-deps.sh, which both scripts call).
# `make fuzz`: every libFuzzer harness in fuzz/ for FUZZ_SECONDS each (build-fuzz/); non-zero exit
# on any crash, timeout, OOM or sanitizer report. `make test-sanitize`: the whole test suite
# under ASan+UBSan (build-asan/).
FUZZ_SECONDS  ?= 60
SANITIZE_DIR  ?= build-asan
SANITIZE_JOBS ?= 2

.PHONY: fuzz test-sanitize

fuzz: deps
	@FUZZ_SECONDS=$(FUZZ_SECONDS) bash scripts/fuzz.sh

test-sanitize: deps
	@JOBS=$(SANITIZE_JOBS) bash scripts/test-sanitize.sh $(SANITIZE_DIR)
