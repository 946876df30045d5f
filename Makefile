# The two commands of the README: `make demo` and `make test`. Both install
# what is missing (scripts/setup), build into build/, and run.
BUILD ?= build
JOBS  ?= 2
BIN   := $(abspath $(BUILD))/bin

.PHONY: all setup build layers test unit e2e examples demo bench clean

all: build

setup:
	@bash scripts/setup

build: setup
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null
	@cmake --build $(BUILD) -j$(JOBS)

unit: build examples
	ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)

# Unit and end-to-end tests use the example models (booster's cylinder, the
# bracket's parametric mesh, the pipeline runs); build them first. With
# PAM_BIN set, each example also gets its original mesh's quality report.
examples: build
	@PAM_BIN=$(BIN) $(MAKE) --no-print-directory -C examples all

e2e: build examples
	PAM_BIN=$(BIN) bats --jobs 1 tests/e2e

# The include layers of docs/architecture.md; needs no build, so it goes first.
layers:
	@/usr/bin/python3 scripts/check_layers

test: layers unit e2e

demo: build
	@PAM_BIN=$(BIN) bash scripts/demo

clean:
	rm -rf $(BUILD)
