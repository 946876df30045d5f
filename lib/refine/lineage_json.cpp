#include "refine/lineage_json.h"

namespace pam::refine {

nlohmann::ordered_json lineage_json(const std::vector<NodeLineage>& lineage, Index input_nodes, LineageCells cells) {
  using Json = nlohmann::ordered_json;
  Json j;
  j["schema"] = "pam.refine-lineage/1";
  j["input_nodes"] = input_nodes;
  Json nodes = Json::array();
  for (const NodeLineage& l : lineage) {
    Json n;
    n["node"] = l.node;
    n["kind"] = insertion_kind_name(l.kind);
    n["entity"] = l.entity;
    if (cells == LineageCells::Tets) {
      n["tet"] = l.tet;
      n["tet_barycentric"] = l.tet_barycentric;
    }
    if (cells == LineageCells::Triangles || l.kind == InsertionKind::BoundaryFace) {
      n["triangle"] = l.triangle;
      n["triangle_barycentric"] = l.triangle_barycentric;
    }
    if (l.kind == InsertionKind::BoundaryEdge) {
      n["edge"] = l.edge;
      n["edge_parameter"] = l.edge_parameter;
    }
    n["projected"] = l.projected;
    nodes.push_back(n);
  }
  j["nodes"] = nodes;
  return j;
}

}  // namespace pam::refine
