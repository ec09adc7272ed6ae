# Figure 5 of the paper: the total shift Delta omega_0 = omega_0(A = 0.005)
# - omega_0(A = 0.030) against p, compressional driving.
$(eval $(call study_rules,figure5,compress))
figure5_DIR = $(STUDY)/figure5
figure5_LOW = 0.005
figure5_HIGH = 0.030

# p, omega_0 at both amplitudes with errors, and their difference with its error.
$(figure5_DIR)/delta-omega0.tsv: $$(foreach p,$$(figure5_P),$(figure5_DIR)/peak-$$p-$(figure5_LOW).tsv $(figure5_DIR)/peak-$$p-$(figure5_HIGH).tsv)
	{ echo "# p omega0_low omega0_low_err omega0_high omega0_high_err delta delta_err"; \
	  for p in $(figure5_P); do \
	    paste <(awk 'NR == 2' $(figure5_DIR)/peak-$$p-$(figure5_LOW).tsv) <(awk 'NR == 2' $(figure5_DIR)/peak-$$p-$(figure5_HIGH).tsv) | \
	    awk -v p=$$p -F '\t' '{ n = NF / 2; if ($$1 == "nan" || $$(n + 1) == "nan") next; \
	      printf "%s\t%s\t%s\t%s\t%s\t%.8g\t%.3g\n", p, $$1, $$2, $$(n + 1), $$(n + 2), $$1 - $$(n + 1), sqrt($$2 * $$2 + $$(n + 2) * $$(n + 2)) }'; \
	  done; } > $@

$(eval $(call draw_figure,figure5,figure5,$(figure5_DIR)/delta-omega0.tsv,))
figure5::
	@awk 'NR > 1 { printf "  p = %s: Delta omega_0 = %.4g +- %.2g\n", $$1, $$6, $$7 }' $(figure5_DIR)/delta-omega0.tsv
