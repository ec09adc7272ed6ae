# The four panels of figures 2 and 4 from the TSVs of pipelines/study.mk
# (powerlaw_figure). Called with dir, name, out, heading, plist, pamps, alist,
# apress, panel_a, panel_c, preset, n, seeds, readout, pdir and tsv set.
# Panels (a) and (c) show one packing's sweeps (pdir, the first of seeds);
# (b) and (d) the ensemble: each p's (or A's) mean omega_0 over the packings
# with its standard error (for one packing, the fit's error), the power law
# fitted to those means, and each packing's omega_0 as small open circles.
# Columns by name: tables through set datafile columnheaders, single values
# through the awk helper tsv (pipelines/tsv-awk, given by make).
# Each sweep's data, the curve its readout reads omega_0 off (none for max,
# the paper's reading: the largest eta) and omega_0 (with its error) in one
# colour; the colour of a p (or an A) is the same in every panel; dashed in
# panel (a), the linear response of the same loaded state (gr-modes
# --response), the A -> 0 limit of the driven eta.
load system("dirname '".ARG0."'")."/style.gp"
set datafile columnheaders
readout_key = readout eq "max" ? "× at {/Symbol w}_0 ± error: the largest {/Symbol h} (gr-fit --peak --readout max)" : \
  sprintf("the curve of gr-fit --peak --readout %s, × at its {/Symbol w}_0 ± error", readout)
