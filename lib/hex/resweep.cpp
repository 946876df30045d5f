#include "hex/resweep.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "hex/hex_edges.h"
#include "hex/hex_validity.h"
#include "hex/node_placement.h"

namespace pam::hex {
namespace {

// An element along the sweep (a quad or model-edge segment of the first
// layer) as columns and levels (0 or 1), to be repeated up the new columns.
struct Template {
  Ref ref = 0;
  std::vector<std::array<int, 2>> corners;  // column, level
};

// A node of the part, or -1.
int level_of(const SweepPart& p, Index n) { return n < static_cast<Index>(p.node_level.size()) ? p.node_level[n] : -1; }

// The element's nodes as a template when they span levels l and l + 1 of
// the part's columns (an element along the sweep), with l in `first_layer`.
bool along_sweep(const SweepPart& p, const Index* nodes, int count, int& low) {
  int lo = 1 << 30, hi = -1;
  for (int i = 0; i < count; ++i) {
    const int l = level_of(p, nodes[i]);
    if (l < 0) return false;
    lo = std::min(lo, l);
    hi = std::max(hi, l);
  }
  low = lo;
  return hi == lo + 1;
}

// Between two old levels of one column: the interpolation weight.
struct ColumnPlace {
  int level = 0;  // the old stretch [level, level + 1]
  double weight = 0;  // toward level + 1
};

ColumnPlace place_on_column(const std::vector<double>& arc, double f) {
  const double target = f * arc.back();
  int i = 0;
  const int last = static_cast<int>(arc.size()) - 2;
  while (i < last && arc[i + 1] < target) ++i;
  const double span = arc[i + 1] - arc[i];
  return {i, span > 0 ? std::clamp((target - arc[i]) / span, 0.0, 1.0) : 0.5};
}

// The least-squares affine map of points `from` onto `to` as a displacement
// (p -> p + [p - centre, 1] W), the smallest such map where the points do not
// fix it (a planar face says nothing across its plane).
struct AffineDisplacement {
  Vec3 centre{0, 0, 0};
  Eigen::Matrix<double, 4, 3> w = Eigen::Matrix<double, 4, 3>::Zero();
  Vec3 apply(const Vec3& p) const {
    Eigen::RowVector4d x(p[0] - centre[0], p[1] - centre[1], p[2] - centre[2], 1.0);
    const Eigen::RowVector3d d = x * w;
    return {p[0] + d[0], p[1] + d[1], p[2] + d[2]};
  }
};

AffineDisplacement fit_displacement(const std::vector<Vec3>& from, const std::vector<Vec3>& to) {
  AffineDisplacement a;
  const std::size_t n = from.size();
  for (const Vec3& p : from) a.centre = a.centre + (1.0 / static_cast<double>(n)) * p;
  Eigen::MatrixXd x(n, 4), y(n, 3);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      x(i, k) = from[i][k] - a.centre[k];
      y(i, k) = to[i][k] - from[i][k];
    }
    x(i, 3) = 1.0;
  }
  a.w = x.completeOrthogonalDecomposition().solve(y);
  return a;
}

NodeOrigin mix_of(const HexMesh& h, Index a, Index b, double w, Index element) {
  NodeOrigin o;
  o.element = element;
  std::unordered_map<Index, double> weights;
  std::vector<Index> order;
  const auto add = [&](Index n, double f) {
    if (f == 0) return;
    for (std::size_t i = 0; i < h.origins[n].nodes.size(); ++i) {
      const Index m = h.origins[n].nodes[i];
      if (!weights.count(m)) order.push_back(m);
      weights[m] += f * h.origins[n].weights[i];
    }
  };
  add(a, 1 - w);
  add(b, w);
  for (Index m : order) {
    o.nodes.push_back(m);
    o.weights.push_back(weights[m]);
  }
  return o;
}

}  // namespace

int resweep_layers(double length, double thickness) {
  if (!(thickness > 0)) return 1;
  return std::max(1, static_cast<int>(std::lround(length / thickness)));
}

