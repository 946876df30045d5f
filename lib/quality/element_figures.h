#pragma once
// A mesh's per-element figures kept in a file beside it (`quality
// --figures-out`, `reassign --figures`), so that a later stage measuring a
// mesh that shares most of its elements with that one measures only the
// elements that changed (`quality --reuse-figures`, issue 25): a gate after
// a local change measures what the change touched, and its report still
// covers every element.
//
// The file holds what mesh_quality() measured, type by type (the metrics,
// each element's validity and values), and
// the signature of the mesh it was measured on, so figures are never taken
// for another mesh's. It is written straight from the arrays and read in
// place (mapped, each array 8-byte aligned): a large mesh's figures file
// is large, and a copy of it would be as many fresh pages again
// (docs/pipeline.md, "The gates' figures").

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/file_bytes.h"
#include "mesh/mesh.h"
#include "quality/mesh_quality.h"

namespace pam {

class AtomicFile;

// A 64-bit digest of a mesh's coordinates and connectivity (every block's
// node ids, in order), with its dimension and counts: two meshes with the
// same signature have the same figures, element for element, in practice.
struct MeshSignature {
  std::uint64_t digest = 0;
  std::size_t nodes = 0;
  std::array<std::size_t, kElementTypeCount> elements{};
  int dimension = 3;

  bool operator==(const MeshSignature&) const = default;
};

MeshSignature mesh_signature(const Mesh& mesh);

// Writes the figures file of `quality`, measured on `mesh`, into `file`;
// the sizing metrics' figures are left out (they depend on a size, not only
// on the elements' points).
void write_figures(AtomicFile& file, const Mesh& mesh, const MeshQuality& quality);

// A figures file, read in place: the arrays of `figures` point into the
// mapped file, which lives as long as this object.
class StoredFigures {
 public:
  // Throws Io when the file cannot be read, BadInput (naming `path`) for
  // bytes that are not a whole figures file of this format.
  explicit StoredFigures(const std::string& path);
  StoredFigures(const StoredFigures&) = delete;
  StoredFigures& operator=(const StoredFigures&) = delete;

  const MeshSignature& signature() const { return signature_; }
  // What mesh_quality() takes, with its `mesh` set to `measured_on`, the
  // mesh the figures were measured on; throws BadInput (naming the file and
  // `mesh_name`) when its signature is not theirs.
  EarlierFigures figures_of(const Mesh& measured_on, const std::string& mesh_name) const;

 private:
  std::string path_;
  FileView file_;
  MeshSignature signature_;
  EarlierFigures figures_;
};

}  // namespace pam
