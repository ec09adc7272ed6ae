# The experimentalists' analysis (nonlinear resonant ultrasound
# spectroscopy, NRUS) of the compressional resonance, `make nrus`:
#   (a) Delta omega_0 / omega_0 against the dynamic strain at the peak,
#       log-log, at each p of nrus_P, from the sweeps of the store (shared
#       with the other figures) read by NRUS_READOUT, with each packing's
#       fitted slope (gr-nrus) and the experiments' reference slopes 1 and 2;
#   (b) the same from resonance tracking (gr-track) of the same loaded states;
#   (c) the resonance after conditioning against the waiting time (gr-recover)
#       at p = nrus_RECOVERY_P.
# Each packing's tables are in $(STUDY)/nrus/sSEED/: peak-P-A.tsv (the
# peaks, with epsilon at the peak), shift-P.tsv and fit-P.tsv (gr-nrus of the
# sweeps' peaks), tracked-P.tsv, track-shift-P.tsv and track-fit-P.tsv (the
# tracking and its gr-nrus), agree-P.tsv (omega_0 of both per A, their
# difference in combined errors), recovery.tsv (gr-recover). The ensemble's
# are in $(STUDY)/nrus/: nrus-sweep-P.tsv and nrus-track-P.tsv (slope, alpha,
# alpha2: means over the packings with standard errors; from
# fit-slope-P.tsv and the like, gr-ensemble's), points-P.tsv and
# track-points-P.tsv (the mean softening and strain per A), recovery.tsv
# (the shift per waiting time); doc/design.md, section 4, lists them.

# The lists of each preset: the loads, the drive amplitudes (the first, the
# smallest, is each packing's reference, omega_0 at epsilon -> 0: small
# against the others, see gr-nrus(1), REFERENCE), the load of the
# recovery, and gr-recover's waits.
# The ensemble preset's amplitudes above the reference are figure 2's (its
# sweeps at p = 0.005 are shared); 10 sweeps a packing.
ifneq ($(filter paper paper-ensemble,$(PRESET)),)
  nrus_P = 0.005 0.010
  nrus_A = 0.0005 0.0025 0.005 0.0075 0.010 0.015 0.020 0.025 0.030 0.040
  nrus_WAITS = 100:1000000:11:log
else ifeq ($(PRESET),ensemble)
  nrus_P = 0.005 0.010
  nrus_A = 0.0005 0.005 0.010 0.020 0.030
  nrus_WAITS = 100:100000:7:log
else ifeq ($(PRESET),quick)
  nrus_P = 0.005 0.010
  nrus_A = 0.0005 0.005 0.010 0.020 0.030
  nrus_WAITS = 100:100000:4:log
else
  nrus_P = 0.005 0.010
  nrus_A = 0.001 0.005 0.010 0.020
  nrus_WAITS = 100,10000
endif
nrus_RECOVERY_P = 0.005
# omega_0 from each sweep by the readout local (gr-fit(1), READOUTS): the top
# of the curve the sweep followed, between grid points; max, the paper's,
# cannot see a shift below half the grid's spacing (3% at the ensemble
# preset's), which small amplitudes give. NRUS_TRACK_FLAGS go to every
# gr-track, NRUS_RECOVER_FLAGS to every gr-recover (after --wait).
NRUS_READOUT ?= local
NRUS_TRACK_FLAGS ?=
NRUS_RECOVER_FLAGS ?=
nrus_FIT_PEAK = $(BIN)/gr-fit --peak --readout $(NRUS_READOUT)
# The sweeps of figure 2's grid (the store's, shared).
OMEGA_REF_nrus = $(OMEGA_REF_figure2)
P_REF_nrus = 0.005

$(eval $(call study_rules,nrus,compress))
nrus_DIR = $(STUDY)/nrus
nrus_list = $(subst $() ,$(comma),$(strip $1))

# Packing $1's tables.
define nrus_packing
$(nrus_DIR)/s$1/shift-%.tsv $(nrus_DIR)/s$1/fit-%.tsv: $$$$(foreach a,$$$$(nrus_A),$(nrus_DIR)/s$1/peak-$$$$*-$$$$a.tsv) \
  $(call tool_code,gr-nrus) $$(call tracked,$(nrus_DIR)/s$1,nrus_A)
	$(BIN)/gr-nrus -q $$(filter %.tsv,$$^) --fit $(nrus_DIR)/s$1/fit-$$*.tsv -o $(nrus_DIR)/s$1/shift-$$*.tsv

