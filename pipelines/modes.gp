# The modes of a loaded packing (pipelines/modes.mk): the density of states,
# the participation ratio against omega, the four lowest modes above zero
# as arrows at the grains (each mode scaled to its largest arrow), and, on
# the same grains, gr-softspots' map of a driven sweep of that state beside
# the grains' share of its localised low-frequency modes. Called with dir,
# out (the files less .png, .pdf), p, n and A set. The tables' '#' lines are
# comments to gnuplot, their first line the column names.
set datafile columnheaders
# the localised modes ("# localised mode K: ..." lines of localised.tsv)
chosen = system("awk '/^# localised mode/ { sub(\":\", \"\", $4); printf \"%s \", $4 }' ".dir."/localised.tsv")
is_chosen(k) = strstrt(" ".chosen, sprintf(" %d ", k)) > 0
spots = system("awk '!/^#/ && h++' ".dir."/spots.tsv | wc -l") + 0
w_spots = real(system("awk '!/^#/ && h++ { print $4; exit }' ".dir."/spots.tsv"))
box = system("awk '!/^#/ && h++ { r = $4 / 2; if (!n++ || $2 - r < a) a = $2 - r; if (n == 1 || $2 + r > b) b = $2 + r; if (n == 1 || $3 - r < c) c = $3 - r; if (n == 1 || $3 + r > d) d = $3 + r } END { print a, b, c, d }' ".dir."/localised.tsv")
x_lo = real(word(box, 1)); x_hi = real(word(box, 2)); y_lo = real(word(box, 3)); y_hi = real(word(box, 4))
do for [term in "png pdf"] {
  if (term eq "png") { set terminal pngcairo size 1400,1330 font ",11"; set output out.'.png' } \
  else { set terminal pdfcairo size 14in,13.3in font ",11"; set output out.'.pdf' }
  unset title
  set size noratio
  set multiplot layout 4,2 title sprintf("Normal modes: N = %s, p = %s (g = 10, a_0 = 1, m_{small} = 1)", n, p)
  set xlabel "{/Symbol w}"
  set ylabel "density of states"
  set key off
  set size noratio
  plot dir.'/dos.tsv' using 1:3 with steps lw 2 lc rgb "#1f77b4"
  set ylabel "participation ratio"
  set logscale y
  set key top right
  plot dir.'/modes.tsv' using ($3 > 0 && $5 < 1e-3 ? $2 : NaN):4 with points pt 7 ps 0.5 lc rgb "#d62728" title "modes", \
       '' using ($3 > 0 && is_chosen($1) ? $2 : NaN):4 with points pt 6 ps 2 lw 2 lc rgb "black" title "localised, drawn below"
  unset logscale y
  set key off
  set xlabel "x"
  set ylabel "y"
  set size ratio -1
  modes = system("awk '!/^#/ && h++ && !($1 in s) { s[$1]; printf \"%s \", $1; if (++c == 4) exit }' ".dir."/shapes.tsv")
  do for [k in modes] {
    big = real(system("awk -v k=".k." '!/^#/ && h++ && $1 == k { a = sqrt($7 * $7 + $8 * $8); if (a > m) m = a } END { print m }' ".dir."/shapes.tsv"))
    w = real(system("awk -v k=".k." '!/^#/ && h++ && $1 == k { print $2; exit }' ".dir."/shapes.tsv"))
    set title sprintf("mode %s, {/Symbol w} = %.4g", k, w)
    plot dir.'/shapes.tsv' using ($1 == k ? $4 : NaN):5:($6 / 2) with circles lc rgb "gray70", \
         '' using ($1 == k ? $4 : NaN):5:(2.5 * $7 / big):(2.5 * $8 / big) with vectors head filled size 0.15,20 lc rgb "#1f77b4"
  }
  # The same grains (the loaded state) and ranges in both maps; the soft spots (+) in both.
  set xrange [x_lo:x_hi]
  set yrange [y_lo:y_hi]
  set palette defined (0 "white", 0.3 "#fdd49e", 0.7 "#ef6548", 1 "#7f0000")
  set title sprintf("soft spots: gr-softspots' map of {/Symbol d}r at {/Symbol w} = %.4g (A = %s), %d spots (+)", w_spots, A, spots)
  set cblabel "{/Symbol d}r"
  plot dir.'/softmap.tsv' using 1:2:3 with image, \
       dir.'/localised.tsv' using 2:3:($4 / 2) with circles lc rgb "gray40", \
       dir.'/spots.tsv' using 1:2 with points pt 1 ps 3 lw 3 lc rgb "#1f77b4"
  set title sprintf("localised low-frequency modes (%s): each grain's share of their energy", chosen[1:strlen(chosen) - 1])
  # log colours: a mode's halo beyond its few most moving grains shows too
  set cblabel "share"
  set logscale cb
  set cbrange [1e-4:*]
  set format cb "10^{%T}"
  plot dir.'/localised.tsv' using 2:3:($4 / 2):($5 > 1e-4 ? $5 : 1e-4) with circles fill solid border lc rgb "gray40" lc palette, \
       dir.'/spots.tsv' using 1:2 with points pt 1 ps 3 lw 3 lc rgb "#1f77b4"
  unset multiplot
  set autoscale xy
  unset logscale cb
  set autoscale cb
  set format cb
}
