# gr-tools: build, tests, man pages, install and the studies (pipelines/*.mk).
# `make demo` is the main job, `make check` runs the tests (plain and under
# the sanitizers). On Debian both install the packages they need (`make
# deps`), but only when a library or test tool is missing; NO_DEPS=1 never
# does (a cluster with modules).

CXX ?= g++
CXXFLAGS ?= -O2 -g
# -fno-math-errno lets sqrt be one instruction; -fopenmp splits the per-step
# loops of large packings over threads (lib/engine/parallel.hpp). No -ffast-math, no
# -march: the numbers must not depend on the machine or the thread count (hot
# loops get AVX-512 and AVX2 clones, chosen at run time, with the same IEEE
# results; -ffp-contract=off keeps the AVX-512 clone from fusing a multiply
# and an add, which rounds once where the others round twice).
override CXXFLAGS += -std=c++17 -Wall -Wextra -Werror -MMD -MP -fno-math-errno -ffp-contract=off -fopenmp
# On x86-64, no jump may cross or end on a 32-byte boundary (the assembler
# pads before it): Intel's JCC erratum fix keeps such jumps out of the
# decoded-instruction cache, and whether a hot loop's jump lands there
# depends on where the linker happens to put it. Without the padding the
# same objects linked another way (HDF5 from its archive) ran the force
# loop slower (bench/engine shows it). Padding only: the instructions, and
# so the results, are the same.
ifeq ($(shell uname -m),x86_64)
  override CXXFLAGS += -Wa,-mbranches-within-32B-boundaries
endif
# The libraries' flags from pkg-config (hdf5, fftw3, gsl; eigen3), or
# Debian's paths where pkg-config does not know them. Set LIB_CPPFLAGS and
# LIB_LDLIBS to give them by hand (say from a module's HDF5_DIR).
PKG_CONFIG ?= pkg-config
ifeq ($(origin LIB_CPPFLAGS)$(origin LIB_LDLIBS),undefinedundefined)
  ifeq ($(shell $(PKG_CONFIG) --exists hdf5 fftw3 gsl 2>/dev/null && echo yes),yes)
    LIB_CPPFLAGS := $(shell $(PKG_CONFIG) --cflags hdf5 fftw3 gsl) \
                    $(shell $(PKG_CONFIG) --cflags eigen3 2>/dev/null || echo -I/usr/include/eigen3)
    # The high-level library (in-memory file images) sits beside libhdf5.
    # HDF5 is linked from its archives where they are there (Debian's
    # libhdf5-dev has them): the shared libhdf5 needs libcurl and libcrypto,
    # which load some 30 libraries more, for remote files the tools never
    # open, a fixed cost of every tool's start (bench/engine's gr-drive line).
    # HDF5_STATIC= links the shared library, as the sanitized and fuzz
    # builds do (tests/lsan.supp names it).
    HDF5_STATIC ?= $(if $(SANITIZE),,yes)
    HDF5_LIBDIR := $(patsubst -L%,%,$(filter -L%,$(shell $(PKG_CONFIG) --libs hdf5)))
    HDF5_SHARED := $(patsubst -lhdf5,-lhdf5_hl -lhdf5,$(shell $(PKG_CONFIG) --libs hdf5))
    HDF5_ARCHIVES := -L$(HDF5_LIBDIR) -Wl,-Bstatic -lhdf5_hl -lhdf5 -Wl,-Bdynamic -lsz -lz -ldl
    HDF5_LDLIBS := $(if $(and $(HDF5_STATIC),$(wildcard $(HDF5_LIBDIR)/libhdf5.a),$(wildcard $(HDF5_LIBDIR)/libhdf5_hl.a)),\
                     $(HDF5_ARCHIVES),$(HDF5_SHARED))
    LIB_LDLIBS := $(HDF5_LDLIBS) $(shell $(PKG_CONFIG) --libs fftw3 gsl)
    SHARED_LDLIBS := $(HDF5_SHARED) $(shell $(PKG_CONFIG) --libs fftw3 gsl)
  else
    LIB_CPPFLAGS = -I/usr/include/hdf5/serial -I/usr/include/eigen3
    LIB_LDLIBS = -lhdf5_serial_hl -lhdf5_serial -lgsl -lgslcblas -lfftw3
  endif
