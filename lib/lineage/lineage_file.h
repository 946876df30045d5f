#pragma once
// Writing and reading a lineage file: JSON (lineage_json.h), or for a path
// ending in .vtk the output mesh with the lineage as data arrays
// (lineage_arrays.h). The one writer every tool's --lineage uses.

#include <string>
#include <vector>

#include "io/mesh_io.h"
#include "lineage/lineage.h"

namespace pam::lineage {

// What a tool adds of its own: an object under `key` in the JSON (its text,
// as the tool renders it: reassign writes a record per node, which it
// prints by hand rather than build as a JSON tree), arrays on the mesh in
// the VTK file.
struct ToolData {
  std::string key;
  std::string json_text;
  std::vector<DataArray> point_data;
};

// Writes the file into `outputs`, committed with the tool's other outputs.
// Throws the errors of write_mesh and OutputSet.
void write_lineage(OutputSet& outputs, const std::string& path, const Lineage& l, const Mesh& output,
                   const WriteOptions& options, const ToolData* tool_data = nullptr);

// A lineage JSON file; BadInput or Io naming `path`.
Lineage read_lineage(const std::string& path);

// True when `path` names a VTK file (the lineage goes on the mesh).
bool lineage_path_is_vtk(const std::string& path);

}  // namespace pam::lineage
