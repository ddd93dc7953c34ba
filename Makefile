# The two commands of the README:  `make demo`  and  `make test`.
# Each installs what it needs (scripts/install-deps.sh is idempotent), configures and builds.
BUILD_DIR ?= build
JOBS      ?= $(shell nproc)
WERROR    := $(if $(CI),ON,OFF)

.PHONY: all deps configure build demo test bench clean

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Release -DSF_WARNINGS_AS_ERRORS=$(WERROR) >/dev/null
	@echo "configured $(BUILD_DIR)/ (Release, warnings as errors: $(WERROR))"

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

demo: build
	@bash scripts/demo.sh $(BUILD_DIR)

test: build
	@ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS) --timeout 900

bench: build
	@bash scripts/bench.sh $(BUILD_DIR)

clean:
	@rm -rf $(BUILD_DIR) out
