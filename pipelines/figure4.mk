# Figure 4 of the paper: shear driving, the four panels of figure 2.
$(eval $(call powerlaw_figure,figure4,shear,Shear driving))
