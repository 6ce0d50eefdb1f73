# Thin wrapper over CMake: the two set-up commands of the README.
#   make run   installs the dependencies, builds grip (Release; the executable only, not the
#              tests and benchmarks) and runs the default scene
#   make test  installs the dependencies, builds and runs every test (ctest, MPI included)
JOBS ?= $(shell nproc)
SCENE ?= inputs/examples/block_slide.yaml
export OMPI_ALLOW_RUN_AS_ROOT := 1
export OMPI_ALLOW_RUN_AS_ROOT_CONFIRM := 1

.PHONY: deps configure build run test sanitize docs clean
deps:
	scripts/install-deps
configure: deps
	cmake --preset release >/dev/null
build: configure
	cmake --build --preset release -j $(JOBS)
run: configure
	cmake --build --preset release -j $(JOBS) --target grip
	./build/grip run $(SCENE)
test: build
	ctest --preset release -j $(JOBS)
sanitize: deps
	cmake --preset sanitize >/dev/null
	cmake --build --preset sanitize -j $(JOBS)
	ctest --preset sanitize -j $(JOBS)
docs: build
	./build/grip schema > docs/input.md
	./build/grip outputs > docs/output.md
clean:
	rm -rf build build-debug build-sanitize
