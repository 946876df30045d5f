#include "hex/sheet_removal.h"

#include <algorithm>
#include <map>

#include "hex/entity_closure.h"
#include "hex/hex_validity.h"
#include "hex/node_placement.h"

namespace pam::hex {
namespace {

std::string entity_text(NodeEntity e) { return entity_name(EntityKey{e.dim, e.id}); }

RemovalResult refused(Refusal r, std::string why) {
  RemovalResult out;
  out.refusal = r;
  out.reason = std::move(why);
  return out;
}

bool degenerate(const Index* v, int n) {
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (v[i] == v[j]) return true;
  return false;
}

}  // namespace

const char* refusal_name(Refusal r) {
  switch (r) {
    case Refusal::None: return "none";
    case Refusal::NoSuchSheet: return "no_such_sheet";
    case Refusal::SelfIntersecting: return "self_intersecting";
    case Refusal::OppositeBoundaryFaces: return "opposite_boundary_faces";
    case Refusal::SharedAxisNode: return "shared_axis_node";
    case Refusal::DifferentEntities: return "different_entities";
    case Refusal::Invalid: return "invalid";
    case Refusal::LonelySheet: return "lonely_sheet";
    case Refusal::NoGain: return "no_gain";
    case Refusal::NotContracted: return "not_contracted";
  }
  return "none";
}

RemovalResult remove_sheet(HexMesh& h, const SheetSet& sheets, int sheet, const MeshModel* model) {
  if (sheet < 0 || sheet >= static_cast<int>(sheets.sheets.size()))
    return refused(Refusal::NoSuchSheet, "sheet " + std::to_string(sheet) + " does not exist (the mesh has " +
                                             std::to_string(sheets.sheets.size()) + ", ids 0 to " +
                                             std::to_string(static_cast<int>(sheets.sheets.size()) - 1) + ")");
  const Sheet& s = sheets.sheets[sheet];
  if (s.self_intersecting)
    return refused(Refusal::SelfIntersecting, "sheet " + std::to_string(sheet) + " crosses itself");

  // Faces on the boundary: used by one hex.
  std::map<std::array<Index, 4>, int> face_uses;
  const auto face_key = [&](Index e, int d, int side) {
    std::array<Index, 4> k{};
    for (int i = 0; i < 4; ++i) k[i] = h.hexes[e][kHexFacesAcross[d][side][i]];
    std::sort(k.begin(), k.end());
    return k;
  };
  for (std::size_t e = 0; e < h.hexes.size(); ++e)
    for (int d = 0; d < 3; ++d)
      for (int side = 0; side < 2; ++side) ++face_uses[face_key(static_cast<Index>(e), d, side)];
  for (const SheetHex& x : s.hexes)
    if (face_uses[face_key(x.hex, x.direction, 0)] == 1 && face_uses[face_key(x.hex, x.direction, 1)] == 1)
      return refused(Refusal::OppositeBoundaryFaces,
                     "hex " + std::to_string(x.hex) + " of sheet " + std::to_string(sheet) +
                         " has both faces across the sheet's axis on the boundary");

  // Which node survives each axis edge, and where.
  const EntityClosure closure(h);
  std::vector<Index> survivor(h.node_count(), kNoIndex);
  std::vector<std::pair<Index, Vec3>> moves;
  for (Index edge : s.axis_edges) {
    const Index a = sheets.edges.ends[edge][0], b = sheets.edges.ends[edge][1];
    if (survivor[a] != kNoIndex || survivor[b] != kNoIndex)
      return refused(Refusal::SharedAxisNode, "node " + std::to_string(survivor[a] != kNoIndex ? a : b) +
                                                  " is on two axis edges of sheet " + std::to_string(sheet));
    const NodeEntity ea = h.entities[a], eb = h.entities[b];
    Index keep = kNoIndex;
    Vec3 at{};
    if (ea == eb && ea.dim > 0) {
      keep = a;
      at = on_entity(model, ea, 0.5 * (h.points[a] + h.points[b]));
    } else if (closure.bounds(ea, eb)) {
      keep = a;
      at = h.points[a];
    } else if (closure.bounds(eb, ea)) {
      keep = b;
      at = h.points[b];
    } else {
      return refused(Refusal::DifferentEntities, "the axis edge " + std::to_string(a) + "-" + std::to_string(b) +
                                                     " of sheet " + std::to_string(sheet) + " joins " +
                                                     entity_text(ea) + " and " + entity_text(eb) +
                                                     ", neither on the other's boundary");
    }
    survivor[a] = survivor[b] = keep;
    moves.emplace_back(keep, at);
  }

  // The edit, on a copy that replaces h only when it is valid.
  HexMesh out = h;
  for (std::size_t n = 0; n < h.node_count(); ++n)
    if (survivor[n] != kNoIndex && survivor[n] != static_cast<Index>(n)) {
      out.alive[n] = 0;
      out.merged_into[n] = survivor[n];
    }
  std::vector<std::uint8_t> moved(h.node_count(), 0);
  for (const auto& m : moves) {
    out.points[m.first] = m.second;
    moved[m.first] = 1;
  }
  const auto rename = [&](Index n) { return survivor[n] == kNoIndex ? n : survivor[n]; };
  std::vector<std::uint8_t> in_sheet(h.hexes.size(), 0);
  for (const SheetHex& x : s.hexes) in_sheet[x.hex] = 1;
  out.hexes.clear();
  out.hex_refs.clear();
  out.hex_source.clear();
  std::vector<std::uint8_t> changed;
  for (std::size_t e = 0; e < h.hexes.size(); ++e) {
    if (in_sheet[e]) continue;
    std::array<Index, 8> v = h.hexes[e];
    bool renamed = false, touched = false;
    for (Index& n : v) {
      const Index r = rename(n);
      renamed |= r != n;
      touched |= r != n || moved[r];
      n = r;
    }
    out.hexes.push_back(v);
    out.hex_refs.push_back(h.hex_refs[e]);
    out.hex_source.push_back(renamed ? kNoIndex : h.hex_source[e]);
    changed.push_back(touched ? 1 : 0);
  }
  out.quads.clear();
  out.quad_refs.clear();
  out.quad_source.clear();
  for (std::size_t q = 0; q < h.quads.size(); ++q) {
    std::array<Index, 4> v = h.quads[q];
    bool renamed = false;
    for (Index& n : v) {
      const Index r = rename(n);
      renamed |= r != n;
      n = r;
    }
    if (degenerate(v.data(), 4)) continue;  // a quad along the layer: collapsed with it
    out.quads.push_back(v);
    out.quad_refs.push_back(h.quad_refs[q]);
    out.quad_source.push_back(renamed ? kNoIndex : h.quad_source[q]);
  }
  out.edges.clear();
  out.edge_refs.clear();
  out.edge_source.clear();
  for (std::size_t e = 0; e < h.edges.size(); ++e) {
    std::array<Index, 2> v{rename(h.edges[e][0]), rename(h.edges[e][1])};
    if (v[0] == v[1]) continue;  // an axis edge on a model edge
    const bool renamed = v != h.edges[e];
    out.edges.push_back(v);
    out.edge_refs.push_back(h.edge_refs[e]);
    out.edge_source.push_back(renamed ? kNoIndex : h.edge_source[e]);
  }
  out.corners.clear();
  for (Index c : h.corners)
    if (out.alive[c]) out.corners.push_back(c);

  const std::string problem = hex_mesh_problem(out, changed, quads_cover_boundary(h));
  if (!problem.empty())
    return refused(Refusal::Invalid, "removing sheet " + std::to_string(sheet) + ": " + problem);
  const SheetSet after = whisker_sheets(out);
  for (const Sheet& other : after.sheets) {
    const bool meets_two = std::any_of(other.hexes.begin(), other.hexes.end(), [&](const SheetHex& x) {
      const std::array<int, 3>& t = after.sheet_of_hex[x.hex];
      return t[0] != t[1] && t[1] != t[2] && t[0] != t[2];
    });
    if (!meets_two)
      return refused(Refusal::LonelySheet, "removing sheet " + std::to_string(sheet) +
                                               " would leave a sheet that meets no two other sheets at a hex");
  }

  RemovalResult r;
  r.hexes_removed = s.hexes.size();
  r.nodes_merged = s.axis_edges.size();
  r.changed_hexes = std::move(changed);
  h = std::move(out);
  return r;
}

}  // namespace pam::hex
