# The data flow every figure shares. The simulations live in one store per
# study, named by everything that enters them, so that a sweep the same
# (packing, p, A, mode, grid) is simulated once whichever figures use it:
#   out/PRESET/runs/nN-sSEED/packed.h5                    the packing
#   out/PRESET/runs/nN-sSEED/pP/loaded.h5                 loaded at p
#   out/PRESET/runs/nN-sSEED/pP/MODE-aA-wLO_HI_COUNT.sweep.h5   a sweep
# A study runs on the packings SEEDS (default: STUDY_SEED, one packing).
# Each packing's tables are in its own directory of the figure's, named by p
# and A:
#   out/PRESET/FIGURE/sSEED/eta-P-A.tsv, contacts-P-A.tsv, peak-P-A.tsv, ...
# and the figure's directory holds the ensemble over the packings
# (gr-ensemble): peak-P-A.tsv (each packing's peak, omega0_mean, omega0_sem,
# omega0_mean_err, packings), and the figure's own tables (doc/design.md, section 4, lists
# them).
# Every simulation runs through $(RUN). A step can be replaced by overriding
# its command variable (examples/ shows one), e.g. FIT_PEAK, or inserted with
# FILTER_ETA, a command that reads and writes an eta table (default: cat).

# Prerequisites that name p and A of a target are computed from its stem.
.SECONDEXPANSION:

STUDY     = out/$(PRESET)
# The store of simulations (below); studies that read the same sweeps
# another way (the readouts target) share it.
STORE    ?= $(STUDY)/runs
# What a file made by tool T depends on: T's code, $(TOOL_CODE)/T (the
# Makefile's: touched when T's objects change, not for the commit --version
# names, so that a commit alone reruns nothing), or, installed, T itself.
tool_code = $(if $(TOOL_CODE),$(TOOL_CODE)/$1,$(BIN)/$1)
# FIT_PEAK is called as gr-fit --peak is: --no-fit nan [--branch B] TABLE -o
# FILE, and for the figures' curves -q [--branch B] TABLE --curve FILE -o -.
# READOUT is how it reads omega_0 off a sweep (gr-fit(1), READOUTS): max, the
# paper's "peak value", by default.
READOUT ?= max
FIT_PEAK ?= $(BIN)/gr-fit --peak --readout $(READOUT)
FILTER_ETA ?= cat
# PROGRESS=always: the long runs (gr-pack, gr-load, gr-drive) write one line
# per stage or frequency, and their summaries, to standard error, for a batch
# log. Otherwise (auto, never) they run with -q: many run side by side.
PROGRESS ?= auto
STUDY_QUIET = $(if $(filter always,$(PROGRESS)),--progress always,-q)

# No stale results. A parameter that a file's name does not say (a command,
# a list, a reference frequency) has a parameter file, DIR/.params/NAME,
# holding NAME=value. The files made with it depend on it, and it is
# rewritten when a file that depends on it is considered and the value
# changed: so they are remade exactly when it changes (and when it changes
# back), and a make of one figure leaves the others' parameter files alone.
# `make -n` writes nothing: a changed value stands for a prerequisite that is
# always out of date. $(call tracked,DIR,VARIABLES) in a rule's
# prerequisites: it makes the missing files as make starts (a file made
# later would be missed by make's cache of directories), and leaves for the
# second expansion the check of the values.
differs = $(subst x$1x,,x$2x)$(subst x$2x,,x$1x)
DRY_RUN = $(findstring n,$(firstword -$(MAKEFLAGS)))
param_line = $1=$(strip $($1))
define param
$(strip $(if $(call differs,$(file <$1/.params/$2),$(call param_line,$2)),\
  $(if $(DRY_RUN),params-changed,$(file >$1/.params/$2,$(call param_line,$2))$1/.params/$2),\
  $1/.params/$2))
endef
define tracked
$(if $(DRY_RUN),,$(foreach v,$2,$(if $(file <$1/.params/$v),,$(shell mkdir -p $1/.params)$(file >$1/.params/$v,$(call param_line,$v)))))$$(foreach v,$2,$$(call param,$1,$$v))
endef
.PHONY: params-changed
params-changed: ;

