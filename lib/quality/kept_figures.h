#pragma once
// A mesh's figures kept in a file across runs (reassign --old-figures: a
// design study's original, measured once for all its variants): read when
// the file is there, else measured and written with the run's outputs.

#include <optional>
#include <string>

#include "core/output_set.h"
#include "mesh/mesh.h"
#include "quality/element_figures.h"
#include "quality/mesh_quality.h"

namespace pam {

class KeptFigures {
 public:
  // Reads `path` when it exists (BadInput, naming it and `mesh_name`, when
  // it was measured on another mesh); else measures `mesh`, every metric
  // that needs no size (so that any later stage finds its own), on
  // `threads` threads, and writes the file into `outputs`, committed with
  // the run's other outputs. `mesh` must outlive this object.
  KeptFigures(const std::string& path, const Mesh& mesh, const std::string& mesh_name, int threads,
              OutputSet& outputs);
  KeptFigures(const KeptFigures&) = delete;
  KeptFigures& operator=(const KeptFigures&) = delete;

  const EarlierFigures& figures() const { return figures_; }

 private:
  std::optional<StoredFigures> stored_;
  MeshQuality measured_;
  EarlierFigures figures_;
};

}  // namespace pam
