# Figure 6 from pipelines/figure6.mk.
set datafile columnheaders
do for [term_name in "pngcairo pdfcairo"] {
  if (term_name eq "pngcairo") { set terminal pngcairo size 1500,500 font ",11"; set output out.".png" }
  else { set terminal pdfcairo size 15in,5in font ",11"; set output out.".pdf" }
  set multiplot layout 1,3 title sprintf("Compressional driving: contacts (preset %s, N = %s)", preset, n)
  set key top right font ",9"
  set xlabel "{/Symbol w}"; set ylabel "{/Symbol h}"; set title "(a) {/Symbol h} vs {/Symbol w}, p = ".panel
  plot for [a in alist] sprintf("%s/eta-%s-%s.tsv", dir, panel, a) using "omega":"eta" with linespoints pt 7 ps 0.5 title "A = ".a
  set ylabel "<Z_c>"; set title "(b) <Z_c> vs {/Symbol w}, p = ".panel
  plot for [a in alist] sprintf("%s/contacts-%s-%s.tsv", dir, panel, a) using "omega":"z_mean" with linespoints pt 7 ps 0.5 title "A = ".a
  set xlabel "A"; set ylabel "<Z_c({/Symbol w}_0)>"; set title "(c) <Z_c> at {/Symbol w}_0 vs A"
  plot for [p in plist] sprintf("%s/zc-vs-a-%s.tsv", dir, p) using "amplitude":"z_c" with linespoints pt 7 title "p = ".p
  unset multiplot
  set output
}
