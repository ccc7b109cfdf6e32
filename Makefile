# lobe — top-level entry points. `make demo` and `make test` work on a fresh Debian 12 machine as root:
# both install any missing Debian package first (idempotent, quiet when nothing is missing).

PACKAGES := cmake make g++ pkg-config libglm-dev glslang-dev glslang-tools spirv-tools \
            libopenimageio-dev openimageio-tools libegl-dev libopengl-dev libgl-dev libegl-mesa0 \
            libgl1-mesa-dri libtinyobjloader-dev nlohmann-json3-dev libcli11-dev libgtest-dev \
            libgmock-dev libbenchmark-dev libsleef-dev libpng-dev fonts-dejavu-core libcairo2-dev

# What `make sanitize` and `make fuzz` add (.ci/run runs both): clang with libFuzzer and the sanitizers' runtime.
SAN_PACKAGES := clang libclang-rt-14-dev

BUILD      ?= build
BUILD_TYPE ?= Release
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
LOBE       := $(BUILD)/lobe
DEMO       ?= examples/materials/plastic.lobe
DEMO_SCENE ?= examples/scenes/materials.json

.PHONY: all deps deps-san configure build demo test sanitize sanitize-build fuzz fuzz-smoke fuzz-campaign bench accuracy \
        hard-cases difftest plots format clean

all: build

deps-san: PACKAGES += $(SAN_PACKAGES)
deps-san: deps

deps:
	@missing=""; \
	for p in $(PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "lobe: installing missing packages:$$missing"; \
	  if [ "$$(id -u)" != 0 ]; then SUDO=sudo; else SUDO=; fi; \
	  $$SUDO apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $$missing >/dev/null || \
	  { echo "lobe: apt-get install failed for:$$missing" >&2; exit 1; }; \
	fi

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	@mkdir -p out
	$(LOBE) check stdlib/*.lobe examples/materials/*.lobe
	$(LOBE) render $(DEMO_SCENE) -o out/demo.png
	$(LOBE) ir $(DEMO) -O2 -o out/demo.ir
	$(LOBE) compile $(DEMO) --target glsl450 -o out/demo.glsl
	$(LOBE) compile $(DEMO) --target glsl450 --emit program --scene $(DEMO_SCENE) -o out/demo
	@echo "lobe: wrote out/demo.png (CPU render), out/demo.ir, out/demo.glsl (library), out/demo.vert + out/demo.frag (program)"

test: build
	@cd $(BUILD) && MESA_SHADER_CACHE_DISABLE=true ctest --output-on-failure -j $(JOBS)

# The whole CTest suite again, built by clang with AddressSanitizer + UBSan (every report fails its test),
# and the fuzz targets' corpora replayed (tests/fuzz). RelWithDebInfo keeps it inside CI's time.
SAN_BUILD ?= build-san
SAN_ENV   := MESA_SHADER_CACHE_DISABLE=true ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 \
             UBSAN_OPTIONS=print_stacktrace=1
sanitize-build: deps-san
	@cmake -S . -B $(SAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
	  -DLOBE_SANITIZE=ON -DLOBE_FUZZ=ON >/dev/null
	@cmake --build $(SAN_BUILD) -j $(JOBS)

sanitize: sanitize-build
	@cd $(SAN_BUILD) && $(SAN_ENV) ctest --output-on-failure -j $(JOBS)

# Each fuzz target for FUZZ_SECONDS on its seeds and committed corpus, new inputs kept under out/fuzz/;
# prints execs/s. A finding stops it with the input saved (crash-*, leak-*, timeout-*) and fails.
FUZZ_SECONDS ?= 60
FUZZ_TARGETS := fuzz_source fuzz_glsl fuzz_scene fuzz_obj fuzz_brdf
fuzz: sanitize-build
	@tests/fuzz/run_fuzzers.sh $(SAN_BUILD) $(FUZZ_SECONDS) $(FUZZ_TARGETS)

# What CI runs after the sanitized suite: every target for a few seconds.
fuzz-smoke: FUZZ_SECONDS = 15
fuzz-smoke: fuzz

# A long run of one target toward 10M executions, resumable: `make fuzz-campaign FUZZ_TARGET=fuzz_glsl
# FUZZ_SECONDS=7200` (default 3600) forks FUZZ_JOBS workers on out/fuzz-campaign/TARGET/corpus and
# appends a row to its campaign.tsv; the next call resumes from that corpus (tests/fuzz/campaign.sh).
FUZZ_TARGET ?= fuzz_source
FUZZ_JOBS   ?= $(JOBS)
fuzz-campaign: FUZZ_SECONDS = 3600
fuzz-campaign: sanitize-build
	@tests/fuzz/campaign.sh $(SAN_BUILD) $(FUZZ_TARGET) out/fuzz-campaign/$(FUZZ_TARGET) $(FUZZ_SECONDS) $(FUZZ_JOBS)

# STARTUP_BASELINE=path/to/an/older/lobe: bench_startup also times it, alternating, and prints ratios.
STARTUP_BASELINE ?=
bench: build
	@MESA_SHADER_CACHE_DISABLE=true $(BUILD)/bench/bench_interp_vs_cpp --runs 7
	@$(BUILD)/bench/bench_specialize --runs 21
	@$(BUILD)/bench/bench_pow_cost
	@$(BUILD)/bench/bench_cpu_vs_gl --runs 7
	@$(BUILD)/bench/bench_startup --lobe $(LOBE) --runs 21 --source . \
	  $(if $(STARTUP_BASELINE),--baseline $(STARTUP_BASELINE))
	@bench/specialize_whole_process.sh $(LOBE) 7
	@bench/big_mesh.sh $(LOBE) 3
	@$(BUILD)/bench/bench_scaling --runs 5

# docs/accuracy.md from a real run of `lobe tradeoff` over the example scenes (a few minutes).
accuracy: build
	@bench/accuracy.sh $(BUILD)

# docs/plots/*.svg, the plots in docs/stdlib.md, from `lobe plot` (docs/plots/make_plots.sh; seconds).
plots: build
	@docs/plots/make_plots.sh $(LOBE)

# docs/hard_cases.md from a run of every hard case (tests/hard_cases) on every back end (seconds).
hard-cases: configure
	@cmake --build $(BUILD) -j $(JOBS) --target hard_case_tests
	@MESA_SHADER_CACHE_DISABLE=true $(BUILD)/tests/hard_cases/hard_case_tests --write-doc docs/hard_cases.md

# Differential testing of the back ends (docs/testing.md): DIFFTEST_N random materials on the evaluator,
# the interpreter and llvmpipe (every DIFFTEST_GL_EVERY-th program), from seed DIFFTEST_SEED.
DIFFTEST_N        ?= 2000
DIFFTEST_SEED     ?= 1
DIFFTEST_GL_EVERY ?= 4
difftest: configure
	@cmake --build $(BUILD) -j $(JOBS) --target difftest
	@MESA_SHADER_CACHE_DISABLE=true $(BUILD)/tests/difftest/difftest --seed $(DIFFTEST_SEED) --count $(DIFFTEST_N) \
	  --gl-every $(DIFFTEST_GL_EVERY) --keep out/difftest
	@MESA_SHADER_CACHE_DISABLE=true $(BUILD)/tests/difftest/difftest --gl --replay tests/difftest/regressions

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.h')

clean:
	rm -rf $(BUILD) out