$(nrus_DIR)/s$1/tracked-%.tsv: $$$$(call loaded_of,nrus,$$$$*,$1) $(call tool_code,gr-track) $$(call tracked,$(nrus_DIR)/s$1,nrus_A NRUS_TRACK_FLAGS)
	$(RUN) $(BIN)/gr-track $(STUDY_QUIET) $(NRUS_TRACK_FLAGS) -A $$(call nrus_list,$$(nrus_A)) $$< -o $$@

$(nrus_DIR)/s$1/track-shift-%.tsv $(nrus_DIR)/s$1/track-fit-%.tsv: $(nrus_DIR)/s$1/tracked-%.tsv $(call tool_code,gr-nrus)
	$(BIN)/gr-nrus -q $$< --fit $(nrus_DIR)/s$1/track-fit-$$*.tsv -o $(nrus_DIR)/s$1/track-shift-$$*.tsv

# omega_0 of the sweep's readout and of the tracking at each A, their
# difference and how many combined standard errors it is.
$(nrus_DIR)/s$1/agree-%.tsv: $(nrus_DIR)/s$1/shift-%.tsv $(nrus_DIR)/s$1/track-shift-%.tsv
	$(TSV_AWK) 'FNR == 1 { k++ } k == 1 && data { w[v("amplitude")] = v("omega0"); e[v("amplitude")] = v("omega0_err") } \
	  k == 2 && header { table_start("amplitude [f0] omega0_sweep [rad/t0] omega0_sweep_err [rad/t0] omega0_track [rad/t0] omega0_track_err [rad/t0] difference [rad/t0] z [1]") } \
	  k == 2 && data { a = v("amplitude"); if (w[a] == "nan" || v("omega0") == "nan" || !(a in w)) { d = z = "nan" } \
	    else { d = v("omega0") - w[a]; s = sqrt(v("omega0_err")^2 + e[a]^2); z = s > 0 ? sprintf("%.3g", d / s) : "nan"; d = sprintf("%.6g", d) } \
	    print a, w[a], e[a], v("omega0"), v("omega0_err"), d, z }' $$^ $$(TO_TARGET)

$(nrus_DIR)/s$1/recovery.tsv: $$$$(call loaded_of,nrus,$$$$(nrus_RECOVERY_P),$1) $(call tool_code,gr-recover) \
  $$(call tracked,$(nrus_DIR)/s$1,nrus_RECOVERY_P nrus_WAITS NRUS_RECOVER_FLAGS)
	$(RUN) $(BIN)/gr-recover $(STUDY_QUIET) --wait $(nrus_WAITS) $(NRUS_RECOVER_FLAGS) $$< -o $$@
endef
$(foreach s,$(SEEDS),$(eval $(call nrus_packing,$s)))

# The ensembles: each packing's fit of method $1 (fit: the sweeps', track-fit:
# the tracking's) and the mean of quantity $2 over the packings.
define nrus_ensemble
$(nrus_DIR)/$1-$2-%.tsv: $(foreach s,$(SEEDS),$(nrus_DIR)/s$s/$1-%.tsv) $(call tool_code,gr-ensemble) $(call tracked,$(nrus_DIR),SEEDS)
	$$(call ensemble_of,$2,$$(filter %.tsv,$$^))
endef
$(foreach m,fit track-fit,$(foreach q,slope alpha alpha2,$(eval $(call nrus_ensemble,$m,$q))))

# One row per p and method: slope, alpha and alpha2, means over the
# packings and their standard errors (for one packing its own values and
# errors), and how many packings gave a slope (nrus-sweep-P: the sweeps;
# nrus-track-P: the tracking).
define nrus_summary
$(nrus_DIR)/nrus-$1-%.tsv: $(nrus_DIR)/$2-slope-%.tsv $(nrus_DIR)/$2-alpha-%.tsv $(nrus_DIR)/$2-alpha2-%.tsv
	$(TSV_AWK) -v p=$$* -v many=$(if $(word 2,$(SEEDS)),1,0) 'FNR == 1 { k++ } data && !seen[k]++ { \
	    q = k == 1 ? "slope" : k == 2 ? "alpha" : "alpha2"; m[k] = v(many ? q "_mean" : q); s[k] = v(many ? q "_sem" : q "_err"); \
	    n[k] = v("packings") } \
	  END { table_start("p [f0] slope [1] slope_err [1] alpha [1] alpha_err [1] alpha2 [1] alpha2_err [1] packings [1]"); \
	    print p, m[1], s[1], m[2], s[2], m[3], s[3], n[1] }' $$^ $$(TO_TARGET)
endef
$(eval $(call nrus_summary,sweep,fit))
$(eval $(call nrus_summary,track,track-fit))

