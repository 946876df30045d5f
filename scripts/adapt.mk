# The paper's pipeline (ARCHITECTURE §6): carry an old mesh over to a changed
# design model and repair it only where it has to.
#
#   make -f scripts/adapt.mk OUT=DIR OLD_MESH=old.mesh OLD_MODEL=old.msh \
#        NEW_MODEL=new.msh [OLD_VT=old.vt.json] [RADIUS_EDGE=2.5] [MIN_DIHEDRAL=10]
#
# Stages, each a file target with its JSON report in a side file. The meshes
# between stages are binary MEDIT (.meshb: read and written several times
# faster than ASCII .mesh, docs/pipeline.md); only the result is ASCII.
#   compile  -> DIR/old.pamodel, DIR/new.pamodel: each design model compiled
#               once (compile-model, docs/model.md) for the stages after,
#               which read it instead of the geometry mesh with the same
#               results; a model given compiled is used as it is
#   vtcopy   -> DIR/new.vt.json, DIR/map.json          (§3)
#   reassign -> DIR/copied.meshb                        (§4.1), and
#               DIR/old.meshb: OLD_MESH as it read it, which the later
#               stages read instead of OLD_MESH (none for a .meshb)
#   smooth   -> DIR/smoothed.meshb                      (§4.2)
#   gate     -> DIR/gate.json, DIR/gate.status          (quality on the gate's
#               metrics; 0 pass, 1 fail)
#   density  -> DIR/density.json, DIR/density.status    (coarsen --check
#               against the old mesh's own size: 1 where the copy is denser
#               than the old mesh because the model shrank; docs/coarsen.md;
#               its report also says under_dense, edges stretched past
#               sqrt 2 of their old length)
#   repair   -> DIR/repaired.meshb: the gate passed and the copy is not
#               over-dense (a hex mesh: nor under-dense): a hard link to
#               the smoothed mesh; otherwise:
#               simplices -> coarsen where over-dense (§5.1.3,
#               DIR/coarsened.meshb, then smoothed where it fails the gate:
#               DIR/coarsened-smoothed.meshb), refine (§5.1.1, DIR/refined.meshb)
#               then smooth again where refine changed
#               the mesh, guarded by the gate (DIR/refined-smoothed.meshb);
#               where that still fails the gate (DIR/after-refine-gate.json),
#               remesh-region (§5.2.1, DIR/remeshed.meshb), refine again
#               (DIR/remeshed-refined.meshb) and the guarded smoothing
#               where it changed the mesh (DIR/remeshed-smoothed.meshb);
#               with PACKING=1, simplices -> refine --packing (§5.1.2,
#               DIR/packed.meshb) then the guarded smoothing where it
#               changed the mesh (DIR/packed-smoothed.meshb) instead;
#               hexahedra -> hexsheet --auto (§5.2.1-2, DIR/sheeted.meshb),
#               also where only the density gate found the copy over- or
#               under-dense (edges stretched past sqrt 2 of the old mesh's):
#               sweepable parts whose layers are out of the AR bounds as a
#               whole re-swept (from the copy before smoothing, with the
#               layer thickness of OLD_MESH), then whisker sheets removed
#               and split until each is within its AR bounds, the changed
#               hexes smoothed (docs/hexsheet.md);
#               sheets it leaves out of bounds are named on stderr
#   final    -> DIR/final.mesh (ASCII MEDIT, written by the final gate;
#               FINAL_FORMAT=meshb: DIR/final.meshb, binary MEDIT, or vtk),
#               DIR/final-gate.json, DIR/final.status
#   lineage  -> DIR/lineage.json: where every node and element of the
#               repaired mesh came from in OLD_MESH (pam.lineage/1), the
#               stages' lineages (DIR/<stage>-lineage.json) composed by
#               compose-lineage and checked against both meshes
#   summary  -> DIR/summary.json (every stage's report, in order)
# The exit status is the final gate's: 0 the mesh meets the requirements,
# 1 it does not (the mesh and reports are still written), 3 bad input.
# A sweep (a design study) is this file run once per new model, in parallel
# with `make -j`, the old model compiled once for all of them:
#   old.pamodel: old.msh ; compile-model -i $< -o $@
#   %/summary.json: old.pamodel
#   	$(MAKE) -f scripts/adapt.mk OUT=$* OLD_MESH=old.mesh OLD_MODEL=old.pamodel \
#   	  NEW_MODEL=new-$*.msh $@
# (tests/e2e/pipeline.bats runs one over booster's s125 and s200 models).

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
# The result's format: mesh (ASCII MEDIT, the default: gmsh, meshio and
# ParaView's readers take it), meshb (binary MEDIT: written and read many
# times faster, for a chain of changes or a large mesh; meshio reads it) or
# vtk (legacy VTK). The result is OUT/final.<format> (docs/pipeline.md).
FINAL_FORMAT ?= mesh
ifeq ($(filter mesh meshb vtk,$(FINAL_FORMAT)),)
$(error FINAL_FORMAT is '$(FINAL_FORMAT)': mesh, meshb or vtk)
endif
FINAL := $(OUT)/final.$(FINAL_FORMAT)
BIN          ?= $(TOP)/build/bin
RADIUS_EDGE  ?= 2.5
# The gate's sliver bound, and refine's --min-dihedral. refine's own default
# is 5 degrees; here 10: refine's sliver flips and perturbations with the
# guarded second smoothing reach it on booster at both sizes for no
# measurable time and slightly fewer old tets kept; 12 is reached too but
# costs seconds more at 1M tets (docs/pipeline.md, docs/refine.md).
MIN_DIHEDRAL ?= 10
SCALED_JACOBIAN ?= 0.2
HEX_EDGE_RATIO ?= 4
# Mean-ratio optimisation, two sweeps: on booster it leaves far fewer tets
# over radius-edge 2.5 than the smart Laplacian, for little CPU
# (docs/pipeline.md).
SMOOTH_FLAGS ?= --method optimize --iterations 2
# reassign's own flags: how far a moved node's displacement spreads
# (docs/reassign.md, "Reach"); nodes beyond keep their place. 5: the
# smallest factor tried that passes every case 20 passed (bench/sweep,
# bench/external), with far more nodes left in place (docs/pipeline.md).
REASSIGN_FLAGS ?= --reach 5 --local-hex
# The old mesh as the stages after reassign read it: reassign parses
# OLD_MESH and writes what it read as OUT/old.meshb (--old-mesh-out), and
# the first smoothing's region, the density gate, hexsheet, packing, the
# lineage check and the final gate read that binary copy instead of
# parsing OLD_MESH's text again, four to six times. The same mesh: node
# ids, elements, refs and positions to the bit (the stages use nothing
# else of it). An OLD_MESH given as .meshb is read as it is.
OLD_MESH_OUT := $(if $(filter %.meshb,$(OLD_MESH)),,$(OUT)/old.meshb)
OLD_READ := $(or $(OLD_MESH_OUT),$(OLD_MESH))
# Where the first smoothing works (smooth's region flags; empty: the whole
# mesh): the elements with a node reassign moved (--changed-from the old
# mesh, whose node ids the copy keeps) and those the gate fails, inverted
# ones always, grown by FIRST_SMOOTH_LAYERS rings. Every other node stays
# exactly where the old mesh had it: an unchanged model gives back the old
# mesh, and a local change moves only nodes near it (docs/pipeline.md).
FIRST_SMOOTH_LAYERS ?= 0
FIRST_SMOOTH_REGION ?= --changed-from $(OLD_READ) $(FAILING_GATE) --layers $(FIRST_SMOOTH_LAYERS)
REFINE_FLAGS ?=
# refine after remesh-region (both rounds) with --keep-going: refine gives
# up where its insertions leave more tets over the bound than it began with
# (docs/refine.md, "Giving up"), for the first refine of a copy far from
# its model, which remesh-region then takes over; on remesh-region's own
# filling nothing comes after it, and booster sx4's refine after the remesh
# gave up there, the remesh was then thrown away as no better and the
# final gate failed (docs/pipeline.md, "After remesh-region").
REMESH_REFINE_FLAGS ?= --keep-going
# coarsen's own flags (it takes the gate's bounds and the old mesh's size).
COARSEN_FLAGS ?=
# The mesh whose density the copy should have: the old mesh. In a chain of
# changes (the old mesh is an earlier run's result), the first mesh with
# SIZE_LINEAGE, the earlier run's OUT/lineage.json from it to OLD_MESH, so
# a model stretched and shrunk back gets the first mesh's density back, not
# the stretched one's (docs/coarsen.md).
SIZE_FROM ?= $(OLD_MESH)
SIZE_LINEAGE ?=
SIZE_FLAGS := --size-from $(if $(filter $(OLD_MESH),$(SIZE_FROM)),$(OLD_READ),$(SIZE_FROM)) $(if $(SIZE_LINEAGE),--size-lineage $(SIZE_LINEAGE))
# After coarsen, smoothing where the coarsened mesh fails the gate, grown by
# COARSENED_LAYERS rings (coarsen renumbers the nodes, so --changed-from has
# no reference here): refine then has fewer tets to split (docs/pipeline.md
# has the runs).
COARSENED_LAYERS ?= 1
# The density gate: the copy is over-dense (and coarsened) when more than
# this share of its edges are short against the old mesh's size. Smoothing
# shortens a few edges of a stretched copy too, a shrunk copy has many times
# more; the bound lies between (docs/pipeline.md has the shares measured).
DENSITY_FRACTION ?= 0.02
# OLD_TARGETS (empty): a density targets file of OLD_MESH kept outside OUT
# for a design study's many variants of one original (coarsen
# --targets-out: OLD_MESH's size at each node, its edges and their
# lengths). Every variant's density gate reads it in place of OLD_MESH,
# whose edges it would list again; made here when it is missing or older
# than OLD_MESH (not than coarsen: the timing wrappers are remade per run;
# a file of another format version is refused, naming it). The same
# counts (docs/coarsen.md, "Density targets"). Taken only where the gate
# sizes the copy by OLD_MESH's node ids (SIZE_FROM is OLD_MESH, no
# SIZE_LINEAGE); coarsen itself, when it runs, still reads OLD_MESH.
OLD_TARGETS ?=
DENSITY_TARGETS := $(if $(and $(OLD_TARGETS),$(filter $(OLD_MESH),$(SIZE_FROM))),$(if $(SIZE_LINEAGE),,$(OLD_TARGETS)))
DENSITY_SIZE_FLAGS := $(if $(DENSITY_TARGETS),--targets $(DENSITY_TARGETS),$(SIZE_FLAGS))
# Rings of elements around refine's changes that the second smoothing may
# move: each ring takes in many times the changed elements. None: the
# nodes of the changed elements only, a fraction of the movable nodes and
# of that smoothing's time, and the final gate passes with the same worst
# radius-edge and dihedral at both sizes (docs/smooth.md, docs/pipeline.md);
# fewer moved nodes also keep the mesh closer to the old one.
REFINED_LAYERS ?= 0
# PACKING=1: on a simplex mesh that needs repair, the sphere-packing pass
# (refine --packing, §5.1.2, docs/packing.md) instead of coarsen and refine:
# one pass fills the gaps where the model stretched and removes the nodes
# where it was pressed, against the old mesh's spacing (--size-from
# OLD_MESH, by node id; SIZE_FROM and SIZE_LINEAGE are coarsen's and not
# taken here), and ends with its own guarded smoothing of what is left
# past the bounds (DIR/packed.meshb, DIR/packing.json). The pass keeps the
# ids of the nodes it keeps, so the smoothing after it works where it
# changed the mesh (--changed-from the smoothed copy, REFINED_LAYERS rings,
# the gate as its guard: DIR/packed-smoothed.meshb), as after refine. Its
# exit 1 (gaps or overlaps left, reported) is the final gate's to judge;
# remesh-region does not run after it. Empty (the default): coarsen and
# refine as above.
PACKING ?=
PACKING_FLAGS ?=
# hexsheet's flags in the hex branch (its --max-ar and --min-ar defaults,
# 2 and 0.6, leave the sheets of every example's old mesh alone;
# docs/hexsheet.md).
HEXSHEET_FLAGS ?=
# Where refine and the smoothing after it leave the gate failed (or tets
# inverted), remesh-region cuts the failing tets (and those on boundary
# triangles over the bound) out with its --layers rings around them, meshes
# the model's faces inside that region again on the new model, and fills
# the hole by TetGen on that surface (docs/remesh.md); refine then splits
# what is left on the model's boundary and the smoothing after it works where
# refine changed the mesh, guarded by the gate, as after the first refine.
# Where no filling could be made (its report says "remeshed": false; the
# mesh is its input), the repair stays the smoothed refinement and only
# remesh-region's report is kept, for the summary.
# Where that remesh is kept and its gate still fails, one more round runs
# on its result the same way (remesh-region-2, refine-after-remesh-2,
# smooth-after-remesh-2, OUT/after-remesh-2-gate.json), kept only when it
# fails in fewer figures: the first round's region can be most of the mesh
# (a large change), and what it leaves is a few tets that a small region
# around them mends (docs/remesh.md, holeblock xlarge). Both rounds run
# with --no-model-fallback. Where the first smoothing leaves tets inverted
# (coarsen and refine take valid meshes only), the repair starts at
# remesh-region with the smoothed copy. Where the gate still fails after
# all that, a last round makes the whole mesh again inside the new model's
# own surface, sized by the original through the stages' lineages
# (remesh-model, coarsen-after-remesh-model, refine-after-remesh-model, smooth-after-remesh-model,
# OUT/after-remesh-model-gate.json), kept on the same rule; it keeps no old
# element (docs/pipeline.md, "The last round").
REMESH_FLAGS ?=
QUIET        ?= -q
# glibc's malloc backs its heap with transparent huge pages under this
# tunable (the kernel's default policy here is madvise, so it does not
# otherwise). Most of each tool's fresh memory is touched once; huge pages
# cut the page faults that dominated small runs (docs/pipeline.md).
# top_pad grows each heap 64 MB at a time from its first allocation: the
# kernel puts a huge page only where a whole aligned 2 MB lies inside the
# heap, and a heap grown by each request's size had its first 2 MB, where a
# tool's small objects live, and every new edge on 4 kB pages. The tools set
# it themselves too (tools/common/tool.cpp), but only once main has run,
# after the C++ runtime made the heap; from here it also covers that heap,
# make and its shells, with fewer page faults again (docs/pipeline.md). The
# results do not change. A tunable set by the caller is left as it is.
GLIBC_TUNABLES ?= glibc.malloc.hugetlb=1:glibc.malloc.top_pad=67108864
export GLIBC_TUNABLES

