#include "simplex/cavity_insertion.h"

#include <algorithm>
#include <cmath>

#include "geom/predicates.h"
#include "quality/simplex_metrics.h"

namespace pam::simplex {

namespace {

void next_stamp(const TetComplex& c, CavityWorkspace& ws) {
  if (ws.mark.size() < static_cast<std::size_t>(c.tet_slots())) ws.mark.resize(c.tet_slots() + c.tet_slots() / 2 + 64, 0);
  if (++ws.stamp == 0) {
    std::fill(ws.mark.begin(), ws.mark.end(), 0);
    ws.stamp = 1;
  }
}

bool contains(std::span<const Index> list, Index x) { return std::find(list.begin(), list.end(), x) != list.end(); }

// |6 V| relative to the cube of the longest edge.
bool is_flat(const double* a, const double* b, const double* c, const double* d) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  const double det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
                     u[2] * (v[0] * w[1] - v[1] * w[0]);
  const double l2 = std::max({dist2(a, b), dist2(a, c), dist2(a, d), dist2(b, c), dist2(b, d), dist2(c, d)});
  return std::abs(det) <= kFlatTetRatio * l2 * std::sqrt(l2);
}

}  // namespace

void grow_cavity(const TetComplex& c, const double* p, std::span<const Index> seeds,
                 std::span<const Index> passable, CavityWorkspace& ws) {
  next_stamp(c, ws);
  ws.cavity.clear();
  for (Index t : seeds)
    if (ws.mark[t] != ws.stamp) {
      ws.mark[t] = ws.stamp;
      ws.cavity.push_back(t);
    }
  for (std::size_t q = 0; q < ws.cavity.size(); ++q) {
    const Index t = ws.cavity[q];
    for (int k = 0; k < 4; ++k) {
      const Index n = c.neighbor(t, k);
      if (n == kNoIndex || ws.mark[n] == ws.stamp) continue;
      const Index tri = c.face_triangle(t, k);
      if (tri != kNoIndex && !contains(passable, tri)) continue;
      const Index* v = c.tet(n);
      if (insphere(c.point(v[0]), c.point(v[1]), c.point(v[2]), c.point(v[3]), p) != Sign::Positive) continue;
      ws.mark[n] = ws.stamp;
      ws.cavity.push_back(n);
    }
  }
}

