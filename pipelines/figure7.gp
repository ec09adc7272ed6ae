# Figure 7 from pipelines/figure7.mk: delta r maps at omega_0 with soft spots,
# in one perceptual palette (viridis) on one colour scale for every panel (0
# to the largest delta r of all maps), so that the colours compare across A.
# The maps are one packing's (pdir); with several, each title adds the mean
# count over the packings and its standard error.
load system("dirname '".ARG0."'")."/style.gp"
set datafile columnheaders
map(a) = sprintf("%s/map-%s-%s.tsv", pdir, panel, a)
spots(a) = sprintf("%s/spots-%s-%s.tsv", pdir, panel, a)
K = words(seeds)
mean_count(a) = system(sprintf("%s -v a=%s 'data && v(\"amplitude\") == a { printf \"%%.3g ± %%.2g\", v(\"spots_mean\"), v(\"spots_sem\") }' %s/spot-count.tsv", tsv, a, dir))
maps = ""; do for [a in alist] { maps = maps." ".map(a) }
top = range_of(maps, "delta_r", "")
cb_max = top eq "" ? 1 : real(word(top, 2))
do for [term_name in "pngcairo pdfcairo"] {
  if (term_name eq "pngcairo") { set terminal pngcairo size 1400,1000 font ",11"; set output out.".png" }
  else { set terminal pdfcairo size 14in,10in font ",11"; set output out.".pdf" }
  set multiplot layout 2,2 title sprintf("Largest displacement {/Symbol d}r at {/Symbol w}_0, p = %s (preset %s, N = %s%s)\nsoft spots (circles): gr-softspots %s\n{/*0.8 %s}", \
    panel, preset, n, K > 1 ? sprintf(", packing %s of %d", word(seeds, 1), K) : "", criterion, L_units)
  set view map; set size ratio -1
  set cbrange [0:cb_max]
  set xlabel L_x; set ylabel L_y; set cblabel "{/Symbol d}r [a_0]"
  set key off
  do for [i = 1:words(alist)] {
    a = word(alist, i)
    count = system(sprintf("%s 'data { k++ } END { print k + 0 }' %s", tsv, spots(a)))
    set title sprintf("(%c) A = %s: %s soft spot%s%s", 96 + i, a, count, count eq "1" ? "" : "s", \
      K > 1 ? sprintf("; %s over %d packings", mean_count(a), K) : "")
    splot map(a) using "x":"y":"delta_r" with pm3d notitle, \
          spots(a) using "x":"y":"delta_r" with points pt 6 ps 2 lw 2 lc rgb "black" notitle
  }
  unset multiplot
  set output
}