# One gate for every kind of mesh, by element type: on simplices the paper's
# radius-edge bound (boundary triangles too) plus no slivers; on hexahedra
# (and their boundary quadrilaterals) a scaled-Jacobian floor and an
# edge-ratio ceiling: a copied hex mesh stays valid where the model
# stretched, but its elements there get long (the paper's Figures 2 and 11),
# which smoothing cannot undo and whisker-sheet splitting is for. A qualified
# gate holds trivially on a mesh without its type, so on a tet or triangle
# mesh this is exactly the simplex gate and on a hex or quad mesh the hex gate.
GATE := --require "inverted==0" \
        --require "tri:radius_edge<=$(RADIUS_EDGE)" --require "tet:radius_edge<=$(RADIUS_EDGE)" \
        --require "tet:min_dihedral>=$(MIN_DIHEDRAL)" \
        --require "quad:scaled_jacobian>=$(SCALED_JACOBIAN)" --require "quad:edge_ratio<=$(HEX_EDGE_RATIO)" \
        --require "hex:scaled_jacobian>=$(SCALED_JACOBIAN)" --require "hex:edge_ratio<=$(HEX_EDGE_RATIO)"

# The metrics the gate names: the first gate's report measures only these
# (the final gate's has every metric), which makes the first gate faster
# with the same requirement figures (docs/pipeline.md).
GATE_METRICS := radius_edge,min_dihedral,scaled_jacobian,edge_ratio

