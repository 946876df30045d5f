#include "lineage/lineage_file.h"

#include "core/file_bytes.h"
#include "lineage/lineage_arrays.h"
#include "lineage/lineage_json.h"

namespace pam::lineage {

bool lineage_path_is_vtk(const std::string& path) {
  return path.size() >= 4 && path.compare(path.size() - 4, 4, ".vtk") == 0;
}

void write_lineage(OutputSet& outputs, const std::string& path, const Lineage& l, const Mesh& output,
                   const WriteOptions& options, const ToolData* tool_data) {
  if (lineage_path_is_vtk(path)) {
    Mesh m = with_lineage_arrays(output, l);
    if (tool_data)
      for (const DataArray& a : tool_data->point_data) m.set_point_data(a);
    write_mesh(m, path, options, outputs);
    return;
  }
  outputs.add(path, tool_data ? lineage_json_text(l, tool_data->key, tool_data->json_text) : lineage_json_text(l));
}

Lineage read_lineage(const std::string& path) { return lineage_from_json_text(read_file_bytes(path), path); }

}  // namespace pam::lineage
