# brink: `make run` installs what is missing, builds and runs the detector on the bundled frames;
# `make test` builds and runs every test. Other targets: build, build-cli, minimal (every optional part
# off), bench, bench-memory, datasets, format, lint, clean, paraview-test (the ParaView plugin in a private
# ParaView, docs/paraview.md).
BUILD ?= build
JOBS ?= $(shell nproc)
PYTHON := /usr/bin/python3
BRINK := $(BUILD)/bin/brink
RUN_OUT := $(BUILD)/run

.PHONY: all deps configure build build-cli run test minimal sanitize tsan fuzz bench bench-memory datasets format lint clean \
        paraview-test

all: build

deps:
	@scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DPython_EXECUTABLE=$(PYTHON) > /dev/null

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

# Only what `make run` runs: the CLI and the Poisson plug-in the library loads (not the tests, the
# benchmarks or the Python module), so a fresh clone gets to its first output in a fraction of the time.
build-cli: configure
	@cmake --build $(BUILD) -j$(JOBS) --target brink_cli

run: build-cli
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

# The ParaView plugin in Debian's ParaView 5.11, unpacked into a private prefix (python3-paraview
# conflicts with python3-vtk9, which the other tests need): scripts/paraview/run_tests.sh installs it,
# checks the plugin against the CLI in pvbatch, and skips only when the packages cannot be fetched.
paraview-test: configure
	@cmake --build $(BUILD) -j$(JOBS) --target brink_cli _brink
	@scripts/paraview/run_tests.sh $(BUILD)

# Every optional part off (BRINK_WITH_OPEN3D, _MPI, _HDF5, _NPZ): what a machine without Open3D, MPI,
# libhdf5 and libzip builds, in its own folder (MINIMAL_BUILD). Left-out parts must say so where they are
# asked for (the *_off tests), and everything else must pass as before. MINIMAL_TARGETS picks the
# executables to build (all when empty), MINIMAL_TESTS a ctest -R subset (.ci/run uses both; no '$' in
# it: make would expand it).
MINIMAL_BUILD ?= build-minimal
MINIMAL_TARGETS ?=
MINIMAL_TESTS ?= .
minimal: deps
	@cmake -S . -B $(MINIMAL_BUILD) -DCMAKE_BUILD_TYPE=Release -DPython_EXECUTABLE=$(PYTHON) \
	  -DBRINK_BUILD_BENCHMARKS=OFF -DBRINK_WITH_OPEN3D=OFF -DBRINK_WITH_MPI=OFF -DBRINK_WITH_HDF5=OFF \
	  -DBRINK_WITH_NPZ=OFF > /dev/null
	@cmake --build $(MINIMAL_BUILD) -j$(JOBS) $(if $(MINIMAL_TARGETS),--target $(MINIMAL_TARGETS),)
	@ctest --test-dir $(MINIMAL_BUILD) --output-on-failure -j$(JOBS) -R '$(MINIMAL_TESTS)'

# ASan + UBSan, stopping at the first report, in its own folder (SANITIZE_BUILD). -O1 -g1 (line tables,
# enough for the reports' stacks) compiles in much less time than RelWithDebInfo's -O2 -g and is what
# ASan's own documentation suggests. SANITIZE_TESTS picks a ctest -R subset, SANITIZE_TARGETS the
# executables to build for it (all when empty; each test program links the folder libraries it needs
# only, cmake/folder_library.cmake, so a subset compiles just those folders).
# allocator_may_return_null: libhdf5 mallocs sizes read from damaged files and handles null (as tests/io/data/fuzz_hdf5_cache_size.h5 did before brink
# checked local heaps); operator new, which
# brink uses, still aborts on an oversized request. Leaks inside third-party libraries are suppressed by
# cmake/sanitize/lsan.supp, each line with its reason.
# The MPI tests run with ASan's slow unwinder (fast_unwind_on_malloc=0): Open MPI's libraries have no
# frame pointers, and only full stacks let lsan.supp name the leaks that are Open MPI's. The package
# tests build programs against the instrumented library without ASan's runtime, so they do not run here.
# python_pytest loads the instrumented module _brink into the uninstrumented /usr/bin/python3, so it runs
# apart, with ASan's runtime preloaded and leak checking off (the interpreter keeps its objects at exit).
# libstdc++ is preloaded with it: python3 does not link it, and ASan's __cxa_throw interceptor, set up
# before the module loads, otherwise finds no real __cxa_throw and aborts at the first C++ exception.
# .ci/run runs the readers' and HPR's tests only (see there).
SANITIZE_BUILD ?= build-sanitize
SANITIZE_FLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
SANITIZE_OPT ?= -O1 -g1
SANITIZE_TESTS ?= .
SANITIZE_TARGETS ?=
SANITIZE_ENV := ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:allocator_may_return_null=1 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/cmake/sanitize/lsan.supp:print_suppressions=0 \
  UBSAN_OPTIONS=print_stacktrace=1