endif
override CPPFLAGS += -Ilib $(LIB_CPPFLAGS)
LDLIBS = $(LIB_LDLIBS) -lboost_program_options -lm

DEBIAN_PACKAGES = g++ make libeigen3-dev libfftw3-dev libgsl-dev libhdf5-dev \
  libboost-program-options-dev bats bats-support bats-assert gnuplot-nox hdf5-tools python3-pandas man-db \
  clang libclang-rt-14-dev libspectra-dev python3-meshio python3-h5py python3-ase lammps

# SANITIZE=1 builds everything with AddressSanitizer and
# UndefinedBehaviorSanitizer into build/san (tools in build/san/bin), and
# `make test SANITIZE=1` runs the tests on those tools.
ifeq ($(SANITIZE),1)
  BUILD = build/san
  BIN = build/san/bin
  SANITIZER_FLAGS = -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
  override CXXFLAGS += $(SANITIZER_FLAGS)
else ifneq ($(CLONE),)
  # CLONE=avx512f|avx2|default builds the per-step loops for that instruction
  # set alone (lib/engine/clones.hpp) into build/clone-NAME; bench/clones
  # checks that each gives the same records.
  BUILD = build/clone-$(CLONE)
  BIN = build/clone-$(CLONE)/bin
  override CPPFLAGS += $(if $(filter default,$(CLONE)),-DGR_NO_CLONES,-DGR_ONLY_TARGET=$(CLONE))
else
  BUILD = build
  BIN = bin
endif