# The points of the figure: -shift and epsilon at each A, means over the
# packings (shift-P.tsv with shift_mean, shift_sem; epsilon-P.tsv likewise).
define nrus_points
$(nrus_DIR)/$1-%.tsv: $(foreach s,$(SEEDS),$(nrus_DIR)/s$s/$1-%.tsv) $(call tool_code,gr-ensemble) $(call tracked,$(nrus_DIR),SEEDS)
	$$(call ensemble_of,shift,$$(filter %.tsv,$$^),--by amplitude --summary)
$(nrus_DIR)/$2-%.tsv: $(foreach s,$(SEEDS),$(nrus_DIR)/s$s/$1-%.tsv) $(call tool_code,gr-ensemble) $(call tracked,$(nrus_DIR),SEEDS)
	$$(call ensemble_of,epsilon,$$(filter %.tsv,$$^),--by amplitude --summary)
endef
$(eval $(call nrus_points,shift,epsilon))
$(eval $(call nrus_points,track-shift,track-epsilon))

# The figure's points: the mean softening -shift against the mean strain at
# each A that softens (points-P.tsv; track-points-P.tsv), the errors those
# of the means (for one packing its own, and no error of epsilon).
define nrus_join
$(nrus_DIR)/$1points-%.tsv: $(nrus_DIR)/$1shift-%.tsv $(nrus_DIR)/$1epsilon-%.tsv
	$(TSV_AWK) -v se=$(call ensemble_err,shift) -v ee=$(if $(word 2,$(SEEDS)),epsilon_sem) 'FNR == 1 { k++ } \
	  k == 1 && data { s[v("amplitude")] = v("shift_mean"); e[v("amplitude")] = v(se) } \
	  k == 2 && header { table_start("amplitude [f0] epsilon [1] epsilon_err [1] softening [1] softening_err [1]") } \
	  k == 2 && data && s[v("amplitude")] != "nan" && s[v("amplitude")] + 0 < 0 { a = v("amplitude"); \
	    print a, v("epsilon_mean"), ee == "" ? 0 : v(ee), sprintf("%.8g", -s[a]), e[a] }' $$^ $$(TO_TARGET)
endef
$(eval $(call nrus_join,))
$(eval $(call nrus_join,track-))

$(nrus_DIR)/recovery.tsv: $(foreach s,$(SEEDS),$(nrus_DIR)/s$s/recovery.tsv) $(call tool_code,gr-ensemble) $(call tracked,$(nrus_DIR),SEEDS)
	$(call ensemble_of,shift,$(filter %.tsv,$^),--by wait --summary)

nrus_DATA = $(foreach p,$(nrus_P),$(foreach m,sweep track,$(nrus_DIR)/nrus-$m-$p.tsv) \
              $(foreach t,points track-points,$(nrus_DIR)/$t-$p.tsv) \
              $(foreach s,$(SEEDS),$(nrus_DIR)/s$s/shift-$p.tsv $(nrus_DIR)/s$s/track-shift-$p.tsv $(nrus_DIR)/s$s/agree-$p.tsv)) \
            $(nrus_DIR)/recovery.tsv $(foreach s,$(SEEDS),$(nrus_DIR)/s$s/recovery.tsv)
$(eval $(call draw_figure,nrus,nrus,$(nrus_DATA),plist='$(nrus_P)'; err_shift='$(call ensemble_err,shift)'; nrus_readout='$(NRUS_READOUT)'))
nrus::
	@for p in $(nrus_P); do for m in sweep track; do $(TSV_AWK) -v m=$$m -v r=$(NRUS_READOUT) 'data { \
	  printf "  p = %s, %s: slope %.3f +- %.3f, alpha %.4g +- %.2g, alpha2 %.4g +- %.2g (%s)\n", v("p"), \
	    m == "sweep" ? "sweeps (readout " r ")" : "tracking", v("slope"), v("slope_err"), v("alpha"), v("alpha_err"), \
	    v("alpha2"), v("alpha2_err"), packings(v("packings")) }' $(nrus_DIR)/nrus-$$m-$$p.tsv; done; \
	  $(TSV_AWK) -v p=$$p 'data && v("z") != "nan" { n++; z = v("z"); if (z < 0) z = -z; \
	    if (z <= 2) k++ } END { printf "  p = %s: tracking and sweep agree within 2 combined errors at %d of %d (packing, A)\n", p, k, n }' \
	    $(foreach s,$(SEEDS),$(nrus_DIR)/s$s/agree-$$p.tsv); done
	@$(TSV_AWK) -v e=$(call ensemble_err,shift) 'data { printf "  recovery at p = $(nrus_RECOVERY_P): wait %g: shift %.3g +- %.2g (%s)\n", \
	  v("wait"), v("shift_mean"), v(e), packings(v("packings")) }' $(nrus_DIR)/recovery.tsv
