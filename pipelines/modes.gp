# The modes of a loaded packing (pipelines/modes.mk): the density of states,
# the participation ratio against omega, and the four lowest modes above
# zero as arrows at the grains (each mode scaled to its largest arrow).
# Called with dir, out (the files less .png, .pdf), p and n set. The tables'
# '#' lines are comments to gnuplot, their first line the column names.
set datafile columnheaders
do for [term in "png pdf"] {
  if (term eq "png") { set terminal pngcairo size 1400,1000 font ",11"; set output out.'.png' } \
  else { set terminal pdfcairo size 14in,10in font ",11"; set output out.'.pdf' }
  unset title
  set size noratio
  set multiplot layout 3,2 title sprintf("Normal modes: N = %s, p = %s (g = 10, a_0 = 1, m_{small} = 1)", n, p)
  set xlabel "{/Symbol w}"
  set ylabel "density of states"
  set key off
  set size noratio
  plot dir.'/dos.tsv' using 1:3 with steps lw 2 lc rgb "#1f77b4"
  set ylabel "participation ratio"
  set logscale y
  plot dir.'/modes.tsv' using ($3 > 0 && $5 < 1e-3 ? $2 : NaN):4 with points pt 7 ps 0.5 lc rgb "#d62728"
  unset logscale y
  set xlabel "x"
  set ylabel "y"
  set size ratio -1
  modes = system("awk '!/^#/ && h++ && !($1 in s) { s[$1]; printf \"%s \", $1 }' ".dir."/shapes.tsv")
  do for [k in modes] {
    big = real(system("awk -v k=".k." '!/^#/ && h++ && $1 == k { a = sqrt($7 * $7 + $8 * $8); if (a > m) m = a } END { print m }' ".dir."/shapes.tsv"))
    w = real(system("awk -v k=".k." '!/^#/ && h++ && $1 == k { print $2; exit }' ".dir."/shapes.tsv"))
    set title sprintf("mode %s, {/Symbol w} = %.4g", k, w)
    plot dir.'/shapes.tsv' using ($1 == k ? $4 : NaN):5:($6 / 2) with circles lc rgb "gray70", \
         '' using ($1 == k ? $4 : NaN):5:(2.5 * $7 / big):(2.5 * $8 / big) with vectors head filled size 0.15,20 lc rgb "#1f77b4"
  }
  unset multiplot
}
