# Thin wrapper: the real build is CMake. `make demo` and `make test` do all set-up on a fresh machine.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release
# Paths under the checkout are hashed relative to it, so clones in other folders (CI) share ccache hits.
export CCACHE_BASEDIR := $(CURDIR)
# The sanitized build compiles with debug line tables (-g1), for which ccache hashes the working
# directory unless told not to: without this, every clone in a new folder recompiles the whole ASan build (~30 min).
export CCACHE_NOHASHDIR := 1

.PHONY: deps configure build test demo bench test-asan clean

deps:
	bash scripts/install-deps

configure: deps
	cmake -S . -B $(BUILD) -G Ninja $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

demo: build
	$(BUILD)/tessella run -o demo-out
	@echo "demo: the package is in $(CURDIR)/demo-out — open demo-out/report.html, demo-out/assembly.glb, demo-out/schedule.xlsx"

bench: build
	BUILD=$(BUILD) JOBS=$(JOBS) bash bench/run $(BENCH_ARGS)

test-asan:
	LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 $(MAKE) test BUILD=build-asan CMAKE_FLAGS="-DCMAKE_BUILD_TYPE=RelWithDebInfo -DTESSELLA_SANITIZE=ON"

.PHONY: fuzz
fuzz:
	bash scripts/fuzz

clean:
	rm -rf $(BUILD) build-asan demo-out
