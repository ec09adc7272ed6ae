# Figure 5 from pipelines/figure5.mk: Delta omega_0 against p, with the
# errors of the two fitted omega_0 combined.
load system("dirname '".ARG0."'")."/style.gp"
set datafile columnheaders
do for [term_name in "pngcairo pdfcairo"] {
  if (term_name eq "pngcairo") { set terminal pngcairo size 800,600 font ",12"; set output out.".png" }
  else { set terminal pdfcairo size 8in,6in font ",12"; set output out.".pdf" }
  set title sprintf("{/Symbol D}{/Symbol w}_0 = {/Symbol w}_0(A = 0.005) - {/Symbol w}_0(A = 0.030) (preset %s, N = %s)\n{/*0.7 %s}", preset, n, L_units)
  set xlabel L_p; set ylabel "{/Symbol D}{/Symbol w}_0 [rad/t_0]"
  set key off
  set xzeroaxis lt 0
  set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05
  plot dir."/delta-omega0.tsv" using "p":"delta":"delta_err" with yerrorlines pt 7 lw 1.5 lc rgb "#3b528b"
  set output
}