sanitize: deps
	@cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPython_EXECUTABLE=$(PYTHON) \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$(SANITIZE_OPT) -DNDEBUG" -DBRINK_BUILD_BENCHMARKS=OFF \
	  -DCMAKE_CXX_FLAGS="$(SANITIZE_FLAGS)" -DCMAKE_EXE_LINKER_FLAGS="$(SANITIZE_FLAGS)" > /dev/null
	@cmake --build $(SANITIZE_BUILD) -j$(JOBS) $(if $(SANITIZE_TARGETS),--target $(SANITIZE_TARGETS),)
	@$(SANITIZE_ENV) ctest --test-dir $(SANITIZE_BUILD) --output-on-failure -j$(JOBS) -R '$(SANITIZE_TESTS)' \
	  -E '^(datasets_pytest|python_pytest)$$' -LE '^(mpi|package)$$'
	@if ctest --test-dir $(SANITIZE_BUILD) -N -R '$(SANITIZE_TESTS)' -L '^mpi$$' | grep -q 'Total Tests: [1-9]'; then \
	  $(SANITIZE_ENV) ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:allocator_may_return_null=1:fast_unwind_on_malloc=0 \
	  ctest --test-dir $(SANITIZE_BUILD) --output-on-failure -j$(JOBS) -R '$(SANITIZE_TESTS)' -L '^mpi$$'; fi
	@if [ -z "$(SANITIZE_TARGETS)" ] && ctest --test-dir $(SANITIZE_BUILD) -N -R '^python_pytest$$' | grep -q python_pytest; then \
	  $(SANITIZE_ENV) ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:allocator_may_return_null=1 \
	  LD_PRELOAD="$$($(CXX) -print-file-name=libasan.so) $$($(CXX) -print-file-name=libstdc++.so.6)" \
	  ctest --test-dir $(SANITIZE_BUILD) --output-on-failure -R '^python_pytest$$'; fi

# ThreadSanitizer on the threaded stages' tests (clang 14 with libomp and LLVM's Archer, so OpenMP's own
# synchronisation is understood): apt-get install clang-14 libomp-14-dev. Reports go to build-tsan/reports.*
TSAN_TESTS := spatial_tests hpr_tests exact_tests sph_tests methods_tests surface_tests curve_tests
tsan:
	@cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
	  -DCMAKE_C_COMPILER=clang-14 -DPython_EXECUTABLE=$(PYTHON) -DBRINK_BUILD_BENCHMARKS=OFF \
	  -DCMAKE_CXX_FLAGS="-fsanitize=thread -fno-omit-frame-pointer" -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread \
	  -DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=thread > /dev/null
	@cmake --build build-tsan -j$(JOBS) --target $(TSAN_TESTS)
	@rm -f build-tsan/reports.*
	@set -e; for t in $(TSAN_TESTS); do BRINK_SOURCE_DIR=$(CURDIR) OMP_NUM_THREADS=2 OMP_WAIT_POLICY=passive \
	  OMP_TOOL_LIBRARIES=/usr/lib/llvm-14/lib/libarcher.so \
	  TSAN_OPTIONS="halt_on_error=0 ignore_noninstrumented_modules=1 log_path=$(CURDIR)/build-tsan/reports" \
	  build-tsan/bin/$$t --gtest_brief=1; done
	@if ls build-tsan/reports.* > /dev/null 2>&1; then grep -h SUMMARY build-tsan/reports.* | sort | uniq -c; exit 1; fi
	@echo "ThreadSanitizer: no reports"

