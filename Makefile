# touchdown — top-level driver. `make test` and `make demo` work on a fresh Debian 12 machine:
# they install missing Debian packages, configure with Ninja + ccache, build, then run.
BUILD    ?= build
TYPE     ?= Release
JOBS     ?= $(shell nproc)
PKGS     := cmake ninja-build ccache g++ pkg-config libeigen3-dev libyaml-cpp-dev libnlopt-cxx-dev \
            libceres-dev libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev libboost-dev \
            nlohmann-json3-dev chromium clang-format \
            libtbb-dev libsundials-dev clang libclang-rt-14-dev
# Node.js and npm (plotly.js for `touchdown report` comes from the npm registry at build time):
# installed only if no npm is on PATH, since a Node.js from elsewhere (e.g. NodeSource's nodejs,
# which conflicts with Debian's npm package) ships its own npm.
NODE_PKGS := nodejs npm
SUDO     := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
CMAKE_FLAGS ?=
# ccache hashes paths relative to the checkout, so several checkouts share one cache.
export CCACHE_BASEDIR := $(CURDIR)

.PHONY: all deps configure build test demo bench clean debug sanitize fuzz

all: build

deps:
	@missing=$$(for p in $(PKGS); do dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'ok installed' || echo $$p; done); \
	command -v npm >/dev/null 2>&1 || missing="$$missing $(NODE_PKGS)"; \
	if [ -n "$$missing" ]; then \
	  echo "make: installing missing Debian packages:" $$missing; \
	  $(SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; \
	fi

$(BUILD)/build.ninja: | deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=$(TYPE) \
	  -DCMAKE_CXX_COMPILER_LAUNCHER=ccache $(CMAKE_FLAGS)

configure: deps $(BUILD)/build.ninja

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

demo: build
	./scripts/demo.sh $(BUILD)

bench: build
	$(BUILD)/bin/touchdown_bench

debug:
	$(MAKE) BUILD=build-debug TYPE=Debug build

# ASan + UBSan (float-cast-overflow included, every finding fatal, leaks checked) over the whole
# test suite, in its own build directory. Sanitized code runs several times slower: the hostile
# table's time budgets are scaled by TOUCHDOWN_TEST_TIME_SCALE.
SAN_ENV := ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=0 \
           UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 TOUCHDOWN_TEST_TIME_SCALE=4
sanitize:
	$(MAKE) BUILD=build-sanitize TYPE=RelWithDebInfo \
	  CMAKE_FLAGS="-DTOUCHDOWN_SANITIZE=ON -DTOUCHDOWN_BUILD_BENCH=OFF" build
	cd build-sanitize && $(SAN_ENV) ctest --output-on-failure -j $(JOBS) $(CTEST_ARGS)

# libFuzzer targets (clang, fuzz/README.md): builds them instrumented in build-fuzz, then fuzzes
# each for FUZZ_SECONDS; the corpus grows in build-fuzz/fuzz-corpus, crashes land in
# build-fuzz/fuzz-artifacts (copy each into fuzz/regressions/<target>/ with its fix).
FUZZ_SECONDS ?= 120
FUZZ_TARGETS := fuzz_problem_loader fuzz_set_override fuzz_report_csv fuzz_report_json \
                fuzz_study_loader fuzz_identification_loader fuzz_measured_data
fuzz: deps
	[ -f build-fuzz/build.ninja ] || cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DTOUCHDOWN_FUZZ=ON \
	  -DTOUCHDOWN_BUILD_BENCH=OFF
	cmake --build build-fuzz -j $(JOBS) --target fuzz_all
	cd build-fuzz && for t in $(FUZZ_TARGETS); do \
	  ./bin/$$t -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2560 -print_final_stats=1 \
	    -artifact_prefix=fuzz-artifacts/$$t- fuzz-corpus/$$t $$(ls -d ../fuzz/corpus/$${t#fuzz_} 2>/dev/null) \
	    ../fuzz/regressions/$$t || exit 1; done

clean:
	rm -rf $(BUILD) build-debug build-sanitize build-fuzz out
