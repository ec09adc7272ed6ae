# The normal modes of the demo's loaded packing (gr-modes): the density of
# states, the participation ratio of every mode, the shapes of the four
# lowest modes above zero, drawn as arrows at the grains, and beside
# gr-softspots' map of the same loaded state (the same p) where its
# localised low-frequency modes lie.
MODES_DIR ?= out/modes
# The soft spots need a drive: a short sweep of the loaded state around the
# peak its linear response predicts (gr-drive --omega auto), at the demo's A.
MODES_A ?= $(DEMO_A)
MODES_SWEEP ?= auto:9
# The low-frequency end of the spectrum: the lowest N/5 modes above zero
# (about a tenth of the 2N translations); of these the MODES_LOCALISED with
# the lowest participation ratio are the localised modes drawn.
MODES_LOW = $(shell echo $$(( $(DEMO_N) / 5 > 4 ? $(DEMO_N) / 5 : 4 )))
MODES_LOCALISED ?= 5

$(MODES_DIR)/modes.tsv: $(DEMO_DIR)/loaded.h5 $(call tool_code,gr-modes)
	@mkdir -p $(@D)
	$(BIN)/gr-modes -q $< --dos $(MODES_DIR)/dos.tsv --shapes $(MODES_DIR)/shapes.tsv --shape-count $(MODES_LOW) -o $@

$(MODES_DIR)/sweep.h5: $(DEMO_DIR)/loaded.h5 $(call tool_code,gr-drive) $(call tracked,$(MODES_DIR),MODES_A MODES_SWEEP)
	@mkdir -p $(@D)
	$(RUN) $(BIN)/gr-drive --progress $(PROGRESS) --resume -A $(MODES_A) --omega $(MODES_SWEEP) $< -o $@

# At the swept frequency of the largest eta (gr-softspots' default).
$(MODES_DIR)/spots.tsv: $(MODES_DIR)/sweep.h5 $(call tool_code,gr-softspots)
	$(BIN)/gr-softspots -q $< --map $(MODES_DIR)/softmap.tsv -o $@

# Per grain, the sum over the localised modes of its share of each mode's
# kinetic energy, m_i |u_i|^2 / sum_j m_j |u_j|^2 (m = diameter^2; each mode's
# shares sum to 1). The table carries the history of its inputs, a line of
# its own and the units, as the tools' tables do.
$(MODES_DIR)/localised.tsv: $(MODES_DIR)/modes.tsv $(call tracked,$(MODES_DIR),MODES_LOCALISED)
	$(TSV_AWK) -v keep=$(MODES_LOCALISED) ' \
	  FILENAME == ARGV[1] && comment && !/^# units:/ { print } \
	  FILENAME == ARGV[1] && header { printf "# pipelines/modes.mk: %s, each grain%cs share of the kinetic energy of the MODES_LOCALISED=%d modes of lowest participation ratio in %s\n", "$@", 39, keep, ARGV[2] } \
	  FILENAME == ARGV[1] && data { pr[v("mode")] = v("participation"); next } \
	  FILENAME == ARGV[2] && data { k = v("mode"); if (!(k in w)) { order[++n] = k; w[k] = v("omega") } \
	    i = v("i"); x[i] = v("x"); y[i] = v("y"); d[i] = v("diameter"); \
	    e = d[i] * d[i] * (v("dx") ^ 2 + v("dy") ^ 2); u[k, i] = e; tot[k] += e; if (i + 1 > g) g = i + 1 } \
	  END { for (a = 1; a <= keep && a <= n; a++) { best = 0; \
	          for (b = 1; b <= n; b++) if (!(order[b] in chosen) && (!best || pr[order[b]] < pr[best])) best = order[b]; \
	          chosen[best]; printf "# localised mode %s: omega %.5g, participation ratio %.3g\n", best, w[best], pr[best] } \
	        table_start("i [1] x [a0] y [a0] diameter [a0] share [1]"); \
	        for (i = 0; i < g; i++) { s = 0; for (k in chosen) s += u[k, i] / tot[k]; \
	          print sprintf("%d", i), sprintf("%.6g", x[i]), sprintf("%.6g", y[i]), sprintf("%.6g", d[i]), sprintf("%.6g", s) } }' \
	  $< $(MODES_DIR)/shapes.tsv > $@.part && mv -f $@.part $@

$(MODES_DIR)/modes.png: $(PIPELINES)/modes.gp $(PIPELINES)/style.gp $(MODES_DIR)/modes.tsv $(MODES_DIR)/spots.tsv $(MODES_DIR)/localised.tsv
	gnuplot -e "dir='$(MODES_DIR)'; out='$(MODES_DIR)/modes.part'; p='$(DEMO_P)'; n='$(DEMO_N)'; A='$(MODES_A)'; tsv='$(TSV_AWK)'" $(PIPELINES)/modes.gp
	mv -f $(MODES_DIR)/modes.part.pdf $(MODES_DIR)/modes.pdf && mv -f $(MODES_DIR)/modes.part.png $@

.PHONY: modes
modes: $(MODES_DIR)/modes.png
	@echo "figure: $(MODES_DIR)/modes.png"
