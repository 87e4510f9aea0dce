# Marionette's two set-up commands:
#   make run    install what is missing, build, open the viewer on the built-in character
#   make test   install what is missing, build, run every test
# Other targets: make build, make test-asan, make bench, make clean.

BUILD     ?= build
ASAN_BUILD ?= build-asan
JOBS      ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all build run test test-asan fuzz bench clean deps deps-test deps-asan deps-fuzz

all: build

deps:
	@scripts/install-deps.sh build
deps-test:
	@scripts/install-deps.sh test
deps-asan:
	@scripts/install-deps.sh asan
deps-fuzz:
	@scripts/install-deps.sh fuzz

$(BUILD)/build.ninja:
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)
	@echo "built $(BUILD)/bin/marionette"

run: build
	@scripts/run-viewer.sh $(BUILD)/bin/marionette

test: deps-test $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# Mesa unloads its driver at exit, which hides the driver's own allocations from
# LeakSanitizer as "leaks" in an unknown module; preloading it keeps it mapped to the end.
MESA_DRIVER := $(wildcard /usr/lib/x86_64-linux-gnu/dri/swrast_dri.so)

$(ASAN_BUILD)/build.ninja:
	CC=clang CXX=clang++ cmake -S . -B $(ASAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMARIONETTE_SANITIZE=ON $(CMAKE_FLAGS)

# The window tests (label "window": the viewer under Xvfb, minutes each) run in `make test`;
# under the sanitizers they would double CI's time, so they run here only with
# ASAN_CTEST_ARGS= (empty).
ASAN_CTEST_ARGS ?= -LE window
test-asan: deps-asan $(ASAN_BUILD)/build.ninja
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	cd $(ASAN_BUILD) && LD_PRELOAD=$(MESA_DRIVER) ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitizers/lsan.supp:print_suppressions=0 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ctest --output-on-failure -j $(JOBS) $(ASAN_CTEST_ARGS)

# The libFuzzer targets (fuzz/): builds them, then runs each for FUZZ_SECONDS, seeded with
# fuzz/corpus, the regression corpus and the course files (see fuzz/run.sh, docs/robustness.md).
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_TARGETS ?=
$(FUZZ_BUILD)/build.ninja:
	CC=clang CXX=clang++ cmake -S . -B $(FUZZ_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DMARIONETTE_SANITIZE=ON -DMARIONETTE_FUZZ=ON -DMARIONETTE_GUI=OFF -DBUILD_TESTING=OFF $(CMAKE_FLAGS)

fuzz: deps-fuzz $(FUZZ_BUILD)/build.ninja
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target fuzzers
	fuzz/run.sh $(FUZZ_BUILD) $(FUZZ_SECONDS) $(FUZZ_TARGETS)

bench: build
	@ls $(BUILD)/bin/bench_* >/dev/null 2>&1 || { echo "no benchmarks built"; exit 1; }
	@for b in $(BUILD)/bin/bench_*; do echo "== $$b"; $$b; done

clean:
	rm -rf $(BUILD) $(ASAN_BUILD)
