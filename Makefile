# The README's commands. `make run` builds and runs the main job (the paper's faucet-on-sand scene,
# headless); `make test` builds and runs every test. Both install what is missing first.
VENV ?= build/venv
PY := $(VENV)/bin/python
JOBS ?= $(shell nproc)

.PHONY: all deps build run test test-c test-python bench clean

all: build

deps:
	@bash .ci/install-deps

build: deps
	cmake --preset release
	cmake --build --preset release -j $(JOBS)

run: build
	./build/release/samples/faucet_on_sand $(ARGS)

test-c: build
	ctest --preset release -j $(JOBS)

test-python: deps
	$(PY) -m pip install -q --disable-pip-version-check --no-build-isolation .
	$(PY) -m pytest -q tests/python

test: test-c test-python

bench: build
	./build/release/samples/sandwater_benchmark $(ARGS)

clean:
	rm -rf build
