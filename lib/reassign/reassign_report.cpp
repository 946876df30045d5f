#include "reassign/reassign_report.h"

#include <algorithm>

#include "core/json_number.h"
#include "quality/metric_catalog.h"

namespace pam {

namespace {

using nlohmann::ordered_json;

ordered_json or_null(const std::string& s) { return s.empty() ? ordered_json(nullptr) : ordered_json(s); }

ordered_json quality_summary_json(const MeshQuality& q) {
  ordered_json j;
  ordered_json counts = ordered_json::object();
  for (ElementType t : kAllElementTypes)
    if (q.of(t).count) counts[element_type_plural(t)] = q.of(t).count;
  j["counts"] = counts;
  j["inverted"] = q.inverted;
  j["degenerate"] = q.degenerate;
  ordered_json metrics = ordered_json::object();
  for (ElementType t : kAllElementTypes) {
    const TypeQuality& tq = q.of(t);
    if (tq.count == 0) continue;
    ordered_json per = ordered_json::object();
    for (const MetricDefinition& d : metric_definitions()) {
      if (!d.main || d.type != t) continue;
      const std::vector<double>* v = tq.find(d.metric);
      if (!v || v->empty()) continue;
      const Stats s = stats(*v);
      per[metric_name(d.metric)] = {{"min", s.min}, {"max", s.max}, {"mean", s.mean}, {"median", s.median}};
    }
    metrics[element_type_plural(t)] = per;
  }
  j["metrics"] = metrics;
  return j;
}

}  // namespace

QualityOptions reported_metrics() {
  QualityOptions q;
  for (const MetricDefinition& d : metric_definitions())
    if (d.main && !metric_info(d.metric).needs_size &&
        std::find(q.metrics.begin(), q.metrics.end(), d.metric) == q.metrics.end())
      q.metrics.push_back(d.metric);
  q.required = {Metric::RadiusEdge};
  return q;
}

std::size_t tets_above_radius_edge(const MeshQuality& quality, double bound) {
  const std::vector<double>* v = quality.of(ElementType::Tetrahedron).find(Metric::RadiusEdge);
  if (!v) return 0;
  std::size_t n = 0;
  for (double x : *v) n += x > bound;
  return n;
}

ordered_json reassign_report(const ReassignReport& r, const Mesh& copy, const MeshQuality& quality,
                             const ReassignReportInputs& in) {
  ordered_json j;
  j["schema"] = "pam.report/1";
  j["tool"] = "reassign";
  j["input"] = in.input;
  j["output"] = or_null(in.output);
  j["status"] = in.exit_code == 0 ? "ok" : "inverted_elements";
  j["exit_code"] = in.exit_code;
  j["from"] = in.from;
  j["to"] = in.to;
  j["map"] = or_null(in.map);
  j["vt"] = or_null(in.vt);
  j["interior"] = interior_method_name(in.interior);
  ordered_json bg;
  bg["file"] = or_null(in.background);
  bg["reused"] = in.background_reused;
  bg["tets"] = r.built_background ? ordered_json(r.built_background->tets.size()) : ordered_json(nullptr);
  j["background"] = bg;

  ordered_json nodes;
  nodes["total"] = copy.node_count();
  static const std::array<const char*, 4> dims = {"vertices", "edges", "faces", "volumes"};
  ordered_json by_dim = ordered_json::object();
  for (std::size_t d = 0; d < 4; ++d) by_dim[dims[d]] = r.nodes_by_dim[d];
  nodes["by_entity_dimension"] = by_dim;
  nodes["unclassified"] = r.unclassified_nodes;
  nodes["without_geometry"] = r.nodes_without_geometry;
  nodes["moved"] = r.nodes_moved;
  ordered_json by_method = ordered_json::object();
  for (int m = 0; m < kPlacementMethodCount; ++m)
    by_method[placement_method_name(static_cast<PlacementMethod>(m))] = r.nodes_by_method[static_cast<std::size_t>(m)];
  nodes["by_method"] = by_method;
  j["nodes"] = nodes;
  j["elements_touched"] = r.elements_touched;
  j["faces"] = {{"uv", r.faces_uv}, {"background", r.faces_background}, {"harmonic", r.faces_harmonic}};
  j["reach"] = {{"factor", in.reach},
                {"face_nodes_beyond", r.face_nodes_beyond_reach},
                {"interior_nodes_beyond", r.interior_nodes_beyond_reach}};
  if (r.local_copy.tried)
    j["local_copy"] = {{"kept", r.local_copy.kept},
                       {"min_scaled_jacobian", r.local_copy.min_scaled_jacobian},
                       {"usual_min_scaled_jacobian", r.local_copy.usual_min_scaled_jacobian},
                       {"inverted", r.local_copy.inverted}};

  ordered_json disp;
  disp["max"] = r.max_displacement;
  disp["mean"] = r.mean_displacement;
  disp["max_node"] = r.max_displacement_node == kNoIndex ? ordered_json(nullptr) : ordered_json(r.max_displacement_node + 1);
  disp["model_size"] = r.model_size;
  disp["max_relative"] = r.model_size > 0 ? r.max_displacement / r.model_size : 0.0;
  j["displacement"] = disp;

  ordered_json validity;
  validity["inverted"] = r.validation.inverted.count;
  validity["degenerate"] = r.validation.degenerate.count;
  ordered_json first = ordered_json::array();
  for (const ElementId& e : r.validation.inverted.first)
    first.push_back({{"type", element_type_name(e.type)}, {"index", e.index + 1}});
  validity["first_inverted"] = first;
  j["validity"] = validity;

  ordered_json q = quality_summary_json(quality);
  if (quality.of(ElementType::Tetrahedron).count)
    q["radius_edge_above"] = {{"bound", in.radius_edge_bound},
                              {"count", tets_above_radius_edge(quality, in.radius_edge_bound)},
                              {"of", quality.of(ElementType::Tetrahedron).count}};
  j["quality"] = q;
  return j;
}

lineage::ToolData lineage_tool_data(const ReassignReport& r) {
  lineage::ToolData d;
  d.key = "reassign";
  // {"displacement":[[dx,dy,dz],...],"method":["vertex",...]}, the text an
  // ordered_json tree of it dumps (the method names need no escaping),
  // printed record by record: a tree of a record per node is a large share
  // of reassign's time on a local change (docs/reassign.md, "Outputs").
  std::string& out = d.json_text;
  out.reserve(r.methods.size() * 32);
  out += "{\"displacement\":[";
  for (std::size_t i = 0; i < r.methods.size(); ++i) {
    if (i) out += ',';
    out += '[';
    append_json_number(out, r.displacement[3 * i]);
    out += ',';
    append_json_number(out, r.displacement[3 * i + 1]);
    out += ',';
    append_json_number(out, r.displacement[3 * i + 2]);
    out += ']';
  }
  out += "],\"method\":[";
  for (std::size_t i = 0; i < r.methods.size(); ++i) {
    if (i) out += ',';
    out += '"';
    out += placement_method_name(r.methods[i]);
    out += '"';
  }
  out += "]}";
  d.point_data.push_back({"reassign:displacement", 3, false, r.displacement});
  DataArray codes{"reassign:method", 1, true, {}};
  for (PlacementMethod m : r.methods) codes.values.push_back(static_cast<double>(m));
  d.point_data.push_back(std::move(codes));
  return d;
}

}  // namespace pam
