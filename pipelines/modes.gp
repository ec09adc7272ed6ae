# The modes of a loaded packing (pipelines/modes.mk): the density of states,
# the participation ratio against omega, the four lowest modes above zero
# as arrows at the grains (each mode scaled to its largest arrow), and, on
# the same grains, gr-softspots' map of a driven sweep of that state beside
# the grains' share of its localised low-frequency modes. Called with dir,
# out (the files less .png, .pdf), p, n, A and tsv set; columns by name
# (gnuplot's columnheaders, pipelines/tsv-awk).
load system("dirname '".ARG0."'")."/style.gp"
set datafile columnheaders
shapes = dir.'/shapes.tsv'
modes = system(sprintf("%s 'data && !(v(\"mode\") in s) { s[v(\"mode\")]; printf \"%%s \", v(\"mode\"); if (++c == 4) exit }' %s", tsv, shapes))
shape_of(k, prog) = real(system(sprintf("%s -v k=%s 'data && v(\"mode\") == k { %s }' %s", tsv, k, prog, shapes)))
# the localised modes ("# localised mode K: ..." lines of localised.tsv)
chosen = system("awk '/^# localised mode/ { sub(\":\", \"\", $4); printf \"%s \", $4 }' ".dir."/localised.tsv")
is_chosen(k) = strstrt(" ".chosen, sprintf(" %d ", k)) > 0
spots = system(sprintf("%s 'data { n++ } END { print n + 0 }' %s/spots.tsv", tsv, dir)) + 0
w_spots = real(system(sprintf("%s 'data { print v(\"omega\"); exit }' %s/spots.tsv", tsv, dir)))
box = system(sprintf("%s 'data { r = v(\"diameter\") / 2; x = v(\"x\"); y = v(\"y\"); if (!n++ || x - r < a) a = x - r; if (n == 1 || x + r > b) b = x + r; if (n == 1 || y - r < c) c = y - r; if (n == 1 || y + r > d) d = y + r } END { print a, b, c, d }' %s/localised.tsv", tsv, dir))
x_lo = real(word(box, 1)); x_hi = real(word(box, 2)); y_lo = real(word(box, 3)); y_hi = real(word(box, 4))
# Modes by their rank above the zero modes (the first shape is the lowest
# above zero), the number of modes.tsv beside: "mode 775" alone says nothing.
first = real(word(modes, 1))
nth(k) = (r = int(k - first + 1), r % 100 >= 11 && r % 100 <= 13 ? sprintf("%dth", r) : \
  sprintf("%d%s", r, word("th st nd rd th th th th th th", r % 10 + 1)))