sweep(what, p, a) = sprintf("%s/%s-%s-%s.tsv", pdir, what, p, a)
linear(what, p) = sprintf("%s/linear-%s-%s.tsv", pdir, what, p)
K = words(seeds)
mean_err = K > 1 ? "omega0_mean_err" : "omega0_err"
packing(s, what, x) = sprintf("%s/s%s/%s-%s.tsv", dir, s, what, x)
shown = K > 1 ? sprintf("; (a), (c): packing %s", word(seeds, 1)) : ""
# One colour per value of p and of A across the figure.
p_all = plist." ".apress
a_all = alist." ".pamps." ".panel_a
p_lo = list_min(p_all); p_hi = list_max(p_all)
a_lo = list_min(a_all); a_hi = list_max(a_all)
hue_p(p) = hue(real(p), p_lo, p_hi)
hue_a(a) = hue(real(a), a_lo, a_hi)
# The fits, read once (a function calling awk would run at every sample of a curve).
# With several packings, also the mean of the packings' own exponents.
array Bp[words(pamps)]; array Ep[words(pamps)]; array Cp[words(pamps)]; array Mp[words(pamps)]
array Ba[words(apress)]; array Ea[words(apress)]; array Ca[words(apress)]; array Ma[words(apress)]
per_packing(f) = K > 1 ? sprintf("; per packing %s", pm(number_of(f, "beta_mean"), number_of(f, "beta_mean_err"))) : ""
do for [i = 1:words(pamps)] {
  f = dir."/fit-p-".word(pamps, i).".tsv"
  Bp[i] = number_of(f, "beta"); Ep[i] = number_of(f, "beta_err"); Cp[i] = number_of(f, "c")
  Mp[i] = per_packing(dir."/beta-p-".word(pamps, i).".tsv")
}
do for [i = 1:words(apress)] {
  f = dir."/fit-a-".word(apress, i).".tsv"
  Ba[i] = number_of(f, "beta"); Ea[i] = number_of(f, "beta_err"); Ca[i] = number_of(f, "c")
  Ma[i] = per_packing(dir."/beta-a-".word(apress, i).".tsv")
}
# omega_0 of the sweeps of panels (a) and (c), and of the linear responses of (a).
array Wa[words(plist)]; array WEa[words(plist)]; array La[words(plist)]; array LEa[words(plist)]
array Wc[words(alist)]; array WEc[words(alist)]
do for [i = 1:words(plist)] {
  p = word(plist, i)
  Wa[i] = number_of(sweep("peak", p, panel_a), "omega0"); WEa[i] = number_of(sweep("peak", p, panel_a), "omega0_err")
  La[i] = number_of(linear("peak", p), "omega0"); LEa[i] = number_of(linear("peak", p), "omega0_err")
}
do for [i = 1:words(alist)] {
  a = word(alist, i)
  Wc[i] = number_of(sweep("peak", panel_c, a), "omega0"); WEc[i] = number_of(sweep("peak", panel_c, a), "omega0_err")
}
# The ranges of the log-log panels, from their data and errors: the
# ensemble's means (omega0_mean) and each packing's omega0.
files_b = ""; do for [a in pamps] { files_b = files_b." ".dir."/omega0-vs-p-".a.".tsv" }
files_d = ""; do for [p in apress] { files_d = files_d." ".dir."/omega0-vs-a-".p.".tsv" }
packings_b = ""; do for [s in seeds] { do for [a in pamps] { packings_b = packings_b." ".packing(s, "omega0-vs-p", a) } }
packings_d = ""; do for [s in seeds] { do for [p in apress] { packings_d = packings_d." ".packing(s, "omega0-vs-a", p) } }
yb = joined_range(range_of(files_b, "omega0_mean", mean_err), range_of(packings_b, "omega0", ""))
yd = joined_range(range_of(files_d, "omega0_mean", mean_err), range_of(packings_d, "omega0", ""))
# Panels (a) and (c) span omega up to 1.8 times the highest omega_0 they show
# (driven or linear), not the sweeps' top (2.2 times the reference): the
# peaks, and the baseline past them.
w_top_a = 0; w_top_c = 0
do for [i = 1:words(plist)] {
  if (!is_nan(Wa[i]) && Wa[i] > w_top_a) { w_top_a = Wa[i] }
  if (!is_nan(La[i]) && La[i] > w_top_a) { w_top_a = La[i] }
}
do for [i = 1:words(alist)] { if (!is_nan(Wc[i]) && Wc[i] > w_top_c) { w_top_c = Wc[i] } }
unset colorbox
set key outside below center Left reverse maxcols 2 font ",9"
do for [term_name in terminals] {
  if (term_name eq "pngcairo") {
    set terminal pngcairo size 1500,1200 font ",11"; set output out.".png"
  } else { if (term_name eq "pdfcairo") {
    set terminal pdfcairo size 15in,12in font ",11"; set output out.".pdf"
  } else {
    set terminal dumb size 250,160; set output out.".txt"
  } }
  set multiplot layout 2,2 title sprintf("%s (preset %s, N = %s, %d packing%s%s)\n{/*0.8 %s}", heading, preset, n, \
    K, K > 1 ? "s" : "", shown, L_units)
  unset logscale; set xtics autofreq; set ytics autofreq; set autoscale xy
  if (w_top_a > 0) { set xrange [*:1.8 * w_top_a] }
  set xlabel L_omega; set ylabel L_eta
  set title sprintf("(a) {/Symbol h}({/Symbol w}) at A = %s; {/Symbol w}_0 ± error by the readout %s; dashed: linear A {/Symbol \256} 0", panel_a, readout)
  # Each p its colour and its marker: filled on the sweep, open at the linear response's peak.
  plot for [i = 1:words(plist)] sweep("eta", word(plist, i), panel_a) using "omega":"eta":"eta_sem" \
         with yerrorbars pt marker(i) ps 0.7 lc palette frac hue_p(word(plist, i)) \
         title sprintf("p = %s: {/Symbol w}_0 = %s (A {/Symbol \256} 0: %s)", word(plist, i), pm(Wa[i], WEa[i]), pm(La[i], LEa[i])), \
       for [i = 1:(readout eq "max" ? 0 : words(plist))] sweep("curve", word(plist, i), panel_a) using "omega":"eta" \
         with lines lw 1.5 lc palette frac hue_p(word(plist, i)) notitle, \
       for [i = 1:words(plist)] linear("eta", word(plist, i)) using "omega":"eta" \
         with lines dt 2 lw 1 lc palette frac hue_p(word(plist, i)) notitle, \
       for [i = 1:words(plist)] linear("peak", word(plist, i)) using "omega0":(column("baseline") + column("height")) \
         with points pt marker(i) - 1 ps 1.3 lw 1.5 lc palette frac hue_p(word(plist, i)) notitle, \
       for [i = 1:words(plist)] sweep("peak", word(plist, i), panel_a) using "omega0":(column("baseline") + column("height")):"omega0_err" \
         with xerrorbars pt 2 ps 1.5 lw 1.5 lc palette frac hue_p(word(plist, i)) notitle, \
       for [k = 1:(readout eq "max" ? 0 : 1)] NaN with lines lw 1.5 lc rgb "black" title readout_key, \
       for [k = 1:(readout eq "max" ? 1 : 0)] NaN with points pt 2 ps 1.5 lw 1.5 lc rgb "black" title readout_key, \
       NaN with linespoints dt 2 lw 1 pt 6 lc rgb "black" title "linear response, A {/Symbol \256} 0 (gr-modes --response), its {/Symbol w}_0 open"
  eval set_log_axis("x", p_lo, p_hi)
  if (yb ne "") { eval set_log_axis("y", real(word(yb, 1)), real(word(yb, 2))) }
  set xlabel L_p; set ylabel L_omega0
  set title sprintf("(b) {/Symbol w}_0 against p (log-log)%s, fits {/Symbol w}_0 ∝ p^{/Symbol b}", K > 1 ? ": means over the packings ± standard error" : "")
  plot for [i = 1:words(pamps)] dir."/omega0-vs-p-".word(pamps, i).".tsv" using "p":"omega0_mean":mean_err \
         with yerrorbars pt marker(i) lc palette frac hue_a(word(pamps, i)) title "A = ".word(pamps, i), \
       for [j = 1:(K > 1 ? K : 0)] for [i = 1:words(pamps)] packing(word(seeds, j), "omega0-vs-p", word(pamps, i)) using "p":"omega0" \
         with points pt 6 ps 0.6 lc palette frac hue_a(word(pamps, i)) notitle, \
       for [i = 1:words(pamps)] Cp[i] * x ** Bp[i] with lines lw 1.5 lc palette frac hue_a(word(pamps, i)) \
         title is_nan(Bp[i]) ? sprintf("A = %s: no fit", word(pamps, i)) : sprintf("A = %s: {/Symbol b} = %s%s", word(pamps, i), pm(Bp[i], Ep[i]), Mp[i]), \
       NaN with points pt 6 ps 0.6 lc rgb "black" title (K > 1 ? "each packing" : "")
  unset logscale; set xtics autofreq; set ytics autofreq; set autoscale xy
  if (w_top_c > 0) { set xrange [*:1.8 * w_top_c] }
  set xlabel L_omega; set ylabel L_eta
  set title sprintf("(c) {/Symbol h}({/Symbol w}) at p = %s; {/Symbol w}_0 ± error by the readout %s", panel_c, readout)
  plot for [i = 1:words(alist)] sweep("eta", panel_c, word(alist, i)) using "omega":"eta":"eta_sem" \
         with yerrorbars pt marker(i) ps 0.7 lc palette frac hue_a(word(alist, i)) \
         title sprintf("A = %s: {/Symbol w}_0 = %s", word(alist, i), pm(Wc[i], WEc[i])), \
       for [i = 1:(readout eq "max" ? 0 : words(alist))] sweep("curve", panel_c, word(alist, i)) using "omega":"eta" \
         with lines lw 1.5 lc palette frac hue_a(word(alist, i)) notitle, \
       for [i = 1:words(alist)] sweep("peak", panel_c, word(alist, i)) using "omega0":(column("baseline") + column("height")):"omega0_err" \
         with xerrorbars pt 2 ps 1.5 lw 1.5 lc palette frac hue_a(word(alist, i)) notitle, \
       for [k = 1:(readout eq "max" ? 0 : 1)] NaN with lines lw 1.5 lc rgb "black" title readout_key, \
       for [k = 1:(readout eq "max" ? 1 : 0)] NaN with points pt 2 ps 1.5 lw 1.5 lc rgb "black" title readout_key
  eval set_log_axis("x", list_min(alist), list_max(alist))
  if (yd ne "") { eval set_log_axis("y", real(word(yd, 1)), real(word(yd, 2))) }
  set xlabel L_A; set ylabel L_omega0
  set title sprintf("(d) {/Symbol w}_0 against A (log-log)%s, fits {/Symbol w}_0 ∝ A^{/Symbol b}", K > 1 ? ": means ± standard error" : "")
  plot for [i = 1:words(apress)] dir."/omega0-vs-a-".word(apress, i).".tsv" using "amplitude":"omega0_mean":mean_err \
         with yerrorbars pt marker(i) lc palette frac hue_p(word(apress, i)) title "p = ".word(apress, i), \
       for [j = 1:(K > 1 ? K : 0)] for [i = 1:words(apress)] packing(word(seeds, j), "omega0-vs-a", word(apress, i)) using "amplitude":"omega0" \
         with points pt 6 ps 0.6 lc palette frac hue_p(word(apress, i)) notitle, \
       for [i = 1:words(apress)] Ca[i] * x ** Ba[i] with lines lw 1.5 lc palette frac hue_p(word(apress, i)) \
         title is_nan(Ba[i]) ? sprintf("p = %s: no fit", word(apress, i)) : sprintf("p = %s: {/Symbol b} = %s%s", word(apress, i), pm(Ba[i], Ea[i]), Ma[i]), \
       NaN with points pt 6 ps 0.6 lc rgb "black" title (K > 1 ? "each packing" : "")
  unset multiplot
  set output
}
