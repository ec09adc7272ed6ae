# Figure 6 from pipelines/figure6.mk: (a) eta(omega) with the fitted curves
# and omega_0, (b) <Z_c>(omega), at p = panel for each A; (c) <Z_c> at
# omega_0 against A for each p. An A has one colour in every panel. (a) and
# (b) show one packing (pdir); (c) the mean over the packings with its
# standard error, and each packing's as open circles.
load system("dirname '".ARG0."'")."/style.gp"
set datafile columnheaders
sweep(what, a) = sprintf("%s/%s-%s-%s.tsv", pdir, what, panel, a)
K = words(seeds)
a_lo = list_min(alist); a_hi = list_max(alist)
p_lo = list_min(plist); p_hi = list_max(plist)
a_tics = ""; do for [a in alist] { a_tics = a_tics.(a_tics eq "" ? "" : ", ").sprintf("\"%s\" %s", a, a) }
array W[words(alist)]; array WE[words(alist)]
do for [i = 1:words(alist)] { W[i] = number_of(sweep("peak", word(alist, i)), "omega0"); WE[i] = number_of(sweep("peak", word(alist, i)), "omega0_err") }
unset colorbox
do for [term_name in "pngcairo pdfcairo"] {
  if (term_name eq "pngcairo") { set terminal pngcairo size 1500,600 font ",11"; set output out.".png" }
  else { set terminal pdfcairo size 15in,6in font ",11"; set output out.".pdf" }
  set multiplot layout 1,3 title sprintf("Compressional driving: contacts (preset %s, N = %s, %d packing%s%s)\n{/*0.8 %s}", preset, n, \
    K, K > 1 ? "s" : "", K > 1 ? sprintf("; (a), (b): packing %s", word(seeds, 1)) : "", L_units)
  set key outside below center Left reverse font ",9"
  set autoscale xy; set xtics autofreq
  set xlabel L_omega; set ylabel L_eta; set title "(a) {/Symbol h}({/Symbol w}), p = ".panel.", {/Symbol w}_0 ± error by the readout ".readout
  plot for [i = 1:words(alist)] sweep("eta", word(alist, i)) using "omega":"eta":"eta_sem" with yerrorbars pt 7 ps 0.6 \
         lc palette frac hue(real(word(alist, i)), a_lo, a_hi) title sprintf("A = %s: {/Symbol w}_0 = %s", word(alist, i), pm(W[i], WE[i])), \
       for [i = 1:(readout eq "max" ? 0 : words(alist))] sweep("curve", word(alist, i)) using "omega":"eta" with lines lw 1.5 \
         lc palette frac hue(real(word(alist, i)), a_lo, a_hi) notitle, \
       for [i = 1:words(alist)] sweep("peak", word(alist, i)) using "omega0":(column("baseline") + column("height")):"omega0_err" \
         with xerrorbars pt 2 ps 1.5 lw 1.5 lc palette frac hue(real(word(alist, i)), a_lo, a_hi) notitle
  set ylabel L_zc; set title "(b) <Z_c>({/Symbol w}), p = ".panel
  plot for [i = 1:words(alist)] sweep("contacts", word(alist, i)) using "omega":"z_mean" with linespoints pt 7 ps 0.5 \
         lc palette frac hue(real(word(alist, i)), a_lo, a_hi) title "A = ".word(alist, i)
  set xlabel L_A; set ylabel "<Z_c({/Symbol w}_0)> [1]"; set title "(c) <Z_c> at {/Symbol w}_0 against A"
  set xrange [a_lo - 0.1 * (a_hi - a_lo):a_hi + 0.1 * (a_hi - a_lo)]; eval sprintf("set xtics (%s)", a_tics)
  if (K > 1) {
    plot for [p in plist] sprintf("%s/zc-vs-a-%s.tsv", dir, p) using "amplitude":"z_c_mean":"z_c_sem" with yerrorlines pt 7 \
           lc palette frac hue(real(p), p_lo, p_hi) title "p = ".p.": mean ± standard error", \
         for [s in seeds] for [p in plist] sprintf("%s/s%s/zc-vs-a-%s.tsv", dir, s, p) using "amplitude":"z_c" with points pt 6 ps 0.6 \
           lc palette frac hue(real(p), p_lo, p_hi) notitle
  } else {
    plot for [p in plist] sprintf("%s/zc-vs-a-%s.tsv", dir, p) using "amplitude":"z_c_mean" with linespoints pt 7 \
           lc palette frac hue(real(p), p_lo, p_hi) title "p = ".p
  }
  unset multiplot
  set output
}