# The packings; their labels as gr-ensemble takes them (1,2,3); the packing
# whose eta(omega) the figures draw; and the error of an ensemble mean of
# column $1: the standard error over the packings (with the packings' own
# errors in it for the columns of OWN_ERRORS, below), or for one packing its
# own error (the fit's).
SEEDS ?= $(STUDY_SEED)
# A packing named twice would enter every mean twice (and make's list of
# prerequisites, which drops repeats, would no longer match the labels).
$(if $(call differs,$(words $(SEEDS)),$(words $(sort $(SEEDS)))),$(error SEEDS = $(SEEDS) names a packing twice: give each seed once))
comma = ,
seed_labels = $(subst $() ,$(comma),$(strip $(SEEDS)))
SHOWN_SEED = $(firstword $(SEEDS))
ensemble_err = $(if $(word 2,$(SEEDS)),$(if $(filter $1,$(OWN_ERRORS)),$1_mean_err,$1_sem),$1_err)

p_of = $(word 1,$(subst -, ,$1))
a_of = $(word 2,$(subst -, ,$1))
# The sweep of figure $2 at load p = $1: around OMEGA_REF_$2 (p / P_REF_$2)^(1/3),
# from 0.35 to 2.2 times it, OMEGA_COUNT frequencies; with $3 = K, K - 1 more
# between each two of them (the sweep's frequencies among them).
omega_grid = $(shell awk -v p=$1 -v p0=$(P_REF_$2) -v w=$(OMEGA_REF_$2) -v n=$(OMEGA_COUNT) -v k=$(or $3,1) 'BEGIN { s = w * (p / p0) ^ (1 / 3); printf "%.6g:%.6g:%d", 0.35 * s, 2.2 * s, (n - 1) * k + 1 }')
# The protocol choices the paper leaves open (doc/design.md, section 4):
# options for every gr-load of a study (LOAD_FLAGS: --gravity on,
# --piston-mass M) and every gr-drive (DRIVE_FLAGS: --transient N,
# --cycles N), and SWEEP_DIRECTION=down, each grid swept from its top (the
# sweep's name says so: wHI_LO_COUNT), or updown, up and then down again in
# one record (named wLO_HI_COUNT-updown), whose peaks are read on the branch
# PEAK_BRANCH (up, the paper's, by default) and whose hysteresis tables
# (hysteresis-P-A.tsv, gr-fit --hysteresis) compare the two. Each is tracked for the store's
# states and sweeps once it has been set in that store; a study of another
# choice belongs in a store of its own (STUDY=out/NAME), so that the two
# keep their sweeps.
LOAD_FLAGS ?=
DRIVE_FLAGS ?=
SWEEP_DIRECTION ?= up
PEAK_BRANCH ?= up
ifeq ($(filter $(SWEEP_DIRECTION),up down updown),)
  $(error SWEEP_DIRECTION must be up, down or updown, not '$(SWEEP_DIRECTION)')
endif
store_tracked = $(if $(strip $($1))$(wildcard $(STORE)/.params/$1),$(call tracked,$(STORE),$1))
sweep_grid = $(if $(filter down,$(SWEEP_DIRECTION)),$(shell echo $1 | awk -F: '{ print $$2 ":" $$1 ":" $$3 }'),$1)
sweep_suffix = $(if $(filter updown,$(SWEEP_DIRECTION)),-updown)
# The options that read one branch of an updown sweep's tables.
branch_flags = $(if $(filter updown,$(SWEEP_DIRECTION)),--branch $(PEAK_BRANCH))

# sweeps FIGURE, P-LIST, A-LIST: the file stems of every pair.
pairs = $(foreach p,$2,$(foreach a,$3,$p-$a))

