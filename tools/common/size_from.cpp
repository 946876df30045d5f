#include "common/size_from.h"

#include "core/error.h"
#include "io/mesh_io.h"
#include "lineage/lineage_file.h"

namespace pam::cli {

SizeFrom read_size_from(const std::string& size_from_path, const std::string& size_lineage_path,
                        std::size_t input_nodes, const std::string& input_path, int threads) {
  SizeFrom s;
  if (size_from_path.empty()) return s;
  s.original.emplace(read_mesh(size_from_path, ReadOptions{.threads = threads}, nullptr));
  if (!size_lineage_path.empty()) {
    s.lineage.emplace(lineage::read_lineage(size_lineage_path));
    if (static_cast<std::size_t>(s.lineage->input_nodes) != s.original->node_count() ||
        static_cast<std::size_t>(s.lineage->output_nodes()) != input_nodes)
      throw_bad_input("cannot take the size through", size_lineage_path, 0,
                      "it goes from " + std::to_string(s.lineage->input_nodes) + " to " +
                          std::to_string(s.lineage->output_nodes()) + " nodes; '" + size_from_path + "' has " +
                          std::to_string(s.original->node_count()) + " and '" + input_path + "' " +
                          std::to_string(input_nodes));
  } else if (s.original->node_count() != input_nodes) {
    throw_bad_input("cannot take the size from", size_from_path, 0,
                    "it has " + std::to_string(s.original->node_count()) + " nodes and '" + input_path + "' " +
                        std::to_string(input_nodes) +
                        "; --size-from needs the mesh the input was copied from (the same node ids)");
  }
  return s;
}

}  // namespace pam::cli
