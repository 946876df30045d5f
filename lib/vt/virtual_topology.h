#pragma once
// The mesh model's virtual topology file, "*.vt.json", schema "pam.vt/1"
// (ARCHITECTURE §2.4): composites (`of`), splits without design geometry
// (`split_of`) and the features suppressed to build it.

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "model/design_model.h"

namespace pam {

struct VirtualEntity {
  int dim = 0;
  int id = 0;
  std::vector<int> of;           // design ids (same dim) it is the union of; empty for a split
  std::optional<int> split_of;   // for a split: the design entity of dim+1 it cuts
  std::string note;
};

struct SuppressedFeature {
  int dim = 0;
  int id = 0;  // design id
  std::string why;
  double size = std::numeric_limits<double>::quiet_NaN();  // as recorded; NaN when absent
};

struct VirtualTopology {
  double mesh_size = std::numeric_limits<double>::quiet_NaN();  // NaN when absent
  std::vector<VirtualEntity> entities;
  std::vector<SuppressedFeature> suppressed;
  bool has_mesh_size() const { return std::isfinite(mesh_size); }
};

// Parses the text of a .vt.json. Throws BadInput naming `path` (and the line
// for JSON syntax errors): not JSON, wrong schema, a field of the wrong type.
VirtualTopology parse_virtual_topology(const std::string& text, const std::string& path);
// read_file_bytes + parse_virtual_topology.
VirtualTopology read_virtual_topology(const std::string& path);

// The mesh size H the suppressed features of `vt` are checked against:
// `given` (a tool's --mesh-size) when positive, else the file's
// "mesh_size", else 0 when nothing is suppressed. A file that suppresses
// features and gives no mesh size, with none given, is bad input (what the
// file holds, not how the tool was called): throws BadInput naming `path`.
double suppression_mesh_size(const VirtualTopology& vt, double given, const std::string& path);

// Checks `vt` against the design model it is built on; throws BadInput naming
// `path` when an entity it names does not exist, a composite's members are
// not connected (faces through shared edges, edges as a chain through shared
// vertices, volumes through shared faces), a design entity belongs to two
// composites. (A virtual id that collides with an unnamed design entity is
// found by MeshModel, which knows which design entities are absorbed.)
void check_virtual_topology(const VirtualTopology& vt, const DesignModel& design, const std::string& path);

// The file's text: stable key order, two-space indent, trailing newline.
std::string virtual_topology_json(const VirtualTopology& vt);

}  // namespace pam
