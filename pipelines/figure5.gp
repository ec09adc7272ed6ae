# Figure 5 from pipelines/figure5.mk: Delta omega_0 against p, the mean over
# the packings with its standard error (err; for one packing, the errors of
# its two omega_0 combined), and each packing's as open circles; omega_0 as
# readout (READOUT) reads it.
load system("dirname '".ARG0."'")."/style.gp"
set datafile columnheaders
K = words(seeds)
do for [term_name in "pngcairo pdfcairo"] {
  if (term_name eq "pngcairo") { set terminal pngcairo size 800,600 font ",12"; set output out.".png" }
  else { set terminal pdfcairo size 8in,6in font ",12"; set output out.".pdf" }
  set title sprintf("{/Symbol D}{/Symbol w}_0 = {/Symbol w}_0(A = 0.005) - {/Symbol w}_0(A = 0.030) (preset %s, N = %s, %d packing%s)\n{/*0.7 {/Symbol w}_0 read by gr-fit --peak --readout %s}\n{/*0.7 %s}", preset, n, K, K > 1 ? "s" : "", readout, L_units)
  set xlabel L_p; set ylabel "{/Symbol D}{/Symbol w}_0 [rad/t_0]"
  set xzeroaxis lt 0
  set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05
  set key top right
  plot dir."/delta-omega0.tsv" using "p":"delta_mean":err with yerrorlines pt 7 lw 1.5 lc rgb "#3b528b" \
         title K > 1 ? "mean over the packings ± standard error" : "", \
       for [s in (K > 1 ? seeds : "")] sprintf("%s/s%s/delta-omega0.tsv", dir, s) using "p":"delta" with points pt 6 ps 0.7 lc rgb "#21918c" \
         title (s eq word(seeds, 1) ? "each packing" : "")
  set output
}
