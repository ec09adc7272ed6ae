# Figure 7 of the paper: maps of the grains' largest displacements at omega_0,
# p = 0.005, for several A, with the soft spots (gr-softspots): one criterion
# for every A, N and p (figure7_CRITERION, pipelines/presets.mk), so that the
# counts compare.
$(eval $(call study_rules,figure7,compress))
figure7_DIR = $(STUDY)/figure7

# Packing $1's maps and spots, and its number of soft spots against A.
define figure7_packing
$(STUDY)/figure7/s$1/spots-%.tsv $(STUDY)/figure7/s$1/map-%.tsv &: $$$$(call sweep_of,figure7,compress,$$$$*,$1) $(STUDY)/figure7/s$1/peak-%.tsv \
  $(call tool_code,gr-softspots) $$(call tracked,$(STUDY)/figure7/s$1,$$(figure7_SELECT) figure7_CRITERION)
	if $$(call peak_fitted,$(STUDY)/figure7/s$1/peak-$$*.tsv); then sel="--peak $(STUDY)/figure7/s$1/peak-$$*.tsv"; else sel=; fi; \
	$(BIN)/gr-softspots -q $$$$sel $$(figure7_CRITERION) --map $(STUDY)/figure7/s$1/map-$$*.tsv $$< -o $(STUDY)/figure7/s$1/spots-$$*.tsv

$(STUDY)/figure7/s$1/spot-count.tsv: $(foreach a,$(figure7_A),$(STUDY)/figure7/s$1/spots-$(figure7_PANEL)-$a.tsv) \
  $$(call tracked,$(STUDY)/figure7/s$1,figure7_A figure7_PANEL)
	$$(TSV_AWK) -v alist='$$(figure7_A)' -v p=$$(figure7_PANEL) 'BEGIN { n = split(alist, as, " "); table_start("amplitude [f0] p [f0] spots [1]") } \
	  FNR == 1 { k++ } data { c[k]++ } END { for (i = 1; i <= n; i++) print as[i], p, c[i] + 0 }' \
	  $$(foreach a,$$(figure7_A),$(STUDY)/figure7/s$1/spots-$$(figure7_PANEL)-$$a.tsv) $$(TO_TARGET)
endef
$(foreach s,$(SEEDS),$(eval $(call figure7_packing,$s)))

# The ensemble: each A's spots_mean, spots_sem and packings.
$(figure7_DIR)/spot-count.tsv: $(foreach s,$(SEEDS),$(figure7_DIR)/s$s/spot-count.tsv) $(call tool_code,gr-ensemble) $(call tracked,$(figure7_DIR),SEEDS)
	$(call ensemble_of,spots,$(filter %.tsv,$^),--by amplitude --summary)

figure7_DATA = $(figure7_DIR)/spot-count.tsv $(foreach s,$(SEEDS),$(figure7_DIR)/s$s/spot-count.tsv)
$(eval $(call draw_figure,figure7,figure7,$(figure7_DATA),alist='$(figure7_A)'; panel='$(figure7_PANEL)'; criterion='$(figure7_CRITERION)'))
figure7::
	@$(TSV_AWK) 'data { printf "  A = %s: %s soft spots (%s)\n", v("amplitude"), pm(v("spots_mean"), v("spots_sem"), " +- "), packings(v("packings")) }' $(figure7_DIR)/spot-count.tsv
