# fracdem: the user's entry point. Every target installs what is missing, then uses CMake presets.
PRESET        ?= release
BUILD_DIR     ?= build
FRACDEM_WERROR ?= OFF
JOBS          ?= $(shell nproc 2>/dev/null || echo 2)

.PHONY: all setup configure build test run bench figures format clean

all: build

setup:
	@bash scripts/setup.sh

configure: setup
	@cmake --preset $(PRESET) -DFRACDEM_WERROR=$(FRACDEM_WERROR) >/dev/null

build: configure
	@cmake --build --preset $(PRESET) -j $(JOBS)

test: build
	@ctest --preset $(PRESET) -j $(JOBS)

run: build
	@$(BUILD_DIR)/bin/fracdem run examples/fig2/fig2-stack.yaml

bench: build
	@cmake --build --preset $(PRESET) -j $(JOBS) --target benchmarks
	@$(BUILD_DIR)/bin/bench-fractional --benchmark_min_time=0.2
	@$(BUILD_DIR)/bin/bench-engine
	@bench/peers/run.sh

format:
	@find include src apps tests bench examples -name '*.[ch]pp' | xargs clang-format -i

clean:
	@rm -rf $(BUILD_DIR) build-debug build-asan

# the paper's figures from fracdem runs (Fig. 2 so far; docs/img/)
figures: build
	@$(BUILD_DIR)/bin/fracdem run examples/fig2/fig2-stack.yaml --quiet
	@$(BUILD_DIR)/bin/fracdem run examples/fig2/fig2-stack-cohesive.yaml --quiet
	@/usr/bin/python3 examples/fig2/plot_fig2.py out/fig2 out/fig2-cohesive docs/img/fig2.png
	@echo "fracdem: wrote docs/img/fig2.png"
