# The demo (the README's main job): pack, load, sweep one compressional
# amplitude across the resonance, fit the peak, draw eta(omega).
# Every simulation runs through $(RUN) (empty by default: a batch scheduler's
# launcher goes there). Override DEMO_* to change the study; PROGRESS
# (auto, always or never: study.mk) is passed to the long runs. Each DEMO_*
# is tracked (study.mk's parameter files): a change remakes what it enters.

DEMO_DIR   ?= out/demo
DEMO_N     ?= 700
DEMO_SEED  ?= 1
DEMO_P     ?= 0.005
DEMO_A     ?= 0.025
DEMO_OMEGA ?= 0.010:0.040:31
# How omega_0 is read off the sweep (gr-fit(1), READOUTS).
DEMO_READOUT ?= max
RUN        ?=

$(DEMO_DIR)/packed.h5: $(call tool_code,gr-pack) $(call tracked,$(DEMO_DIR),DEMO_N DEMO_SEED)
	@mkdir -p $(@D)
	$(RUN) $(BIN)/gr-pack --progress $(PROGRESS) -n $(DEMO_N) --seed $(DEMO_SEED) --report $(DEMO_DIR)/packed.tsv -o $@

$(DEMO_DIR)/loaded.h5: $(DEMO_DIR)/packed.h5 $(call tool_code,gr-load) $(call tracked,$(DEMO_DIR),DEMO_P)
	$(RUN) $(BIN)/gr-load --progress $(PROGRESS) -p $(DEMO_P) --report $(DEMO_DIR)/loaded.tsv $< -o $@

$(DEMO_DIR)/sweep.h5: $(DEMO_DIR)/loaded.h5 $(call tool_code,gr-drive) $(call tracked,$(DEMO_DIR),DEMO_A DEMO_OMEGA)
	$(RUN) $(BIN)/gr-drive --progress $(PROGRESS) --resume -A $(DEMO_A) --omega $(DEMO_OMEGA) $< -o $@

$(DEMO_DIR)/eta.tsv: $(DEMO_DIR)/sweep.h5 $(call tool_code,gr-spectrum)
	$(BIN)/gr-spectrum $< -o $@

$(DEMO_DIR)/contacts.tsv: $(DEMO_DIR)/sweep.h5 $(call tool_code,gr-contacts)
	$(BIN)/gr-contacts $< -o $@

$(DEMO_DIR)/peak.tsv: $(DEMO_DIR)/eta.tsv $(call tool_code,gr-fit) $(call tracked,$(DEMO_DIR),DEMO_READOUT)
	$(BIN)/gr-fit --peak --readout $(DEMO_READOUT) $< --curve $(DEMO_DIR)/curve.tsv -o $@

# The linear response of the same loaded state (gr-modes --response), the
# A -> 0 limit of the sweep, and its peak; at four times the sweep's
# frequencies when DEMO_OMEGA is LO:HI:N[:log], else at the same.
DEMO_LINEAR_OMEGA ?= $(shell echo '$(DEMO_OMEGA)' | awk -F: -v OFS=: 'NF >= 3 { $$3 = 4 * ($$3 - 1) + 1 } 1')

$(DEMO_DIR)/linear-eta.tsv: $(DEMO_DIR)/loaded.h5 $(call tool_code,gr-modes) $(call tracked,$(DEMO_DIR),DEMO_LINEAR_OMEGA)
	$(BIN)/gr-modes -q --response --omega $(DEMO_LINEAR_OMEGA) $< -o $@

$(DEMO_DIR)/linear-peak.tsv: $(DEMO_DIR)/linear-eta.tsv $(call tool_code,gr-fit) $(call tracked,$(DEMO_DIR),DEMO_READOUT)
	$(BIN)/gr-fit --peak --readout $(DEMO_READOUT) --no-fit nan $< -o $@

# The figure as PNG and PDF, both renamed into place once both are drawn.
$(DEMO_DIR)/eta.png $(DEMO_DIR)/eta.pdf &: $(PIPELINES)/demo.gp $(PIPELINES)/style.gp $(PIPELINES)/tsv.awk $(DEMO_DIR)/eta.tsv \
  $(DEMO_DIR)/peak.tsv $(DEMO_DIR)/contacts.tsv $(DEMO_DIR)/linear-eta.tsv $(DEMO_DIR)/linear-peak.tsv
	gnuplot -e "dir='$(DEMO_DIR)'; out='$(DEMO_DIR)/eta.part'; A='$(DEMO_A)'; p='$(DEMO_P)'; n='$(DEMO_N)'; readout='$(DEMO_READOUT)'; tsv='$(TSV_AWK)'" $(PIPELINES)/demo.gp
	mv -f $(DEMO_DIR)/eta.part.pdf $(DEMO_DIR)/eta.pdf && mv -f $(DEMO_DIR)/eta.part.png $(DEMO_DIR)/eta.png

# The values with their errors by the figures' rule (pm of pipelines/tsv.awk).
demo: $(DEMO_DIR)/eta.png $(DEMO_DIR)/eta.pdf
	@$(TSV_AWK) 'data { printf "omega_0 = %s (Q = %.3g) at p = $(DEMO_P), A = $(DEMO_A), N = $(DEMO_N); figure: $(DEMO_DIR)/eta.png, .pdf\n", pm(v("omega0"), v("omega0_err"), " +- "), v("Q") }' $(DEMO_DIR)/peak.tsv
	@$(TSV_AWK) 'data { printf "linear response (A -> 0, gr-modes --response): omega_0 = %s (Q = %.3g)\n", pm(v("omega0"), v("omega0_err"), " +- "), v("Q") }' $(DEMO_DIR)/linear-peak.tsv
