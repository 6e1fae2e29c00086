# brink: `make run` installs what is missing, builds and runs the detector on the bundled frames;
# `make test` builds and runs every test. Other targets: build, bench, datasets, format, clean.
BUILD ?= build
JOBS ?= $(shell nproc)
PYTHON := /usr/bin/python3
BRINK := $(BUILD)/bin/brink
RUN_OUT := $(BUILD)/run

.PHONY: all deps configure build run test sanitize bench datasets format clean

all: build

deps:
	@scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DPython_EXECUTABLE=$(PYTHON) > /dev/null

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

run: build
	@mkdir -p $(RUN_OUT)
	$(BRINK) detect data/sandim_vortex_frame100.dat -o $(RUN_OUT)/sandim_vortex_frame100.txt --rho 0.022105
	$(BRINK) detect data/dam_break_2d_t0.4.xyz -o $(RUN_OUT)/dam_break_2d_t0.4.vtk --rho 0.038973316441317865
	$(BRINK) detect data/bunny_volume_14k.ply -o $(RUN_OUT)/bunny_volume_14k.ply --rho 0.30269443325815193 \
	  --viewpoints $(RUN_OUT)/bunny_volume_14k.viewpoints.ply
	$(BRINK) eval data/bunny_volume_14k.ply --rho 0.30269443325815193
	$(BRINK) reconstruct data/bunny_volume_14k.ply -o $(RUN_OUT)/bunny_volume_14k.surface.ply --rho 0.30269443325815193
	$(BRINK) reconstruct data/zalesak_turn1.xyz -o $(RUN_OUT)/zalesak_turn1.svg --rho 0.01706175593
	@echo "Outputs in $(RUN_OUT)/"

test: build
	@ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)

# ASan + UBSan, stopping at the first report, in its own folder; SANITIZE_TESTS picks a ctest -R subset.
SANITIZE_FLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
SANITIZE_TESTS ?= .
sanitize: deps
	@cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPython_EXECUTABLE=$(PYTHON) \
	  -DBRINK_BUILD_BENCHMARKS=OFF -DCMAKE_CXX_FLAGS="$(SANITIZE_FLAGS)" \
	  -DCMAKE_EXE_LINKER_FLAGS="$(SANITIZE_FLAGS)" > /dev/null
	@cmake --build build-sanitize -j$(JOBS)
	@ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir build-sanitize --output-on-failure -j$(JOBS) -R '$(SANITIZE_TESTS)' -E datasets_pytest

bench: build
	scripts/bench_table1.sh $(BUILD)/bin/brink_bench
	$(BUILD)/bin/hull_bench data/bunny_volume_14k.ply 0.30269443325815193
	scripts/surfaces/bench.sh $(BUILD)/bin/surface_bench
	$(BUILD)/bin/curve_bench

datasets: deps
	@scripts/install-deps.sh --with-datasets
	datasets/make_datasets.sh $(if $(WITH_SPH),--with-sph,)

format:
	@clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD)
