# Figure 6 of the paper: (a) eta(omega) and (b) <Z_c>(omega) at p = 0.005
# for several A; (c) <Z_c> at omega_0 against A for several p.
$(eval $(call study_rules,figure6,compress))
figure6_DIR = $(STUDY)/figure6

# Packing $1's <Z_c> at the recorded frequency nearest omega_0, for every A
# at load p (nan where no peak was fitted).
define figure6_packing
$(STUDY)/figure6/s$1/zc-vs-a-%.tsv: $$$$(foreach a,$$$$(figure6_A),$(STUDY)/figure6/s$1/peak-$$$$*-$$$$a.tsv $(STUDY)/figure6/s$1/contacts-$$$$*-$$$$a.tsv) \
  $$(call tracked,$(STUDY)/figure6/s$1,figure6_A)
	$$(TSV_AWK) -v alist='$$(figure6_A)' -v p=$$* 'BEGIN { n = split(alist, as, " "); table_start("amplitude [f0] p [f0] omega0 [rad/t0] z_c [1]") } \
	  FNR == 1 { k++; i = int((k + 1) / 2) } \
	  k % 2 == 1 && data && !(i in w) { w[i] = v("omega0") } \
	  k % 2 == 0 && data && w[i] != "nan" { d = v("omega") - w[i]; if (d < 0) d = -d; if (!(i in best) || d < best[i]) { best[i] = d; z[i] = v("z_mean") } } \
	  END { for (i = 1; i <= n; i++) if (w[i] == "nan") print as[i], p, "nan", "nan"; else print as[i], p, w[i], z[i] }' \
	  $$(foreach a,$$(figure6_A),$(STUDY)/figure6/s$1/peak-$$*-$$a.tsv $(STUDY)/figure6/s$1/contacts-$$*-$$a.tsv) $$(TO_TARGET)
endef
$(foreach s,$(SEEDS),$(eval $(call figure6_packing,$s)))

# The ensemble: each A's z_c_mean, z_c_sem and packings, at load p.
$(figure6_DIR)/zc-vs-a-%.tsv: $(foreach s,$(SEEDS),$(figure6_DIR)/s$s/zc-vs-a-%.tsv) $(call tool_code,gr-ensemble) $(call tracked,$(figure6_DIR),SEEDS)
	$(call ensemble_of,z_c,$(filter %.tsv,$^),--by amplitude --summary)

figure6_SHOWN = $(figure6_DIR)/s$(SHOWN_SEED)
figure6_DATA = $(foreach a,$(figure6_A),$(figure6_SHOWN)/eta-$(figure6_PANEL)-$a.tsv $(figure6_SHOWN)/curve-$(figure6_PANEL)-$a.tsv \
                 $(figure6_SHOWN)/contacts-$(figure6_PANEL)-$a.tsv $(figure6_SHOWN)/peak-$(figure6_PANEL)-$a.tsv) \
               $(foreach p,$(figure6_P),$(figure6_DIR)/zc-vs-a-$p.tsv $(foreach s,$(SEEDS),$(figure6_DIR)/s$s/zc-vs-a-$p.tsv) \
                 $(foreach a,$(figure6_A),$(figure6_DIR)/peak-$p-$a.tsv))

$(eval $(call draw_figure,figure6,figure6,$(figure6_DATA),alist='$(figure6_A)'; plist='$(figure6_P)'; panel='$(figure6_PANEL)'))
figure6::
	@for p in $(figure6_P); do $(TSV_AWK) -v p=$$p 'data { s = s " A=" v("amplitude") ":" pm(v("z_c_mean"), v("z_c_sem"), " +- ") } \
	  END { print "  <Z_c(omega_0)> at p = " p ":" s }' $(figure6_DIR)/zc-vs-a-$$p.tsv; done
