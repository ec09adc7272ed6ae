# make help: the targets and the variables a user sets, after what the
# including Makefile builds (BUILD_HELP; none when installed). The README
# says more of each.
define STUDY_HELP
Studies (pipelines/*.mk; outputs under STUDY, default out/PRESET):
  make demo               a 700-grain compressional sweep, fitted and drawn (out/demo/eta.png)
  make figure2 figure4 figure5 figure6 figure7   the paper's figures (PNG, PDF and their tables)
  make modes              the demo packing's normal modes beside its soft spots (out/modes/modes.png)
  make readouts           the study read by each readout of READOUTS, in STUDY/readout-R (sweeps shared)
  make nrus               the NRUS analysis: the shift against the dynamic strain, tracking, recovery
Variables:
  PRESET=paper|paper-ensemble|ensemble|quick|tiny   the scale (default quick)
  SEEDS="1 2 3"           the packings of an ensemble (default STUDY_SEED, one)
  STUDY=DIR               the study's directory and its store of simulations (default out/PRESET)
  RUN="srun -n1"          a launcher for every simulation
  PROGRESS=always         progress lines and summaries of the long runs, for a batch log
  LOAD_FLAGS, DRIVE_FLAGS, SWEEP_DIRECTION=down|updown   the protocol choices the paper leaves open
  READOUT=max|local|lorentzian, PEAK_BRANCH=up|down   how omega_0 is read off a sweep, on which branch
  READOUTS, READOUT_FIGURES   make readouts: the readouts and the figures it reads
  NRUS_READOUT            make nrus: the readout of its peaks (default local)
  FILTER_ETA, FIT_PEAK    a step between gr-spectrum and gr-fit, the command that fits a peak
  DEMO_N DEMO_SEED DEMO_P DEMO_A DEMO_OMEGA   the demo's packing, load, amplitude and grid
  MODES_A MODES_SWEEP MODES_LOCALISED   make modes: its sweep, and how many localised modes it draws
endef

.PHONY: help
help:
	@: $(if $(BUILD_HELP),$(info $(BUILD_HELP))$(info ))$(info $(STUDY_HELP))
