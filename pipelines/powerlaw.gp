# The four panels of figures 2 and 4 from the TSVs of pipelines/study.mk
# (powerlaw_figure). Called with dir, name, out, heading, plist, pamps, alist,
# apress, panel_a, panel_c, preset and n set.
# Columns by name: tables through set datafile columnheaders, single values
# through the awk helper tsv (pipelines/tsv-awk, given by make).
set datafile columnheaders
column_of(f, name) = system(sprintf("%s 'data { print v(\"%s\"); exit }' %s", tsv, name, f))
beta(f) = real(column_of(f, "beta"))
berr(f) = real(column_of(f, "beta_err"))
coef(f) = real(column_of(f, "c"))
ok(f) = column_of(f, "beta") ne "nan"
eta(p, a) = sprintf("%s/eta-%s-%s.tsv", dir, p, a)
# The fits, read once (a function calling awk would run at every sample of a curve).
array Bp[words(pamps)]; array Ep[words(pamps)]; array Cp[words(pamps)]
array Ba[words(apress)]; array Ea[words(apress)]; array Ca[words(apress)]
do for [i = 1:words(pamps)] {
  f = dir."/fit-p-".word(pamps, i).".tsv"
  Bp[i] = ok(f) ? beta(f) : NaN; Ep[i] = ok(f) ? berr(f) : NaN; Cp[i] = ok(f) ? coef(f) : NaN
}
do for [i = 1:words(apress)] {
  f = dir."/fit-a-".word(apress, i).".tsv"
  Ba[i] = ok(f) ? beta(f) : NaN; Ea[i] = ok(f) ? berr(f) : NaN; Ca[i] = ok(f) ? coef(f) : NaN
}
set xlabel "{/Symbol w}"
set key outside right font ",9"
do for [term_name in "pngcairo pdfcairo"] {
  if (term_name eq "pngcairo") {
    set terminal pngcairo size 1400,1000 font ",11"; set output out.".png"
  } else {
    set terminal pdfcairo size 14in,10in font ",11"; set output out.".pdf"
  }
  set multiplot layout 2,2 title sprintf("%s (preset %s, N = %s)", heading, preset, n)
  unset logscale
  set xlabel "{/Symbol w}"; set ylabel "{/Symbol h}"
  set title sprintf("(a) {/Symbol h} vs {/Symbol w}, A = %s, p from %s to %s", panel_a, word(plist, 1), word(plist, words(plist)))
  plot for [p in plist] eta(p, panel_a) using "omega":"eta" with linespoints pt 7 ps 0.5 title "p = ".p
  set logscale xy
  set xlabel "p"; set ylabel "{/Symbol w}_0"
  set title "(b) {/Symbol w}_0 vs p (log-log), fits {/Symbol w}_0 ∝ p^{/Symbol b}"
  plot for [a in pamps] dir."/omega0-vs-p-".a.".tsv" using "p":"omega0":"omega0_err" with yerrorbars pt 7 title "A = ".a, \
       for [i = 1:words(pamps)] Cp[i] * x ** Bp[i] \
         with lines dt 2 title sprintf("A = %s: {/Symbol b} = %.2f ± %.2f", word(pamps, i), Bp[i], Ep[i])
  unset logscale
  set xlabel "{/Symbol w}"; set ylabel "{/Symbol h}"
  set title sprintf("(c) {/Symbol h} vs {/Symbol w}, p = %s, A from %s to %s", panel_c, word(alist, 1), word(alist, words(alist)))
  plot for [a in alist] eta(panel_c, a) using "omega":"eta" with linespoints pt 7 ps 0.5 title "A = ".a
  set logscale xy
  set xlabel "A"; set ylabel "{/Symbol w}_0"
  set title "(d) {/Symbol w}_0 vs A (log-log), fits {/Symbol w}_0 ∝ A^{-{/Symbol b}}"
  plot for [p in apress] dir."/omega0-vs-a-".p.".tsv" using "amplitude":"omega0":"omega0_err" with yerrorbars pt 7 title "p = ".p, \
       for [i = 1:words(apress)] Ca[i] * x ** Ba[i] \
         with lines dt 2 title sprintf("p = %s: {/Symbol b} = %.2f ± %.2f", word(apress, i), -Ba[i], Ea[i])
  unset multiplot
  set output
}
