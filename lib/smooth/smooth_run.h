#pragma once
// The smooth tool's run over one mesh, from the mesh as read to the mesh
// with its new positions, in the order its inputs are needed: the working
// copy and what it needs of the mesh alone (classification, boundary nodes,
// the elements a repair changed) are found while the model still loads;
// then the entity each node moves on; then the constraints and the region;
// then the smoothing (smooth.h).
//
// Three steps rather than one call so that the tool can say what it found
// between them, in the order it always has: the nodes pinned for want of a
// classification are reported before a node on an entity the model lacks
// stops the run, and "smoothing ..." only once the smoothing starts.
//
// A run in its own numbering (mesh/working_order.h), for memory locality;
// the mesh given keeps its own numbering and only gets new positions.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mesh/mesh.h"
#include "mesh/working_order.h"
#include "quality/requirement.h"
#include "smooth/model_constraints.h"
#include "smooth/node_entities.h"
#include "smooth/smooth.h"
#include "vt/mesh_model.h"

namespace pam::smooth {

struct SmoothRunOptions {
  // Method, sweeps, keep requirements, threads... Its poor_cells and
  // changed_cells are filled in from the two regions below.
  SmoothOptions smoothing;
  // --only-below (repeatable): smooth the elements any of these metric
  // requirements holds for (cells_matching.h); none: no such region.
  std::vector<Requirement> only_below;
  // --changed-from: a mesh file with the same node numbering (refine's
  // input); smooth the elements that are not elements of it, or whose
  // nodes moved (changed_elements.h). "": no such region.
  std::string changed_from;
  // The elements an editing stage made or changed, one flag per input cell
  // (cell-data order; hexsheet's sheet operations, whose output has no
  // node-for-node reference to compare with); with changed_from, the union.
  std::vector<std::uint8_t> changed_cells;
  // --figures: the input's figures file (quality/element_figures.h, as
  // reassign --figures writes it), from which the --only-below region
  // takes its elements' figures instead of measuring them. "": measured.
  std::string input_figures;
};

class SmoothRun {
 public:
  // Step 1. The working copy of `input`, its node classification and
  // boundary nodes and, with changed_from, the changed elements (the
  // reference read on a second thread), all before `model` is called; then
  // the mesh-model entity of every node. `model` is called once and may
  // wait for a model loading meanwhile. Errors come in the order the inputs
  // are named: the model's (rethrown by `model`) before the reference's.
  // `input` need live only through this call and step 3.
  SmoothRun(const Mesh& input, const std::function<const MeshModel&()>& model, const SmoothRunOptions& options);

  const NodeEntities& entities() const { return entities_; }
  // What reading the changed_from mesh warned about.
  const std::vector<std::string>& reference_warnings() const { return reference_warnings_; }

  // Step 2. The node constraints over the model and the --only-below
  // region. Throws BadInput naming the first node classified on an entity
  // the model does not have.
  void constrain();

  // Step 3 (runs step 2 first if it has not run). Smooths the working copy
  // and puts its positions into `input`, the mesh step 1 was given. Throws
  // as smooth_mesh does.
  SmoothReport smooth(Mesh& input);

 private:
  WorkingOrder order_;
  Mesh mesh_;  // the working copy
  const MeshModel* model_ = nullptr;
  NodeEntities entities_;
  std::vector<std::string> reference_warnings_;
  std::vector<Requirement> only_below_;
  // The --only-below region in working order, when the input's figures
  // gave it in step 1; empty: measured in step 2.
  std::vector<std::uint8_t> matching_;
  SmoothOptions options_;
  std::optional<ModelConstraints> constraints_;
};

}  // namespace pam::smooth