bool insert_point(TetComplex& c, const CavityRequest& rq, CavityWorkspace& ws, CavityResult& result) {
  result = {};
  grow_cavity(c, rq.point.data(), rq.forced, rq.surface_cavity, ws);
  std::vector<Index> cavity = ws.cavity;
  const Index p = c.add_node(rq.point.data());
  auto fail = [&] {
    c.coords.resize(c.coords.size() - 3);
    c.node_tet.pop_back();
    return false;
  };
  // Cavity membership is the tet's mark (grow_cavity set it for every tet
  // of the cavity): a lookup per face instead of a scan of the cavity,
  // which cost most of the insertion on cavities of a few dozen tets.
  auto in_cavity = [&](Index t) { return ws.mark[t] == ws.stamp; };
  // A tet that joined the cavity across a forced tet's face (below) and is
  // dropped again in the very next round leaves the cavity as it was two
  // rounds before: the rounds are a function of the cavity alone, so they
  // would go round those two until the guard ends them, and the insertion
  // fails now instead (how often that was, on stack xlarge: docs/refine.md,
  // "Performance notes").
  int step = 0, joined_in = -2;
  Index joined = kNoIndex;
  bool cycles = false;
  auto drop = [&](Index t) {
    if (contains(rq.forced, t)) return false;
    cycles = cycles || (t == joined && joined_in == step - 1);
    cavity.erase(std::find(cavity.begin(), cavity.end(), t));
    ws.mark[t] = 0;  // stamps start at 1
    return true;
  };

  // The fan of new surface triangles: each boundary edge of the surface
  // cavity joined to p, facing the way its triangle did.
  ws.new_triangles.clear();
  {
    struct Side {
      std::uint64_t key;
      Index a, b, tri;
    };
    std::vector<Side> sides;
    for (Index tri : rq.surface_cavity) {
      const SurfaceTriangle& s = c.triangles[tri];
      for (int k = 0; k < 3; ++k) {
        const Index a = s.nodes[k], b = s.nodes[(k + 1) % 3];
        sides.push_back({edge_key(a, b), a, b, tri});
      }
    }
    std::vector<Index> rim_nodes, all_nodes;
    for (std::size_t i = 0; i < sides.size(); ++i) {
      int uses = 0;
      for (const Side& o : sides) uses += o.key == sides[i].key;
      all_nodes.push_back(sides[i].a);
      if (uses == 1) {
        const SurfaceTriangle& s = c.triangles[sides[i].tri];
        SurfaceTriangle n = s;
        n.nodes = {sides[i].a, sides[i].b, p};
        n.alive = true;
        n.input_index = kNoIndex;
        n.tet = kNoIndex;
        ws.new_triangles.push_back(n);
        rim_nodes.push_back(sides[i].a);
        rim_nodes.push_back(sides[i].b);
      } else {
        // An inner side disappears: it must not be a model edge, unless it
        // is the one being split.
        const bool split = rq.split_edge != kNoIndex &&
                           edge_key(c.edges[rq.split_edge].nodes[0], c.edges[rq.split_edge].nodes[1]) == sides[i].key;
        if (!split && c.edge_constrained(sides[i].a, sides[i].b)) return fail();
      }
    }
    // A surface node inside the cavity would be lost from the surface.
    for (Index v : all_nodes)
      if (!contains(rim_nodes, v)) return fail();
  }

  // Whether face k of cavity tet t joined to p is a valid new tet (positive
  // by exact orient3d and not flat): a function of those four nodes only,
  // so worked out once per insertion however often the cavity shrinks.
  if (ws.face_mark.size() < ws.mark.size()) {
    ws.face_mark.resize(ws.mark.size(), 0);
    ws.face_valid.resize(ws.mark.size(), 0);
    ws.face_measured.resize(ws.mark.size(), 0);
    ws.face_measure.resize(4 * ws.mark.size(), 0);
  }
  ws.measured.clear();
  if (++ws.face_stamp == 0) {
    std::fill(ws.face_mark.begin(), ws.face_mark.end(), 0);
    ws.face_stamp = 1;
  }
  auto this_insertion = [&](std::size_t s) {
    if (ws.face_mark[s] == ws.face_stamp) return;
    ws.face_mark[s] = ws.face_stamp;
    ws.face_valid[s] = 0;
    ws.face_measured[s] = 0;
  };
  auto valid_face = [&](Index t, int k) {
    const std::size_t s = static_cast<std::size_t>(t);
    this_insertion(s);
    if (!(ws.face_valid[s] & (1u << k))) {
      const Index* v = c.tet(t);
      const double* x[4] = {c.point(v[0]), c.point(v[1]), c.point(v[2]), c.point(v[3])};
      x[k] = rq.point.data();
      const bool ok = orient3d(x[0], x[1], x[2], x[3]) == Sign::Positive && !is_flat(x[0], x[1], x[2], x[3]);
      ws.face_valid[s] |= static_cast<std::uint8_t>((1u << k) | (ok ? 1u << (4 + k) : 0u));
    }
    return (ws.face_valid[s] & (1u << (4 + k))) != 0;
  };
  auto open_face = [&](Index t, int k) {
    const Index n = c.neighbor(t, k);
    if (n != kNoIndex && in_cavity(n)) return false;
    const Index tri = c.face_triangle(t, k);
    return !(tri != kNoIndex && contains(rq.surface_cavity, tri));
  };
  // The cavity tets before `resume` (in cavity order) have no invalid open
  // face: a tet dropped gives open faces only to its cavity neighbours, so
  // the search for the first invalid one starts again at the first of those.
  std::size_t resume = 0;
  // Each round is a function of the cavity (in order) and `resume` alone,
  // so when both come back as they were in an earlier round the rounds go
  // round the same loop until the guard and the insertion fails: it fails
  // there instead. The check of a join dropped at once, above, is the loop
  // of two rounds that has a join in it.
  ws.rounds.restart();
  for (int guard = 0; guard < 1000; ++guard) {
    step = guard;
    if (cycles || ws.rounds.repeats(cavity, resume)) return fail();
    Index bad_tet = kNoIndex;
    int bad_face = -1;
    std::size_t bad_at = 0;
    for (std::size_t i = resume; i < cavity.size() && bad_tet == kNoIndex; ++i)
      for (int k = 0; k < 4; ++k)
        if (open_face(cavity[i], k) && !valid_face(cavity[i], k)) {
          bad_tet = cavity[i];
          bad_face = k;
          bad_at = i;
          break;
        }
    if (bad_tet != kNoIndex) {
      if (drop(bad_tet)) {
        resume = bad_at;
        for (int k = 0; k < 4; ++k) {
          const Index n = c.neighbor(bad_tet, k);
          if (n == kNoIndex || !in_cavity(n)) continue;
          resume = std::min(resume, static_cast<std::size_t>(std::find(cavity.begin(), cavity.end(), n) - cavity.begin()));
        }
        continue;
      }
      // A forced tet with the point (nearly) on one of its faces: the tet
      // beyond that face joins the cavity instead.
      if (bad_face < 0) return fail();
      const Index n = c.neighbor(bad_tet, bad_face);
      const Index tri = c.face_triangle(bad_tet, bad_face);
      if (n == kNoIndex || in_cavity(n) || (tri != kNoIndex && !contains(rq.surface_cavity, tri))) return fail();
      cavity.push_back(n);
      ws.mark[n] = ws.stamp;
      joined = n;
      joined_in = guard;
      resume = bad_at;
      continue;
    }
    ws.new_tets.clear();
    ws.new_source.clear();
    for (Index t : cavity)
      for (int k = 0; k < 4; ++k) {
        if (!open_face(t, k)) continue;
        NewTet nt;
        const Index* v = c.tet(t);
        nt.nodes = {v[0], v[1], v[2], v[3]};
        nt.nodes[k] = p;
        nt.ref = c.tet_refs[t];
        nt.origin = c.tet_origin[t];
        ws.new_tets.push_back(nt);
        ws.new_source.push_back(t);
      }
    // The drops below (a lost node, the floor) may open faces anywhere.
    resume = 0;
    // Every node of the removed tets must remain in a new tet: the new
    // tets' nodes are marked, then the first unmarked node of the cavity
    // (in cavity order) is the one lost.
    if (ws.node_mark.size() < c.coords.size() / 3) ws.node_mark.resize(c.coords.size() / 3 + c.coords.size() / 6 + 64, 0);
    if (++ws.node_stamp == 0) {
      std::fill(ws.node_mark.begin(), ws.node_mark.end(), 0);
      ws.node_stamp = 1;
    }
    for (const NewTet& nt : ws.new_tets)
      for (Index v : nt.nodes) ws.node_mark[v] = ws.node_stamp;
    Index lost = kNoIndex;
    for (Index t : cavity) {
      for (int k = 0; k < 4 && lost == kNoIndex; ++k)
        if (ws.node_mark[c.tet(t)[k]] != ws.node_stamp) lost = c.tet(t)[k];
      if (lost != kNoIndex) break;
    }
    if (lost != kNoIndex) {
      bool dropped = false;
      for (Index t : std::vector<Index>(cavity))
        if (c.slot_of(t, lost) >= 0 && drop(t)) {
          dropped = true;
          break;
        }
      if (!dropped) return fail();
      continue;
    }
    // The floor: a new tet that would fall below it comes from a cavity tet
    // that is better left in place.
    result.worst_min_dihedral = 180;
    result.worst_radius_edge = 0;
    Index below = kNoIndex;
    for (std::size_t i = 0; i < ws.new_tets.size(); ++i) {
      // The same figures however often the cavity shrank: a function of the
      // new tet's nodes, worked out once per insertion.
      const auto& v = ws.new_tets[i].nodes;
      const std::size_t s = static_cast<std::size_t>(ws.new_source[i]);
      this_insertion(s);
      const int k = static_cast<int>(std::find(v.begin(), v.end(), p) - v.begin());
      std::uint32_t& at = ws.face_measure[4 * s + static_cast<std::size_t>(k)];
      if (!(ws.face_measured[s] & (1u << k))) {
        at = static_cast<std::uint32_t>(ws.measured.size());
        ws.measured.push_back(tet_metrics(c.point(v[0]), c.point(v[1]), c.point(v[2]), c.point(v[3])));
        ws.face_measured[s] |= static_cast<std::uint8_t>(1u << k);
      }
      const TetMetrics m = ws.measured[at];
      result.worst_min_dihedral = std::min(result.worst_min_dihedral, m.min_dihedral);
      result.worst_radius_edge = std::max(result.worst_radius_edge, m.radius_edge);
      if (rq.floor && !rq.floor->admits(m)) {
        below = ws.new_source[i];
        break;
      }
    }
    if (below != kNoIndex) {
      if (drop(below)) continue;
      return fail();
    }
    if (rq.min_edge > 0) {
      const double least = rq.min_edge * rq.min_edge;
      for (const NewTet& nt : ws.new_tets)
        for (Index v : nt.nodes)
          if (v != p && dist2(c.point(v), rq.point.data()) < least) return fail();
    }
    if (rq.dry_run) {
      fail();
      result.node = kNoIndex;
      return true;
    }
    std::vector<Index> created;
    if (!c.replace(cavity, ws.new_tets, ws.new_triangles, rq.surface_cavity, &created)) return fail();
    if (rq.split_edge != kNoIndex) {
      const ConstrainedEdge old = c.edges[rq.split_edge];
      c.kill_edge(rq.split_edge);
      for (int h = 0; h < 2; ++h) {
        ConstrainedEdge half = old;
        half.nodes = h == 0 ? std::array<Index, 2>{old.nodes[0], p} : std::array<Index, 2>{p, old.nodes[1]};
        half.input_index = kNoIndex;
        c.add_edge(half);
      }
    }
    result.node = p;
    result.removed = std::move(cavity);
    result.created = std::move(created);
    result.created_metrics.reserve(ws.new_tets.size());
    for (std::size_t i = 0; i < ws.new_tets.size(); ++i) {
      const auto& v = ws.new_tets[i].nodes;
      const std::size_t s = static_cast<std::size_t>(ws.new_source[i]);
      const int k = static_cast<int>(std::find(v.begin(), v.end(), p) - v.begin());
      result.created_metrics.push_back(ws.measured[ws.face_measure[4 * s + static_cast<std::size_t>(k)]]);
    }
    return true;
  }
  return fail();
}

}  // namespace pam::simplex