# libFuzzer harnesses (fuzz/, clang 14, ASan + UBSan) in build-fuzz; each runs FUZZ_SECONDS on its seeds
# (fuzz/corpus/NAME, never written to: hand-made seeds, and files named by their SHA-1 that are
# earlier runs' corpora minimised with -merge=1) and a working corpus in build-fuzz/corpus/NAME. A finding stops
# the run and is left as build-fuzz/findings/NAME-crash-... (or -leak-, -timeout-, -oom-), except for
# read_hdf5 and hdf5_outside, which read libhdf5 in their own process (brink does so in a child) and run
# in fork mode: libhdf5's own crashes are left there and the run goes on; triage them by their stacks.
FUZZ_SECONDS ?= 60
FUZZERS := read_text:text read_ply:ply read_vtk:vtk read_vtkxml:vtkxml read_hdf5:- read_bgeo:bgeo read_npz:npz read_raw3f:- pickle:npz roundtrip:- detector:- vtkxml_range:vtkxml collection:collection hdf5_outside:-
fuzz:
	@cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 > /dev/null
	@cmake --build build-fuzz -j$(JOBS)
	@mkdir -p build-fuzz/findings
	@set -e; for entry in $(FUZZERS); do name=$${entry%%:*}; dict=$${entry##*:}; \
	  seeds=fuzz/corpus/$${name#read_}; mkdir -p build-fuzz/corpus/$$name; echo "== fuzz_$$name"; \
	  build-fuzz/bin/fuzz_$$name -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2048 \
	    -print_final_stats=1 -artifact_prefix=build-fuzz/findings/$$name- \
	    $$( case $$name in read_hdf5 | hdf5_outside) echo -fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1 ;; esac ) \
	    $$( [ "$$dict" = - ] || echo -dict=fuzz/dict/$$dict.dict ) build-fuzz/corpus/$$name $$seeds; done

bench: build
	scripts/bench_table1.sh $(BUILD)/bin/brink_bench
	$(BUILD)/bin/hull_bench data/bunny_volume_14k.ply 0.30269443325815193
	scripts/surfaces/bench.sh $(BUILD)/bin/surface_bench
	$(PYTHON) bench/reconstruct_speed.py --brink $(BRINK) $(RECONSTRUCT_FRAMES)
	$(BUILD)/bin/vertex_data_bench data/bunny_volume_14k.ply 0.30269443325815193 --threads 1 --repeat 7
	$(BUILD)/bin/curve_bench
	$(PYTHON) bench/pvtu_pieces.py $(BRINK)
	$(PYTHON) bench/linear_in_size.py $(BRINK)
	@if [ -d $(BUILD)/python/brink ]; then PYTHONPATH=$(BUILD)/python $(PYTHON) bench/python_overhead.py; fi

# Peak memory and time per particle of brink detect at 1.9M and 20M particles (HPR and exact), and the
# largest frame this machine's memory holds (docs/performance.md); about 1 GB of temporary files.
bench-memory: build
	$(PYTHON) scripts/memory_bench.py --brink $(BRINK) --stages

datasets: deps
	@scripts/install-deps.sh --with-datasets
	datasets/make_datasets.sh $(if $(WITH_SPH),--with-sph,)

format:
	@clang-format-14 -i $$(git ls-files '*.cpp' '*.hpp' '*.h')

# The habits CI holds the code to: every file as clang-format writes it, and clang-tidy's small check
# set (.clang-tidy: bugs a compiler does not warn of; warnings are errors) over src/, the library and
# the CLI, from the build's compile_commands.json. Its log: $(BUILD)/clang-tidy.log.
lint: configure
	@scripts/check_format.sh
	@run-clang-tidy-14 -p $(BUILD) -j$(JOBS) -quiet '$(CURDIR)/src/' > $(BUILD)/clang-tidy.log 2>&1 || \
	  { sed 's/\x1b\[[0-9;]*m//g' $(BUILD)/clang-tidy.log | grep -E -A4 '(error|warning): '; echo "clang-tidy: findings above ($(BUILD)/clang-tidy.log)"; exit 1; }
	@echo "clang-tidy: $$(grep -c '^clang-tidy' $(BUILD)/clang-tidy.log) files of src/, no findings (.clang-tidy)"

clean:
	rm -rf $(BUILD)
