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
# The axes span the maps (the box) and no more; the panels sit in one row up
# to three, else two to a row, and the canvas takes the box's shape, so that
# no part of it is left empty.
xr = range_of(maps, "x", ""); yr = range_of(maps, "y", "")
x_lo = real(word(xr, 1)); x_hi = real(word(xr, 2)); y_lo = real(word(yr, 1)); y_hi = real(word(yr, 2))
count = words(alist)
cols = count <= 3 ? count : 2
rows = (count + cols - 1) / cols
panel_w = 600
panel_h = int(panel_w * 0.78 * (y_hi - y_lo) / (x_hi - x_lo)) + 120
width = cols * panel_w + 140 + 50 * (cols - 1); height = rows * panel_h + 110
# layout=FILE (a test's): the layout and each panel's ranges to FILE.
if (exists("layout")) { set print layout }
do for [term_name in terminals] {
  if (term_name eq "pngcairo") { set terminal pngcairo size width,height font ",11"; set output out.".png" }
  else { if (term_name eq "pdfcairo") { set terminal pdfcairo size width / 100.0,height / 100.0 font ",11"; set output out.".pdf" }
  else { set terminal dumb size 200,60; set output out.".txt" } }
  if (exists("layout")) { print sprintf("layout %d %d of %d", rows, cols, count) }
  set xrange [x_lo:x_hi]; set yrange [y_lo:y_hi]
  # one colour scale for every map: one colour box, right of the last map
  set multiplot layout rows,cols margins 60.0 / width,1 - 150.0 / width,70.0 / height,1 - 110.0 / height \
    spacing 100.0 / width,110.0 / height title sprintf("Largest displacement {/Symbol d}r at {/Symbol w}_0, p = %s (preset %s, N = %s%s)\nsoft spots (circles): gr-softspots %s\n{/*0.8 %s}", \
    panel, preset, n, K > 1 ? sprintf(", packing %s of %d", word(seeds, 1), K) : "", criterion, L_units)
  set view map; set size ratio -1
  set cbrange [0:cb_max]
  set xlabel L_x; set ylabel L_y; set cblabel "{/Symbol d}r [a_0]"
  set key off
  do for [i = 1:words(alist)] {
    a = word(alist, i)
    if (i == words(alist)) { set colorbox user origin (1 - 130.0 / width),(70.0 / height) size 18.0 / width,(1 - 180.0 / height) } \
    else { unset colorbox }
    count = system(sprintf("%s 'data { k++ } END { print k + 0 }' %s", tsv, spots(a)))
    set title sprintf("(%c) A = %s: %s soft spot%s%s", 96 + i, a, count, count eq "1" ? "" : "s", \
      K > 1 ? sprintf("; %s over %d packings", mean_count(a), K) : "")
    splot map(a) using "x":"y":"delta_r" with pm3d notitle, \
          spots(a) using "x":"y":"delta_r" with points pt 6 ps 2 lw 2 lc rgb "black" notitle
    if (exists("layout")) { print sprintf("panel %s x %.10g %.10g y %.10g %.10g", a, GPVAL_X_MIN, GPVAL_X_MAX, GPVAL_Y_MIN, GPVAL_Y_MAX) }
  }
  unset multiplot
  set output
}
