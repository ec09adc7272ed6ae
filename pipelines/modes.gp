# The modes of a loaded packing (pipelines/modes.mk): the density of states,
# the participation ratio against omega, and the four lowest modes above
# zero as arrows at the grains (each mode scaled to its largest arrow).
# Called with dir, out (the files less .png, .pdf), p, n and tsv set; columns
# by name (gnuplot's columnheaders, pipelines/tsv-awk).
load system("dirname '".ARG0."'")."/style.gp"
set datafile columnheaders
shapes = dir.'/shapes.tsv'
modes = system(sprintf("%s 'data && !(v(\"mode\") in s) { s[v(\"mode\")]; printf \"%%s \", v(\"mode\") }' %s", tsv, shapes))
shape_of(k, prog) = real(system(sprintf("%s -v k=%s 'data && v(\"mode\") == k { %s }' %s", tsv, k, prog, shapes)))
do for [term in "png pdf"] {
  if (term eq "png") { set terminal pngcairo size 1400,1000 font ",11"; set output out.'.png' } \
  else { set terminal pdfcairo size 14in,10in font ",11"; set output out.'.pdf' }
  unset title
  set size noratio
  set multiplot layout 3,2 title sprintf("Normal modes: N = %s, p = %s\n{/*0.8 %s}", n, p, L_units)
  set xlabel L_omega
  set ylabel "density of states [t_0/rad]"
  set key off
  plot dir.'/dos.tsv' using "omega":"dos" with steps lw 2 lc rgb "#3b528b"
  set ylabel "participation ratio [1]"
  set logscale y
  set title "modes above zero with less than 10^{-3} of their energy in the piston"
  plot dir.'/modes.tsv' using (column("omega2") > 0 && column("piston") < 1e-3 ? column("omega") : NaN):"participation" \
    with points pt 7 ps 0.5 lc rgb "#21918c"
  unset logscale y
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
  unset multiplot
}
