#include "simplex/tet_complex.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <set>
#include <string>

#include "core/error.h"
#include "geom/predicates.h"
#include "mesh/validate.h"
#include "simplex/cavity_insertion.h"
#include "simplex/simplex_test_support.h"

namespace pam::simplex {
namespace {

// Every link goes both ways across the same three nodes, a constrained face
// is exactly a face with a live triangle, and every live tet is positive.
void expect_consistent(const TetComplex& c) {
  Index live = 0;
  for (Index t = 0; t < c.tet_slots(); ++t) {
    if (!c.alive(t)) continue;
    ++live;
    const Index* v = c.tet(t);
    EXPECT_EQ(orient3d(c.point(v[0]), c.point(v[1]), c.point(v[2]), c.point(v[3])), Sign::Positive) << "tet " << t;
    for (Index n : std::span(v, 4)) EXPECT_TRUE(c.node_alive(n)) << "tet " << t << " uses removed node " << n;
    for (int k = 0; k < 4; ++k) {
      auto f = c.face_nodes(t, k);
      std::sort(f.begin(), f.end());
      const Index n = c.neighbor(t, k);
      if (n != kNoIndex) {
        ASSERT_TRUE(c.alive(n)) << "tet " << t << " links to dead tet " << n;
        int back = -1;
        for (int j = 0; j < 4; ++j)
          if (c.neighbor(n, j) == t) back = j;
        ASSERT_GE(back, 0) << "tet " << n << " does not link back to " << t;
        auto g = c.face_nodes(n, back);
        std::sort(g.begin(), g.end());
        EXPECT_EQ(f, g) << "tets " << t << " and " << n;
        EXPECT_EQ(c.face_triangle(t, k), c.face_triangle(n, back));
      } else {
        EXPECT_NE(c.face_triangle(t, k), kNoIndex) << "a boundary face of tet " << t << " without its triangle";
      }
      const Index tri = c.face_triangle(t, k);
      if (tri != kNoIndex) {
        ASSERT_TRUE(c.triangles[tri].alive);
        auto s = c.triangles[tri].nodes;
        std::sort(s.begin(), s.end());
        EXPECT_EQ(s, f);
      }
    }
  }
  EXPECT_EQ(live, c.live_tet_count());
}

// The complex's arrays, to tell that a refused change changed nothing.
struct Snapshot {
  std::vector<double> coords;
  std::vector<Index> tet_nodes, tet_adj, tet_face_tri, node_tet;
  std::vector<std::uint8_t> tet_alive;
  std::size_t triangles = 0, edges = 0;
  Index live = 0;
  explicit Snapshot(const TetComplex& c)
      : coords(c.coords), tet_nodes(c.tet_nodes), tet_adj(c.tet_adj), tet_face_tri(c.tet_face_tri),
        node_tet(c.node_tet), tet_alive(c.tet_alive), triangles(c.triangles.size()), edges(c.edges.size()),
        live(c.live_tet_count()) {}
  bool operator==(const Snapshot&) const = default;
};

// An interior node of the complex (on no constrained piece) and one of its neighbours.
std::pair<Index, Index> interior_edge(const TetComplex& c) {
  const std::vector<std::uint8_t> free = c.free_nodes();
  for (Index v = 0; v < c.node_count(); ++v) {
    if (!free[static_cast<std::size_t>(v)] || !c.node_alive(v)) continue;
    const Index* t = c.tet(c.node_tet[v]);
    for (int k = 0; k < 4; ++k)
      if (t[k] != v && free[static_cast<std::size_t>(t[k])]) return {v, t[k]};
  }
  return {kNoIndex, kNoIndex};
}

// v collapsed onto w: the tets of v's star without w, with v replaced by w.
std::vector<NewTet> collapse_filling(const TetComplex& c, Index v, Index w) {
  std::vector<Index> star;
  c.node_star(v, star);
  std::vector<NewTet> filling;
  for (Index t : star) {
    const Index* n = c.tet(t);
    if (std::find(n, n + 4, w) != n + 4) continue;
    NewTet nt;
    for (int k = 0; k < 4; ++k) nt.nodes[k] = n[k] == v ? w : n[k];
    nt.ref = c.tet_refs[t];
    nt.origin = c.tet_origin[t];
    filling.push_back(nt);
  }
  return filling;
}

bool collapse_is_positive(const TetComplex& c, const std::vector<NewTet>& filling) {
  return std::all_of(filling.begin(), filling.end(), [&](const NewTet& t) {
    return orient3d(c.point(t.nodes[0]), c.point(t.nodes[1]), c.point(t.nodes[2]), c.point(t.nodes[3])) ==
           Sign::Positive;
  });
}

TEST(TetComplex, AdjacencyIsConsistentOverGeneratedMeshes) {
  for (int n : {1, 2, 4})
    for (unsigned seed : {1u, 2u}) {
      SCOPED_TRACE("box " + std::to_string(n) + " seed " + std::to_string(seed));
      expect_consistent(TetComplex::from_mesh(test::displaced_box(n, n > 1 ? 0.2 : 0.0, seed)));
    }
  expect_consistent(TetComplex::from_mesh(test::shuffled(test::tet_grid(3, 2, 2))));
}

// The triangles' and edges' nodes, refs and flags, in the complex's order.
std::vector<std::array<Index, 6>> pieces(const TetComplex& c) {
  std::vector<std::array<Index, 6>> out;
  for (const SurfaceTriangle& t : c.triangles)
    out.push_back({t.nodes[0], t.nodes[1], t.nodes[2], t.ref, t.tet, t.input_index});
  for (const ConstrainedEdge& e : c.edges)
    out.push_back({e.nodes[0], e.nodes[1], e.origin[0], e.ref, e.origin[1], e.input_index});
  return out;
}

// Large enough for four workers, with node numbers that do not follow the tets.
Mesh mesh_for_workers() { return test::shuffled(test::displaced_box(24, 0.2, 5)); }

TEST(TetComplex, TheComplexIsTheSameForAnyThreadCount) {
  const Mesh m = mesh_for_workers();
  ASSERT_GT(m.block(ElementType::Tetrahedron).size(), 80000u);
  const TetComplex one = TetComplex::from_mesh(m, 1);
  expect_consistent(one);
  for (int threads : {2, 3, 4}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    const TetComplex c = TetComplex::from_mesh(m, threads);
    EXPECT_TRUE(Snapshot(c) == Snapshot(one));
    EXPECT_EQ(pieces(c), pieces(one));
    EXPECT_EQ(c.tet_origin, one.tet_origin);
  }
}

std::string from_mesh_error(const Mesh& m, int threads) {
  try {
    TetComplex::from_mesh(m, threads);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(TetComplex, ABadMeshIsNamedAsOnOneThreadForAnyCount) {
  const Mesh good = mesh_for_workers();
  // Two inverted tets, both past the first worker's run: the first is named.
  Mesh inverted = good;
  ElementBlock& tets = inverted.block(ElementType::Tetrahedron);
  for (std::size_t t : {60000u, 75000u}) std::swap(tets.nodes[4 * t], tets.nodes[4 * t + 1]);
  // And a face of three tets: two tets listed again, late in the mesh.
  Mesh repeated = good;
  ElementBlock& more = repeated.block(ElementType::Tetrahedron);
  for (std::size_t t : {70000u, 50000u}) {
    const Index v[4] = {more.nodes[4 * t], more.nodes[4 * t + 1], more.nodes[4 * t + 2], more.nodes[4 * t + 3]};
    more.add(v, more.refs[t]);
  }
  const std::string first_inverted = from_mesh_error(inverted, 1);
  EXPECT_NE(first_inverted.find("inverted tetrahedron 60000 "), std::string::npos) << first_inverted;
  const std::string first_repeated = from_mesh_error(repeated, 1);
  EXPECT_NE(first_repeated.find("non-manifold face of tetrahedron"), std::string::npos) << first_repeated;
  for (int threads : {2, 3, 4}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    EXPECT_EQ(from_mesh_error(inverted, threads), first_inverted);
    EXPECT_EQ(from_mesh_error(repeated, threads), first_repeated);
  }
}

TEST(TetComplex, AdjacencyStaysConsistentThroughInsertions) {
  TetComplex c = TetComplex::from_mesh(test::displaced_box(4, 0.2, 3));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.2, 3.8);
  CavityWorkspace ws;
  int inserted = 0;
  for (int i = 0; i < 60; ++i) {
    CavityRequest rq;
    rq.point = {u(rng), u(rng), u(rng)};
    // The live tet holding the point, by brute force.
    for (Index t = 0; t < c.tet_slots() && rq.forced.empty(); ++t) {
      if (!c.alive(t)) continue;
      bool inside = true;
      for (int k = 0; k < 4 && inside; ++k) {
        const auto f = c.face_nodes(t, k);
        inside = orient3d(c.point(f[0]), c.point(f[1]), c.point(f[2]), rq.point.data()) == Sign::Positive;
      }
      if (inside) rq.forced.push_back(t);
    }
    if (rq.forced.empty()) continue;
    CavityResult r;
    if (insert_point(c, rq, ws, r)) ++inserted;
  }
  EXPECT_GT(inserted, 30);
  expect_consistent(c);
}

TEST(TetComplex, ARefusedReplaceChangesNothing) {
  TetComplex c = TetComplex::from_mesh(test::displaced_box(3, 0.2, 5));
  const auto [v, w] = interior_edge(c);
  ASSERT_NE(v, kNoIndex);
  std::vector<Index> star;
  c.node_star(v, star);
  std::vector<NewTet> filling = collapse_filling(c, v, w);
  ASSERT_GT(filling.size(), 1u);
  const Snapshot before(c);
  // A hole: one tet of the filling left out.
  filling.pop_back();
  EXPECT_FALSE(c.replace(star, filling, {}, {}));
  EXPECT_TRUE(Snapshot(c) == before);
  // An overlap: one tet of the filling twice.
  filling.push_back(filling.front());
  filling.push_back(filling.front());
  EXPECT_FALSE(c.replace(star, filling, {}, {}));
  EXPECT_TRUE(Snapshot(c) == before);
  // remove_node refuses a filling that still uses the node.
  std::vector<NewTet> keeps_v = collapse_filling(c, v, w);
  keeps_v.front().nodes[0] = v;
  EXPECT_FALSE(c.remove_node(v, keeps_v, {}, {}, {}));
  EXPECT_TRUE(Snapshot(c) == before);
  expect_consistent(c);
}

TEST(TetComplex, EdgeCollapsesRemoveNodesAndTheMeshComesOutCompacted) {
  const Mesh input = test::displaced_box(4, 0.15, 9);
  TetComplex c = TetComplex::from_mesh(input);
  const auto volumes = test::region_volumes(input);
  std::vector<Index> removed;
  for (int round = 0; round < 5; ++round) {
    // Collapse the first interior node whose collapse keeps every tet positive.
    const std::vector<std::uint8_t> free = c.free_nodes();
    bool done = false;
    for (Index v = 0; v < c.node_count() && !done; ++v) {
      if (!free[static_cast<std::size_t>(v)] || !c.node_alive(v)) continue;
      std::vector<Index> star;
      c.node_star(v, star);
      for (Index t : star) {
        for (int k = 0; k < 4 && !done; ++k) {
          const Index w = c.tet(t)[k];
          if (w == v) continue;
          const std::vector<NewTet> filling = collapse_filling(c, v, w);
          if (!collapse_is_positive(c, filling)) continue;
          ASSERT_TRUE(c.remove_node(v, filling, {}, {}, {}));
          removed.push_back(v);
          done = true;
        }
        if (done) break;
      }
    }
    ASSERT_TRUE(done) << "no collapsible node in round " << round;
    expect_consistent(c);
    EXPECT_FALSE(c.node_alive(removed.back()));
    EXPECT_FALSE(c.remove_node(removed.back(), {}, {}, {}, {}));  // gone already
  }
  std::vector<Index> element_source, old_to_new;
  const Mesh out = c.to_mesh(input, &element_source, &old_to_new);
  ASSERT_EQ(out.node_count(), input.node_count() - removed.size());
  ASSERT_EQ(old_to_new.size(), input.node_count());
  Index next = 0;
  for (std::size_t n = 0; n < old_to_new.size(); ++n) {
    const bool gone = std::find(removed.begin(), removed.end(), static_cast<Index>(n)) != removed.end();
    if (gone) {
      EXPECT_EQ(old_to_new[n], kNoIndex);
      continue;
    }
    ASSERT_EQ(old_to_new[n], next++) << "kept nodes keep their order";
    EXPECT_EQ(std::memcmp(out.point(old_to_new[n]), input.point(static_cast<Index>(n)), 3 * sizeof(double)), 0);
    EXPECT_EQ(out.node_refs[static_cast<std::size_t>(old_to_new[n])], input.node_refs[n]);
  }
  // Kept elements are the input's, renumbered; the rest are new.
  ASSERT_EQ(element_source.size(), out.element_count());
  const std::size_t tets_out = out.cell_offset(ElementType::Tetrahedron), tets_in = input.cell_offset(ElementType::Tetrahedron);
  std::size_t created = 0;
  for (std::size_t e = 0; e < out.block(ElementType::Tetrahedron).size(); ++e) {
    const Index s = element_source[tets_out + e];
    if (s == kNoIndex) {
      ++created;
      continue;
    }
    const Index* a = out.block(ElementType::Tetrahedron).element(e);
    const Index* b = input.block(ElementType::Tetrahedron).element(static_cast<std::size_t>(s) - tets_in);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(a[k], old_to_new[static_cast<std::size_t>(b[k])]);
  }
  EXPECT_GT(created, 0u);
  for (std::size_t e = 0; e < out.block(ElementType::Triangle).size(); ++e)
    EXPECT_NE(element_source[out.cell_offset(ElementType::Triangle) + e], kNoIndex) << "interior collapses keep the boundary";
  EXPECT_EQ(test::count_not_positive(out), 0u);
  test::expect_conforming_with_boundary(out);
  const auto after = test::region_volumes(out);
  for (const auto& [ref, vol] : volumes) EXPECT_NEAR(static_cast<double>(after.at(ref)), static_cast<double>(vol), 1e-9);
}

TEST(TetComplex, WithoutRemovalsTheOutputKeepsEveryId) {
  const Mesh input = test::displaced_box(2, 0.1, 4);
  const TetComplex c = TetComplex::from_mesh(input);
  std::vector<Index> element_source, old_to_new;
  const Mesh out = c.to_mesh(input, &element_source, &old_to_new);
  EXPECT_EQ(out.coords, input.coords);
  for (std::size_t n = 0; n < old_to_new.size(); ++n) EXPECT_EQ(old_to_new[n], static_cast<Index>(n));
  for (std::size_t e = 0; e < element_source.size(); ++e) EXPECT_EQ(element_source[e], static_cast<Index>(e));
}

}  // namespace
}  // namespace pam::simplex
