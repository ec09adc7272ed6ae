# Scales of the studies. PRESET=paper is the paper's (N = 700, the lists of
# its captions); quick shows the same trends in minutes; tiny runs every
# figure end to end in CI. A preset sets the packing size, the reference
# frequency (near omega_0 at p = 0.005, small A) and the number of
# frequencies of a sweep, and the lists each figure sweeps.
PRESET ?= quick

ifeq ($(PRESET),paper)
  STUDY_N      = 700
  OMEGA_REF    = 0.02
  OMEGA_COUNT  = 36
  FIG2_P       = 0.0050 0.0055 0.0060 0.0065 0.0070 0.0075 0.0080 0.0090 0.0100 0.0110 0.0120 0.0130 0.0140
  FIG2_P_AMPS  = 0.015 0.020 0.025 0.030
  FIG2_A       = 0.010 0.012 0.014 0.015 0.016 0.018 0.020 0.022 0.024 0.025 0.026 0.028 0.030 0.032 0.034 0.036 0.038 0.040
  FIG2_A_PRESS = 0.005 0.007 0.009 0.011
else ifeq ($(PRESET),quick)
  STUDY_N      = 150
  OMEGA_REF    = 0.065
  OMEGA_COUNT  = 24
  FIG2_P       = 0.005 0.007 0.010 0.014 0.020 0.028
  FIG2_P_AMPS  = 0.005 0.015 0.025
  FIG2_A       = 0.005 0.010 0.015 0.020 0.030 0.040
  FIG2_A_PRESS = 0.005 0.010 0.020
else ifeq ($(PRESET),tiny)
  STUDY_N      = 40
  OMEGA_REF    = 0.15
  OMEGA_COUNT  = 10
  FIG2_P       = 0.005 0.010 0.020
  FIG2_P_AMPS  = 0.005 0.025
  FIG2_A       = 0.005 0.020 0.040
  FIG2_A_PRESS = 0.005 0.020
else
  $(error PRESET must be paper, quick or tiny, not '$(PRESET)')
endif

# Panels (a) and (c) of figure 2 show eta(omega) at one A (0.025, as the
# paper) and one p (0.005).
FIG2_PANEL_A = 0.025
FIG2_PANEL_C = 0.005
STUDY_SEED  ?= 1
