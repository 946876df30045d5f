#pragma once
// The original's half of the density gate (coarsen --check --size-from),
// kept in a file for a design study: every run checks a copy of the same
// original, whose size at each node, edges and their lengths are the
// same each time, so they are measured once (`coarsen --targets-out`)
// and each run's gate reads them in place (`coarsen --check --targets`)
// instead of reading the original and listing its edges again (issue 25:
// nothing read or parsed twice; docs/coarsen.md, "Density targets").
//
// Per edge of the original, as unique_edge_nodes lists them: its two
// nodes, its target (the shorter of the size at its ends and its own
// length, as EdgeTargets takes it) and its length. A copy is checked
// against them only when it has the original's elements (the pipeline's
// first smoothing keeps them), which the file's digest of the original's
// elements stands for, as a figures file's signature does for a mesh
// (quality/element_figures.h): the same numbers as --size-from, counted
// in the same order.

#include <cstdint>
#include <string>

#include "coarsen/density_check.h"
#include "core/file_bytes.h"
#include "mesh/mesh.h"

namespace pam {
class AtomicFile;
}

namespace pam::coarsen {

// The original's top-dimension elements (types, counts and nodes, in
// order), digested: a copy that only moved nodes has the same.
struct ElementsSignature {
  std::uint64_t digest = 0;
  std::uint64_t nodes = 0;
  std::uint64_t elements = 0;
  bool operator==(const ElementsSignature&) const = default;
};

ElementsSignature elements_signature(const Mesh& mesh);

// Measures `original`'s targets (what check_density takes from
// --size-from) and writes them into `file`. Throws BadInput as
// --size-from does for a mesh without a size (no edges, zero lengths).
void write_density_targets(AtomicFile& file, const Mesh& original);

// A density targets file, read in place (mapped).
class StoredDensityTargets {
 public:
  // Throws Io when the file cannot be read, BadInput (naming `path`) for
  // bytes that are not a whole targets file of this format (node ids out
  // of range included).
  explicit StoredDensityTargets(const std::string& path);
  StoredDensityTargets(const StoredDensityTargets&) = delete;
  StoredDensityTargets& operator=(const StoredDensityTargets&) = delete;

  const ElementsSignature& signature() const { return signature_; }
  std::size_t edges() const { return edges_; }

  // check_density(mesh, {size_from = the original}, fraction, max_length)
  // for a copy of the original these targets were measured on, with
  // `min_length` its --min-length. Throws BadInput (naming the file and
  // `mesh_name`) when `mesh` does not have the original's elements.
  DensityCheck check(const Mesh& mesh, const std::string& mesh_name, double min_length, double fraction,
                     double max_length) const;

 private:
  std::string path_;
  FileView file_;
  ElementsSignature signature_;
  std::size_t edges_ = 0;
  const Index* edge_nodes_ = nullptr;  // 2 per edge
  const double* target_ = nullptr;
  const double* length_ = nullptr;
};

}  // namespace pam::coarsen
