# The README's commands. `make run` builds and runs the main job (the paper's faucet-on-sand scene,
# headless); `make test` builds and runs every test. Both install what is missing first.
VENV ?= build/venv
PY := $(VENV)/bin/python
JOBS ?= $(shell nproc)

.PHONY: all deps build run capture test test-c test-long test-python test-sanitize bench bench-peers fuzz clean

all: build

deps:
	@bash .ci/install-deps

build: deps
	cmake --preset release
	cmake --build --preset release -j $(JOBS)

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

# The gl variants of the nine longest physics scenes, and the 20R dry heap (cpu only), carry
# the label `long` (minutes each): `make test` leaves them out, `make test-long` runs just them.
test-c: build
	@echo "test-c: SANDWATER_GL_REQUIRED=$(GL_REQUIRED)"
	SANDWATER_GL_REQUIRED=$(GL_REQUIRED) ctest --preset release -j $(JOBS) -LE long

test-long: build
	SANDWATER_GL_REQUIRED=$(GL_REQUIRED) ctest --preset release -j $(JOBS) -L long

test-python: deps
	$(PY) -m pip install -q --disable-pip-version-check --no-build-isolation .
	@echo "test-python: SANDWATER_GL_REQUIRED=$(GL_REQUIRED)"
	SANDWATER_GL_REQUIRED=$(GL_REQUIRED) $(PY) -m pytest -q tests/python

test: test-c test-python

bench: build
	./build/release/samples/sandwater_benchmark $(ARGS)

# sandwater beside Taichi on shared/peers' reference scenes, one after the other: make bench-peers SIZE=16k
SIZE ?= 64k
bench-peers: build
	./samples/bench/peers.sh $(SIZE)

# The debug-asan preset (AddressSanitizer + UBSan, gcc): the C API conformance, snapshot, fuzz replay
# and Unity host tests, and the cpu physics tests. Minutes: not part of make test.
test-sanitize: deps
	cmake --preset debug-asan
	cmake --build --preset debug-asan -j $(JOBS) --target capi_conformance_c capi_conformance_cpp capi_snapshot \
	  fuzz_capi_replay fuzz_snapshot_replay sandwater_unity_host_test sandwater_physics
	SANDWATER_TEST_BACKENDS=cpu UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1 \
	  ctest --preset debug-asan -j $(JOBS) -R 'capi_conformance|capi_snapshot|fuzz_|unity_host\.|/cpu' -LE long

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
