# eta(omega) of the demo sweep, the fitted Lorentzian, omega_0 marked, and
# <Z_c> on the right axis. Called with dir, out (the file less .png), A, p, n
# and tsv set (pipelines/demo.mk).
set terminal pngcairo size 900,600 font ",12"
set output out.'.png'
set datafile columnheaders
column_of(f, name) = system(sprintf("%s 'data { print v(\"%s\"); exit }' %s", tsv, name, f))
omega0 = real(column_of(dir.'/peak.tsv', "omega0"))
err = real(column_of(dir.'/peak.tsv', "omega0_err"))
set title sprintf("Compressional sweep: N = %s, p = %s, A = %s", n, p, A)
set xlabel "{/Symbol w} (rad per time unit; g = 10, a_0 = 1, m_{small} = 1)"
set ylabel "{/Symbol h} = S_b / S_t at the drive frequency"
set y2label "<Z_c>"
set ytics nomirror
set y2tics
set arrow from omega0, graph 0 to omega0, graph 1 nohead dt 2 lc rgb "gray40"
set label sprintf("{/Symbol w}_0 = %.4f ± %.1g", omega0, err) at omega0, graph 0.95 offset 1,0
set key at graph 0.98, graph 0.62 right
plot dir.'/eta.tsv' using "omega":"eta" with points pt 7 ps 1.2 lc rgb "#1f77b4" title "{/Symbol h} (gr-spectrum)", \
     dir.'/curve.tsv' using "omega":"eta" with lines lw 2 lc rgb "#d62728" title "split Lorentzian fit (gr-fit --peak)", \
     dir.'/contacts.tsv' using "omega":"z_mean" axes x1y2 with linespoints pt 6 lc rgb "#2ca02c" title "<Z_c> (gr-contacts)"
