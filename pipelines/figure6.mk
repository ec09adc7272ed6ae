# Figure 6 of the paper: (a) eta(omega) and (b) <Z_c>(omega) at p = 0.005
# for several A; (c) <Z_c> at omega_0 against A for several p.
$(eval $(call study_rules,figure6,compress))
figure6_DIR = $(STUDY)/figure6

# <Z_c> at the recorded frequency nearest omega_0, for every A at load p.
$(figure6_DIR)/zc-vs-a-%.tsv: $$(foreach a,$$(figure6_A),$(figure6_DIR)/peak-$$*-$$a.tsv $(figure6_DIR)/contacts-$$*-$$a.tsv) \
  $(call tracked,$(figure6_DIR),figure6_A)
	{ echo "# units: amplitude [f0] p [f0] omega0 [rad/t0] z_c [1]"; printf 'amplitude\tp\tomega0\tz_c\n'; \
	  for a in $(figure6_A); do \
	    w=$$($(TSV_AWK) 'data { print v("omega0"); exit }' $(figure6_DIR)/peak-$*-$$a.tsv); [ "$$w" = nan ] && continue; \
	    $(TSV_AWK) -v w=$$w -v a=$$a -v p=$* 'data { d = v("omega") - w; if (d < 0) d = -d; if (!n++ || d < best) { best = d; z = v("z_mean") } } \
	      END { printf "%s\t%s\t%s\t%s\n", a, p, w, z }' $(figure6_DIR)/contacts-$*-$$a.tsv; \
	  done; } $(TO_TARGET)

figure6_DATA = $(foreach a,$(figure6_A),$(figure6_DIR)/eta-$(figure6_PANEL)-$a.tsv $(figure6_DIR)/curve-$(figure6_PANEL)-$a.tsv \
                 $(figure6_DIR)/contacts-$(figure6_PANEL)-$a.tsv) \
               $(foreach p,$(figure6_P),$(figure6_DIR)/zc-vs-a-$p.tsv)

$(eval $(call draw_figure,figure6,figure6,$(figure6_DATA),alist='$(figure6_A)'; plist='$(figure6_P)'; panel='$(figure6_PANEL)'))
figure6::
	@for p in $(figure6_P); do $(TSV_AWK) -v p=$$p 'data { s = s sprintf(" A=%s:%.3f", v("amplitude"), v("z_c")) } END { print "  <Z_c(omega_0)> at p = " p ":" s }' $(figure6_DIR)/zc-vs-a-$$p.tsv; done
