# Figure 7 from pipelines/figure7.mk: delta r maps at omega_0 with soft spots.
set datafile columnheaders
do for [term_name in "pngcairo pdfcairo"] {
  if (term_name eq "pngcairo") { set terminal pngcairo size 1400,1000 font ",11"; set output out.".png" }
  else { set terminal pdfcairo size 14in,10in font ",11"; set output out.".pdf" }
  set multiplot layout 2,2 title sprintf("Largest displacement {/Symbol d}r at {/Symbol w}_0, p = %s (preset %s, N = %s)", panel, preset, n)
  set view map; set size ratio -1; set palette rgbformulae 33,13,10
  set xlabel "x"; set ylabel "y"; set cblabel "{/Symbol d}r"
  do for [i = 1:words(alist)] {
    a = word(alist, i)
    set title sprintf("(%c) A = %s", 96 + i, a)
    splot sprintf("%s/map-%s-%s.tsv", dir, panel, a) using "x":"y":"delta_r" with pm3d notitle, \
          sprintf("%s/spots-%s-%s.tsv", dir, panel, a) using "x":"y":"delta_r" with points pt 6 ps 2 lc rgb "black" title "soft spots"
  }
  unset multiplot
  set output
}
