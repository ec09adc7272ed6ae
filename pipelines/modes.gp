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
do for [term in "png pdf"] {
  if (term eq "png") { set terminal pngcairo size 1400,1330 font ",11"; set output out.'.png' } \
  else { set terminal pdfcairo size 14in,13.3in font ",11"; set output out.'.pdf' }
  unset title
  set size noratio
  set multiplot layout 4,2 title sprintf("Normal modes: N = %s, p = %s\n{/*0.8 %s}", n, p, L_units)
  set xlabel L_omega
  set ylabel "density of states [t_0/rad]"
  set key off
  plot dir.'/dos.tsv' using "omega":"dos" with steps lw 2 lc rgb "#3b528b"
  set ylabel "participation ratio [1]"
  set logscale y
  set key top right
  set title "modes above zero with less than 10^{-3} of their energy in the piston"
  plot dir.'/modes.tsv' using (column("omega2") > 0 && column("piston") < 1e-3 ? column("omega") : NaN):"participation" \
         with points pt 7 ps 0.5 lc rgb "#21918c" title "modes", \
       '' using (column("omega2") > 0 && is_chosen(column("mode")) ? column("omega") : NaN):"participation" \
         with points pt 6 ps 2 lw 2 lc rgb "black" title "localised, drawn below"
  unset logscale y
  set key off
  set xlabel L_x
  set ylabel L_y
  set size ratio -1
  do for [k in modes] {
    big = shape_of(k, "a = sqrt(v(\"dx\") ^ 2 + v(\"dy\") ^ 2); if (a > m) m = a } END { print m")
    w = shape_of(k, "print v(\"omega\"); exit")
    set title sprintf("mode %s, {/Symbol w} = %.4g rad/t_0 (arrows: displacement, largest 2.5 a_0)", k, w)
    plot shapes using (column("mode") == k ? column("x") : NaN):"y":(column("diameter") / 2) with circles lc rgb "gray70", \
         '' using (column("mode") == k ? column("x") : NaN):"y":(2.5 * column("dx") / big):(2.5 * column("dy") / big) \
         with vectors head filled size 0.15,20 lc rgb "#3b528b"
  }
  # The same grains (the loaded state) and ranges in both maps; the soft spots (+) in both.
  set xrange [x_lo:x_hi]
  set yrange [y_lo:y_hi]
  set title sprintf("soft spots: gr-softspots' map of {/Symbol d}r at {/Symbol w} = %.4g rad/t_0 (A = %s f_0), %d spots (+)", w_spots, A, spots)
  set cblabel "{/Symbol d}r [a_0]"
  plot dir.'/softmap.tsv' using "x":"y":"delta_r" with image, \
       dir.'/localised.tsv' using "x":"y":(column("diameter") / 2) with circles lc rgb "gray40", \
       dir.'/spots.tsv' using "x":"y" with points pt 1 ps 3 lw 3 lc rgb "#fde725"
  set title sprintf("localised low-frequency modes (%s): each grain's share of their energy", chosen[1:strlen(chosen) - 1])
  # log colours: a mode's halo beyond its few most moving grains shows too
  set cblabel "share [1]"
  set logscale cb
  set cbrange [1e-4:*]
  set format cb "10^{%T}"
  plot dir.'/localised.tsv' using "x":"y":(column("diameter") / 2):(column("share") > 1e-4 ? column("share") : 1e-4) \
         with circles fill solid border lc rgb "gray40" lc palette, \
       dir.'/spots.tsv' using "x":"y" with points pt 1 ps 3 lw 3 lc rgb "#fde725"
  unset multiplot
  set autoscale xy
  unset logscale cb
  set autoscale cb
  set format cb
}
