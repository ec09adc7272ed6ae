# Figure 7 of the paper: maps of the grains' largest displacements at omega_0,
# p = 0.005, for several A, with the soft spots (gr-softspots). One absolute
# threshold for every A (figure7_THRESHOLD), so that the counts compare: a
# threshold relative to each map would rise with the map.
$(eval $(call study_rules,figure7,compress))
figure7_DIR = $(STUDY)/figure7

$(figure7_DIR)/spots-%.tsv $(figure7_DIR)/map-%.tsv &: $$(call sweep_of,figure7,compress,$$*) $(figure7_DIR)/peak-%.tsv $(call tool_code,gr-softspots) \
  $(call tracked,$(figure7_DIR),$(figure7_SELECT) figure7_THRESHOLD)
	if $(call peak_fitted,$(figure7_DIR)/peak-$*.tsv); then sel="--peak $(figure7_DIR)/peak-$*.tsv"; else sel=; fi; \
	$(BIN)/gr-softspots -q $$sel --threshold $(figure7_THRESHOLD) --map $(figure7_DIR)/map-$*.tsv $< -o $(figure7_DIR)/spots-$*.tsv

# The number of soft spots against A.
$(figure7_DIR)/spot-count.tsv: $(foreach a,$(figure7_A),$(figure7_DIR)/spots-$(figure7_PANEL)-$a.tsv) $(call tracked,$(figure7_DIR),figure7_A figure7_PANEL)
	{ echo "# units: amplitude [f0] p [f0] spots [1]"; printf 'amplitude\tp\tspots\n'; for a in $(figure7_A); do \
	  echo "$$a	$(figure7_PANEL)	$$($(TSV_AWK) 'data { n++ } END { print n + 0 }' $(figure7_DIR)/spots-$(figure7_PANEL)-$$a.tsv)"; done; } $(TO_TARGET)

$(eval $(call draw_figure,figure7,figure7,$(figure7_DIR)/spot-count.tsv,alist='$(figure7_A)'; panel='$(figure7_PANEL)'))
figure7::
	@$(TSV_AWK) 'data { printf "  A = %s: %d soft spots\n", v("amplitude"), v("spots") }' $(figure7_DIR)/spot-count.tsv
