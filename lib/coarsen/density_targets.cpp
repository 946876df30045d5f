#include "coarsen/density_targets.h"

#include <algorithm>
#include <limits>
#include <vector>

#include "coarsen/collapse_candidates.h"
#include "core/binary_file.h"
#include "core/error.h"
#include "core/output_set.h"
#include "mesh/topology.h"

namespace pam::coarsen {

namespace {

// "PAMDTG1" and a newline, core/binary_file.h's byte-order mark and the
// targets' version, the signature of the original's elements, the edge
// count, then the edges' node pairs (padded to 8 bytes), their targets and
// their lengths.
constexpr char kMagic[8] = {'P', 'A', 'M', 'D', 'T', 'G', '1', '\n'};
// What the targets are, by version: a file of another (its sizes measured
// another way) is refused, not read as this one's. Bumped whenever
// write_density_targets or what it takes from coarsen changes its numbers.
constexpr std::uint32_t kVersion = 1;

}  // namespace

ElementsSignature elements_signature(const Mesh& mesh) {
  ElementsSignature s;
  s.nodes = mesh.node_count();
  binary_file::Digest d;
  const ElementSet top = top_elements(mesh);
  for (const ElementSpan& span : top.spans()) {
    const std::uint64_t head[2] = {static_cast<std::uint64_t>(span.type), static_cast<std::uint64_t>(span.count)};
    d.add(head, sizeof head);
    d.add(span.nodes, static_cast<std::size_t>(span.count) * nodes_per_element(span.type) * sizeof(Index));
    s.elements += static_cast<std::uint64_t>(span.count);
  }
  s.digest = d.value();
  return s;
}

void write_density_targets(AtomicFile& file, const Mesh& original) {
  CoarsenOptions o;
  o.size_from = &original;
  const EdgeTargets targets = coarsen_targets(original, o);
  const std::vector<Index>& ev2v = targets.original_edge_nodes();
  const std::size_t edges = ev2v.size() / 2;
  // The target EdgeTargets::ratio_of_original_edge divides by.
  std::vector<double> target(edges), length(edges);
  for (std::size_t e = 0; e < edges; ++e) {
    length[e] = targets.original_length(static_cast<Index>(e));
    target[e] = std::min(targets.size().target(ev2v[2 * e], ev2v[2 * e + 1]), length[e]);
  }
  const ElementsSignature s = elements_signature(original);
  file.write(kMagic, sizeof kMagic);
  binary_file::put(file, binary_file::kOrderMark);
  binary_file::put(file, kVersion);
  binary_file::put(file, s.nodes);
  binary_file::put(file, s.elements);
  binary_file::put(file, s.digest);
  binary_file::put(file, std::uint64_t{edges});
  file.write(ev2v.data(), ev2v.size() * sizeof(Index));
  binary_file::pad(file, ev2v.size() * sizeof(Index));
  file.write(target.data(), edges * sizeof(double));
  file.write(length.data(), edges * sizeof(double));
}

StoredDensityTargets::StoredDensityTargets(const std::string& path) : path_(path), file_(path) {
  binary_file::Reader r(file_.bytes(), path_, "bad density targets file");
  r.header(kMagic, "not a pam density targets file (no PAMDTG1 header)");
  if (const std::uint32_t version = r.get<std::uint32_t>("the header"); version != kVersion)
    r.fail("written by another version of coarsen (targets version " + std::to_string(version) + ", this one reads " +
           std::to_string(kVersion) + "): make it again with coarsen --targets-out");
  signature_.nodes = r.get<std::uint64_t>("the header");
  signature_.elements = r.get<std::uint64_t>("the header");
  signature_.digest = r.get<std::uint64_t>("the header");
  const std::uint64_t edges = r.get<std::uint64_t>("the header");
  if (signature_.nodes > static_cast<std::uint64_t>(std::numeric_limits<Index>::max())) r.fail("more nodes than a mesh can have");
  // The count is checked against what is left before it is used (a
  // damaged count cannot reach past the file).
  if (edges > r.left() / (2 * sizeof(Index) + 2 * sizeof(double)) ||
      binary_file::padded(edges * 2 * sizeof(Index)) + edges * 2 * sizeof(double) != r.left())
    r.fail("its edge count does not match its size");
  edges_ = static_cast<std::size_t>(edges);
  edge_nodes_ = reinterpret_cast<const Index*>(r.take(binary_file::padded(edges_ * 2 * sizeof(Index)), "the edges"));
  target_ = reinterpret_cast<const double*>(r.take(edges_ * sizeof(double), "the targets"));
  length_ = reinterpret_cast<const double*>(r.take(edges_ * sizeof(double), "the lengths"));
  for (std::size_t k = 0; k < 2 * edges_; ++k)
    if (edge_nodes_[k] < 0 || static_cast<std::uint64_t>(edge_nodes_[k]) >= signature_.nodes)
      r.fail("edge " + std::to_string(k / 2 + 1) + " has node index " + std::to_string(edge_nodes_[k] + 1LL) +
             " out of range [1, " + std::to_string(signature_.nodes) + "]");
}

DensityCheck StoredDensityTargets::check(const Mesh& mesh, const std::string& mesh_name, double min_length,
                                         double fraction, double max_length) const {
  if (!(min_length > 0) || !(min_length <= 1))
    throw_bad_input("cannot coarsen", "", 0, "--min-length must be in (0, 1]");
  if (elements_signature(mesh) != signature_)
    throw_bad_input("density targets of another mesh", path_, 0,
                    "they were measured on a mesh with other elements than " + mesh_name +
                        " (--targets is for a copy of their original that only moved nodes; give --size-from)");
  return count_density(
      mesh, edge_nodes_, edges_, min_length, fraction, max_length,
      [&](std::size_t e, double length) { return length / target_[e]; },
      [&](std::size_t e, double length, double) { return length / length_[e]; });
}

}  // namespace pam::coarsen
