# Tandem's entry points. `make demo` and `make test` each install what is
# missing, configure and build, so they work on a fresh Debian machine.
MAKEFLAGS += --no-print-directory
BUILD_DIR ?= build
JOBS ?= 2
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release
PREFIX ?= /usr/local

.PHONY: all deps configure build build-tandem demo test bench install format clean

all: build

deps:
	@scripts/install-deps.sh

$(BUILD_DIR)/CMakeCache.txt: | deps
	@cmake -S . -B $(BUILD_DIR) $(CMAKE_FLAGS) > /dev/null

configure: deps $(BUILD_DIR)/CMakeCache.txt

build: configure
	@cmake --build $(BUILD_DIR) -j$(JOBS)

# Only the executable: what the demo and install need (no tests, no benchmarks).
build-tandem: configure
	@cmake --build $(BUILD_DIR) --target tandem -j$(JOBS)

# The paper's scenario under every method, on SUMO, with the paper's table.
demo: build-tandem
	@$(BUILD_DIR)/tandem compare scenarios/paper.yaml

# tandem into PREFIX/bin (on the PATH), the scenarios and networks into
# PREFIX/share/tandem; `make install PREFIX=$$HOME/.local` needs no root.
install: build-tandem
	@cmake --install $(BUILD_DIR) --prefix $(PREFIX) > /dev/null
	@echo "installed $(PREFIX)/bin/tandem and $(PREFIX)/share/tandem/{scenarios,sumo_networks}"

test: build
	@ctest --test-dir $(BUILD_DIR) -j$(JOBS) --output-on-failure

bench: build
	@mkdir -p bench/results
	@$(BUILD_DIR)/bench/tandem_bench_cosim --benchmark_out=bench/results/cosim.json --benchmark_out_format=json
	@$(BUILD_DIR)/bench/tandem_bench_corridor --benchmark_out=bench/results/corridor.json --benchmark_out_format=json
	@$(BUILD_DIR)/bench/tandem_bench_rpnc --benchmark_out=bench/results/rpnc.json --benchmark_out_format=json
	@$(BUILD_DIR)/bench/tandem_bench_dmpc --benchmark_out=bench/results/dmpc.json --benchmark_out_format=json
	@bench/campaign_speedup.sh $(BUILD_DIR)

# Rewrites every C++ file to .clang-format (the test Format.TreeFollowsClangFormat checks it).
format:
	@git ls-files '*.cpp' '*.h' '*.inc' | xargs clang-format -i

clean:
	@rm -rf $(BUILD_DIR) out bench/results
