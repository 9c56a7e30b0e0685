# The README's commands. `make run` builds and runs the main job (the paper's faucet-on-sand scene,
# headless); `make test` builds and runs every test. Both install what is missing first.
VENV ?= build/venv
PY := $(VENV)/bin/python
JOBS ?= $(shell nproc)

.PHONY: all deps build run capture test test-c test-long test-python test-sanitize test-sanitize-ci test-windows unity-package-windows bench bench-peers fuzz clean

all: build

deps:
	@bash .ci/install-deps

# ccache where it is installed (install-deps installs it): the Python module's build (pip, below)
# compiles the library's sources again, with the release build's compiler and flags, so it takes
# their objects from the cache instead of compiling them a second time (about two and a half
# minutes on two cores). The cache lives in build/ccache: a fresh clone starts with an empty one.
# pip is told the release build's compilers (c++, cc), as ccache keys on the compiler's name, and
# ccache leaves the locale out of its key (sloppiness locale: pip's build runs under another
# locale; it changes only the language of the compiler's messages).
CCACHE = $$(command -v ccache >/dev/null && echo CCACHE_DIR=$(CURDIR)/build/ccache CCACHE_SLOPPINESS=locale \
	CMAKE_C_COMPILER_LAUNCHER=ccache CMAKE_CXX_COMPILER_LAUNCHER=ccache)
PIP_COMPILERS = -C cmake.define.CMAKE_C_COMPILER=cc -C cmake.define.CMAKE_CXX_COMPILER=c++

build: deps
	env $(CCACHE) cmake --preset release
	env $(CCACHE) cmake --build --preset release -j $(JOBS)

# The main job writes its pictures to build/captures/faucet_on_sand (and an MP4 where ffmpeg is).
run: build
	./build/release/samples/faucet_on_sand --capture build/captures/faucet_on_sand $(ARGS)

# Any scene's pictures: make capture SCENE=fig7 ARGS="--frames 300"
SCENE ?= fig6
capture: build
	samples/capture $(SCENE) $(ARGS)

# Every suite runs on each backend (cpu, gl). Where the machine has Mesa's EGL and llvmpipe (which
# install-deps provides) the gl runs are required: SANDWATER_GL_REQUIRED=1 makes a gl test that
# cannot get a gl world fail instead of skip. Elsewhere they skip with the library's reason and the
# cpu runs decide. Either way can be forced: make test SANDWATER_GL_REQUIRED=0 (or 1); and
# SANDWATER_TEST_BACKENDS=cpu leaves gl out (ctest -LE gl does the same for the C tests).
GL_REQUIRED = $${SANDWATER_GL_REQUIRED:-$$(bash .ci/gl-expected)}

# The gl variants of the ten longest physics scenes, and the 20R dry heap and the 16R columns
# (cpu only; the 12R columns are their twin in `make test`), carry the label `long` (minutes
# each): `make test` leaves them out, `make test-long` runs just them.
test-c: build
	@echo "test-c: SANDWATER_GL_REQUIRED=$(GL_REQUIRED)"
	SANDWATER_GL_REQUIRED=$(GL_REQUIRED) ctest --preset release -j $(JOBS) -LE long

test-long: build
	SANDWATER_GL_REQUIRED=$(GL_REQUIRED) ctest --preset release -j $(JOBS) -L long

# pytest runs the tests in $(PYTEST_JOBS) worker processes (pytest-xdist; an idle worker takes tests
# from a busy one, as the gl runs of a few files are far the longest). The tests are independent:
# each makes its own worlds, and files go to pytest's per-worker temporary folders.
# PYTEST_JOBS=0 runs them in pytest's own process.
PYTEST_JOBS ?= $(JOBS)
test-python: deps
	env $(CCACHE) $(PY) -m pip install -q --disable-pip-version-check --no-build-isolation $(PIP_COMPILERS) .
	@echo "test-python: SANDWATER_GL_REQUIRED=$(GL_REQUIRED)"
	SANDWATER_GL_REQUIRED=$(GL_REQUIRED) $(PY) -m pytest -q -n $(PYTEST_JOBS) --dist worksteal --durations=15 tests/python

test: test-c test-python

bench: build
	./build/release/samples/sandwater_benchmark $(ARGS)

# sandwater beside Taichi on shared/peers' reference scenes, one after the other: make bench-peers SIZE=16k
SIZE ?= 64k
bench-peers: build
	./samples/bench/peers.sh $(SIZE)

# The sanitizer lane: the asan preset (gcc, AddressSanitizer + UBSan, the library at -O2) builds
# SANITIZE_TARGETS and runs the ctest tests SANITIZE_TESTS selects (by default the C API
# conformance tests, the snapshot test, the Unity host test and the cpu physics tests not labelled long: the physics
# run ten to thirty times slower than in release, most of an hour), then each fuzz harness of
# tests/fuzz for SANITIZE_FUZZ_SECONDS with the driver of fuzz_main.cpp (the committed corpus,
# then mutations of it; libFuzzer's coverage-guided runs are make fuzz, below; 0 seconds: none). Any
# report of either sanitizer fails the lane. .ci/run runs test-sanitize-ci instead (below).
SANITIZE_FUZZ_SECONDS ?= 30
SANITIZE_TESTS ?= capi_conformance|capi_snapshot|unity_host\.|/cpu
SANITIZE_TARGETS ?= capi_conformance_c capi_conformance_cpp capi_snapshot fuzz_capi_replay fuzz_snapshot_replay \
  sandwater_unity_host_test sandwater_physics