# The store. $(call sweep_of,FIGURE,MODE,P-A,SEED): the sweep file of figure
# FIGURE's pair P-A on packing SEED; its name holds the packing, p, mode, A
# and grid, and the rules below read them back from it.
runs_of = $(STORE)/n$(STUDY_N)-s$1
sweep_of = $(call runs_of,$4)/p$(call p_of,$3)/$2-a$(call a_of,$3)-w$(subst :,_,$(call sweep_grid,$(call omega_grid,$(call p_of,$3),$1)))$(sweep_suffix).sweep.h5
# Of a store stem (nN-sSEED, nN-sSEED/pP, or nN-sSEED/pP/MODE-aA-wGRID[-updown]):
# the packing's N and seed, p, and the sweep's mode, A, grid and direction.
store_n    = $(patsubst n%,%,$(word 1,$(subst -, ,$(word 1,$(subst /, ,$1)))))
store_seed = $(patsubst s%,%,$(word 2,$(subst -, ,$(word 1,$(subst /, ,$1)))))
store_p    = $(patsubst p%,%,$(word 2,$(subst /, ,$1)))
store_mode = $(word 1,$(subst -, ,$(notdir $1)))
store_a    = $(patsubst a%,%,$(word 2,$(subst -, ,$(notdir $1))))
store_grid = $(subst _,:,$(patsubst w%,%,$(word 3,$(subst -, ,$(notdir $1)))))
store_direction = $(if $(filter updown,$(word 4,$(subst -, ,$(notdir $1)))),--direction updown)

$(STORE)/%/packed.h5: $(call tool_code,gr-pack)
	@mkdir -p $(@D)
	$(RUN) $(BIN)/gr-pack $(STUDY_QUIET) -n $(call store_n,$*) --seed $(call store_seed,$*) -o $@

$(STORE)/%/loaded.h5: $(STORE)/$$(word 1,$$(subst /, ,$$*))/packed.h5 $(call tool_code,gr-load) $(call store_tracked,LOAD_FLAGS)
	@mkdir -p $(@D)
	$(RUN) $(BIN)/gr-load $(STUDY_QUIET) $(LOAD_FLAGS) -p $(call store_p,$*) $< -o $@

$(STORE)/%.sweep.h5: $(STORE)/$$(dir $$*)loaded.h5 $(call tool_code,gr-drive) $(call store_tracked,DRIVE_FLAGS)
	$(RUN) $(BIN)/gr-drive $(STUDY_QUIET) $(DRIVE_FLAGS) --resume --mode $(call store_mode,$*) -A $(call store_a,$*) --omega $(call store_grid,$*) $(call store_direction,$*) $< -o $@

# A recipe's standard output goes to TARGET.part, renamed to the target only
# when the whole recipe succeeded: make never takes a half-written file (a
# kill -9, a power cut) for a result. The tools' own outputs (-o) are
# all-or-nothing already, and gr-drive --resume goes on from the checkpoint a
# killed sweep left (FILE.partial beside the sweep in the store).
TO_TARGET = > $@.part && mv -f $@.part $@

# Tables are read by column name through pipelines/tsv-awk (rules in tsv.awk).
TSV_AWK = $(PIPELINES)/tsv-awk

# The loaded state at p = $2 of packing $3 that figure $1's sweeps at p start
# from (and gr-modes --response linearises about).
loaded_of = $(call runs_of,$3)/p$2/loaded.h5

# $1 (a peak table) holds a fitted peak: a shell test.
peak_fitted = [ "$$($(TSV_AWK) 'data { print v("omega0"); exit }' $1)" != nan ]

