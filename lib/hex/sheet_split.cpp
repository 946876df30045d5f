#include "hex/sheet_split.h"

#include <algorithm>
#include <map>
#include <unordered_map>

#include "core/error.h"
#include "hex/hex_edges.h"
#include "hex/hex_validity.h"
#include "hex/node_placement.h"
#include "hex/sheet_aspect_ratio.h"

namespace pam::hex {
namespace {

// The mix (1 - t) a + t b of two origins, equal input nodes summed.
NodeOrigin mix(const NodeOrigin& a, const NodeOrigin& b, double t, Index element) {
  NodeOrigin o;
  o.element = element;
  const auto add = [&](const NodeOrigin& x, double w) {
    for (std::size_t i = 0; i < x.nodes.size(); ++i) {
      const auto it = std::find(o.nodes.begin(), o.nodes.end(), x.nodes[i]);
      if (it == o.nodes.end()) {
        o.nodes.push_back(x.nodes[i]);
        o.weights.push_back(w * x.weights[i]);
      } else {
        o.weights[it - o.nodes.begin()] += w * x.weights[i];
      }
    }
  };
  add(a, 1 - t);
  add(b, t);
  return o;
}

}  // namespace

SplitResult split_sheet(HexMesh& h, const SheetSet& sheets, int sheet, int parts, const MeshModel* model) {
  SplitResult r;
  if (sheet < 0 || sheet >= static_cast<int>(sheets.sheets.size())) {
    r.refusal = Refusal::NoSuchSheet;
    r.reason = "sheet " + std::to_string(sheet) + " does not exist (the mesh has " +
               std::to_string(sheets.sheets.size()) + ", ids 0 to " +
               std::to_string(static_cast<int>(sheets.sheets.size()) - 1) + ")";
    return r;
  }
  if (parts < 2) throw_internal("a sheet split needs 2 or more parts");
  const Sheet& s = sheets.sheets[sheet];
  if (s.self_intersecting) {
    r.refusal = Refusal::SelfIntersecting;
    r.reason = "sheet " + std::to_string(sheet) + " crosses itself; its hexes would need cutting in two directions";
    return r;
  }
  // What each axis edge lies on: a model edge element, else a boundary quad's side, else a volume.
  std::unordered_map<std::uint64_t, Ref> model_edge_of, face_of;
  for (std::size_t e = 0; e < h.edges.size(); ++e) model_edge_of[edge_key(h.edges[e][0], h.edges[e][1])] = h.edge_refs[e];
  for (std::size_t q = 0; q < h.quads.size(); ++q)
    for (int i = 0; i < 4; ++i) face_of.emplace(edge_key(h.quads[q][i], h.quads[q][(i + 1) % 4]), h.quad_refs[q]);
  std::unordered_map<Index, std::pair<Ref, Index>> hex_of_edge;  // axis edge -> (volume, input hex)
  for (const SheetHex& x : s.hexes)
    for (int k = 0; k < 4; ++k)
      hex_of_edge.emplace(sheets.edges.of_hex[x.hex][x.direction][k], std::make_pair(h.hex_refs[x.hex], h.hex_source[x.hex]));

  HexMesh out = h;
  // chain[edge]: parts + 1 nodes from ends[0] to ends[1].
  std::unordered_map<Index, std::vector<Index>> chain;
  for (Index edge : s.axis_edges) {
    const Index a = sheets.edges.ends[edge][0], b = sheets.edges.ends[edge][1];
    const std::uint64_t key = edge_key(a, b);
    NodeEntity on{3, hex_of_edge[edge].first};
    if (const auto it = model_edge_of.find(key); it != model_edge_of.end())
      on = {1, it->second};
    else if (const auto jt = face_of.find(key); jt != face_of.end())
      on = {2, jt->second};
    std::vector<Index> nodes{a};
    for (int j = 1; j < parts; ++j) {
      const double t = static_cast<double>(j) / parts;
      const Vec3 p = on.dim == 1 ? along_model_edge(model, on.id, h.points[a], h.points[b], t)
                                 : on_entity(model, on, h.points[a] + t * (h.points[b] - h.points[a]));
      nodes.push_back(out.add_node(p, on, mix(h.origins[a], h.origins[b], t, hex_of_edge[edge].second)));
    }
    nodes.push_back(b);
    chain.emplace(edge, std::move(nodes));
  }
  // The node at step j (0 at `from`) of the axis edge from `from` to `to`.
  const auto step = [&](Index from, Index to, int j) {
    const std::vector<Index>& c = chain.at(sheets.edges.find(from, to));
    return from == c.front() ? c[j] : c[parts - j];
  };

  std::vector<int> direction_of(h.hexes.size(), -1);
  for (const SheetHex& x : s.hexes) direction_of[x.hex] = x.direction;
  out.hexes.clear();
  out.hex_refs.clear();
  out.hex_source.clear();
  double ar_sum = 0;
  for (std::size_t e = 0; e < h.hexes.size(); ++e) {
    const int d = direction_of[e];
    if (d < 0) {
      out.hexes.push_back(h.hexes[e]);
      out.hex_refs.push_back(h.hex_refs[e]);
      out.hex_source.push_back(h.hex_source[e]);
      r.changed_hexes.push_back(0);
      continue;
    }
    for (int i = 0; i < parts; ++i) {
      std::array<Index, 8> v{};
      for (int p = 0; p < 8; ++p) {
        const CornerOnEdge c = kCornerOnEdge[d][p];
        const Index low = h.hexes[e][kHexEdges[d][c.edge][0]], high = h.hexes[e][kHexEdges[d][c.edge][1]];
        v[p] = step(low, high, i + c.end);
      }
      out.hexes.push_back(v);
      out.hex_refs.push_back(h.hex_refs[e]);
      out.hex_source.push_back(kNoIndex);
      r.changed_hexes.push_back(1);
      ar_sum += hex_aspect_ratio(out, static_cast<Index>(out.hexes.size() - 1), d);
    }
  }
  // Quads with two opposite sides along the axis, cut the same way.
  out.quads.clear();
  out.quad_refs.clear();
  out.quad_source.clear();
  const auto is_axis = [&](Index a, Index b) {
    const Index e = sheets.edges.find(a, b);
    return e != kNoIndex && chain.count(e) > 0;
  };
  for (std::size_t q = 0; q < h.quads.size(); ++q) {
    const std::array<Index, 4>& v = h.quads[q];
    int first = -1;  // the quad side (v[first], v[first + 1]) along the axis
    if (is_axis(v[0], v[1]) && is_axis(v[3], v[2])) first = 0;
    else if (is_axis(v[1], v[2]) && is_axis(v[0], v[3])) first = 1;
    if (first < 0) {
      out.quads.push_back(v);
      out.quad_refs.push_back(h.quad_refs[q]);
      out.quad_source.push_back(h.quad_source[q]);
      continue;
    }
    for (int i = 0; i < parts; ++i) {
      std::array<Index, 4> w{};
      if (first == 0)
        w = {step(v[0], v[1], i), step(v[0], v[1], i + 1), step(v[3], v[2], i + 1), step(v[3], v[2], i)};
      else
        w = {step(v[0], v[3], i), step(v[1], v[2], i), step(v[1], v[2], i + 1), step(v[0], v[3], i + 1)};
      out.quads.push_back(w);
      out.quad_refs.push_back(h.quad_refs[q]);
      out.quad_source.push_back(kNoIndex);
    }
  }
  out.edges.clear();
  out.edge_refs.clear();
  out.edge_source.clear();
  for (std::size_t e = 0; e < h.edges.size(); ++e) {
    const Index a = h.edges[e][0], b = h.edges[e][1];
    if (!is_axis(a, b)) {
      out.edges.push_back(h.edges[e]);
      out.edge_refs.push_back(h.edge_refs[e]);
      out.edge_source.push_back(h.edge_source[e]);
      continue;
    }
    for (int i = 0; i < parts; ++i) {
      out.edges.push_back({step(a, b, i), step(a, b, i + 1)});
      out.edge_refs.push_back(h.edge_refs[e]);
      out.edge_source.push_back(kNoIndex);
    }
  }
  const std::string problem = hex_mesh_problem(out, r.changed_hexes, quads_cover_boundary(h));
  if (!problem.empty()) {
    SplitResult bad;
    bad.refusal = Refusal::Invalid;
    bad.reason = "splitting sheet " + std::to_string(sheet) + ": " + problem;
    return bad;
  }
  r.hexes_split = s.hexes.size();
  r.nodes_added = out.node_count() - h.node_count();
  r.aspect_ratio_after = ar_sum / static_cast<double>(s.hexes.size() * parts);
  h = std::move(out);
  return r;
}

}  // namespace pam::hex
