# depict: the two set-up commands (README) and the developer targets.
#   make run    install what is missing, build (Release), make the demo gallery
#   make test   install, build, run every test (ctest)
#   make bench  build and run the benchmarks (with peers where installed)
#   make fuzz   build the libFuzzer targets with clang and run each for a while
#   make golden regenerate the golden images under tests/golden/
#   make docs-images  regenerate docs/images from the gallery items that name them
#   make sanitize  build with AddressSanitizer + UBSan (build-sanitize/) and run the tests

BUILD ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=
GALLERY ?= out/gallery
FUZZ_SECONDS ?= 60
export DEPICT_TEST_DATA ?= $(HOME)/.cache/depict/test-data

.PHONY: all deps data configure build run test bench fuzz golden docs-images sanitize clean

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
	bash bench/studio_frame.sh $(BUILD)
	cmake --build $(BUILD) -j $(JOBS) --target depict_python
	PYTHONPATH=$(BUILD)/python /usr/bin/python3 bench/python_bench.py
	PYTHONPATH=$(BUILD)/python /usr/bin/python3 bench/dask_bench.py

fuzz: deps
	bash scripts/install-deps.sh --fuzz
	CC=clang CXX=clang++ cmake -S . -B $(BUILD)-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DDEPICT_BUILD_FUZZERS=ON -DDEPICT_BUILD_TESTS=OFF -DDEPICT_BUILD_VIEWER=OFF
	cmake --build $(BUILD)-fuzz -j $(JOBS)
	bash fuzz/run.sh $(BUILD)-fuzz $(FUZZ_SECONDS)

# The tests under AddressSanitizer + UndefinedBehaviorSanitizer, at -O1 without debug info (a
# third of the compile time of -O2 -g; reports still name functions and files). Leak checking
# is off for the gl label: Mesa's llvmpipe keeps allocations until exit that LeakSanitizer
# reports as leaks (docs/testing.md). The Python package is left out: an instrumented module
# cannot load into an uninstrumented interpreter without preloading the runtime, and its C++ is
# the library the other tests cover.
SANITIZE_TARGETS ?= depict_test_programs
sanitize: data
	cmake -S . -B $(BUILD)-sanitize -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS=-O1 \
	  -DCMAKE_C_FLAGS=-O1 -DDEPICT_SANITIZE=ON -DDEPICT_BUILD_VIEWER=ON -DDEPICT_BUILD_PYTHON=OFF \
	  $(if $(CI),-DDEPICT_WERROR=ON)
	cmake --build $(BUILD)-sanitize -j $(JOBS) --target $(SANITIZE_TARGETS)
	cd $(BUILD)-sanitize && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
	  UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j $(JOBS) -LE gl
	cd $(BUILD)-sanitize && ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 \
	  UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j $(JOBS) -L gl

# Each picture under docs/images is an output of a gallery item (its "docs" in data/gallery);
# the test Gallery.DocsPictures fails when one differs from what its item makes now.
docs-images: build data
	$(BUILD)/apps/depict/depict demo -o $(GALLERY) --docs docs/images

golden: build
	DEPICT_UPDATE_GOLDEN=1 $(BUILD)/tests/depict_gl_tests --gtest_filter='Golden*'

clean:
	rm -rf $(BUILD) $(BUILD)-fuzz $(BUILD)-sanitize out
