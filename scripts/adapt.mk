# The paper's pipeline (ARCHITECTURE §6): carry an old mesh over to a changed
# design model and repair it only where it has to.
#
#   make -f scripts/adapt.mk OUT=DIR OLD_MESH=old.mesh OLD_MODEL=old.msh \
#        NEW_MODEL=new.msh [OLD_VT=old.vt.json] [RADIUS_EDGE=2.5] [MIN_DIHEDRAL=10]
#
# Stages, each a file target with its JSON report in a side file:
#   vtcopy   -> DIR/new.vt.json, DIR/map.json          (§3)
#   reassign -> DIR/copied.mesh                         (§4.1)
#   smooth   -> DIR/smoothed.mesh                       (§4.2)
#   gate     -> DIR/gate.json, DIR/gate.status          (quality; 0 pass, 1 fail)
#   repair   -> DIR/repaired.mesh: the gate passed: the smoothed mesh as is;
#               failed: simplices -> refine (§5.1.1) then smooth again;
#               hexahedra -> needs `hexsheet` (§5.2), which does not exist yet:
#               the pipeline stops with exit 1 saying so.
#   final    -> DIR/final.mesh, DIR/final-gate.json
#   summary  -> DIR/summary.json (every stage's report, in order)
# The exit status is the final gate's: 0 the mesh meets the requirements,
# 1 it does not (the mesh and reports are still written), 3 bad input.
# A sweep is this file run once per new model, in parallel with `make -j`
# (see examples/Makefile's `sweep-<name>` targets).

ifndef OUT
$(error OUT is not set: make -f scripts/adapt.mk OUT=DIR OLD_MESH=... OLD_MODEL=... NEW_MODEL=...)
endif
ifndef OLD_MESH
$(error OLD_MESH is not set)
endif
ifndef OLD_MODEL
$(error OLD_MODEL is not set)
endif
ifndef NEW_MODEL
$(error NEW_MODEL is not set)
endif

TOP          := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/..)
BIN          ?= $(TOP)/build/bin
PYTHON       ?= /usr/bin/python3
RADIUS_EDGE  ?= 2.5
MIN_DIHEDRAL ?= 5
SCALED_JACOBIAN ?= 0.2
HEX_EDGE_RATIO ?= 4
# Mean-ratio optimisation, two sweeps: on booster it leaves 27 tets over
# radius-edge 2.5 (smart Laplacian: 235) for about 1 s of CPU.
SMOOTH_FLAGS ?= --method optimize --iterations 2
REFINE_FLAGS ?=
QUIET        ?= -q

# The gate on simplices is the paper's radius-edge bound plus no slivers and
# no inverted element; on hexahedra a scaled-Jacobian floor and an edge-ratio
# ceiling: a copied hex mesh stays valid where the model stretched, but its
# elements there get long (the paper's Figures 2 and 11), which smoothing
# cannot undo and whisker-sheet splitting is for.
SIMPLEX_GATE := --require "inverted==0" --require "radius_edge<=$(RADIUS_EDGE)" --require "min_dihedral>=$(MIN_DIHEDRAL)"
HEX_GATE     := --require "inverted==0" --require "scaled_jacobian>=$(SCALED_JACOBIAN)" --require "edge_ratio<=$(HEX_EDGE_RATIO)"

VT_FLAG := $(if $(OLD_VT),--vt $(OLD_VT))

# Make exits 2 whenever a recipe fails, whatever the tool said. The stage that
# fails records the status it means (ARCHITECTURE §4: 1 a check failed, 3 bad
# input, 4 internal) in OUT/exit.status; scripts/adapt exits with it.
OR_FAIL        = || { rc=$$?; echo $$rc > $(OUT)/exit.status; exit $$rc; }
# reassign's 1 (the copy has inverted elements) is not a failure: smoothing
# untangles them.
OR_FAIL_OVER_1 = || { rc=$$?; [ $$rc -eq 1 ] || { echo $$rc > $(OUT)/exit.status; exit $$rc; }; }

.DELETE_ON_ERROR:
.PHONY: all
all: $(OUT)/summary.json
	@status=$$(cat $(OUT)/final.status); \
	 if [ "$$status" != 0 ]; then echo "adapt: final gate failed: see $(OUT)/final-gate.json" >&2; \
	   echo $$status > $(OUT)/exit.status; fi; \
	 exit $$status

$(OUT)/.dir:
	@mkdir -p $(OUT) && touch $@

# ---- §3: virtual topology copy and parameter check ----
$(OUT)/new.vt.json $(OUT)/map.json &: $(OLD_MODEL) $(NEW_MODEL) $(OLD_VT) | $(OUT)/.dir
	$(BIN)/vtcopy $(QUIET) --from $(OLD_MODEL) $(VT_FLAG) --to $(NEW_MODEL) \
	  -o $(OUT)/new.vt.json --map $(OUT)/map.json --json $(OUT)/vtcopy.json $(OR_FAIL)

