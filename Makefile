# depict: the two set-up commands (README) and the developer targets.
#   make run    install what is missing, build (Release), make the demo gallery
#   make test   install, build, run every test (ctest)
#   make bench  build and run the benchmarks (with peers where installed)
#   make fuzz   build the libFuzzer targets with clang and run each for a while
#   make golden regenerate the golden images under tests/golden/

BUILD ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=
GALLERY ?= out/gallery
FUZZ_SECONDS ?= 60
export DEPICT_TEST_DATA ?= $(HOME)/.cache/depict/test-data

.PHONY: all deps data configure build run test bench fuzz golden clean

all: build

deps:
	bash scripts/install-deps.sh

data: deps
	@bash scripts/test-data.sh >/dev/null || echo "make: some test data could not be fetched; the tests that need it are skipped" >&2

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(if $(CI),-DDEPICT_WERROR=ON) $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

run: build data
	$(BUILD)/apps/depict/depict demo -o $(GALLERY)
	@echo "Gallery: $(abspath $(GALLERY))/index.html"

test: build data
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: deps data
	bash scripts/install-deps.sh --bench
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DDEPICT_BUILD_BENCH=ON $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS) --target depict_bench palette_score depict_cli
	$(BUILD)/bench/depict_bench --benchmark_counters_tabular=true
	bash bench/palette_quality.sh $(BUILD)

fuzz: deps
	bash scripts/install-deps.sh --fuzz
	CC=clang CXX=clang++ cmake -S . -B $(BUILD)-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DDEPICT_BUILD_FUZZERS=ON -DDEPICT_BUILD_TESTS=OFF -DDEPICT_BUILD_VIEWER=OFF
	cmake --build $(BUILD)-fuzz -j $(JOBS)
	bash fuzz/run.sh $(BUILD)-fuzz $(FUZZ_SECONDS)

golden: build
	DEPICT_UPDATE_GOLDEN=1 $(BUILD)/tests/depict_gl_tests --gtest_filter='Golden*'

clean:
	rm -rf $(BUILD) $(BUILD)-fuzz out
