# The normal modes of the demo's loaded packing (gr-modes): the density of
# states, the participation ratio of every mode, and the shapes of the four
# lowest modes above zero, drawn as arrows at the grains.
MODES_DIR ?= out/modes

$(MODES_DIR)/modes.tsv: $(DEMO_DIR)/loaded.h5 $(BIN)/gr-modes
	@mkdir -p $(@D)
	$(BIN)/gr-modes -q $< --dos $(MODES_DIR)/dos.tsv --shapes $(MODES_DIR)/shapes.tsv -o $@

$(MODES_DIR)/modes.png: $(PIPELINES)/modes.gp $(PIPELINES)/style.gp $(MODES_DIR)/modes.tsv
	gnuplot -e "dir='$(MODES_DIR)'; out='$(MODES_DIR)/modes.part'; p='$(DEMO_P)'; n='$(DEMO_N)'; tsv='$(TSV_AWK)'" $(PIPELINES)/modes.gp
	mv -f $(MODES_DIR)/modes.part.pdf $(MODES_DIR)/modes.pdf && mv -f $(MODES_DIR)/modes.part.png $@

.PHONY: modes
modes: $(MODES_DIR)/modes.png
	@echo "figure: $(MODES_DIR)/modes.png"
