# gr-tools: build, tests, man pages and the studies (pipelines/*.mk).
# `make demo` is the main job, `make test` runs the tests; both install the
# Debian packages they need first (`make deps`).

CXX ?= g++
CXXFLAGS ?= -O2 -g
# -fno-math-errno lets sqrt be one instruction; -fopenmp splits the per-step
# loops of large packings over threads (lib/parallel.hpp). No -ffast-math, no
# -march: the numbers must not depend on the machine or the thread count (hot
# loops get an AVX2 clone, chosen at run time, with the same IEEE results).
override CXXFLAGS += -std=c++17 -Wall -Wextra -Werror -MMD -MP -fno-math-errno -fopenmp
override CPPFLAGS += -Ilib -I/usr/include/hdf5/serial -I/usr/include/eigen3
LDLIBS = -lhdf5_serial_hl -lhdf5_serial -lboost_program_options -lgsl -lgslcblas -lfftw3 -lm

DEBIAN_PACKAGES = g++ make libeigen3-dev libfftw3-dev libgsl-dev libhdf5-dev \
  libboost-program-options-dev bats bats-support bats-assert gnuplot-nox hdf5-tools \
  libspectra-dev

TOOLS = gr-pack gr-load gr-drive gr-spectrum gr-fit gr-contacts gr-softspots gr-modes
BINS = $(TOOLS:%=bin/%)
LIB_OBJ = $(patsubst lib/%.cpp,build/lib/%.o,$(wildcard lib/*.cpp))
PROBE = build/tests/gr-probe
DEPS_OK = build/.deps-ok

.PHONY: all deps test man demo clean
.DELETE_ON_ERROR:
# A pipe in a recipe fails when any of its commands does.
SHELL = /bin/bash
.SHELLFLAGS = -o pipefail -c
.SECONDARY:

all: $(BINS)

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

$(DEPS_OK):
	@$(MAKE) --no-print-directory deps

build/lib/%.o: lib/%.cpp | $(DEPS_OK)
	@mkdir -p $(@D)
	$(CXX) $(CPPFLAGS) $(CXXFLAGS) -c $< -o $@

# The per-step loops: -O3 runs the loop vectoriser, and -fno-trapping-math
# lets it treat a compare as data (neither changes a result).
HOT_OBJ = build/lib/forces.o build/lib/integrator.o
$(HOT_OBJ): override CXXFLAGS += -O3 -fno-trapping-math

# GCC 12 sees uninitialised values inside Eigen's dense and sparse products
# (a false positive); only for the units that use them.
EIGEN_OBJ = build/lib/linearise.o build/lib/modes.o build/lib/response.o build/lib/symmetric_ldlt.o build/tests/probe.o
$(EIGEN_OBJ): override CXXFLAGS += -Wno-maybe-uninitialized

build/tools/%.o: tools/%.cpp | $(DEPS_OK)
	@mkdir -p $(@D)
	$(CXX) $(CPPFLAGS) $(CXXFLAGS) -c $< -o $@

build/tests/%.o: tests/%.cpp | $(DEPS_OK)
	@mkdir -p $(@D)
	$(CXX) $(CPPFLAGS) $(CXXFLAGS) -c $< -o $@

build/libgr.a: $(LIB_OBJ)
	rm -f $@ && $(AR) rcs $@ $^

bin/%: build/tools/%.o build/libgr.a
	@mkdir -p $(@D)
	$(CXX) $(CXXFLAGS) $^ $(LDLIBS) -o $@

$(PROBE): build/tests/probe.o build/libgr.a
	$(CXX) $(CXXFLAGS) $^ $(LDLIBS) -o $@

test: $(BINS) $(PROBE)
	bats --tap tests

# The man pages of section 1 are generated from the option tables; a test
# fails when the committed ones differ from what the tools print.
man: $(BINS)
	@for t in $(TOOLS); do bin/$$t --man > man/$$t.1; done

clean:
	rm -rf build bin

# Presets and the shared data flow first, then the studies.
include pipelines/presets.mk pipelines/study.mk
include $(filter-out pipelines/presets.mk pipelines/study.mk,$(wildcard pipelines/*.mk))

-include $(LIB_OBJ:.o=.d) $(TOOLS:%=build/tools/%.d) build/tests/probe.d