# ---- §4.1: mesh reassignment ----
$(OUT)/copied.mesh: $(OLD_MESH) $(OUT)/map.json $(OUT)/new.vt.json
	$(BIN)/reassign $(QUIET) -i $(OLD_MESH) --from $(OLD_MODEL) --to $(NEW_MODEL) \
	  --map $(OUT)/map.json --vt $(OUT)/new.vt.json -o $@ --json $(OUT)/reassign.json \
	  $(OR_FAIL_OVER_1)

# ---- §4.2: smoothing ----
$(OUT)/smoothed.mesh: $(OUT)/copied.mesh
	$(BIN)/smooth $(QUIET) -i $< --model $(NEW_MODEL) --vt $(OUT)/new.vt.json $(SMOOTH_FLAGS) \
	  -o $@ --json $(OUT)/smooth.json $(OR_FAIL)

# ---- the quality gate: its exit status decides which repairs run ----
$(OUT)/gate.status: $(OUT)/smoothed.mesh
	@gate='$(SIMPLEX_GATE)'; \
	 if $(PYTHON) $(TOP)/scripts/mesh_kind.py $< | grep -q hex; then gate='$(HEX_GATE)'; fi; \
	 eval $(BIN)/quality $(QUIET) -i $< --json $(OUT)/gate.json $$gate; rc=$$?; \
	 if [ $$rc -gt 1 ]; then echo $$rc > $(OUT)/exit.status; exit $$rc; fi; echo $$rc > $@

# ---- §5: connectivity repair, only where the gate failed ----
# Later stages slot in here: coarsening (§5.1.3) where elements shrank, and
# whisker-sheet removal/split (§5.2.2) for hexahedral meshes.
# After refine the mesh is smoothed again; smoothing optimises the mean ratio
# and may push a refined tet back over the radius-edge bound, so its result
# is kept only when it still passes the gate (refined-smoothed.status);
# otherwise the refined mesh goes on as it is.
$(OUT)/repaired.mesh: $(OUT)/smoothed.mesh $(OUT)/gate.status
	@if [ "$$(cat $(OUT)/gate.status)" = 0 ]; then \
	   cp $< $@; \
	 elif $(PYTHON) $(TOP)/scripts/mesh_kind.py $< | grep -q hex; then \
	   echo "adapt: the hexahedral mesh fails the gate (see $(OUT)/gate.json) and needs the" \
	        "whisker-sheet stage (hexsheet, paper §5.2), which pam does not have yet" >&2; \
	   echo 1 > $(OUT)/exit.status; exit 1; \
	 else \
	   $(BIN)/refine $(QUIET) -i $< --model $(NEW_MODEL) --vt $(OUT)/new.vt.json \
	     --radius-edge $(RADIUS_EDGE) --min-dihedral $(MIN_DIHEDRAL) $(REFINE_FLAGS) \
	     -o $(OUT)/refined.mesh --json $(OUT)/refine.json --lineage $(OUT)/refine-lineage.json \
	     $(OR_FAIL_OVER_1); \
	   $(BIN)/smooth $(QUIET) -i $(OUT)/refined.mesh --model $(NEW_MODEL) --vt $(OUT)/new.vt.json \
	     $(SMOOTH_FLAGS) -o $(OUT)/refined-smoothed.mesh --json $(OUT)/smooth-after-refine.json $(OR_FAIL); \
	   gate='$(SIMPLEX_GATE)'; \
	   eval $(BIN)/quality $(QUIET) -i $(OUT)/refined-smoothed.mesh --json $(OUT)/refined-smoothed-gate.json $$gate; rc=$$?; \
	   if [ $$rc -gt 1 ]; then echo $$rc > $(OUT)/exit.status; exit $$rc; fi; echo $$rc > $(OUT)/refined-smoothed.status; \
	   if [ $$rc = 0 ]; then cp $(OUT)/refined-smoothed.mesh $@; \
	   else echo "adapt: smoothing after refine broke the gate; keeping the refined mesh" >&2; cp $(OUT)/refined.mesh $@; fi; \
	 fi

# ---- the final gate; the mesh is kept whatever it says ----
$(OUT)/final.mesh: $(OUT)/repaired.mesh
	cp $< $@

$(OUT)/final.status: $(OUT)/final.mesh
	@gate='$(SIMPLEX_GATE)'; \
	 if $(PYTHON) $(TOP)/scripts/mesh_kind.py $< | grep -q hex; then gate='$(HEX_GATE)'; fi; \
	 eval $(BIN)/quality $(QUIET) -i $< --json $(OUT)/final-gate.json --plot $(OUT)/final-quality.svg $$gate; rc=$$?; \
	 if [ $$rc -gt 1 ]; then echo $$rc > $(OUT)/exit.status; exit $$rc; fi; echo $$rc > $@

$(OUT)/summary.json: $(OUT)/final.status
	$(PYTHON) $(TOP)/scripts/collect_reports.py $(OUT) > $@.tmp && mv $@.tmp $@