# REUSE_FIGURES (yes; empty turns it off): reassign keeps the copy's
# per-element figures of the gate's metrics in OUT/copied.figures, and the
# gates after it (the first, and those after refine and remesh-region)
# measure only the elements that changed since the copy, taking the
# others' figures from that file: the same reports, with a "figures" object
# saying how many were taken. The first smoothing's --only-below region
# (the elements the gate fails) is read from it too. The final gate measures every metric, which
# the file does not hold, so it measures every element (docs/pipeline.md,
# "The gates' figures").
REUSE_FIGURES ?= yes
# OLD_FIGURES (empty): a figures file of OLD_MESH kept outside OUT for a
# design study's many variants of one original: reassign reads it when it
# is there, else measures OLD_MESH and writes it, and the copy's elements
# the change left in place take their figures from it, so each variant
# after the first measures only what its change moved (docs/pipeline.md).
OLD_FIGURES ?=
# The final gate measures every metric, which OLD_FIGURES holds (reassign
# measures them all when it writes the file): the final mesh's elements
# that are the original's, unmoved, take their figures from it.
FINAL_FIGURES = $(if $(OLD_FIGURES),--reuse-figures $(OLD_FIGURES) --figures-of $(OLD_READ))
COPY_FIGURES = $(if $(REUSE_FIGURES),--figures $(OUT)/copied.figures --figure-metrics $(GATE_METRICS)) \
               $(if $(OLD_FIGURES),--old-figures $(OLD_FIGURES))
GATE_FIGURES = $(if $(REUSE_FIGURES),--reuse-figures $(OUT)/copied.figures --figures-of $(OUT)/copied.meshb)
SMOOTH_FIGURES = $(if $(REUSE_FIGURES),--figures $(OUT)/copied.figures)

# The elements the gate fails, as smooth's region (--only-below: where any holds).
FAILING_GATE := --only-below "tri:radius_edge>$(RADIUS_EDGE)" --only-below "tet:radius_edge>$(RADIUS_EDGE)" \
        --only-below "tet:min_dihedral<$(MIN_DIHEDRAL)" \
        --only-below "quad:scaled_jacobian<$(SCALED_JACOBIAN)" --only-below "quad:edge_ratio>$(HEX_EDGE_RATIO)" \
        --only-below "hex:scaled_jacobian<$(SCALED_JACOBIAN)" --only-below "hex:edge_ratio>$(HEX_EDGE_RATIO)"

# The simplex part of the gate, as smoothing's guard after refine.
KEEP := --keep "tri:radius_edge<=$(RADIUS_EDGE)" --keep "tet:radius_edge<=$(RADIUS_EDGE)" \
        --keep "tet:min_dihedral>=$(MIN_DIHEDRAL)"

