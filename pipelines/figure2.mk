# Figure 2 of the paper: compressional driving. (a) eta(omega) at one A for
# every p; (b) omega_0 against p for several A, fits omega_0 ~ p^beta;
# (c) eta(omega) at one p for every A; (d) omega_0 against A for several p,
# fits omega_0 ~ A^beta (beta < 0: it softens). Lists in pipelines/presets.mk.
$(eval $(call powerlaw_figure,figure2,compress,Compressional driving))
