# Figure 5 of the paper: the total shift Delta omega_0 = omega_0(A = 0.005)
# - omega_0(A = 0.030) against p, compressional driving.
$(eval $(call study_rules,figure5,compress))
figure5_DIR = $(STUDY)/figure5
figure5_LOW = 0.005
figure5_HIGH = 0.030

# Packing $1's table: p, omega_0 at both amplitudes with errors, and their
# difference with its error; a row of nan where either peak was not fitted.
define figure5_packing
$(STUDY)/figure5/s$1/delta-omega0.tsv: $$$$(foreach p,$$$$(figure5_P),$(STUDY)/figure5/s$1/peak-$$$$p-$(figure5_LOW).tsv $(STUDY)/figure5/s$1/peak-$$$$p-$(figure5_HIGH).tsv) \
  $$(call tracked,$(STUDY)/figure5/s$1,figure5_P)
	$$(TSV_AWK) -v plist='$$(figure5_P)' 'function pair(i) { \
	    if (w[i, 1] == "nan" || w[i, 2] == "nan") print ps[i], w[i, 1], e[i, 1], w[i, 2], e[i, 2], "nan", "nan"; \
	    else print ps[i], w[i, 1], e[i, 1], w[i, 2], e[i, 2], sprintf("%.8g", w[i, 1] - w[i, 2]), \
	      sprintf("%.3g", sqrt(e[i, 1] * e[i, 1] + e[i, 2] * e[i, 2])) } \
	  BEGIN { n = split(plist, ps, " "); table_start("p [f0] omega0_low [rad/t0] omega0_low_err [rad/t0] omega0_high [rad/t0] omega0_high_err [rad/t0] delta [rad/t0] delta_err [rad/t0]") } \
	  FNR == 1 { k++ } data { w[int((k + 1) / 2), 2 - k % 2] = v("omega0"); e[int((k + 1) / 2), 2 - k % 2] = v("omega0_err") } \
	  END { for (i = 1; i <= n; i++) pair(i) }' \
	  $$(foreach p,$$(figure5_P),$(STUDY)/figure5/s$1/peak-$$p-$(figure5_LOW).tsv $(STUDY)/figure5/s$1/peak-$$p-$(figure5_HIGH).tsv) $$(TO_TARGET)
endef
$(foreach s,$(SEEDS),$(eval $(call figure5_packing,$s)))

# The ensemble: each p's delta_mean, delta_sem, delta_mean_err and packings (the difference
# taken in each packing first, so that what the packings share cancels).
$(figure5_DIR)/delta-omega0.tsv: $(foreach s,$(SEEDS),$(figure5_DIR)/s$s/delta-omega0.tsv) $(call tool_code,gr-ensemble) $(call tracked,$(figure5_DIR),SEEDS)
	$(call ensemble_of,delta,$(filter %.tsv,$^),--by p --summary)

figure5_DATA = $(figure5_DIR)/delta-omega0.tsv $(foreach s,$(SEEDS),$(figure5_DIR)/s$s/delta-omega0.tsv) \
  $(foreach p,$(figure5_P),$(foreach a,$(figure5_LOW) $(figure5_HIGH),$(figure5_DIR)/peak-$p-$a.tsv))
$(eval $(call draw_figure,figure5,figure5,$(figure5_DATA),err='$(call ensemble_err,delta)'))
figure5::
	@$(TSV_AWK) -v e=$(call ensemble_err,delta) 'data { printf "  p = %s: Delta omega_0 = %s (%s)\n", v("p"), pm(v("delta_mean"), v(e), " +- "), packings(v("packings")) }' $(figure5_DIR)/delta-omega0.tsv
