# Figure 2 of the paper: compressional driving. (a) eta(omega) at one A for
# every p; (b) omega_0 against p for several A, fits omega_0 ~ p^beta;
# (c) eta(omega) at one p for every A; (d) omega_0 against A for several p,
# fits omega_0 ~ A^-beta.
F2 = $(STUDY)/figure2
$(eval $(call study_rules,figure2,compress))

F2_SWEEPS = $(sort $(call pairs,,$(FIG2_P),$(FIG2_P_AMPS) $(FIG2_PANEL_A)) $(call pairs,,$(FIG2_A_PRESS) $(FIG2_PANEL_C),$(FIG2_A)))

# omega_0 against p at fixed A, and against A at fixed p, with their fits.
$(F2)/omega0-vs-p-%.tsv: $$(foreach p,$$(FIG2_P),$(F2)/peak-$$p-$$*.tsv)
	$(call join_peaks,$^)
$(F2)/omega0-vs-a-%.tsv: $$(foreach a,$$(FIG2_A),$(F2)/peak-$$*-$$a.tsv)
	$(call join_peaks,$^)
$(F2)/fit-p-%.tsv: $(F2)/omega0-vs-p-%.tsv bin/gr-fit
	bin/gr-fit --power-law --x p --y omega0 $< -o $@ || printf '# beta beta_err\nnan\tnan\n' > $@
$(F2)/fit-a-%.tsv: $(F2)/omega0-vs-a-%.tsv bin/gr-fit
	bin/gr-fit --power-law --x amplitude --y omega0 $< -o $@ || printf '# beta beta_err\nnan\tnan\n' > $@

F2_DATA = $(foreach s,$(F2_SWEEPS),$(F2)/eta-$s.tsv) \
          $(foreach a,$(FIG2_P_AMPS),$(F2)/fit-p-$a.tsv) \
          $(foreach p,$(FIG2_A_PRESS),$(F2)/fit-a-$p.tsv)

$(F2)/figure2.png $(F2)/figure2.pdf &: $(F2_DATA) pipelines/figure2.gp
	gnuplot -e "dir='$(F2)'; plist='$(FIG2_P)'; pamps='$(FIG2_P_AMPS)'; alist='$(FIG2_A)'; apress='$(FIG2_A_PRESS)'; \
	  panel_a='$(FIG2_PANEL_A)'; panel_c='$(FIG2_PANEL_C)'; preset='$(PRESET)'; n='$(STUDY_N)'" pipelines/figure2.gp

figure2: $(F2)/figure2.png $(F2)/figure2.pdf
	@echo "figure 2 ($(PRESET)): $(F2)/figure2.png, $(F2)/figure2.pdf"
	@for f in $(F2)/fit-p-*.tsv; do awk -v f="$$f" 'NR == 2 { printf "  %s: omega_0 ~ p^%.3f +- %.3f\n", f, $$1, $$2 }' $$f; done
	@for f in $(F2)/fit-a-*.tsv; do awk -v f="$$f" 'NR == 2 { printf "  %s: omega_0 ~ A^%.3f +- %.3f\n", f, $$1, $$2 }' $$f; done

.PHONY: figure2
