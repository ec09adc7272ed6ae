# The data flow every figure shares: one unloaded packing per figure, loaded
# at each p; a sweep per (p, A) from that same packing (as the paper does);
# its eta(omega), <Z_c>(omega) and fitted peak. Files are named by p and A:
#   out/PRESET/FIGURE/sweep-P-A.h5, eta-P-A.tsv, contacts-P-A.tsv, peak-P-A.tsv
# Every simulation runs through $(RUN). A step can be replaced by overriding
# its command variable (examples/ shows one), e.g. FIT_PEAK, or inserted with
# FILTER_ETA, a command that reads and writes an eta table (default: cat).

# Prerequisites that name p and A of a target are computed from its stem.
.SECONDEXPANSION:

STUDY     = out/$(PRESET)
FIT_PEAK ?= bin/gr-fit --peak
FILTER_ETA ?= cat

p_of = $(word 1,$(subst -, ,$1))
a_of = $(word 2,$(subst -, ,$1))
# The sweep for load p: OMEGA_REF (p / 0.005)^(1/3), from 0.35 to 2.2 times it.
omega_grid = $(shell awk -v p=$1 -v w=$(OMEGA_REF) -v n=$(OMEGA_COUNT) 'BEGIN { s = w * (p / 0.005) ^ (1 / 3); printf "%.6g:%.6g:%d", 0.35 * s, 2.2 * s, n }')
# sweeps FIGURE, P-LIST, A-LIST: the file stems of every pair.
pairs = $(foreach p,$2,$(foreach a,$3,$p-$a))

# A table of the peaks of some sweeps (rows with no resolved peak left out).
define join_peaks
	awk 'FNR == 1 { if (NR == 1) print; next } $$1 != "nan" { print }' $1 > $@
endef

# The columns of gr-fit --peak on a gr-spectrum table (amplitude and p pass through).
PEAK_COLUMNS = \# omega0 omega0_err width width_err Q Q_err half_left half_right height baseline lo hi points amplitude p

define study_rules
$(STUDY)/$1/packed.h5: bin/gr-pack
	@mkdir -p $$(@D)
	$$(RUN) bin/gr-pack -q -n $(STUDY_N) --seed $(STUDY_SEED) -o $$@

$(STUDY)/$1/loaded-%.h5: $(STUDY)/$1/packed.h5 bin/gr-load
	$$(RUN) bin/gr-load -q -p $$* $$< -o $$@

$(STUDY)/$1/sweep-%.h5: $(STUDY)/$1/loaded-$$$$(call p_of,$$$$*).h5 bin/gr-drive
	$$(RUN) bin/gr-drive -q --mode $2 -A $$(call a_of,$$*) --omega $$(call omega_grid,$$(call p_of,$$*)) $$< -o $$@

$(STUDY)/$1/eta-%.tsv: $(STUDY)/$1/sweep-%.h5 bin/gr-spectrum
	bin/gr-spectrum -q $$< | $$(FILTER_ETA) > $$@

$(STUDY)/$1/contacts-%.tsv: $(STUDY)/$1/sweep-%.h5 bin/gr-contacts
	bin/gr-contacts -q $$< -o $$@

# A sweep whose peak cannot be fitted (at an edge, or not resolved) gives a
# row of nan and a warning, not a failed study.
$(STUDY)/$1/peak-%.tsv: $(STUDY)/$1/eta-%.tsv bin/gr-fit
	$$(FIT_PEAK) $$< -o $$@ || { echo "warning: no peak fitted for $$*" >&2; \
	  { echo "$$(PEAK_COLUMNS)"; printf 'nan\t%.0s' 1 2 3 4 5 6 7 8 9 10 11 12 13; \
	    echo "$$(call a_of,$$*)	$$(call p_of,$$*)"; } > $$@; }
endef