# A step of the study given by variable $1 (FILTER_ETA) in the history of the
# table on standard input: a line "# pipelines/study.mk: $1=VALUE (what $2)"
# after the others, before the units; the tables made from it carry it on.
# A command, or nothing where $1 is its default, cat.
step_history = $(if $(filter-out cat,$(strip $($1))),| $(TSV_AWK) -v line='# pipelines/study.mk: $1=$(subst ','\'',$(strip $($1))) ($2)' \
  '!done && (header || /^\# units:/) { print line; done = 1 } { print }')

# One table of the tables $1 (the peaks of some sweeps, say): the comment
# lines of all (each once), one header, every row (nan rows too: an ensemble
# needs every packing's row for each p).
define join_rows
	$(TSV_AWK) 'comment && !seen[$$0]++ { c[++nc] = $$0 } header { h = $$0 } data { r[++nr] = $$0 } \
	  END { for (i = 1; i <= nc; i++) print c[i]; print h; for (i = 1; i <= nr; i++) print r[i] }' $1 $(TO_TARGET)
endef
# Table $2 without its rows where column $1 is nan (for a fit): a command.
finite_rows = $(TSV_AWK) '!data || v("$1") != "nan"' $2

# An ensemble table of column $1 over the tables $2, one per packing of
# SEEDS in order (gr-ensemble $3: --summary, --by KEY); a packing left out is
# named on standard error. The columns of OWN_ERRORS are measurements with
# their own standard error $1_err in each packing (a peak read off a grid, a
# fit): their ensembles take it in (gr-ensemble --err), and $1_mean_err is
# then the error of the mean, which the spread alone understates (zero where
# every packing reads the same grid point).
OWN_ERRORS = omega0 delta beta
ensemble_of = $(BIN)/gr-ensemble -q --of $1 $(if $(filter $1,$(OWN_ERRORS)),--err $1_err) --labels $(seed_labels) $3 $2 -o $@

# Every fit runs with gr-fit --no-fit nan: where the data hold no peak (or
# too few points for a power law) it writes a row of nan and says so on
# standard error; any other failure of the fit (a killed process, a wrong
# option in FIT_PEAK) fails the study, and make does the step again next
# time.

# The tables of figure $1 (mode $2), of each packing and of the ensemble.
# $(call study_rules,FIGURE,MODE) defines their rules (and expands to
# nothing, so that $(eval $(call study_rules,...)) works too).
study_rules = $(foreach s,$(SEEDS),$(eval $(call packing_rules,$1,$2,$s)))$(eval $(call ensemble_rules,$1))

# Packing $3's tables of figure $1 (mode $2) from the store, in
# $(STUDY)/$1/s$3. What selects a sweep besides p, A and the packing (the
# grid) is tracked for the tables made from it, so that a table follows its
# sweep when the grid changes back. A figure that reads its peaks its own
# way sets $1_FIT_PEAK (nrus: another readout) before its study_rules.
define packing_rules
$1_SELECT = STUDY_N OMEGA_COUNT OMEGA_REF_$1 P_REF_$1 SWEEP_DIRECTION
$1_PEAK_CMD = $$(or $$($1_FIT_PEAK),$$(FIT_PEAK))
$1_PEAK_PARAMS = FIT_PEAK $(if $($1_FIT_PEAK),$1_FIT_PEAK)

$(STUDY)/$1/s$3/eta-%.tsv: $$$$(call sweep_of,$1,$2,$$$$*,$3) $(call tool_code,gr-spectrum) $$(call tracked,$(STUDY)/$1/s$3,$$($1_SELECT) FILTER_ETA)
	$(BIN)/gr-spectrum -q $$< | $$(FILTER_ETA) $$(call step_history,FILTER_ETA,a step between gr-spectrum and gr-fit) $$(TO_TARGET)

$(STUDY)/$1/s$3/contacts-%.tsv: $$$$(call sweep_of,$1,$2,$$$$*,$3) $(call tool_code,gr-contacts) $$(call tracked,$(STUDY)/$1/s$3,$$($1_SELECT))
	$(BIN)/gr-contacts -q $$< -o $$@

# A sweep that holds no peak (its largest eta at an edge, a fit that does
# not settle) gives a row of nan and a message, not a failed study; a fit
# that fails otherwise fails the study.
$(STUDY)/$1/s$3/peak-%.tsv: $(STUDY)/$1/s$3/eta-%.tsv $(call tool_code,gr-fit) $$(call tracked,$(STUDY)/$1/s$3,$$($1_PEAK_PARAMS) PEAK_BRANCH)
	$$($1_PEAK_CMD) --no-fit nan $$(branch_flags) $$< -o $$@

# Where the sweeps go up and down: where each branch jumps, and the area
# between them.
$(STUDY)/$1/s$3/hysteresis-%.tsv: $(STUDY)/$1/s$3/eta-%.tsv $(call tool_code,gr-fit)
	$(BIN)/gr-fit -q --hysteresis $$< -o $$@

# The fitted curve of a peak, for the figures (the same fit again, with
# --curve); a table of comment lines only where no peak was fitted.
$(STUDY)/$1/s$3/curve-%.tsv: $(STUDY)/$1/s$3/eta-%.tsv $(STUDY)/$1/s$3/peak-%.tsv $(call tool_code,gr-fit) $$(call tracked,$(STUDY)/$1/s$3,$$($1_PEAK_PARAMS))
	if $$(call peak_fitted,$(STUDY)/$1/s$3/peak-$$*.tsv); then $$($1_PEAK_CMD) -q $$(branch_flags) $$< --curve $$@ -o - > /dev/null; \
	else echo "# no peak fitted to $$<" $$(TO_TARGET); fi

# The linear response of the loaded state at p (gr-modes --response), the
# A -> 0 limit of its sweeps, at four times their frequencies, and its peak.
$(STUDY)/$1/s$3/linear-eta-%.tsv: $$$$(call loaded_of,$1,$$$$*,$3) $(call tool_code,gr-modes) $$(call tracked,$(STUDY)/$1/s$3,$$($1_SELECT))
	$(BIN)/gr-modes -q --response --mode $2 --omega $$(call omega_grid,$$*,$1,4) $$< -o $$@

$(STUDY)/$1/s$3/linear-peak-%.tsv: $(STUDY)/$1/s$3/linear-eta-%.tsv $(call tool_code,gr-fit) $$(call tracked,$(STUDY)/$1/s$3,$$($1_PEAK_PARAMS))
	$$($1_PEAK_CMD) --no-fit nan $$< -o $$@
endef

# The ensemble of figure $1's peaks: each packing's peak of the pair P-A,
# with omega0_mean, omega0_sem, omega0_mean_err and packings.
define ensemble_rules
$(STUDY)/$1/peak-%.tsv: $(foreach s,$(SEEDS),$(STUDY)/$1/s$s/peak-%.tsv) $(call tool_code,gr-ensemble) $$(call tracked,$(STUDY)/$1,SEEDS)
	$$(call ensemble_of,omega0,$$(filter %.tsv,$$^))
endef

# Figure $1 (PNG and PDF) drawn by pipelines/$2.gp from the data $3; gnuplot
# gets dir, name, preset and n, seeds (the packings), readout (READOUT) and
# pdir (the tables of the packing whose eta it draws), the assignments $4, and out, the name of
# the files it writes (less .png, .pdf), which are renamed when both are
# done. `make $1` draws it and prints where; a figure adds its summary with a
# `$1::` rule of its own.
define draw_figure
$1_DRAW = $(PRESET) $(STUDY_N) $(SEEDS) $(READOUT) $4
$(STUDY)/$1/$1.png $(STUDY)/$1/$1.pdf &: $3 $(PIPELINES)/$2.gp $(PIPELINES)/style.gp $$(call tracked,$(STUDY)/$1,$1_DRAW)
	gnuplot -e "dir='$(STUDY)/$1'; name='$1'; out='$(STUDY)/$1/$1.part'; preset='$(PRESET)'; n='$(STUDY_N)'; \
	  seeds='$(SEEDS)'; readout='$(READOUT)'; pdir='$(STUDY)/$1/s$(SHOWN_SEED)'; tsv='$(TSV_AWK)'; $4" $(PIPELINES)/$2.gp
	mv -f $(STUDY)/$1/$1.part.pdf $(STUDY)/$1/$1.pdf && mv -f $(STUDY)/$1/$1.part.png $(STUDY)/$1/$1.png
$1:: $(STUDY)/$1/$1.png $(STUDY)/$1/$1.pdf
	@echo "$1 ($(PRESET), $(words $(SEEDS)) packing$(if $(word 2,$(SEEDS)),s)): $(STUDY)/$1/$1.png, $(STUDY)/$1/$1.pdf"
.PHONY: $1
endef

# A power law of omega_0 against column $2 (p or amplitude) in table $3, to
# $@, or a row of nan and a warning: a command. $1 is omega0 (a packing's
# table) or omega0_mean (the ensemble's, weighted by ensemble_err).
powerlaw_fit = $(call finite_rows,$1,$3) | $(BIN)/gr-fit --power-law --no-fit nan --x $2 --y $1 \
  $(if $(filter omega0_mean,$1),--y-err $(call ensemble_err,omega0)) - -o $@

# Packing $2's tables of the powerlaw figure $1: omega_0 against p at each A
# of $1_P_AMPS, and against A at each p of $1_A_PRESS, and their fits.
define powerlaw_packing
$(STUDY)/$1/s$2/omega0-vs-p-%.tsv: $$$$(foreach p,$$$$($1_P),$(STUDY)/$1/s$2/peak-$$$$p-$$$$*.tsv) $$(call tracked,$(STUDY)/$1/s$2,$1_P)
	$$(call join_rows,$$(filter %.tsv,$$^))
$(STUDY)/$1/s$2/omega0-vs-a-%.tsv: $$$$(foreach a,$$$$($1_A),$(STUDY)/$1/s$2/peak-$$$$*-$$$$a.tsv) $$(call tracked,$(STUDY)/$1/s$2,$1_A)
	$$(call join_rows,$$(filter %.tsv,$$^))
$(STUDY)/$1/s$2/fit-p-%.tsv: $(STUDY)/$1/s$2/omega0-vs-p-%.tsv $(call tool_code,gr-fit)
	$$(call powerlaw_fit,omega0,p,$$<)
$(STUDY)/$1/s$2/fit-a-%.tsv: $(STUDY)/$1/s$2/omega0-vs-a-%.tsv $(call tool_code,gr-fit)
	$$(call powerlaw_fit,omega0,amplitude,$$<)
endef

# The fits $2 of omega_0 against $1 (p or A), one line each: the fit of the
# ensemble means and the mean of the packings' exponents (the beta- table
# beside each fit- table).
print_powerlaw = for f in $2; do $(TSV_AWK) -v f="$$f" 'FNR == 1 { k++ } \
  k == 1 && data { b = v("beta"); e = v("beta_err"); n = v("points") } k == 2 && data && !m++ { bm = v("beta_mean"); bs = v("beta_mean_err"); np = v("packings") } \
  END { means = b ~ /nan/ ? "no power law fitted to the means" : "beta = " pm(b, e, " +- ") " (fit of the means at " n " points)"; \
    per = bm ~ /nan/ ? "no packing gave an exponent" : "per packing " pm(bm, bs, " +- ") " (" packings(np) ")"; \
    printf "  %s: omega_0 ~ $1^beta, %s; %s\n", f, means, per }' \
  "$$f" "$${f/fit-/beta-}"; done

# A figure of the paper's four panels (figures 2 and 4): $1 the figure, $2 the
# mode, $3 its title. Lists from the preset: $1_P (loads of panels a, b),
# $1_P_AMPS (amplitudes of b), $1_A (amplitudes of c, d), $1_A_PRESS (loads
# of d), $1_PANEL_A (the A of a), $1_PANEL_C (the p of c).
# The ensemble: omega0-vs-p-A.tsv (each p's omega0_mean, omega0_sem,
# omega0_mean_err, packings), fit-p-A.tsv (the power law of those means, weighted by their
# errors), beta-p-A.tsv (each packing's exponent, beta_mean, beta_sem and
# beta_mean_err);
# the same against A.
define powerlaw_figure
$(eval $(call study_rules,$1,$2))
$(foreach s,$(SEEDS),$(eval $(call powerlaw_packing,$1,$s)))
$1_DIR = $(STUDY)/$1
$1_SWEEPS = $$(sort $$(call pairs,,$$($1_P),$$($1_P_AMPS) $$($1_PANEL_A)) $$(call pairs,,$$($1_A_PRESS) $$($1_PANEL_C),$$($1_A)))

$$($1_DIR)/omega0-vs-p-%.tsv: $(foreach s,$(SEEDS),$(STUDY)/$1/s$s/omega0-vs-p-%.tsv) $(call tool_code,gr-ensemble) $$(call tracked,$$($1_DIR),SEEDS)
	$$(call ensemble_of,omega0,$$(filter %.tsv,$$^),--by p --summary)
$$($1_DIR)/omega0-vs-a-%.tsv: $(foreach s,$(SEEDS),$(STUDY)/$1/s$s/omega0-vs-a-%.tsv) $(call tool_code,gr-ensemble) $$(call tracked,$$($1_DIR),SEEDS)
	$$(call ensemble_of,omega0,$$(filter %.tsv,$$^),--by amplitude --summary)
$$($1_DIR)/fit-p-%.tsv: $$($1_DIR)/omega0-vs-p-%.tsv $(call tool_code,gr-fit)
	$$(call powerlaw_fit,omega0_mean,p,$$<)
$$($1_DIR)/fit-a-%.tsv: $$($1_DIR)/omega0-vs-a-%.tsv $(call tool_code,gr-fit)
	$$(call powerlaw_fit,omega0_mean,amplitude,$$<)
$$($1_DIR)/beta-p-%.tsv: $(foreach s,$(SEEDS),$(STUDY)/$1/s$s/fit-p-%.tsv) $(call tool_code,gr-ensemble) $$(call tracked,$$($1_DIR),SEEDS)
	$$(call ensemble_of,beta,$$(filter %.tsv,$$^))
$$($1_DIR)/beta-a-%.tsv: $(foreach s,$(SEEDS),$(STUDY)/$1/s$s/fit-a-%.tsv) $(call tool_code,gr-ensemble) $$(call tracked,$$($1_DIR),SEEDS)
	$$(call ensemble_of,beta,$$(filter %.tsv,$$^))

$1_SHOWN = $(STUDY)/$1/s$(SHOWN_SEED)
$1_DATA = $$(foreach s,$$($1_SWEEPS),$$($1_SHOWN)/eta-$$s.tsv $$($1_DIR)/peak-$$s.tsv) \
          $$(foreach p,$$($1_P),$$($1_SHOWN)/curve-$$p-$$($1_PANEL_A).tsv $$($1_SHOWN)/linear-eta-$$p.tsv $$($1_SHOWN)/linear-peak-$$p.tsv) \
          $$(foreach a,$$($1_A),$$($1_SHOWN)/curve-$$($1_PANEL_C)-$$a.tsv) \
          $$(foreach a,$$($1_P_AMPS),$$($1_DIR)/fit-p-$$a.tsv $$($1_DIR)/beta-p-$$a.tsv) \
          $$(foreach p,$$($1_A_PRESS),$$($1_DIR)/fit-a-$$p.tsv $$($1_DIR)/beta-a-$$p.tsv)

$$(eval $$(call draw_figure,$1,powerlaw,$$($1_DATA),heading='$3'; plist='$$($1_P)'; pamps='$$($1_P_AMPS)'; \
  alist='$$($1_A)'; apress='$$($1_A_PRESS)'; panel_a='$$($1_PANEL_A)'; panel_c='$$($1_PANEL_C)'))
$1::
	@$$(call print_powerlaw,p,$$(foreach a,$$($1_P_AMPS),$$($1_DIR)/fit-p-$$a.tsv))
	@$$(call print_powerlaw,A,$$(foreach p,$$($1_A_PRESS),$$($1_DIR)/fit-a-$$p.tsv))
endef

# The study read by each readout of READOUTS (gr-fit(1), READOUTS), side by
# side: figures READOUT_FIGURES of each in STUDY/readout-R, from the same
# sweeps (the store is shared); pipelines/check-trends prints the trends of
# all of them.
READOUTS ?= max local lorentzian
READOUT_FIGURES ?= figure2 figure5 figure6 figure7
readouts:
	@for r in $(READOUTS); do \
	  $(MAKE) --no-print-directory $(READOUT_FIGURES) READOUT=$$r STUDY=$(STUDY)/readout-$$r STORE=$(STORE) || exit 1; done
.PHONY: readouts
