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

.PHONY: all deps configure build test demo bench clean debug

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

clean:
	rm -rf $(BUILD) build-debug out