ResweepResult resweep(HexMesh& h, const SweepPart& part, int layers, const MeshModel* model,
                      const std::vector<double>* unsmoothed) {
  ResweepResult r;
  r.volume = part.volume;
  r.layers_before = part.layers;
  r.layers_after = layers;
  r.length = part.length;
  const auto refuse = [&](std::string why) {
    r.reason = std::move(why);
    return r;
  };
  if (!part.sweep) return refuse("volume " + std::to_string(part.volume) + " is " + part.reason);
  if (layers < 1) return refuse("a re-sweep needs at least one layer");
  if (!part.linking_neighbours.empty())
    return refuse("its linking faces meet hexes of volume " + std::to_string(part.linking_neighbours.front()) +
                  " outside it: re-sweeping would change the mesh of the face they share");
  const int old_layers = part.layers;
  const std::size_t nc = part.columns.size();

  // The entity of each column's inner nodes.
  std::unordered_map<std::uint64_t, Ref> edge_ref, quad_ref;
  for (std::size_t e = 0; e < h.edges.size(); ++e) edge_ref[edge_key(h.edges[e][0], h.edges[e][1])] = h.edge_refs[e];
  for (std::size_t q = 0; q < h.quads.size(); ++q)
    for (int c = 0; c < 4; ++c) quad_ref[edge_key(h.quads[q][c], h.quads[q][(c + 1) % 4])] = h.quad_refs[q];
  std::vector<NodeEntity> column_entity(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    const std::vector<Index>& col = part.columns[c];
    if (old_layers >= 2) {
      column_entity[c] = h.entities[col[1]];
      for (int l = 1; l < old_layers; ++l) {
        if (h.entities[col[l]].dim == 0)
          return refuse("node " + std::to_string(col[l]) + " inside the sweep (level " + std::to_string(l) +
                        ") is a model vertex");
        if (!(h.entities[col[l]] == column_entity[c]))
          return refuse("the inner nodes of the column from node " + std::to_string(col[0]) +
                        " lie on different entities (a model edge or face split across the sweep)");
      }
    } else {
      const std::uint64_t k = edge_key(col[0], col[1]);
      if (const auto e = edge_ref.find(k); e != edge_ref.end()) column_entity[c] = {1, e->second};
      else if (const auto q = quad_ref.find(k); q != quad_ref.end()) column_entity[c] = {2, q->second};
      else column_entity[c] = {3, part.volume};
    }
  }
  // Elements across the sweep between its ends would have no place.
  for (std::size_t q = 0; q < h.quads.size(); ++q) {
    const int l = level_of(part, h.quads[q][0]);
    if (l > 0 && l < old_layers &&
        std::all_of(h.quads[q].begin(), h.quads[q].end(), [&](Index n) { return level_of(part, n) == l; }))
      return refuse("quad " + std::to_string(q) + " (face " + std::to_string(h.quad_refs[q]) +
                    ") lies across the sweep inside the part, at level " + std::to_string(l));
  }
  for (std::size_t e = 0; e < h.edges.size(); ++e) {
    const int l = level_of(part, h.edges[e][0]);
    if (l > 0 && l < old_layers && level_of(part, h.edges[e][1]) == l)
      return refuse("a model edge (" + std::to_string(h.edge_refs[e]) + ") lies across the sweep inside the part, at level " +
                    std::to_string(l));
  }

  const HexMesh before = h;
  std::vector<std::uint8_t> in_part(h.hexes.size(), 0);
  for (Index e : part.hexes) in_part[e] = 1;
  r.min_scaled_jacobian_before = min_scaled_jacobian(h, in_part);
  // The part's ends back where the copy put them; the kept hexes on them
  // are checked with the new ones.
  std::vector<std::uint8_t> end_moved(h.node_count(), 0);
  if (unsmoothed)
    for (const std::vector<Index>& col : part.columns)
      for (Index n : {col.front(), col.back()}) {
        if (n >= h.input_nodes) continue;
        const Vec3 p{(*unsmoothed)[3 * n], (*unsmoothed)[3 * n + 1], (*unsmoothed)[3 * n + 2]};
        if (p == h.points[n]) continue;
        h.points[n] = p;
        end_moved[n] = 1;
      }

  // The old columns' arc lengths, for the new levels' places on them.
  std::vector<std::vector<double>> arc(nc, std::vector<double>(old_layers + 1, 0.0));
  for (std::size_t c = 0; c < nc; ++c)
    for (int l = 1; l <= old_layers; ++l)
      arc[c][l] = arc[c][l - 1] + distance(h.points[part.columns[c][l - 1]], h.points[part.columns[c][l]]);
  // The new levels' fractions: the old distribution resampled.
  std::vector<double> fraction(layers + 1);
  for (int j = 0; j <= layers; ++j) {
    const double u = static_cast<double>(j) * old_layers / layers;
    const int i = std::min(static_cast<int>(u), old_layers - 1);
    const double w = u - i;
    fraction[j] = (1 - w) * part.distribution[i] + w * part.distribution[i + 1];
  }
  const auto point_on_old_column = [&](std::size_t c, double f) {
    const ColumnPlace p = place_on_column(arc[c], f);
    const std::vector<Index>& col = part.columns[c];
    return (1 - p.weight) * h.points[col[p.level]] + p.weight * h.points[col[p.level + 1]];
  };

  // New positions, level by level: boundary columns first, then the inner
  // ones by the sweep projection from them.
  std::vector<std::size_t> boundary;
  for (std::size_t c = 0; c < nc; ++c)
    if (column_entity[c].dim < 3) boundary.push_back(c);
  std::vector<Vec3> source_loop, target_loop;
  for (std::size_t c : boundary) {
    source_loop.push_back(h.points[part.columns[c].front()]);
    target_loop.push_back(h.points[part.columns[c].back()]);
  }
  std::vector<std::vector<Vec3>> position(nc, std::vector<Vec3>(layers + 1));
  for (int j = 1; j < layers; ++j) {
    const double f = fraction[j];
    std::vector<Vec3> level_loop;
    for (std::size_t c : boundary) {
      const std::vector<Index>& col = part.columns[c];
      const NodeEntity e = column_entity[c];
      position[c][j] = e.dim == 1 ? along_model_edge(model, e.id, h.points[col.front()], h.points[col.back()], f)
                                  : on_entity(model, e, point_on_old_column(c, f));
      level_loop.push_back(position[c][j]);
    }
    const bool project = boundary.size() >= 3;
    AffineDisplacement from_source, from_target;
    if (project) {
      from_source = fit_displacement(source_loop, level_loop);
      from_target = fit_displacement(target_loop, level_loop);
    }
    for (std::size_t c = 0; c < nc; ++c) {
      if (column_entity[c].dim < 3) continue;
      const std::vector<Index>& col = part.columns[c];
      position[c][j] = project ? (1 - f) * from_source.apply(h.points[col.front()]) +
                                     f * from_target.apply(h.points[col.back()])
                               : point_on_old_column(c, f);
    }
  }

  // The templates along the sweep, and the elements that go.
  std::vector<Template> quad_templates, edge_templates;
  std::vector<std::uint8_t> quad_goes(h.quads.size(), 0), edge_goes(h.edges.size(), 0);
  for (std::size_t q = 0; q < h.quads.size(); ++q) {
    int low = 0;
    if (!along_sweep(part, h.quads[q].data(), 4, low)) continue;
    quad_goes[q] = 1;
    if (low != 0) continue;
    Template t{h.quad_refs[q], {}};
    for (Index n : h.quads[q]) t.corners.push_back({part.node_column[n], part.node_level[n]});
    quad_templates.push_back(std::move(t));
  }
  for (std::size_t e = 0; e < h.edges.size(); ++e) {
    int low = 0;
    if (!along_sweep(part, h.edges[e].data(), 2, low)) continue;
    edge_goes[e] = 1;
    if (low != 0) continue;
    Template t{h.edge_refs[e], {}};
    for (Index n : h.edges[e]) t.corners.push_back({part.node_column[n], part.node_level[n]});
    edge_templates.push_back(std::move(t));
  }
  std::vector<Template> hex_templates;
  for (Index e : part.hexes) {
    if (part.hex_layer[e] != 0) continue;
    Template t{h.hex_refs[e], {}};
    for (Index n : h.hexes[e]) t.corners.push_back({part.node_column[n], part.node_level[n]});
    hex_templates.push_back(std::move(t));
  }

  // The new columns: the old ends, new nodes between.
  std::vector<std::vector<Index>> column(nc, std::vector<Index>(layers + 1));
  for (std::size_t c = 0; c < nc; ++c) {
    const std::vector<Index>& col = part.columns[c];
    column[c].front() = col.front();
    column[c].back() = col.back();
    for (int l = 1; l < old_layers; ++l) {
      h.alive[col[l]] = 0;
      ++r.nodes_removed;
    }
    for (int j = 1; j < layers; ++j) {
      const ColumnPlace p = place_on_column(arc[c], fraction[j]);
      const Index holder = part.column_hexes[c][p.level];
      const Index n = h.add_node(position[c][j], column_entity[c],
                                 mix_of(before, col[p.level], col[p.level + 1], p.weight,
                                        holder != kNoIndex ? before.hex_source[holder] : kNoIndex));
      h.node_refs[n] = old_layers >= 2 ? before.node_refs[col[1]] : 0;
      column[c][j] = n;
      ++r.nodes_added;
    }
  }

  // The elements: the part's and those along its sweep go; the templates
  // repeated up the new columns come.
  const auto keep_if = [](auto& items, auto& refs, auto& sources, const std::vector<std::uint8_t>& goes) {
    std::size_t k = 0;
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (goes[i]) continue;
      items[k] = items[i];
      refs[k] = refs[i];
      sources[k] = sources[i];
      ++k;
    }
    items.resize(k);
    refs.resize(k);
    sources.resize(k);
  };
  keep_if(h.hexes, h.hex_refs, h.hex_source, in_part);
  keep_if(h.quads, h.quad_refs, h.quad_source, quad_goes);
  keep_if(h.edges, h.edge_refs, h.edge_source, edge_goes);
  r.hexes_removed = part.hexes.size();
  const std::size_t kept_hexes = h.hexes.size();
  for (int j = 0; j < layers; ++j) {
    for (const Template& t : hex_templates) {
      std::array<Index, 8> v{};
      for (int c = 0; c < 8; ++c) v[c] = column[t.corners[c][0]][t.corners[c][1] + j];
      h.hexes.push_back(v);
      h.hex_refs.push_back(t.ref);
      h.hex_source.push_back(kNoIndex);
    }
    for (const Template& t : quad_templates) {
      std::array<Index, 4> v{};
      for (int c = 0; c < 4; ++c) v[c] = column[t.corners[c][0]][t.corners[c][1] + j];
      h.quads.push_back(v);
      h.quad_refs.push_back(t.ref);
      h.quad_source.push_back(kNoIndex);
    }
    for (const Template& t : edge_templates) {
      h.edges.push_back({column[t.corners[0][0]][t.corners[0][1] + j], column[t.corners[1][0]][t.corners[1][1] + j]});
      h.edge_refs.push_back(t.ref);
      h.edge_source.push_back(kNoIndex);
    }
  }
  r.hexes_added = h.hexes.size() - kept_hexes;
  r.new_hexes.assign(h.hexes.size(), 0);
  std::fill(r.new_hexes.begin() + static_cast<std::ptrdiff_t>(kept_hexes), r.new_hexes.end(), 1);
  std::vector<std::uint8_t> check = r.new_hexes;
  for (std::size_t e = 0; e < kept_hexes; ++e)
    for (Index n : h.hexes[e]) check[e] |= end_moved[n];
  const std::string problem = hex_mesh_problem(h, check, quads_cover_boundary(before));
  if (!problem.empty()) {
    h = before;
    ResweepResult refused;
    refused.volume = r.volume;
    refused.layers_before = r.layers_before;
    refused.layers_after = r.layers_after;
    refused.length = r.length;
    refused.min_scaled_jacobian_before = r.min_scaled_jacobian_before;
    refused.reason = "the re-swept hexes would break the mesh: " + problem;
    return refused;
  }
  r.min_scaled_jacobian_after = min_scaled_jacobian(h, r.new_hexes);
  r.applied = true;
  return r;
}

}  // namespace pam::hex