# is_sheet_mesh REPORT-TEXT: non-empty when the quality report's element
# counts say the mesh is hexahedral (hexahedra and no tetrahedra, or
# quadrilaterals and no triangles): a failed gate there needs the sheet
# stage, not refine. The report's top-level "counts" object is the only
# place a type's plural key is followed by a number (the metrics objects
# have "TYPE": {), so make's own functions read it, as the repair recipe is
# expanded, after the gate wrote it: no JSON parser, and no sed process.
# report_count TEXT,TYPE: the number after "TYPE": (empty if none).
comma := ,
report_count = $(filter-out {,$(patsubst "$(2)":%,%,$(filter "$(2)":%,$(subst $(comma),,$(subst ": ,":,$(1))))))
nonzero = $(filter-out 0,$(1))
is_sheet_mesh = $(if $(call nonzero,$(call report_count,$(1),tetrahedra)),,$(or \
                  $(call nonzero,$(call report_count,$(1),hexahedra)),$(if \
                  $(call nonzero,$(call report_count,$(1),triangles)),,$(call nonzero,$(call report_count,$(1),quadrilaterals)))))

VT_FLAG := $(if $(OLD_VT),--vt $(OLD_VT))

# The models the stages read: compiled here unless given compiled.
compiled_or = $(if $(filter %.pamodel,$(1)),$(1),$(OUT)/$(2).pamodel)
OLD_COMPILED := $(call compiled_or,$(OLD_MODEL),old)
NEW_COMPILED := $(call compiled_or,$(NEW_MODEL),new)

# Make exits 2 whenever a recipe fails, whatever the tool said. The stage that
# fails records the status it means (ARCHITECTURE §4: 1 a check failed, 2
# usage, 3 bad input, 4 internal) in OUT/exit.status and its name in
# OUT/failed.stage; scripts/adapt exits with the one and names the other
# (and the stage's report) in one line.
# or_fail STAGE: the shell tail of a stage's command.
or_fail = || { rc=$$?; echo $$rc > $(OUT)/exit.status; echo $(1) > $(OUT)/failed.stage; exit $$rc; }
# reassign's and refine's 1 (the copy has inverted elements; the target was
# not met) is not a failure: smoothing untangles, the gate judges.
or_fail_over_1 = || { rc=$$?; [ $$rc -eq 1 ] || { echo $$rc > $(OUT)/exit.status; echo $(1) > $(OUT)/failed.stage; \
                      exit $$rc; }; }

# report_text FILE: the text of FILE; it drops the final newline itself: GNU make 4.3's
# $(file <) fails to when the read moves its output buffer to a lower
# address (it compares the end with a pointer into the old buffer), which
# depends on the heap, so a rerun's summary kept a report's newline now
# and then. The tab marks the end; the tools' JSON has none (indents are
# spaces, and a tab in a string is written \t). It drops up to two final
# newlines: a file with one more than a report has (tests/e2e/pipeline.bats
# makes one to stand for that read) still reads as its report when the
# read that keeps one happens on it too, which the heap decides (make test
# saw it once after remesh-region's stages added reads to the summary).
define newline


endef
empty :=
tab := $(empty)	$(empty)
json_string = "$(subst $(newline),\n,$(subst ",\",$(subst \,\\,$(1))))"
report_text = $(subst $(tab),,$(subst $(newline)$(tab),,$(subst $(newline)$(tab),$(tab),$(file <$(1))$(tab))))

# ---- what each stage is made from, beyond its input files ----
# A stage runs again when any of its inputs changes: content (make's time
# stamps), but also a path (another --to whose file is older than the last
# run's output), a tool binary (rebuilt) or a flag. Each stage's identity
# (the inputs' paths, the binaries' sizes and times, the flags) is written to
# OUT/.id-STAGE as make reads this file, and only when it differs from the
# last run's, so the file's time stamp is that of the last change and the
# stage depends on it like on any input.
# One stat process names every file the identities read ("PATH SIZE TIME"
# each, a missing file left out), in the same shell that makes OUT; each
# stage's part is looked up in it: a stat process per stage, and a shell
# per $(shell), were 18 of the pipeline's processes at about 3 ms each
# (docs/pipeline.md). The identities' text is what one stat per stage gave.
ID_FILES := $(sort $(OLD_MODEL) $(NEW_MODEL) $(OLD_VT) $(OLD_MESH) $(SIZE_FROM) $(SIZE_LINEAGE) \
              $(addprefix $(BIN)/,compile-model vtcopy reassign smooth quality coarsen refine compose-lineage \
                hexsheet remesh-region))
ID_STATS := $(shell mkdir -p $(OUT); stat -L -c '%n %s %Y' $(ID_FILES) 2>/dev/null)
# equal A,B: non-empty when A and B are the same text (no pattern characters).
equal = $(and $(findstring x$(1)x,x$(2)x),$(findstring x$(2)x,x$(1)x))
# stat_find PATH,STATS: the "PATH SIZE TIME" of PATH in STATS (by threes).
stat_find = $(if $(2),$(if $(call equal,$(1),$(firstword $(2))),$(wordlist 1,3,$(2)),$(call stat_find,$(1),$(call after_three,$(2)))))
after_three = $(wordlist 4,$(words $(1)),$(1))
stat_of = $(strip $(foreach f,$(1),$(call stat_find,$(f),$(ID_STATS))))
ID_compile-old := $(abspath $(OLD_MODEL)) $(call stat_of,$(OLD_MODEL) $(BIN)/compile-model)
ID_compile-new := $(abspath $(NEW_MODEL)) $(call stat_of,$(NEW_MODEL) $(BIN)/compile-model)
ID_vtcopy      := $(abspath $(OLD_VT)) $(call stat_of,$(OLD_VT) $(BIN)/vtcopy)
ID_reassign    := $(abspath $(OLD_MESH)) $(call stat_of,$(OLD_MESH) $(BIN)/reassign) $(REASSIGN_FLAGS) $(COPY_FIGURES)
ID_smooth      := $(call stat_of,$(BIN)/smooth) $(SMOOTH_FLAGS) $(FIRST_SMOOTH_REGION) $(SMOOTH_FIGURES)
ID_gate        := $(call stat_of,$(BIN)/quality) $(GATE) $(GATE_FIGURES)
# The targets file by name only: it may be made during the run, and the
# density gate's rule remakes the gate when the file is newer.
ID_density     := $(abspath $(SIZE_FROM) $(SIZE_LINEAGE) $(DENSITY_TARGETS)) \
                  $(call stat_of,$(SIZE_FROM) $(SIZE_LINEAGE) $(BIN)/coarsen) \
                  $(COARSEN_FLAGS) $(DENSITY_FRACTION)
ID_repair      := $(call stat_of,$(BIN)/refine $(BIN)/smooth $(BIN)/coarsen $(BIN)/hexsheet \
                    $(BIN)/quality $(BIN)/remesh-region) $(REFINE_FLAGS) $(REMESH_REFINE_FLAGS) $(HEXSHEET_FLAGS) $(REMESH_FLAGS) \
                  $(REFINED_LAYERS) $(SMOOTH_FLAGS) $(RADIUS_EDGE) $(MIN_DIHEDRAL) $(COARSEN_FLAGS) $(COARSENED_LAYERS) \
                  $(abspath $(SIZE_FROM) $(SIZE_LINEAGE)) $(DENSITY_FRACTION) $(if $(PACKING),packing $(PACKING_FLAGS)) \
                  $(GATE_FIGURES)
ID_lineage     := $(call stat_of,$(BIN)/compose-lineage) $(abspath $(OLD_READ))
ID_final       := $(call stat_of,$(BIN)/quality) $(GATE) $(FINAL_FORMAT) $(FINAL_FIGURES)
STAGE_IDS := compile-old compile-new vtcopy reassign smooth gate density repair lineage final
stage_id = $(OUT)/.id-$(1)
# same TEXT,FILE: non-empty when FILE holds exactly TEXT.
same = $(and $(findstring x$(1)x,x$(call report_text,$(2))x),$(findstring x$(call report_text,$(2))x,x$(1)x))
$(foreach s,$(STAGE_IDS),$(if $(call same,$(ID_$(s)),$(call stage_id,$(s))),,$(file >$(call stage_id,$(s)),$(ID_$(s)))))

.DELETE_ON_ERROR:
.PHONY: all
all: $(OUT)/summary.json
	@read -r status < $(OUT)/final.status; \
	 if [ "$$status" != 0 ]; then \
	   if [ -e $(OUT)/sheeted.meshb ]; then echo "adapt: hexsheet's re-sweeps and whole-sheet edits left hexes the" \
	     "gate fails; the parts it could not re-sweep, and why, are under resweeps in $(OUT)/hexsheet.json" \
	     "(a part that is not a sweep needs a re-mesh of its profile, paper §5.2.1, docs/hexsheet.md)" >&2; fi; \
	   echo "adapt: the pipeline finished but the final gate failed" \
	   "(the mesh is written: $(FINAL)): see $(OUT)/final-gate.json" >&2; \
	   echo $$status > $(OUT)/exit.status; fi; \
	 exit $$status

# OUT itself is made as make reads this file (ID_STATS, above): the mark
# is written by make, with no shell or mkdir process.
$(OUT)/.dir:
	$(file >$@)

# ---- the design models, each compiled once for every stage that reads it ----
# Every stage loads the new model and two load the old one; from the
# geometry mesh each load parses its text, derives its hierarchy and builds
# its trees again, most of a stage's time at paper size (docs/pipeline.md).
# scripts/adapt runs make with -j2, so the two compile at once.
$(OUT)/old.pamodel: $(OLD_MODEL) $(call stage_id,compile-old) | $(OUT)/.dir
	$(BIN)/compile-model $(QUIET) -i $< -o $@ --json $(OUT)/compile-old.json $(call or_fail,compile-old)
$(OUT)/new.pamodel: $(NEW_MODEL) $(call stage_id,compile-new) | $(OUT)/.dir
	$(BIN)/compile-model $(QUIET) -i $< -o $@ --json $(OUT)/compile-new.json $(call or_fail,compile-new)

# ---- §3: virtual topology copy and parameter check ----
$(OUT)/new.vt.json $(OUT)/map.json &: $(OLD_COMPILED) $(NEW_COMPILED) $(OLD_VT) $(call stage_id,vtcopy) | $(OUT)/.dir
	$(BIN)/vtcopy $(QUIET) --from $(OLD_COMPILED) $(VT_FLAG) --to $(NEW_COMPILED) \
	  -o $(OUT)/new.vt.json --map $(OUT)/map.json --json $(OUT)/vtcopy.json $(call or_fail,vtcopy)

# ---- §4.1: mesh reassignment ----
$(OUT)/copied.meshb $(OLD_MESH_OUT) &: $(OLD_MESH) $(OUT)/map.json $(OUT)/new.vt.json $(call stage_id,reassign)
	$(BIN)/reassign $(QUIET) -i $(OLD_MESH) --from $(OLD_COMPILED) --to $(NEW_COMPILED) \
	  --map $(OUT)/map.json --vt $(OUT)/new.vt.json $(REASSIGN_FLAGS) -o $(OUT)/copied.meshb --json $(OUT)/reassign.json \
	  $(if $(OLD_MESH_OUT),--old-mesh-out $(OLD_MESH_OUT)) \
	  --lineage $(OUT)/reassign-lineage.json $(COPY_FIGURES) $(call or_fail_over_1,reassign)

# ---- §4.2: smoothing ----
$(OUT)/smoothed.meshb: $(OUT)/copied.meshb $(OLD_MESH_OUT) $(call stage_id,smooth)
	$(BIN)/smooth $(QUIET) -i $< --model $(NEW_COMPILED) --vt $(OUT)/new.vt.json $(SMOOTH_FLAGS) \
	  $(FIRST_SMOOTH_REGION) $(SMOOTH_FIGURES) -o $@ --json $(OUT)/smooth.json --lineage $(OUT)/smooth-lineage.json $(call or_fail_over_1,smooth)

# ---- the quality gate: its exit status decides which repairs run ----
$(OUT)/gate.status: $(OUT)/smoothed.meshb $(call stage_id,gate)
	@$(BIN)/quality $(QUIET) -i $< --json $(OUT)/gate.json --metrics $(GATE_METRICS) $(GATE) $(GATE_FIGURES); rc=$$?; \
	 if [ $$rc -gt 1 ]; then echo $$rc > $(OUT)/exit.status; echo gate > $(OUT)/failed.stage; exit $$rc; fi; echo $$rc > $@

# ---- the density gate: is the copy denser than the old mesh (§5.1.3)? ----
# coarsen --check counts the edges shorter than coarsen's min length times
# the old mesh's own size there (an edge that did not shrink never is):
# 0 not over-dense, 1 over-dense (more than DENSITY_FRACTION of the edges),
# which sends the copy through coarsen before refine.
$(OUT)/density.status: $(OUT)/smoothed.meshb $(SIZE_FROM) $(SIZE_LINEAGE) $(DENSITY_TARGETS) $(call stage_id,density)
	@$(BIN)/coarsen $(QUIET) --check -i $< $(DENSITY_SIZE_FLAGS) --min-fraction $(DENSITY_FRACTION) $(COARSEN_FLAGS) \
	   --json $(OUT)/density.json; rc=$$?; \
	 if [ $$rc -gt 1 ]; then echo $$rc > $(OUT)/exit.status; echo density > $(OUT)/failed.stage; exit $$rc; fi; echo $$rc > $@

ifneq ($(DENSITY_TARGETS),)
$(DENSITY_TARGETS): $(OLD_MESH)
	@$(BIN)/coarsen $(QUIET) --targets-out $@ -i $(OLD_MESH) $(call or_fail,density-targets)
endif

# is_under_dense: non-empty when the density gate found more than
# DENSITY_FRACTION of the copy's edges stretched past coarsen's max length
# (sqrt 2) against the old mesh's. The hex branch's splits are for those:
# the quality gate holds no size, so a leg stretched 3x across straight
# layers passes it with hexes three times the old length (docs/hexsheet.md,
# "A mapped L"). Read as the repair recipe is expanded, after coarsen
# --check wrote its report.
is_under_dense = $(findstring "under_dense": true,$(file <$(OUT)/density.json))

# ---- §5: connectivity repair, only where the gate failed ----
# Where the density gate found the copy over-dense, coarsen (§5.1.3)
# contracts what shrank first, against the old mesh's own size, and refine
# and the second smoothing work on its output; whisker-sheet removal/split
# (§5.2.2) is the hexahedral meshes' branch instead: hexsheet --auto on
# the smoothed copy, its exit 1 (sheets left out of its AR bounds) named
# on stderr and left to the final gate to judge.
# After refine the mesh is smoothed again, only where refine changed it
# (--changed-from: the elements not in its input, or on a node it moved,
# plus REFINED_LAYERS rings) and with the simplex gate as a guard (--keep): a move that
# would break it, or worsen a tet already over it, is refused, so this pass
# can only improve on what refine left.
# The repaired mesh is a hard link to the mesh kept, not a copy, so its
# time stamp is that mesh's, and can be older than what made it (the
# smoothed mesh kept after a change of the repair's identity) or than an
# earlier run's final mesh and lineage (a repair that now keeps the
# smoothed mesh where that run refined or coarsened it). So the repair's
# time stamp is OUT/lineage.stages, which every repair writes: the
# rule makes that file (and the link, OUT/repaired.meshb, made again when
# it is missing), and the lineage and the final gate depend on it. gate.status
# is order-only: it changes only with smoothed.meshb, or with the gate's
# bounds, which are the repair's identity too.
# A branch that does not coarsen or refine removes what those stages and the
# smoothings after them left in OUT from an earlier run into the same
# folder: those files belong to another mesh, and nothing of this run may
# be read from them.
# FORCE when the repaired mesh is missing (removed by hand): the repair
# runs again, whatever the time stamps say.
REPAIRED_MISSING := $(if $(wildcard $(OUT)/repaired.meshb),,FORCE)
.PHONY: FORCE
FORCE:
$(OUT)/repaired.meshb: $(OUT)/lineage.stages ;
COARSEN_FILES := coarsened.meshb coarsen.json coarsen-lineage.json coarsened-smoothed.meshb \
                 smooth-after-coarsen.json smooth-after-coarsen-lineage.json
REMESH_FILES := after-refine-gate.json remeshed.meshb remesh-region.json remesh-region-lineage.json \
                remeshed-refined.meshb refine-after-remesh.json refine-after-remesh-lineage.json \
                remeshed-smoothed.meshb smooth-after-remesh.json smooth-after-remesh-lineage.json after-remesh-gate.json \
                remeshed-2.meshb remesh-region-2.json remesh-region-2-lineage.json remeshed-2-refined.meshb \
                refine-after-remesh-2.json refine-after-remesh-2-lineage.json remeshed-2-smoothed.meshb \
                smooth-after-remesh-2.json smooth-after-remesh-2-lineage.json after-remesh-2-gate.json \
                remeshed-model.meshb remesh-model.json remesh-model-lineage.json remeshed-model-refined.meshb \
                refine-after-remesh-model.json refine-after-remesh-model-lineage.json remeshed-model-smoothed.meshb \
                smooth-after-remesh-model.json smooth-after-remesh-model-lineage.json after-remesh-model-gate.json \
                remesh-model-sizes.json remesh-model-coarsen-sizes.json remeshed-model-coarsened.meshb coarsen-after-remesh-model.json \
                coarsen-after-remesh-model-lineage.json
# A remesh whose result, refined and smoothed, fails the gate in no fewer
# figures than the mesh before it (the sum of the requirements' failing
# counts) is not kept (docs/remesh.md has the case that showed it). Its
# files go, but remesh-region's report and the gate that judged it, which
# say why.
REMESH_NOT_KEPT := remeshed.meshb remesh-region-lineage.json remeshed-refined.meshb refine-after-remesh.json \
                   refine-after-remesh-lineage.json remeshed-smoothed.meshb smooth-after-remesh.json \
                   smooth-after-remesh-lineage.json
# The second round's (below) the same way.
REMESH_2_NOT_KEPT := remeshed-2.meshb remesh-region-2-lineage.json remeshed-2-refined.meshb refine-after-remesh-2.json \
                     refine-after-remesh-2-lineage.json remeshed-2-smoothed.meshb smooth-after-remesh-2.json \
                     smooth-after-remesh-2-lineage.json
# And the last round's, the whole mesh inside the model's own surface.
REMESH_MODEL_NOT_KEPT := remeshed-model.meshb remesh-model-lineage.json remeshed-model-coarsened.meshb \
                         coarsen-after-remesh-model.json coarsen-after-remesh-model-lineage.json remeshed-model-refined.meshb \
                         refine-after-remesh-model.json refine-after-remesh-model-lineage.json \
                         remeshed-model-smoothed.meshb smooth-after-remesh-model.json smooth-after-remesh-model-lineage.json
# failing_sums BEFORE,AFTER: shell commands setting $$before and $$after to
# the sums of the two quality reports' "failing" counts: one awk for both
# reports, where a grep and an awk in a subshell for each were six
# processes (docs/pipeline.md).
failing_sums = set -- $$(awk '{ k = FILENAME == ARGV[1] ? 1 : 2; l = $$0; \
                 while (match(l, /"failing": [0-9]*/)) { s[k] += substr(l, RSTART + 11, RLENGTH - 11); \
                 l = substr(l, RSTART + RLENGTH) } } END { print s[1] + 0, s[2] + 0 }' $(1) $(2)); \
               before=$$1; after=$$2
# rm_f FILES: rm -f FILES, without starting rm where none of them is there
# (most runs: a fresh folder, or an earlier run that took the same branch).
rm_f = for rm_file in $(1); do if [ -e $$rm_file ] || [ -L $$rm_file ]; then rm -f $(1); break; fi; done
REFINE_FILES := refined.meshb refine.json refine-lineage.json refined-smoothed.meshb \
                smooth-after-refine.json smooth-after-refine-lineage.json $(REMESH_FILES)
HEXSHEET_FILES := sheeted.meshb hexsheet.json hexsheet-lineage.json
PACKING_FILES := packed.meshb packing.json packing-lineage.json packed-smoothed.meshb \
                 smooth-after-packing.json smooth-after-packing-lineage.json
$(OUT)/lineage.stages: $(OUT)/smoothed.meshb $(call stage_id,repair) $(REPAIRED_MISSING) | $(OUT)/gate.status $(OUT)/density.status
	@read -r gate < $(OUT)/gate.status; read -r dense < $(OUT)/density.status; \
	 tangled=; if grep -q '^  "status": "inverted elements remain",$$' $(OUT)/smooth.json; then tangled=1; fi; \
	 sheet="$(call is_sheet_mesh,$(file <$(OUT)/gate.json))"; under="$(call is_under_dense)"; \
	 if [ "$$gate" = 0 ] && [ "$$dense" = 0 ] && { [ -z "$$sheet" ] || [ -z "$$under" ]; }; then \
	   $(call rm_f,$(addprefix $(OUT)/,$(COARSEN_FILES) $(REFINE_FILES) $(HEXSHEET_FILES) $(PACKING_FILES))); \
	   $(call lineage_stages,reassign smooth) \
	   ln -f $< $(OUT)/repaired.meshb; \
	 elif [ -n "$$tangled" ] && { [ -n "$$sheet" ] || [ -n "$(PACKING)" ]; }; then \
	   echo 1 > $(OUT)/exit.status; echo smooth > $(OUT)/failed.stage; exit 1; \
	 elif [ -n "$$sheet" ]; then \
	   $(call rm_f,$(addprefix $(OUT)/,$(COARSEN_FILES) $(REFINE_FILES) $(PACKING_FILES))); \
	   $(BIN)/hexsheet $(QUIET) -i $< --model $(NEW_COMPILED) --vt $(OUT)/new.vt.json --auto $(HEXSHEET_FLAGS) \
	     --old-mesh $(OLD_READ) --unsmoothed $(OUT)/copied.meshb -o $(OUT)/sheeted.meshb --json $(OUT)/hexsheet.json --lineage $(OUT)/hexsheet-lineage.json; rc=$$?; \
	   if [ $$rc -gt 1 ]; then echo $$rc > $(OUT)/exit.status; echo hexsheet > $(OUT)/failed.stage; exit $$rc; fi; \
	   if [ $$rc = 1 ]; then echo "adapt: hexsheet left whisker sheets outside its aspect-ratio bounds" \
	     "(see out_of_bounds in $(OUT)/hexsheet.json)" >&2; fi; \
	   $(call lineage_stages,reassign smooth hexsheet) \
	   ln -f $(OUT)/sheeted.meshb $(OUT)/repaired.meshb; \
	 elif [ -n "$(PACKING)" ]; then \
	   $(call rm_f,$(addprefix $(OUT)/,$(COARSEN_FILES) $(REFINE_FILES) $(HEXSHEET_FILES))); \
	   $(BIN)/refine $(QUIET) --packing -i $< --model $(NEW_COMPILED) --vt $(OUT)/new.vt.json --size-from $(OLD_READ) \
	     --radius-edge $(RADIUS_EDGE) --min-dihedral $(MIN_DIHEDRAL) $(PACKING_FLAGS) -o $(OUT)/packed.meshb \
	     --json $(OUT)/packing.json --lineage $(OUT)/packing-lineage.json $(call or_fail_over_1,packing); \
	   $(BIN)/smooth $(QUIET) -i $(OUT)/packed.meshb --model $(NEW_COMPILED) --vt $(OUT)/new.vt.json \
	     $(SMOOTH_FLAGS) --changed-from $< --layers $(REFINED_LAYERS) $(KEEP) \
	     -o $(OUT)/packed-smoothed.meshb --json $(OUT)/smooth-after-packing.json \
	     --lineage $(OUT)/smooth-after-packing-lineage.json $(call or_fail,smooth-after-packing); \
	   $(call lineage_stages,reassign smooth packing smooth-after-packing) \
	   ln -f $(OUT)/packed-smoothed.meshb $(OUT)/repaired.meshb; \
	 else \
	   src=$<; coarsened=; coarsened_smoothed=; refined=; refined_smoothed=; \
	   $(call rm_f,$(addprefix $(OUT)/,$(COARSEN_FILES) $(HEXSHEET_FILES) $(PACKING_FILES))); \
	   if [ -n "$$tangled" ]; then \
	     $(call rm_f,$(addprefix $(OUT)/,$(REFINE_FILES))); \
	     echo "adapt: the smoothing left elements inverted (see $(OUT)/smooth.json): coarsen and refine take" \
	          "valid meshes only, so remesh-region takes the smoothed copy" >&2; \
	     repaired=$<; last_gate=$(OUT)/gate.json; after_gate=1; \
	   else \
	   if [ "$$dense" = 1 ]; then \
	     $(BIN)/coarsen $(QUIET) -i $< --model $(NEW_COMPILED) --vt $(OUT)/new.vt.json $(SIZE_FLAGS) \
	       --radius-edge $(RADIUS_EDGE) --min-dihedral $(MIN_DIHEDRAL) $(COARSEN_FLAGS) -o $(OUT)/coarsened.meshb \
	       --json $(OUT)/coarsen.json --lineage $(OUT)/coarsen-lineage.json $(call or_fail_over_1,coarsen); \
	     $(BIN)/smooth $(QUIET) -i $(OUT)/coarsened.meshb --model $(NEW_COMPILED) --vt $(OUT)/new.vt.json \
	       $(SMOOTH_FLAGS) $(FAILING_GATE) --layers $(COARSENED_LAYERS) -o $(OUT)/coarsened-smoothed.meshb \
	       --json $(OUT)/smooth-after-coarsen.json --lineage $(OUT)/smooth-after-coarsen-lineage.json \
	       $(call or_fail,smooth-after-coarsen); \
	     src=$(OUT)/coarsened-smoothed.meshb; coarsened=coarsen; coarsened_smoothed=smooth-after-coarsen; \
	   fi; \
	   $(BIN)/refine $(QUIET) -i $$src --model $(NEW_COMPILED) --vt $(OUT)/new.vt.json \
	     --radius-edge $(RADIUS_EDGE) --min-dihedral $(MIN_DIHEDRAL) $(REFINE_FLAGS) \
	     -o $(OUT)/refined.meshb --json $(OUT)/refine.json --lineage $(OUT)/refine-lineage.json \
	     $(call or_fail_over_1,refine); \
	   $(BIN)/smooth $(QUIET) -i $(OUT)/refined.meshb --model $(NEW_COMPILED) --vt $(OUT)/new.vt.json \
	     $(SMOOTH_FLAGS) --changed-from $$src --layers $(REFINED_LAYERS) $(KEEP) \
	     -o $(OUT)/refined-smoothed.meshb --json $(OUT)/smooth-after-refine.json \
	     --lineage $(OUT)/smooth-after-refine-lineage.json $(call or_fail,smooth-after-refine); \
	   refined=refine; refined_smoothed=smooth-after-refine; \
	   repaired=$(OUT)/refined-smoothed.meshb; \
	   $(call rm_f,$(addprefix $(OUT)/,$(REMESH_FILES))); \
	   $(BIN)/quality $(QUIET) -i $$repaired --metrics $(GATE_METRICS) $(GATE) $(GATE_FIGURES) \
	     --json $(OUT)/after-refine-gate.json; after_gate=$$?; \
	   if [ $$after_gate -gt 1 ]; then echo $$after_gate > $(OUT)/exit.status; echo after-refine-gate > $(OUT)/failed.stage; exit $$after_gate; fi; \
	   last_gate=$(OUT)/after-refine-gate.json; \
	   fi; \
	   remeshed=; refined_again=; remeshed_smoothed=; last_rc=$$after_gate; \
	   if [ $$after_gate = 1 ]; then \
	     $(BIN)/remesh-region $(QUIET) -i $$repaired --model $(NEW_COMPILED) --vt $(OUT)/new.vt.json \
	       --radius-edge $(RADIUS_EDGE) --min-dihedral $(MIN_DIHEDRAL) --no-model-fallback $(REMESH_FLAGS) -o $(OUT)/remeshed.meshb --json $(OUT)/remesh-region.json \
	       --lineage $(OUT)/remesh-region-lineage.json $(call or_fail_over_1,remesh-region); \
	   fi; \
	   if [ $$after_gate = 1 ] && ! grep -q '^  "remeshed": true,$$' $(OUT)/remesh-region.json; then \
	     rm -f $(OUT)/remeshed.meshb $(OUT)/remesh-region-lineage.json; \
	   elif [ $$after_gate = 1 ]; then \
	     $(BIN)/refine $(QUIET) -i $(OUT)/remeshed.meshb --model $(NEW_COMPILED) --vt $(OUT)/new.vt.json \
	       --radius-edge $(RADIUS_EDGE) --min-dihedral $(MIN_DIHEDRAL) $(REFINE_FLAGS) $(REMESH_REFINE_FLAGS) \
	       -o $(OUT)/remeshed-refined.meshb --json $(OUT)/refine-after-remesh.json \
	       --lineage $(OUT)/refine-after-remesh-lineage.json $(call or_fail_over_1,refine-after-remesh); \
	     $(BIN)/smooth $(QUIET) -i $(OUT)/remeshed-refined.meshb --model $(NEW_COMPILED) --vt $(OUT)/new.vt.json \
	       $(SMOOTH_FLAGS) --changed-from $(OUT)/remeshed.meshb --layers $(REFINED_LAYERS) $(KEEP) \
	       -o $(OUT)/remeshed-smoothed.meshb --json $(OUT)/smooth-after-remesh.json \
	       --lineage $(OUT)/smooth-after-remesh-lineage.json $(call or_fail,smooth-after-remesh); \
	     $(BIN)/quality $(QUIET) -i $(OUT)/remeshed-smoothed.meshb --metrics $(GATE_METRICS) $(GATE) $(GATE_FIGURES) \
	       --json $(OUT)/after-remesh-gate.json; rc=$$?; \
	     if [ $$rc -gt 1 ]; then echo $$rc > $(OUT)/exit.status; echo after-remesh-gate > $(OUT)/failed.stage; exit $$rc; fi; \
	     $(call failing_sums,$$last_gate,$(OUT)/after-remesh-gate.json); \
	     if [ "$$after" -lt "$$before" ]; then \
	       repaired=$(OUT)/remeshed-smoothed.meshb; last_gate=$(OUT)/after-remesh-gate.json; last_rc=$$rc; \
	       remeshed=remesh-region; refined_again=refine-after-remesh; remeshed_smoothed=smooth-after-remesh; \
	     else \
	       echo "adapt: remesh-region's result, refined and smoothed, fails the gate in $$after element figures" \
	            "against $$before before it (see $(OUT)/after-remesh-gate.json): the mesh before it is kept" >&2; \
	       rm -f $(addprefix $(OUT)/,$(REMESH_NOT_KEPT)); \
	     fi; \
	   fi; \
	   remeshed2=; refined_again2=; remeshed_smoothed2=; \
	   if [ -n "$$remeshed" ] && [ $$rc = 1 ]; then \
	     $(BIN)/remesh-region $(QUIET) -i $(OUT)/remeshed-smoothed.meshb --model $(NEW_COMPILED) --vt $(OUT)/new.vt.json \
	       --radius-edge $(RADIUS_EDGE) --min-dihedral $(MIN_DIHEDRAL) --no-model-fallback $(REMESH_FLAGS) -o $(OUT)/remeshed-2.meshb \
	       --json $(OUT)/remesh-region-2.json --lineage $(OUT)/remesh-region-2-lineage.json $(call or_fail_over_1,remesh-region-2); \
	     if ! grep -q '^  "remeshed": true,$$' $(OUT)/remesh-region-2.json; then \
	       rm -f $(OUT)/remeshed-2.meshb $(OUT)/remesh-region-2-lineage.json; \
	     else \
	       $(BIN)/refine $(QUIET) -i $(OUT)/remeshed-2.meshb --model $(NEW_COMPILED) --vt $(OUT)/new.vt.json \
	         --radius-edge $(RADIUS_EDGE) --min-dihedral $(MIN_DIHEDRAL) $(REFINE_FLAGS) $(REMESH_REFINE_FLAGS) \
	         -o $(OUT)/remeshed-2-refined.meshb --json $(OUT)/refine-after-remesh-2.json \
	         --lineage $(OUT)/refine-after-remesh-2-lineage.json $(call or_fail_over_1,refine-after-remesh-2); \
	       $(BIN)/smooth $(QUIET) -i $(OUT)/remeshed-2-refined.meshb --model $(NEW_COMPILED) --vt $(OUT)/new.vt.json \
	         $(SMOOTH_FLAGS) --changed-from $(OUT)/remeshed-2.meshb --layers $(REFINED_LAYERS) $(KEEP) \
	         -o $(OUT)/remeshed-2-smoothed.meshb --json $(OUT)/smooth-after-remesh-2.json \
	         --lineage $(OUT)/smooth-after-remesh-2-lineage.json $(call or_fail,smooth-after-remesh-2); \
	       $(BIN)/quality $(QUIET) -i $(OUT)/remeshed-2-smoothed.meshb --metrics $(GATE_METRICS) $(GATE) $(GATE_FIGURES) \
	         --json $(OUT)/after-remesh-2-gate.json; rc=$$?; \
	       if [ $$rc -gt 1 ]; then echo $$rc > $(OUT)/exit.status; echo after-remesh-2-gate > $(OUT)/failed.stage; exit $$rc; fi; \
	       $(call failing_sums,$$last_gate,$(OUT)/after-remesh-2-gate.json); \
	       if [ "$$after" -lt "$$before" ]; then \
	         repaired=$(OUT)/remeshed-2-smoothed.meshb; last_gate=$(OUT)/after-remesh-2-gate.json; last_rc=$$rc; \
	         remeshed2=remesh-region-2; refined_again2=refine-after-remesh-2; remeshed_smoothed2=smooth-after-remesh-2; \
	       else \
	         echo "adapt: the second remesh-region's result, refined and smoothed, fails the gate in $$after element figures" \
	              "against $$before before it (see $(OUT)/after-remesh-2-gate.json): the mesh before it is kept" >&2; \
	         rm -f $(addprefix $(OUT)/,$(REMESH_2_NOT_KEPT)); \
	       fi; \
	     fi; \
	   fi; \
	   remeshed3=; coarsened3=; refined_again3=; remeshed_smoothed3=; \
	   if [ "$$last_rc" = 1 ] && ! grep -q '^    "from_model_surface": true,$$' $(OUT)/remesh-region.json $(OUT)/remesh-region-2.json 2>/dev/null; then \
	     $(BIN)/compose-lineage $(QUIET) $(if $(SIZE_LINEAGE),-i $(SIZE_LINEAGE)) $(foreach s,$(REPAIR_STAGES),$(call lineage_input,$(s))) \
	       -o $(OUT)/remesh-model-sizes.json $(call or_fail,remesh-model-sizes); \
	     $(BIN)/remesh-region $(QUIET) -i $$repaired --model $(NEW_COMPILED) --vt $(OUT)/new.vt.json --whole-from-model \
	       --size-from $(MODEL_SIZE_FROM) --size-lineage $(OUT)/remesh-model-sizes.json \
	       --radius-edge $(RADIUS_EDGE) --min-dihedral $(MIN_DIHEDRAL) $(REMESH_FLAGS) -o $(OUT)/remeshed-model.meshb \
	       --json $(OUT)/remesh-model.json --lineage $(OUT)/remesh-model-lineage.json $(call or_fail_over_1,remesh-model); \
	     if ! grep -q '^  "remeshed": true,$$' $(OUT)/remesh-model.json; then \
	       rm -f $(OUT)/remeshed-model.meshb $(OUT)/remesh-model-lineage.json $(OUT)/remesh-model-sizes.json; \
	     else \
	       $(BIN)/compose-lineage $(QUIET) -i $(OUT)/remesh-model-sizes.json -i $(OUT)/remesh-model-lineage.json \
	         -o $(OUT)/remesh-model-coarsen-sizes.json $(call or_fail,remesh-model-sizes); \
	       $(BIN)/coarsen $(QUIET) -i $(OUT)/remeshed-model.meshb --model $(NEW_COMPILED) --vt $(OUT)/new.vt.json \
	         --size-from $(MODEL_SIZE_FROM) --size-lineage $(OUT)/remesh-model-coarsen-sizes.json \
	         --radius-edge $(RADIUS_EDGE) --min-dihedral $(MIN_DIHEDRAL) $(COARSEN_FLAGS) -o $(OUT)/remeshed-model-coarsened.meshb \
	         --json $(OUT)/coarsen-after-remesh-model.json --lineage $(OUT)/coarsen-after-remesh-model-lineage.json \
	         $(call or_fail_over_1,coarsen-after-remesh-model); \
	       rm -f $(OUT)/remesh-model-sizes.json $(OUT)/remesh-model-coarsen-sizes.json; \
	       $(BIN)/refine $(QUIET) -i $(OUT)/remeshed-model-coarsened.meshb --model $(NEW_COMPILED) --vt $(OUT)/new.vt.json \
	         --radius-edge $(RADIUS_EDGE) --min-dihedral $(MIN_DIHEDRAL) $(REFINE_FLAGS) $(REMESH_REFINE_FLAGS) \
	         -o $(OUT)/remeshed-model-refined.meshb --json $(OUT)/refine-after-remesh-model.json \
	         --lineage $(OUT)/refine-after-remesh-model-lineage.json $(call or_fail_over_1,refine-after-remesh-model); \
	       $(BIN)/smooth $(QUIET) -i $(OUT)/remeshed-model-refined.meshb --model $(NEW_COMPILED) --vt $(OUT)/new.vt.json \
	         $(SMOOTH_FLAGS) --changed-from $(OUT)/remeshed-model-coarsened.meshb --layers $(REFINED_LAYERS) $(KEEP) \
	         -o $(OUT)/remeshed-model-smoothed.meshb --json $(OUT)/smooth-after-remesh-model.json \
	         --lineage $(OUT)/smooth-after-remesh-model-lineage.json $(call or_fail,smooth-after-remesh-model); \
	       $(BIN)/quality $(QUIET) -i $(OUT)/remeshed-model-smoothed.meshb --metrics $(GATE_METRICS) $(GATE) $(GATE_FIGURES) \
	         --json $(OUT)/after-remesh-model-gate.json; rc=$$?; \
	       if [ $$rc -gt 1 ]; then echo $$rc > $(OUT)/exit.status; echo after-remesh-model-gate > $(OUT)/failed.stage; exit $$rc; fi; \
	       $(call failing_sums,$$last_gate,$(OUT)/after-remesh-model-gate.json); \
	       if [ "$$after" -lt "$$before" ]; then \
	         echo "adapt: the repair left the gate failed (see $$last_gate); the whole mesh was made again inside" \
	              "the new model's own surface (see $(OUT)/remesh-model.json): no old element is kept" >&2; \
	         repaired=$(OUT)/remeshed-model-smoothed.meshb; \
	         remeshed3=remesh-model; coarsened3=coarsen-after-remesh-model; refined_again3=refine-after-remesh-model; \
	         remeshed_smoothed3=smooth-after-remesh-model; \
	       else \
	         echo "adapt: the whole mesh made again inside the new model's own surface, refined and smoothed, fails" \
	              "the gate in $$after element figures against $$before before it (see $(OUT)/after-remesh-model-gate.json):" \
	              "the mesh before it is kept" >&2; \
	         rm -f $(addprefix $(OUT)/,$(REMESH_MODEL_NOT_KEPT)); \
	       fi; \
	     fi; \
	   fi; \
	   $(call lineage_stages,$(REPAIR_STAGES) $$remeshed3 $$coarsened3 $$refined_again3 $$remeshed_smoothed3) \
	   ln -f $$repaired $(OUT)/repaired.meshb; \
	 fi

# lineage_stages STAGES: a shell command ending in ';' for the repair
# recipe, writing OUT/lineage.stages, compose-lineage's -i arguments for the
# lineages of STAGES in order. A stage written as a shell variable
# ($$coarsened) is the variable's value, and is left out when the variable
# is empty (the stage did not run).
lineage_input = $(if $(filter $$%,$(1)),$${$(1:$$%=%):+-i $(OUT)/$(1)-lineage.json},-i $(OUT)/$(1)-lineage.json)
lineage_stages = echo "$(strip $(foreach s,$(1),$(call lineage_input,$(s))))" > $(OUT)/lineage.stages;
# The simplex repair's stages up to its last round, each a shell variable
# of the recipe where it may not have run.
REPAIR_STAGES := reassign smooth $$coarsened $$coarsened_smoothed $$refined $$refined_smoothed $$remeshed $$refined_again \
                 $$remeshed_smoothed $$remeshed2 $$refined_again2 $$remeshed_smoothed2
# The mesh whose sizes the last round's filling takes (coarsen's), through
# the stages' lineages composed (and SIZE_LINEAGE before them).
MODEL_SIZE_FROM = $(if $(filter $(OLD_MESH),$(SIZE_FROM)),$(OLD_READ),$(SIZE_FROM))

# ---- the lineage: OUT/lineage.json from the repaired mesh's stages ----
# Composed from the stages the repair recipe listed, and checked against
# the old mesh and the repaired mesh, with its report
# OUT/lineage-report.json. A target of its own, beside the final gate
# rather than before it: the two read the repaired mesh and nothing the
# other writes, so make's two jobs run them at once (docs/pipeline.md,
# "The lineage beside the final gate"). The list is read when make starts
# the recipe, after the repair wrote it.
$(OUT)/lineage.json $(OUT)/lineage-report.json &: $(OUT)/lineage.stages $(call stage_id,lineage)
	@$(BIN)/compose-lineage $(QUIET) $(strip $(file <$(OUT)/lineage.stages)) \
	   --check-meshes $(OLD_READ) $(OUT)/repaired.meshb -o $(OUT)/lineage.json --json $(OUT)/lineage-report.json $(call or_fail,lineage-report)

# ---- the final gate; it writes the result, which is kept whatever it says ----
# quality -o writes the mesh it measured; MEDIT carries no cell data, so
# the result is the repaired mesh in FINAL_FORMAT, converted once. A result
# of another format from an earlier run into OUT is not this run's.
$(FINAL) $(OUT)/final.status &: $(OUT)/lineage.stages $(call stage_id,final)
	@$(call rm_f,$(filter-out $(FINAL),$(OUT)/final.mesh $(OUT)/final.meshb $(OUT)/final.vtk)); \
	 $(BIN)/quality $(QUIET) -i $(OUT)/repaired.meshb -o $(FINAL) --json $(OUT)/final-gate.json \
	   --plot $(OUT)/final-quality.svg $(GATE) $(FINAL_FIGURES); rc=$$?; \
	 if [ $$rc -gt 1 ]; then echo $$rc > $(OUT)/exit.status; echo final-gate > $(OUT)/failed.stage; exit $$rc; fi; \
	 echo $$rc > $(OUT)/final.status

# ---- the summary: the report of every stage of this run, in pipeline order ----
# Written by Make itself ($(file)): the Python helper that did this, and a
# shell loop of cat, each cost a noticeable share of the pipeline at paper
# size (docs/pipeline.md).
# Every report is a tool's JSON, embedded as it is. A report is there when
# reading it gives text: $(wildcard) answers from make's cache of the
# folder, which can predate the reports the tools wrote after make looked.
# report_text (above) reads each report.
# Only the stages this run has are listed, whatever else OUT holds from an
# earlier run into it: a model is compiled only when not given compiled;
# coarsen and the smoothing after it run only when the density gate found
# the copy over-dense (density.status 1), refine and the smoothing after it
# when either gate failed on a simplicial mesh, hexsheet when the quality
# gate failed on a hexahedral one or the density gate found it over- or
# under-dense; the gate after refine, and remesh-region, the refine
# and smoothing after it only when that gate failed (the recipe removes
# their reports otherwise, so only this run's are there to list).
SUMMARY_STAGES := compile-old compile-new vtcopy reassign smooth gate density coarsen smooth-after-coarsen refine \
                  smooth-after-refine after-refine-gate remesh-region refine-after-remesh smooth-after-remesh \
                  remesh-region-2 refine-after-remesh-2 smooth-after-remesh-2 remesh-model coarsen-after-remesh-model \
                  refine-after-remesh-model smooth-after-remesh-model packing smooth-after-packing hexsheet \
                  lineage-report final-gate
in_run_compile-old = $(filter-out %.pamodel,$(OLD_MODEL))
in_run_compile-new = $(filter-out %.pamodel,$(NEW_MODEL))
in_run_sheet = $(call is_sheet_mesh,$(file <$(OUT)/gate.json))
in_run_coarsen = $(if $(in_run_sheet)$(PACKING),,$(filter 1,$(file <$(OUT)/density.status)))
in_run_smooth-after-coarsen = $(in_run_coarsen)
in_run_repair = $(if $(in_run_sheet),,$(or $(filter 1,$(file <$(OUT)/gate.status)),$(filter 1,$(file <$(OUT)/density.status))))
in_run_refine = $(if $(in_run_sheet)$(PACKING),,$(or $(filter 1,$(file <$(OUT)/gate.status)),$(in_run_coarsen)))
in_run_packing = $(if $(PACKING),$(in_run_repair))
in_run_smooth-after-packing = $(in_run_packing)
in_run_hexsheet = $(if $(in_run_sheet),$(or $(filter 1,$(file <$(OUT)/gate.status)),$(filter 1,$(file <$(OUT)/density.status)),$(is_under_dense)))
in_run_smooth-after-refine = $(in_run_refine)
in_run_after-refine-gate = $(in_run_refine)
in_run_remesh-region = $(in_run_refine)
in_run_refine-after-remesh = $(in_run_refine)
in_run_smooth-after-remesh = $(in_run_refine)
in_run_remesh-region-2 = $(in_run_refine)
in_run_refine-after-remesh-2 = $(in_run_refine)
in_run_smooth-after-remesh-2 = $(in_run_refine)
in_run_remesh-model = $(in_run_refine)
in_run_coarsen-after-remesh-model = $(in_run_refine)
in_run_refine-after-remesh-model = $(in_run_refine)
in_run_smooth-after-remesh-model = $(in_run_refine)
stage_in_run = $(if $(filter undefined,$(origin in_run_$(1))),yes,$(in_run_$(1)))
summary_entry = {"stage": "$(1)", "report": $(call report_text,$(OUT)/$(1).json)}
summary_stages = $(foreach s,$(SUMMARY_STAGES),$(if $(call stage_in_run,$(s)),$(if $(file <$(OUT)/$(s).json),$(s))))
# summary_entries STAGES: their entries, comma-separated (STAGES is
# expanded once, so each report is checked once).
summary_entries = $(call summary_entry,$(firstword $(1)))$(foreach s,$(wordlist 2,99,$(1)),,$(newline)$(call summary_entry,$(s)))
summary_json = {$(newline)  "schema": "pam.adapt-summary/1",$(newline)  "folder": $(call json_string,$(OUT)),$(newline)  "stages": [$(newline)$(call summary_entries,$(summary_stages))$(newline)  ],$(newline)  "final_mesh": $(call json_string,$(FINAL)),$(newline)  "final_gate_passed": $(if $(filter 0,$(file <$(OUT)/final.status)),true,false)$(newline)}

$(OUT)/summary.json: $(OUT)/final.status $(OUT)/lineage.json
	$(file >$@.tmp,$(summary_json))
	@mv -f $@.tmp $@
