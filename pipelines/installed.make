# The studies with the installed tools, installed as PREFIX/share/gr-tools/Makefile
# by `make install`. From any directory:
#   make -f PREFIX/share/gr-tools/Makefile figure2 PRESET=quick -j2
# writes out/quick/figure2/ there (STUDY=DIR to choose); `demo`, figure4 to
# figure7, RUN, PROGRESS, FILTER_ETA and FIT_PEAK as in the source tree (README).
GR_SHARE := $(patsubst %/,%,$(dir $(lastword $(MAKEFILE_LIST))))
PIPELINES = $(GR_SHARE)/pipelines
BIN ?= $(GR_SHARE)/../../bin

.DEFAULT_GOAL = demo
.DELETE_ON_ERROR:
SHELL = /bin/bash
.SHELLFLAGS = -o pipefail -c
.SECONDARY:

include $(PIPELINES)/presets.mk $(PIPELINES)/study.mk
include $(filter-out $(PIPELINES)/presets.mk $(PIPELINES)/study.mk,$(wildcard $(PIPELINES)/*.mk))
