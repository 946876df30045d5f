#pragma once
// The original mesh a tool takes its target sizes from (--size-from), and
// the lineage from it to the tool's input (--size-lineage) when the input's
// nodes are not the original's by id: read and checked against the input
// the same way in each tool that takes them (coarsen, remesh-region).

#include <optional>
#include <string>

#include "lineage/lineage.h"
#include "mesh/mesh.h"

namespace pam::cli {

struct SizeFrom {
  std::optional<Mesh> original;
  std::optional<lineage::Lineage> lineage;
  const Mesh* mesh() const { return original ? &*original : nullptr; }
  const lineage::Lineage* through() const { return lineage ? &*lineage : nullptr; }
};

// Nothing when size_from_path is empty. Throws BadInput (naming the file)
// when the lineage does not go from the original's nodes to the input's
// (input_nodes, from input_path), or, without a lineage, when the two do
// not have the same node count.
SizeFrom read_size_from(const std::string& size_from_path, const std::string& size_lineage_path,
                        std::size_t input_nodes, const std::string& input_path, int threads);

}  // namespace pam::cli
