# Builds the paper's example models: for each example its design models (fine
# geometry meshes of the original and the changed parameter sets, MSH 4.1 with
# parametric coordinates) and its original analysis mesh (MEDIT, refs =
# mesh-model ids). `make -C examples all`, or `make -C examples <name>`.
# The rules shared by all examples are in example.mk; each example's
# parameters and meshing choices are in <name>/params.mk.

EXAMPLES := plate2d dodecahedron notch lshape tube cone shrink bracket booster crank

.PHONY: all clean $(EXAMPLES)

all: $(EXAMPLES)

$(EXAMPLES):
	@$(MAKE) --no-print-directory -C $@ -f ../example.mk

clean:
	rm -rf $(addsuffix /out,$(EXAMPLES))
