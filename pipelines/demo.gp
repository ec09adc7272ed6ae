# eta(omega) of the demo sweep with omega_0 as gr-fit --peak --readout reads
# it (a line, and a cross at the peak with the error of omega_0; and the
# curve it reads omega_0 off, where the readout has one),
# beside the linear response of the same loaded state (the A -> 0 limit,
# gr-modes --response) with its omega_0, and <Z_c> on the right axis.
# Called with dir, out (the files less .png, .pdf), A, p, n, readout and tsv set
# (pipelines/demo.mk).
load system("dirname '".ARG0."'")."/style.gp"
set datafile columnheaders
omega0 = number_of(dir.'/peak.tsv', "omega0"); err = number_of(dir.'/peak.tsv', "omega0_err")
lin0 = number_of(dir.'/linear-peak.tsv', "omega0"); lin_err = number_of(dir.'/linear-peak.tsv', "omega0_err")
c_eta = "#3b528b"; c_lin = "#21918c"; c_z = "#5ec962"
set title sprintf("Compressional sweep: N = %s, p = %s, A = %s\n{/*0.8 %s}", n, p, A, L_units)
set xlabel L_omega
set ylabel L_eta
set y2label L_zc
set ytics nomirror
set y2tics
set yrange [0:*]
if (!is_nan(omega0)) { set arrow 1 from omega0, graph 0 to omega0, graph 1 nohead lw 1.5 lc rgb c_eta }
if (!is_nan(lin0)) { set arrow 2 from lin0, graph 0 to lin0, graph 1 nohead dt 2 lw 1.5 lc rgb c_lin }
# The key says how large the error bars are: most are smaller than the points.
sem_top = range_of(dir.'/eta.tsv', "eta_sem", "")
sem_text = sem_top eq "" ? "no standard errors (eta\\_sem nan)" : \
  sprintf("error bars: eta\\_sem, at most %.2g, most within the points", real(word(sem_top, 2)))
set key outside below center Left reverse maxcols 2 font ",11"
do for [term_name in terminals] {
  if (term_name eq "pngcairo") { set terminal pngcairo size 1000,750 font ",12"; set output out.'.png' } \
  else { if (term_name eq "pdfcairo") { set terminal pdfcairo size 10in,7.5in font ",12"; set output out.'.pdf' } \
  else { set terminal dumb size 200,60; set output out.'.txt' } }
plot dir.'/eta.tsv' using "omega":"eta":"eta_sem" with yerrorbars pt 7 ps 1 lc rgb c_eta notitle, \
     NaN with points pt 7 ps 1 lc rgb c_eta title sprintf("{/Symbol h} at A = %s (gr-spectrum); %s", A, sem_text), \
     dir.'/curve.tsv' using "omega":"eta" with lines lw 2 lc rgb c_eta notitle, \
     NaN with linespoints pt 2 ps 2 lw 1.5 lc rgb c_eta \
       title sprintf("gr-fit --peak --readout %s: {/Symbol w}_0 = %s (the cross, the line; its curve where it has one)", readout, pm(omega0, err)), \
     dir.'/linear-eta.tsv' using "omega":"eta" with lines dt 2 lw 2 lc rgb c_lin \
       title sprintf("linear response, A {/Symbol \256} 0 (gr-modes --response): {/Symbol w}_0 = %s", pm(lin0, lin_err)), \
     dir.'/peak.tsv' using "omega0":(column("baseline") + column("height")):"omega0_err" with xerrorbars pt 2 ps 2 lw 1.5 lc rgb c_eta notitle, \
     dir.'/linear-peak.tsv' using "omega0":(column("baseline") + column("height")):"omega0_err" with xerrorbars pt 2 ps 2 lw 1.5 lc rgb c_lin notitle, \
     dir.'/contacts.tsv' using "omega":"z_mean" axes x1y2 with linespoints pt 6 lc rgb c_z title "<Z_c> (gr-contacts), right axis"
}
