# Scales of the studies. The reference frequencies (OMEGA_REF_figureN, near
# omega_0 at P_REF_figureN and small A) were read off single sweeps. PRESET=paper is the paper's (N = 700, the lists of
# its captions); quick shows the same trends in minutes; tiny runs every
# figure end to end in CI. A preset sets the packing size, the reference
# frequency (near omega_0 at p = 0.005, small A) and the number of
# frequencies of a sweep, and the lists each figure sweeps.
PRESET ?= quick

ifneq ($(filter paper paper-ensemble,$(PRESET)),)
  # paper-ensemble: the same lists over several packings (SEEDS), on the
  # grid of the ensemble preset (30 frequencies): the trends with their
  # errors over the packings, as check-trends compares them with the
  # paper's. 120 compressional sweeps a packing, shared by figures 2, 5, 6
  # and 7, and 114 shear sweeps for figure 4.
  STUDY_N      = 700
  OMEGA_REF_figure2 = 0.02
  OMEGA_COUNT  = $(if $(filter paper-ensemble,$(PRESET)),30,36)
  ifeq ($(PRESET),paper-ensemble)
    SEEDS     ?= 1 2 3 4
  endif
  figure2_P       = 0.005 0.0055 0.006 0.0065 0.007 0.0075 0.008 0.009 0.010 0.011 0.012 0.013 0.014
  figure2_P_AMPS  = 0.015 0.020 0.025 0.030
  figure2_A       = 0.010 0.012 0.014 0.015 0.016 0.018 0.020 0.022 0.024 0.025 0.026 0.028 0.030 0.032 0.034 0.036 0.038 0.040
  figure2_A_PRESS = 0.005 0.007 0.009 0.011
  # Shear peak at N = 700 (bench packing, seed 1), p = 0.3, A = 1.0, a 30-point log sweep
  # 0.01-0.3: eta 0.048 at omega 0.052-0.058, i.e. 0.065 at P_REF_figure4 = 0.5 by the p^(1/3) scaling.
  OMEGA_REF_figure4 = 0.065
  figure4_P       = 0.3 0.4 0.5 0.6 0.7 0.8
  figure4_P_AMPS  = 3.0 5.0 7.0 10.0
  figure4_A       = 1.0 1.5 2.0 2.5 3.0 3.5 4.0 4.5 5.0 5.5 6.0 6.5 7.0 7.5 8.0 8.5 9.0 9.5 10.0
  figure4_A_PRESS = 0.3 0.4 0.5 0.6 0.7 0.8
  figure5_P = 0.002 0.003 0.004 0.005 0.006 0.008 0.010 0.012 0.014
  figure6_A = 0.010 0.015 0.020 0.025 0.030
  figure6_P = 0.005 0.007 0.009 0.011
  figure7_A = 0.010 0.020 0.025 0.030
else ifeq ($(PRESET),ensemble)
  # The paper's packing size and model, 8 packings, the lists trimmed to the
  # trends: five p at A = 0.025 and five A at p = 0.005 (figure 2); six p at
  # the two amplitudes of figure 5; figures 6 and 7 at p = 0.005 on
  # figure 2's sweeps. 20 sweeps a packing.
  STUDY_N      = 700
  SEEDS       ?= 1 2 3 4 5 6 7 8
  OMEGA_REF_figure2 = 0.02
  OMEGA_COUNT  = 30
  figure2_P       = 0.005 0.0065 0.008 0.011 0.014
  figure2_P_AMPS  = 0.025
  figure2_A       = 0.010 0.015 0.020 0.025 0.030
  figure2_A_PRESS = 0.005
  OMEGA_REF_figure4 = 0.065
  figure4_P       = 0.3 0.5 0.8
  figure4_P_AMPS  = 3.0
  figure4_A       = 1.0 2.0 3.0 5.0 7.0
  figure4_A_PRESS = 0.5
  figure5_P = 0.002 0.003 0.004 0.005 0.008 0.014
  figure6_A = 0.010 0.020 0.030
  figure6_P = 0.005
  figure7_A = 0.010 0.020 0.025 0.030
else ifeq ($(PRESET),quick)
  STUDY_N      = 150
  OMEGA_REF_figure2 = 0.065
  OMEGA_COUNT  = 24
  figure2_P       = 0.005 0.007 0.010 0.014 0.020 0.028
  figure2_P_AMPS  = 0.005 0.015 0.025
  figure2_A       = 0.005 0.010 0.015 0.020 0.030 0.040
  figure2_A_PRESS = 0.005 0.010 0.020
  OMEGA_REF_figure4 = 0.15
  figure4_P       = 0.3 0.4 0.5 0.6 0.8
  figure4_P_AMPS  = 3.0 7.0
  figure4_A       = 1.0 2.0 3.0 5.0 7.0 10.0
  figure4_A_PRESS = 0.3 0.5 0.8
  figure5_P = 0.002 0.005 0.010 0.020
  figure6_A = 0.010 0.020 0.030
  figure6_P = 0.005 0.010
  figure7_A = 0.010 0.020 0.030
else ifeq ($(PRESET),tiny)
  STUDY_N      = 40
  OMEGA_REF_figure2 = 0.15
  OMEGA_COUNT  = 10
  figure2_P       = 0.005 0.010 0.020
  figure2_P_AMPS  = 0.005 0.025
  figure2_A       = 0.005 0.020 0.040
  figure2_A_PRESS = 0.005 0.020
  OMEGA_REF_figure4 = 0.25
  figure4_P       = 0.3 0.5 0.8
  figure4_P_AMPS  = 3.0
  figure4_A       = 1.0 3.0 10.0
  figure4_A_PRESS = 0.5
  figure5_P = 0.005 0.020
  figure6_A = 0.010 0.030
  figure6_P = 0.005
  figure7_A = 0.010 0.030
else
  $(error PRESET must be paper, paper-ensemble, ensemble, quick or tiny, not '$(PRESET)')
endif

# Panels (a) and (c) of figure 2 show eta(omega) at one A (0.025, as the
# paper) and one p (0.005); of figure 4 at A = 2 and p = 0.5.
figure2_PANEL_A = 0.025
figure2_PANEL_C = 0.005
figure4_PANEL_A = 2.0
figure4_PANEL_C = 0.5
P_REF_figure2 = 0.005
P_REF_figure4 = 0.5
# Figures 5 to 7 drive compressionally, about the frequencies of figure 2.
OMEGA_REF_figure5 = $(OMEGA_REF_figure2)
OMEGA_REF_figure6 = $(OMEGA_REF_figure2)
OMEGA_REF_figure7 = $(OMEGA_REF_figure2)
P_REF_figure5 = 0.005
P_REF_figure6 = 0.005
P_REF_figure7 = 0.005
figure6_PANEL = 0.005
figure7_PANEL = 0.005
# Soft spots: single grains that move more than their neighbours by 5.5
# robust spreads (gr-softspots(1), SINGLE GRAINS: fixed once on synthetic
# maps, the same for every N, p and A). The figures of earlier versions
# counted map maxima above an absolute 0.02 a0, set on the quick maps:
# figure7_CRITERION="--threshold 0.02".
figure7_CRITERION ?= --outliers 5.5
STUDY_SEED  ?= 1