TOOLS = gr-pack gr-load gr-drive gr-spectrum gr-fit gr-contacts gr-softspots gr-modes gr-ensemble gr-export gr-track gr-nrus gr-recover
BINS = $(TOOLS:%=$(BIN)/%)
LIB_OBJ = $(patsubst lib/%.cpp,$(BUILD)/lib/%.o,$(wildcard lib/*/*.cpp))
PROBE = $(BUILD)/tests/gr-probe
DEPS_OK = build/.deps-ok

.PHONY: all deps test check fuzz man completion demo clean help
.DELETE_ON_ERROR:
# A pipe in a recipe fails when any of its commands does.
SHELL = /bin/bash
.SHELLFLAGS = -o pipefail -c
.SECONDARY:

# The tools, and gr-probe, the tests' helper: a bats file then runs on a
# plain make.
all: $(BINS) $(PROBE)

# Installs what is missing (as root, on Debian); quick when nothing is.
deps:
	@missing=""; \
	for p in $(DEBIAN_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "make deps: installing$$missing"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing >/dev/null; \
	fi
	@mkdir -p build && touch $(DEPS_OK)

# The libraries are there when a program using each compiles and links;
# make deps runs only when not (and never with NO_DEPS=1).
LIBRARY_CHECK = '\#include <hdf5_hl.h>\n\#include <fftw3.h>\n\#include <gsl/gsl_version.h>\n\#include <boost/program_options.hpp>\nint main() { H5open(); fftw_cleanup(); return gsl_version[0] == 0; }\n'
$(DEPS_OK):
	@mkdir -p build
	@if [ -z "$(NO_DEPS)" ] && ! printf $(LIBRARY_CHECK) | $(CXX) $(CPPFLAGS) -x c++ - -o build/.library-check $(LDLIBS) 2>/dev/null; then \
	  echo "make: a library is missing; installing the Debian packages (NO_DEPS=1 skips this)"; \
	  $(MAKE) --no-print-directory deps; fi
	@rm -f build/.library-check; touch $@

# The tests' tools (bats, gnuplot, h5dump, man, pandas; meshio, h5py, ASE and
# LAMMPS, the independent readers of tests/exchange.bats), checked the same way.
TEST_DEPS_OK = build/.test-deps-ok
$(TEST_DEPS_OK): | $(DEPS_OK)
	@if [ -z "$(NO_DEPS)" ] && ! { command -v bats && command -v gnuplot && command -v h5dump && command -v man && \
	    /usr/bin/python3 -c 'import pandas, meshio, h5py, ase' && command -v lmp && \
	    [ -e /usr/lib/bats/bats-assert/load.bash ]; } > /dev/null 2>&1; then \
	  $(MAKE) --no-print-directory deps; fi
	@touch $@

# The commit the tools are built from, for --version and the history lines;
# build/commit.h is rewritten, as make starts, only when the commit (or its
# dirty mark) changes: no rule that always runs, so `make -n` of an
# unchanged study plans nothing.
COMMIT_LINE := \#define GR_COMMIT "$(shell git describe --always --dirty 2>/dev/null || echo "none: not built from a git checkout")"
ifneq ($(file <build/commit.h),$(COMMIT_LINE))
  $(shell mkdir -p build)$(file >build/commit.h,$(COMMIT_LINE))
endif
$(BUILD)/lib/base/version.o: build/commit.h
$(BUILD)/lib/base/version.o: override CPPFLAGS += -Ibuild

$(BUILD)/lib/%.o: lib/%.cpp | $(DEPS_OK)
	@mkdir -p $(@D)
	$(CXX) $(CPPFLAGS) $(CXXFLAGS) -c $< -o $@

# The per-step loops: -O3 runs the loop vectoriser, and -fno-trapping-math
# lets it treat a compare as data (neither changes a result).
HOT_OBJ = $(BUILD)/lib/engine/forces.o $(BUILD)/lib/engine/integrator.o $(BUILD)/lib/engine/minimise.o
$(HOT_OBJ): override CXXFLAGS += -O3 -fno-trapping-math

# GCC 12 sees uninitialised values inside Eigen's dense and sparse products
# (a false positive); only for the units that use them.
EIGEN_OBJ = $(BUILD)/lib/linear/linearise.o $(BUILD)/lib/linear/modes.o $(BUILD)/lib/linear/response.o $(BUILD)/lib/linear/symmetric_ldlt.o $(BUILD)/tests/probe.o
$(EIGEN_OBJ): override CXXFLAGS += -Wno-maybe-uninitialized

$(BUILD)/tools/%.o: tools/%.cpp | $(DEPS_OK)
	@mkdir -p $(@D)
	$(CXX) $(CPPFLAGS) $(CXXFLAGS) -c $< -o $@

$(BUILD)/tests/%.o: tests/%.cpp | $(DEPS_OK)
	@mkdir -p $(@D)
	$(CXX) $(CPPFLAGS) $(CXXFLAGS) -c $< -o $@

$(BUILD)/libgr.a: $(LIB_OBJ)
	rm -f $@ && $(AR) rcs $@ $^

# The link map names the members of libgr.a a tool contains: they become the
# prerequisites of its code stamp (below), in TOOL_CODE/TOOL.d.
TOOL_CODE = $(BUILD)/code
$(BIN)/%: $(BUILD)/tools/%.o $(BUILD)/libgr.a
	@mkdir -p $(@D) $(TOOL_CODE)
	$(CXX) $(CXXFLAGS) $^ $(LDLIBS) -Wl,-Map,$(TOOL_CODE)/$*.map -o $@
	@{ printf '%s:' $(TOOL_CODE)/$*; sed -n 's|^$(BUILD)/libgr\.a(\([a-z_0-9]*\.o\)).*|/\1|p' $(TOOL_CODE)/$*.map | \
	  grep -v '^/version\.o$$' | sort -u | grep -F -f - <(printf '%s\n' $(LIB_OBJ)) | sed 's|^| |' | tr -d '\n'; echo; } \
	  > $(TOOL_CODE)/$*.d && rm -f $(TOOL_CODE)/$*.map

# A tool's code, for the studies (pipelines/study.mk tool_code): its object
# and the library objects it links, without version.o, whose commit changes
# at every commit; so a change to code a tool does not contain (gr-ensemble's,
# for gr-drive) reruns none of its results.
$(TOOL_CODE)/%: $(BUILD)/tools/%.o | $(BIN)/%
	@mkdir -p $(@D) && touch $@

$(PROBE): $(BUILD)/tests/probe.o $(BUILD)/libgr.a
	$(CXX) $(CXXFLAGS) $^ $(LDLIBS) -o $@

# The tests find the tools through GR_BIN and pass GR_MAKEFLAGS to the
# studies they run, so that SANITIZE=1 tests the sanitized tools throughout.
test: $(BINS) $(PROBE) | $(TEST_DEPS_OK)
	GR_BIN=$(CURDIR)/$(BIN) GR_PROBE_DIR=$(CURDIR)/$(BUILD)/tests GR_MAKEFLAGS="$(if $(SANITIZE),SANITIZE=$(SANITIZE))" \
	  ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 UBSAN_OPTIONS=print_stacktrace=1 \
	  bats --tap tests

# What CI runs (the README's test command): the tests, then the same tests
# on the sanitized build (tests marked plain_pass_only, the studies, the fuzz
# smoke test and the long integrations, run in the first only).
# (Each build on all cores first; the tests themselves run one at a time.)
check:
	$(MAKE) --no-print-directory -j$(shell nproc) all build/tests/gr-probe
	$(MAKE) --no-print-directory test
	$(MAKE) --no-print-directory -j$(shell nproc) all build/san/tests/gr-probe SANITIZE=1
	$(MAKE) --no-print-directory test SANITIZE=1

# libFuzzer harnesses over the readers of states, records and tables
# (tests/fuzz/readers.cpp; bench/fuzz runs them), built with clang and the
# sanitizers, and their seed corpora, made by the tools.
FUZZ_READERS = state record table
FUZZ_LIB = io/h5file base/byte_stream model/state io/state_io model/state_check model/drive_record io/record table/tsv \
  model/contact_law model/contact_history model/hertz_law model/friction_law
# (UBSan's vptr check is left out: with ASan, clang 14 then corrupted a
# reference on the stack when an error was thrown after a failed HDF5 call,
# in the fuzz builds only; neither sanitizer alone did.)
FUZZ_FLAGS = -g -O1 -std=c++17 -fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined
fuzz: $(FUZZ_READERS:%=build/fuzz/fuzz-%) $(FUZZ_READERS:%=build/fuzz/seeds-%/.made)
build/fuzz/lib/%.o: lib/%.cpp | $(DEPS_OK)
	@mkdir -p $(@D)
	clang++ $(CPPFLAGS) $(FUZZ_FLAGS) -fsanitize=fuzzer-no-link -c $< -o $@
build/fuzz/fuzz-%: tests/fuzz/readers.cpp $(FUZZ_LIB:%=build/fuzz/lib/%.o)
	clang++ $(CPPFLAGS) $(FUZZ_FLAGS) -fsanitize=fuzzer -DGR_FUZZ_$(shell echo $* | tr a-z A-Z) $^ \
	  $(or $(SHARED_LDLIBS),$(LIB_LDLIBS)) -o $@
build/fuzz/seeds-state/.made: bin/gr-pack bin/gr-load
	@mkdir -p $(@D)
	bin/gr-pack -q -n 12 --seed 2 -o $(@D)/packed.h5
	bin/gr-load -q $(@D)/packed.h5 -o $(@D)/loaded.h5
	bin/gr-load -q --friction 0.3 $(@D)/packed.h5 -o $(@D)/friction.h5
	touch $@
build/fuzz/seeds-record/.made: build/fuzz/seeds-state/.made bin/gr-drive
	@mkdir -p $(@D)
	bin/gr-drive -q --omega 0.2,0.3 --cycles 2 --transient 1 --samples 8 build/fuzz/seeds-state/loaded.h5 -o $(@D)/sweep.h5
	touch $@
build/fuzz/seeds-table/.made: build/fuzz/seeds-record/.made bin/gr-spectrum bin/gr-contacts
	@mkdir -p $(@D)
	bin/gr-spectrum -q build/fuzz/seeds-record/sweep.h5 -o $(@D)/eta.tsv
	bin/gr-contacts -q build/fuzz/seeds-state/loaded.h5 -o $(@D)/grains.tsv
	touch $@

# The man pages of section 1 are generated from the option tables; a test
# fails when the committed ones differ from what the tools print.
man: $(BINS)
	@for t in $(TOOLS); do bin/$$t --man > man/$$t.1; done

# The bash completions, generated from the option tables likewise (and tested).
completion: $(BINS)
	@mkdir -p completions
	@for t in $(TOOLS); do bin/$$t --completion bash > completions/$$t; done

clean:
	rm -rf build bin

# make install PREFIX=/usr/local DESTDIR=: the tools, man pages (1 and 5),
# bash completions, and under share/gr-tools the pipelines, gnuplot scripts
# and a Makefile that runs the studies from any directory (README).
PREFIX ?= /usr/local
bindir = $(PREFIX)/bin
mandir = $(PREFIX)/share/man
completiondir = $(PREFIX)/share/bash-completion/completions
sharedir = $(PREFIX)/share/gr-tools
SHARE_DATA = $(wildcard pipelines/*.mk pipelines/*.gp) pipelines/tsv.awk
SHARE_SCRIPTS = pipelines/tsv-awk pipelines/check-trends pipelines/slurm-study
MAN1 = $(wildcard man/*.1)
MAN5 = $(wildcard man/*.5)
MAN7 = $(wildcard man/*.7)
.PHONY: install uninstall
install: $(BINS)
	install -d $(DESTDIR)$(bindir) $(DESTDIR)$(mandir)/man1 $(DESTDIR)$(mandir)/man5 $(DESTDIR)$(mandir)/man7 $(DESTDIR)$(completiondir) \
	  $(DESTDIR)$(sharedir)/pipelines $(DESTDIR)$(sharedir)/examples
	install -m 755 $(BINS) $(DESTDIR)$(bindir)
	install -m 644 $(MAN1) $(DESTDIR)$(mandir)/man1
	install -m 644 $(MAN5) $(DESTDIR)$(mandir)/man5
	install -m 644 $(MAN7) $(DESTDIR)$(mandir)/man7
	install -m 644 $(TOOLS:%=completions/%) $(DESTDIR)$(completiondir)
	install -m 644 $(SHARE_DATA) $(DESTDIR)$(sharedir)/pipelines
	install -m 755 $(SHARE_SCRIPTS) $(DESTDIR)$(sharedir)/pipelines
	install -m 644 pipelines/installed.make $(DESTDIR)$(sharedir)/Makefile
	install -m 755 examples/smooth-eta $(DESTDIR)$(sharedir)/examples
	install -m 644 examples/README.md $(DESTDIR)$(sharedir)/examples

uninstall:
	rm -f $(TOOLS:%=$(DESTDIR)$(bindir)/%) $(MAN1:man/%=$(DESTDIR)$(mandir)/man1/%) \
	  $(MAN5:man/%=$(DESTDIR)$(mandir)/man5/%) $(MAN7:man/%=$(DESTDIR)$(mandir)/man7/%) $(TOOLS:%=$(DESTDIR)$(completiondir)/%)
	rm -rf $(DESTDIR)$(sharedir)

# make help: what this Makefile builds, then the studies (pipelines/help.mk).
define BUILD_HELP
Build, test, install (this source tree):
  make all (or make) -j2  the tools in bin/, and build/tests/gr-probe for the tests
  make test               the bats tests on the plain build (about 9 minutes; bats tests/FILE.bats for one)
  make check              CI: make test, then again on tools built with the sanitizers (SANITIZE=1)
  make man completion     the man pages of section 1 and the bash completions, from the option tables
  make install            PREFIX=/usr/local, DESTDIR=... to stage; make uninstall removes it
  make fuzz               the readers' libFuzzer harnesses and seeds (bench/fuzz SECONDS runs them)
  make deps               the Debian packages the build and tests need (as root); NO_DEPS=1 never installs
  make clean              removes build/ and bin/
  make help               this
endef

# Presets and the shared data flow first, then the studies; they run the
# tools of BIN and the scripts of PIPELINES (installed: share/gr-tools/Makefile).
PIPELINES = pipelines
include pipelines/presets.mk pipelines/study.mk
include $(filter-out pipelines/presets.mk pipelines/study.mk,$(wildcard pipelines/*.mk))

-include $(LIB_OBJ:.o=.d) $(TOOLS:%=$(BUILD)/tools/%.d) $(BUILD)/tests/probe.d $(TOOLS:%=$(TOOL_CODE)/%.d)