SANITIZE_ENV = UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
test-sanitize: deps
	env $(CCACHE) cmake --preset asan
	env $(CCACHE) cmake --build --preset asan -j $(JOBS) --target $(SANITIZE_TARGETS)
	SANDWATER_TEST_BACKENDS=cpu $(SANITIZE_ENV) ctest --preset asan -j $(JOBS) -R '$(SANITIZE_TESTS)' -LE long
ifneq ($(SANITIZE_FUZZ_SECONDS),0)
	@echo "test-sanitize: each fuzz harness for $(SANITIZE_FUZZ_SECONDS) s under both sanitizers"
	cd build/asan && $(SANITIZE_ENV) SANDWATER_BACKEND= ./tests/fuzz/fuzz_capi_replay --seconds $(SANITIZE_FUZZ_SECONDS) \
	  ../../tests/fuzz/corpus/capi & capi=$$!; \
	cd build/asan && $(SANITIZE_ENV) SANDWATER_BACKEND= ./tests/fuzz/fuzz_snapshot_replay --seconds $(SANITIZE_FUZZ_SECONDS) \
	  ../../tests/fuzz/corpus/snapshot; snapshot=$$?; wait $$capi; capi=$$?; test $$capi -eq 0 -a $$snapshot -eq 0
endif

# The lane in CI's size, in one clang build (the fuzz preset: AddressSanitizer and the whole of
# UBSan, the library instrumented for coverage): the C API conformance tests, the Unity host test and
# the cpu physics tests that take under half a second in release (SANITIZE_CI_PHYSICS: every pass of
# both models, contacts, bridges, wetness, packing, the finite-state faults, determinism; 24 tests,
# about 55 s on two cores), then libFuzzer's coverage-guided runs of both harnesses for 20 s each
# from the committed corpus (run_fuzzers.sh, as make fuzz). clang is installed where missing. Its
# sanitizer runtime is a shared library outside the loader's path: LD_LIBRARY_PATH names its folder
# for the tests.
SANITIZE_CI_PHYSICS = (Finite|Bridge|DemCollision|Slope|Packing|SaturatedSand|StaticModel)\..*/cpu|Wetness\.(FluidWithout|LargerKp|OverwetSandWets).*/cpu|SphFluid\.FreeWater.*/cpu|WaterBudget\.WaterIsConservedAndNoGrain.*/cpu_paper|Determinism\..*/cpu_static
SANITIZE_CI_TESTS = capi_conformance|unity_host\.|$(SANITIZE_CI_PHYSICS)
SANITIZE_CI_TARGETS = fuzz_capi fuzz_snapshot capi_conformance_c capi_conformance_cpp sandwater_unity_host_test \
  sandwater_physics
test-sanitize-ci:
	@command -v clang++ >/dev/null || (apt-get update -q && apt-get install -y -q clang)
	cmake --preset fuzz
	cmake --build --preset fuzz -j $(JOBS) --target $(SANITIZE_CI_TARGETS)
	LD_LIBRARY_PATH=$$(dirname $$(clang++ -print-file-name=libclang_rt.asan-x86_64.so)) $(SANITIZE_ENV) \
	  SANDWATER_TEST_BACKENDS=cpu ctest --test-dir build/fuzz -j $(JOBS) -R '$(SANITIZE_CI_TESTS)' --output-on-failure
	FUZZ_SECONDS=20 bash tests/fuzz/run_fuzzers.sh

# Windows x86_64: the windows preset cross-compiles build/windows/bin/sandwater.dll with MinGW-w64
# (the cpu backend, the C API and the Unity entry points; no gl backend: it needs EGL) and the C API
# tests, and runs them under Wine. Installs both where missing (Debian: g++-mingw-w64-x86-64-posix,
# wine64). Minutes: not part of make test or .ci/run.
test-windows:
	@command -v x86_64-w64-mingw32-g++-posix >/dev/null || (apt-get update -q && apt-get install -y -q g++-mingw-w64-x86-64-posix)
	@command -v wine >/dev/null || (apt-get update -q && apt-get install -y -q wine64)
	cmake --preset windows
	cmake --build --preset windows -j $(JOBS)
	ctest --preset windows -j $(JOBS)

# The Unity package with both libraries: the Windows DLL (built as for test-windows) beside the .so,
# with its import settings (Plugins/x86_64/sandwater.dll.meta), then the package's layout test.
unity-package-windows: build
	@command -v x86_64-w64-mingw32-g++-posix >/dev/null || (apt-get update -q && apt-get install -y -q g++-mingw-w64-x86-64-posix)
	cmake --preset windows
	cmake --build --preset windows -j $(JOBS) --target sandwater
	cmake --preset release -DSANDWATER_WINDOWS_DLL=$(CURDIR)/build/windows/bin/sandwater.dll
	cmake --build --preset release --target unity_package
	ctest --preset release -R unity_package_layout --output-on-failure

# The libFuzzer harnesses of tests/fuzz (the C API, the snapshot loader) with AddressSanitizer and
# UBSan, each for FUZZ_SECONDS from the committed corpus (copied to build/fuzz/corpus, where the
# inputs libFuzzer finds are kept between runs): make fuzz FUZZ_SECONDS=600. Installs clang if
# missing. A crash leaves its input in build/fuzz/crash-*.
FUZZ_SECONDS ?= 60
fuzz:
	@command -v clang++ >/dev/null || (apt-get update -q && apt-get install -y -q clang)
	cmake --preset fuzz
	cmake --build --preset fuzz -j $(JOBS)
	FUZZ_SECONDS=$(FUZZ_SECONDS) bash tests/fuzz/run_fuzzers.sh

clean:
	rm -rf build
