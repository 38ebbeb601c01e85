# fracdem: the user's entry point. Every target installs what is missing, then uses CMake presets.
PRESET        ?= release
BUILD_DIR     ?= build
FRACDEM_WERROR ?= OFF
JOBS          ?= $(shell nproc 2>/dev/null || echo 2)

FUZZ_SECONDS  ?= 60
ASAN_TESTS    ?=

.PHONY: all setup configure build test test-asan fuzz run bench figures format clean package

all: build

setup:
	@bash scripts/setup.sh

configure: setup
	@cmake --preset $(PRESET) -DFRACDEM_WERROR=$(FRACDEM_WERROR) >/dev/null

build: configure
	@cmake --build --preset $(PRESET) -j $(JOBS)

test: build
	@ctest --preset $(PRESET) -j $(JOBS)

# the whole suite built with AddressSanitizer and UndefinedBehaviorSanitizer (any report fails the
# test); ASAN_TESTS='REGEX' runs the tests whose names match
test-asan: setup
	@cmake --preset asan -DFRACDEM_WERROR=$(FRACDEM_WERROR) >/dev/null
	@cmake --build --preset asan -j $(JOBS)
	@ASAN_OPTIONS=abort_on_error=1:detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --preset asan -j $(JOBS) $(if $(ASAN_TESTS),-R '$(ASAN_TESTS)')

# libFuzzer on the scenario reader, the particle CSV reader and the checkpoint reader, FUZZ_SECONDS
# each, from the stored corpus (tests/fuzz/corpus/); inputs that reach new code are merged back
# into it, anything that crashes lands in build-fuzz/findings/ (tests/fuzz/README.md)
fuzz:
	@bash scripts/setup.sh clang libclang-rt-14-dev
	@cmake --preset fuzz >/dev/null
	@cmake --build --preset fuzz -j $(JOBS) --target fuzz-scenario fuzz-particles_csv fuzz-checkpoint
	@mkdir -p build-fuzz/findings
	@set -e; for t in scenario particles_csv checkpoint; do \
	  mkdir -p build-fuzz/corpus/$$t; \
	  echo "fracdem fuzz: $$t for $(FUZZ_SECONDS) s"; \
	  build-fuzz/bin/fuzz-$$t -max_total_time=$(FUZZ_SECONDS) -timeout=20 -rss_limit_mb=4096 -max_len=8192 \
	    -print_final_stats=1 -artifact_prefix=build-fuzz/findings/$$t- build-fuzz/corpus/$$t tests/fuzz/corpus/$$t \
	    2> build-fuzz/$$t.log || { tail -40 build-fuzz/$$t.log; exit 1; }; \
	  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" build-fuzz/$$t.log | sed "s/^/  /"; \
	  build-fuzz/bin/fuzz-$$t -merge=1 tests/fuzz/corpus/$$t build-fuzz/corpus/$$t 2>/dev/null; \
	done
	@echo "fracdem fuzz: no finding; new inputs merged into tests/fuzz/corpus/"

run: build
	@$(BUILD_DIR)/bin/fracdem run examples/paper/fig2-a0.1.yaml

bench: build
	@cmake --build --preset $(PRESET) -j $(JOBS) --target benchmarks
	@$(BUILD_DIR)/bin/bench-fractional --benchmark_min_time=0.2
	@$(BUILD_DIR)/bin/bench-engine
	@bench/peers/run.sh
	@bench/peers/ranks.sh
	@PYTHONPATH=$(BUILD_DIR)/python /usr/bin/python3 bench/python_step.py

# a Debian package of the whole install (build/package/fracdem_VERSION_ARCH.deb): apt install ./that.deb
package: build
	@cd $(BUILD_DIR) && cpack -G DEB >/dev/null && ls package/*.deb

format:
	@find include src apps tests bench examples python -name '*.[ch]pp' | xargs clang-format -i

clean:
	@rm -rf $(BUILD_DIR) build-debug build-asan build-fuzz

# the paper's figures from fracdem runs, into examples/paper/figures/ (docs/paper.md), with progress;
# about an hour on 2 cores (the alpha-against-np study is most of it)
FIG2_ALPHAS := 0.012 0.1 0.3 0.5 0.7 0.89
figures: build
	@mkdir -p examples/paper/figures
	@for a in $(FIG2_ALPHAS); do echo "fracdem: Fig. 2, alpha = $$a"; \
	  $(BUILD_DIR)/bin/fracdem run examples/paper/fig2-a$$a.yaml --quiet || exit 1; done
	@/usr/bin/python3 examples/paper/plot_fig2.py examples/paper/figures/fig2.png \
	  $(foreach a,$(FIG2_ALPHAS),out/paper/fig2-a$(a))
	@for a in 0.012 0.5 0.91; do echo "fracdem: Fig. 3, alpha = $$a"; \
	  $(BUILD_DIR)/bin/fracdem run examples/paper/fig3-a$$a.yaml --quiet || exit 1; done
	@/usr/bin/python3 examples/paper/plot_fig3.py examples/paper/figures/fig3.png out/paper/fig3-a0.012 \
	  out/paper/fig3-a0.5 out/paper/fig3-a0.91
	@echo "fracdem: Fig. 3 under both forms of the law"
	@/usr/bin/python3 examples/paper/forms.py $(BUILD_DIR)/bin/fracdem out/paper/forms examples/paper/fig3_forms.csv
	@for f in fig4-a0.1 fig4-a0.7 fig4-a0.7-free-walls fig4-a0.7-normal; do echo "fracdem: $$f (minutes)"; \
	  $(BUILD_DIR)/bin/fracdem run examples/paper/$$f.yaml || exit 1; done
	@/usr/bin/python3 examples/paper/plot_fig4.py examples/paper/figures/fig4.png out/paper/fig4-a0.1 out/paper/fig4-a0.7
	@/usr/bin/python3 examples/paper/fig4_clusters.py examples/paper/figures/fig4_walls.png \
	  examples/paper/fig4_clusters.csv out/paper/fig4-a0.7 out/paper/fig4-a0.7-free-walls
	@/usr/bin/python3 examples/paper/plot_restitution.py $(BUILD_DIR)/bin/fracdem examples/paper/figures/restitution.png
	@echo "fracdem: alpha against np, 1095 runs (about 40 minutes on 2 cores)"
	@rm -rf out/paper/np_study
	@/usr/bin/python3 examples/paper/np_study.py $(BUILD_DIR)/bin/fracdem out/paper/np_study \
	  examples/paper/figures/np_study.png examples/paper --jobs $(JOBS)
