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
	{ echo "# units: p [f0] omega0_low [rad/t0] omega0_low_err [rad/t0] omega0_high [rad/t0] omega0_high_err [rad/t0] delta [rad/t0] delta_err [rad/t0]"; \
	  printf 'p\tomega0_low\tomega0_low_err\tomega0_high\tomega0_high_err\tdelta\tdelta_err\n'; \
	  for p in $$(figure5_P); do \
	    $$(TSV_AWK) -v p=$$$$p 'FNR == 1 { k++ } data { w[k] = v("omega0"); e[k] = v("omega0_err") } \
	      END { if (w[1] == "nan" || w[2] == "nan") { printf "%s\t%s\t%s\t%s\t%s\tnan\tnan\n", p, w[1], e[1], w[2], e[2]; exit } \
	        printf "%s\t%s\t%s\t%s\t%s\t%.8g\t%.3g\n", p, w[1], e[1], w[2], e[2], w[1] - w[2], sqrt(e[1] * e[1] + e[2] * e[2]) }' \
	      $(STUDY)/figure5/s$1/peak-$$$$p-$(figure5_LOW).tsv $(STUDY)/figure5/s$1/peak-$$$$p-$(figure5_HIGH).tsv; \
	  done; } $$(TO_TARGET)
endef
$(foreach s,$(SEEDS),$(eval $(call figure5_packing,$s)))

# The ensemble: each p's delta_mean, delta_sem and packings (the difference
# taken in each packing first, so that what the packings share cancels).
$(figure5_DIR)/delta-omega0.tsv: $(foreach s,$(SEEDS),$(figure5_DIR)/s$s/delta-omega0.tsv) $(call tool_code,gr-ensemble) $(call tracked,$(figure5_DIR),SEEDS)
	$(call ensemble_of,delta,$(filter %.tsv,$^),--by p --summary)

figure5_DATA = $(figure5_DIR)/delta-omega0.tsv $(foreach s,$(SEEDS),$(figure5_DIR)/s$s/delta-omega0.tsv) \
  $(foreach p,$(figure5_P),$(foreach a,$(figure5_LOW) $(figure5_HIGH),$(figure5_DIR)/peak-$p-$a.tsv))
$(eval $(call draw_figure,figure5,figure5,$(figure5_DATA),err='$(call ensemble_err,delta)'))
figure5::
	@$(TSV_AWK) -v e=$(call ensemble_err,delta) 'data { printf "  p = %s: Delta omega_0 = %s (%s)\n", v("p"), pm(v("delta_mean"), v(e), " +- "), packings(v("packings")) }' $(figure5_DIR)/delta-omega0.tsv
