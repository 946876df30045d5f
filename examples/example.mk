# Rules for one example, run inside its folder (the top Makefile does
# `make -C <name> -f ../example.mk`). params.mk sets:
#   H, HGEO       analysis and geometry mesh sizes (passed to the .geo as h)
#   SETS          parameter set names; `old` is the original, each other one a
#                 changed model; SET_<name> holds its -setnumber flags
#   MESH_DIM      2 or 3: dimension of the analysis mesh
#   MESHER        gmsh (default) or tetgen (gmsh surface mesh + TetGen tets)
#   CONVERT       extra msh2medit.py flags (--match-bbox, --warp, --planar)
#   MESH_FLAGS    extra gmsh flags for the analysis mesh's .msh (-save_parametric:
#                 its nodes' (u, v), as the README has a user save it)
# With PAM_BIN set (the folder of the pam executables), `all` also writes
# out/quality-old.json, pam's quality report on the original mesh.
# The .geo gets `-setnumber analysis 1` for the analysis mesh, so it can set
# up hex sweeps or a simplified copy that the design models must not have.

include params.mk

NAME      := $(notdir $(CURDIR))
PY        ?= /usr/bin/python3
GMSH      ?= gmsh
TETGEN    ?= tetgen
TOOLS     := ../tools
OUT       := out
GEO       := $(NAME).geo
VT        := $(wildcard $(NAME).vt.json)
MESHER    ?= gmsh
MESH_DIM  ?= 3
CONVERT   ?=
MESH_FLAGS ?=
MODELS    := $(foreach s,$(SETS),$(OUT)/model-$(s).msh)
HELPERS   := $(TOOLS)/msh41.py $(TOOLS)/medit.py $(TOOLS)/mesh_model.py
GMSH_RUN   = $(GMSH) $(GEO) -nopopup -format msh41

.DELETE_ON_ERROR:
.PHONY: all models quality
all: $(OUT)/mesh-old.mesh $(OUT)/tags.ok $(if $(PAM_BIN),$(OUT)/quality-old.json)
quality: $(OUT)/quality-old.json
models: $(MODELS)

$(OUT):
	mkdir -p $@

# Design models: a surface mesh of every face, lines on every curve, points
# on every vertex (gmsh saves all of them when no physical group is defined).
$(OUT)/model-%.msh: $(GEO) params.mk | $(OUT)
	$(GMSH_RUN) -2 $(SET_$*) -setnumber h $(HGEO) -save_parametric \
	  -o $(OUT)/model-$*.tmp.msh > $(OUT)/model-$*.gmsh.log 2>&1 \
	  || { tail -3 $(OUT)/model-$*.gmsh.log; exit 1; }
	mv $(OUT)/model-$*.tmp.msh $@

$(OUT)/tags.ok: $(MODELS) $(TOOLS)/check_tags.py $(TOOLS)/msh41.py
	$(PY) $(TOOLS)/check_tags.py $(MODELS)
	touch $@

$(OUT)/quality-old.json: $(OUT)/mesh-old.mesh
	$(if $(PAM_BIN),,$(error set PAM_BIN to the folder holding pam's quality))
	$(PAM_BIN)/quality -q -i $< --json $@

ifeq ($(MESHER),tetgen)
# The paper's booster mesh was made by Delaunay refinement: gmsh meshes the
# surfaces of the fragments, TetGen fills each volume with radius-edge-bounded
# tets; -Y keeps gmsh's surface mesh, so interface and boundary triangles
# keep their face tags and stay conforming.
$(OUT)/surface-old.msh: $(GEO) params.mk | $(OUT)
	$(GMSH_RUN) -2 $(SET_old) -setnumber h $(H) -setnumber analysis 1 \
	  -o $(OUT)/surface-old.tmp.msh > $(OUT)/surface-old.gmsh.log 2>&1 \
	  || { tail -3 $(OUT)/surface-old.gmsh.log; exit 1; }
	mv $(OUT)/surface-old.tmp.msh $@

$(OUT)/tets.1.ele: $(OUT)/surface-old.msh $(TOOLS)/tetgen_io.py $(HELPERS)
	$(PY) $(TOOLS)/tetgen_io.py smesh $(OUT)/surface-old.msh -o $(OUT)/tets.smesh
	$(TETGEN) $(TETGEN_FLAGS) $(OUT)/tets.smesh > $(OUT)/tetgen.log 2>&1 \
	  || { tail -3 $(OUT)/tetgen.log; exit 1; }

$(OUT)/mesh-old.mesh: $(OUT)/tets.1.ele $(OUT)/model-old.msh $(VT) $(TOOLS)/tetgen_io.py $(TOOLS)/msh2medit.py $(HELPERS)
	$(PY) $(TOOLS)/tetgen_io.py medit $(OUT)/surface-old.msh $(OUT)/tets.1 \
	  --model $(OUT)/model-old.msh $(CONVERT) -o $@
else
$(OUT)/mesh-old.msh: $(GEO) params.mk | $(OUT)
	$(GMSH_RUN) -$(MESH_DIM) $(SET_old) -setnumber h $(H) -setnumber analysis 1 $(MESH_FLAGS) \
	  -o $(OUT)/mesh-old.tmp.msh > $(OUT)/mesh-old.gmsh.log 2>&1 \
	  || { tail -3 $(OUT)/mesh-old.gmsh.log; exit 1; }
	mv $(OUT)/mesh-old.tmp.msh $@

$(OUT)/mesh-old.mesh: $(OUT)/mesh-old.msh $(OUT)/model-old.msh $(VT) $(TOOLS)/msh2medit.py $(HELPERS)
	$(PY) $(TOOLS)/msh2medit.py $(OUT)/mesh-old.msh --model $(OUT)/model-old.msh \
	  $(if $(VT),--vt $(VT)) $(CONVERT) -o $@
endif