ranks = ""; do for [k in chosen] { ranks = ranks.(ranks eq "" ? "" : ", ").nth(real(k)) }
# Every panel of one width: fixed margins, one cell shape, the same ranges for
# the pictures of the box, and a canvas whose rows take the box's shape.
cell_w = 700
cell_h = int(0.8 * cell_w * (y_hi - y_lo) / (x_hi - x_lo)) + 110
height = 4 * cell_h + 90
# layout=FILE (a test's): each picture's ranges and drawn width, in pixels, to FILE.
if (exists("layout")) { set print layout }
do for [term in terminals] {
  if (term eq "pngcairo") { set terminal pngcairo size 2 * cell_w,height font ",11"; set output out.'.png' } \
  else { if (term eq "pdfcairo") { set terminal pdfcairo size 2 * cell_w / 100.0,height / 100.0 font ",11"; set output out.'.pdf' } \
  else { set terminal dumb size 200,80; set output out.'.txt' } }
  unset title
  set size noratio
  set multiplot layout 4,2 margins 0.06,0.94,60.0 / height,1 - 90.0 / height spacing 0.13,110.0 / height \
    title sprintf("Normal modes: N = %s, p = %s\n{/*0.8 %s}", n, p, L_units)
  set xlabel L_omega
  set ylabel "density of states [t_0/rad]"
  set key off
  plot dir.'/dos.tsv' using "omega":"dos" with steps lw 2 lc rgb "#3b528b"
  if (exists("layout")) { print sprintf("plot dos width %d", GPVAL_TERM_XMAX - GPVAL_TERM_XMIN) }
  set ylabel "participation ratio [1]"
  set logscale y
  set key top right
  set title "modes above zero with less than 10^{-3} of their energy in the piston"
  plot dir.'/modes.tsv' using (column("omega2") > 0 && column("piston") < 1e-3 ? column("omega") : NaN):"participation" \
         with points pt 7 ps 0.5 lc rgb "#21918c" title "modes", \
       '' using (column("omega2") > 0 && is_chosen(column("mode")) ? column("omega") : NaN):"participation" \
         with points pt 6 ps 2 lw 2 lc rgb "black" title "localised, drawn below"
  if (exists("layout")) { print sprintf("plot participation width %d", GPVAL_TERM_XMAX - GPVAL_TERM_XMIN) }
  unset logscale y
  set key off
  set xlabel L_x
  set ylabel L_y
  set size ratio -1
  set xrange [x_lo:x_hi]
  set yrange [y_lo:y_hi]
  do for [k in modes] {
    big = shape_of(k, "a = sqrt(v(\"dx\") ^ 2 + v(\"dy\") ^ 2); if (a > m) m = a } END { print m")
    w = shape_of(k, "print v(\"omega\"); exit")
    set title sprintf("the %s mode above zero (modes.tsv: mode %s), {/Symbol w} = %.4g rad/t_0\n{/*0.9 arrows: displacement, the largest 2.5 a_0}", nth(real(k)), k, w)
    plot shapes using (column("mode") == k ? column("x") : NaN):"y":(column("diameter") / 2) with circles lc rgb "gray70", \
         '' using (column("mode") == k ? column("x") : NaN):"y":(2.5 * column("dx") / big):(2.5 * column("dy") / big) \
         with vectors head filled size 0.15,20 lc rgb "#3b528b"
    if (exists("layout")) { print sprintf("picture %s x %.10g %.10g y %.10g %.10g width %d", k, GPVAL_X_MIN, GPVAL_X_MAX, GPVAL_Y_MIN, GPVAL_Y_MAX, GPVAL_TERM_XMAX - GPVAL_TERM_XMIN) }
  }
  # The same grains (the loaded state) and ranges in both maps; the soft spots (+) in both.
  set title sprintf("soft spots: gr-softspots' map of {/Symbol d}r, %d spots (+)\n{/*0.9 a sweep at A = %s f_0, at its largest {/Symbol h}: {/Symbol w} = %.4g rad/t_0}", spots, A, w_spots)
  # The colour boxes in the gaps right of the maps, so that the maps keep the width of the rows above.
  cell_y = 60.0 / height; cell_dy = (1 - 150.0 / height - 3 * 110.0 / height) / 4
  set colorbox user origin 0.443,cell_y size 0.012,cell_dy
  set cblabel "{/Symbol d}r [a_0]"
  plot dir.'/softmap.tsv' using "x":"y":"delta_r" with image, \
       dir.'/localised.tsv' using "x":"y":(column("diameter") / 2) with circles lc rgb "gray40", \
       dir.'/spots.tsv' using "x":"y" with points pt 1 ps 3 lw 3 lc rgb "#fde725"
  if (exists("layout")) { print sprintf("picture softmap x %.10g %.10g y %.10g %.10g width %d", GPVAL_X_MIN, GPVAL_X_MAX, GPVAL_Y_MIN, GPVAL_Y_MAX, GPVAL_TERM_XMAX - GPVAL_TERM_XMIN) }
  set title sprintf("each grain's share of the energy of the %d low modes\nof lowest participation ratio {/*0.9 (the %s above zero)}", words(chosen), ranks)
  # log colours: a mode's halo beyond its few most moving grains shows too
  set colorbox user origin 0.945,cell_y size 0.012,cell_dy
  set cblabel "share [1]"
  set logscale cb
  set cbrange [1e-4:*]
  set format cb "10^{%T}"
  plot dir.'/localised.tsv' using "x":"y":(column("diameter") / 2):(column("share") > 1e-4 ? column("share") : 1e-4) \
         with circles fill solid border lc rgb "gray40" lc palette, \
       dir.'/spots.tsv' using "x":"y" with points pt 1 ps 3 lw 3 lc rgb "#fde725"
  if (exists("layout")) { print sprintf("picture localised x %.10g %.10g y %.10g %.10g width %d", GPVAL_X_MIN, GPVAL_X_MAX, GPVAL_Y_MIN, GPVAL_Y_MAX, GPVAL_TERM_XMAX - GPVAL_TERM_XMIN) }
  unset multiplot
  set autoscale xy
  unset logscale cb
  set colorbox default
  set autoscale cb
  set format cb
}
