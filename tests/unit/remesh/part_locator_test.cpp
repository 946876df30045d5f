#include "remesh/part_locator.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "../mesh/generated_meshes_test_support.h"

namespace pam::remesh {
namespace {

// A tet grid with its nodes jiggled (boxes of every shape, no two tets
// alike), one tet flipped (not positive) and every other tet in the part,
// so the grid's lists leave out both kinds.
struct Part {
  Mesh mesh;
  std::vector<Index> tets;
};

Part jiggled_part(unsigned seed) {
  Part p{test::tet_grid(5, 4, 3), {}};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jiggle(-0.2, 0.2);
  for (double& x : p.mesh.coords) x += jiggle(rng);
  ElementBlock& tets = p.mesh.block(ElementType::Tetrahedron);
  std::swap(tets.nodes[4 * 17 + 1], tets.nodes[4 * 17 + 2]);
  for (std::size_t t = 0; t < tets.size(); ++t)
    if (t % 7 != 3) p.tets.push_back(static_cast<Index>(t));
  return p;
}

void expect_same(const PartLocator& l, const std::array<double, 3>& p) {
  Index a = kNoIndex, b = kNoIndex;
  std::array<double, 4> wa{}, wb{};
  l.locate(p.data(), a, wa);
  l.locate_by_scan(p.data(), b, wb);
  EXPECT_EQ(a, b) << p[0] << " " << p[1] << " " << p[2];
  for (int k = 0; k < 4; ++k) EXPECT_EQ(std::memcmp(&wa[k], &wb[k], sizeof(double)), 0);
}

// The grid's answer is the scan's, tet and weights to the bit: at points
// inside the part, far outside it, at its nodes (on many boxes' corners),
// on the boxes' faces, and not finite.
TEST(PartLocator, FindsWhatTheScanFinds) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Part part = jiggled_part(seed);
    const PartLocator l(part.mesh, part.tets);
    std::mt19937 rng(seed + 100);
    std::uniform_real_distribution<double> in(-0.5, 5.5), far(-50, 50);
    for (int i = 0; i < 2000; ++i) expect_same(l, {in(rng), in(rng) * 0.8, in(rng) * 0.6});
    for (int i = 0; i < 200; ++i) expect_same(l, {far(rng), far(rng), far(rng)});
    for (Index n = 0; n < static_cast<Index>(part.mesh.node_count()); ++n) {
      const double* q = part.mesh.point(n);
      expect_same(l, {q[0], q[1], q[2]});
      expect_same(l, {q[0], std::nextafter(q[1], 1e9), q[2]});
    }
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    expect_same(l, {inf, 1, 1});
    expect_same(l, {1, -inf, 1});
    expect_same(l, {1, 1, nan});
  }
}

// A point inside a positive tet of the part is located in it, with its
// weights; a point outside every tet gets the nearest and weights clamped
// to [0, 1] summing to 1.
TEST(PartLocator, ThePointsOwnTetOrTheNearest) {
  const Part part = jiggled_part(4);
  const PartLocator l(part.mesh, part.tets);
  const ElementBlock& tets = part.mesh.block(ElementType::Tetrahedron);
  const Index t = part.tets[40];
  std::array<double, 3> c{0, 0, 0};
  for (int k = 0; k < 4; ++k)
    for (int d = 0; d < 3; ++d) c[static_cast<std::size_t>(d)] += 0.25 * part.mesh.point(tets.element(static_cast<std::size_t>(t))[k])[d];
  Index found = kNoIndex;
  std::array<double, 4> w{};
  l.locate(c.data(), found, w);
  EXPECT_EQ(found, t);
  for (double x : w) EXPECT_NEAR(x, 0.25, 1e-9);

  const std::array<double, 3> outside{100, 100, 100};
  l.locate(outside.data(), found, w);
  EXPECT_NE(found, kNoIndex);
  double sum = 0;
  for (double x : w) {
    EXPECT_GE(x, 0);
    EXPECT_LE(x, 1);
    sum += x;
  }
  EXPECT_NEAR(sum, 1, 1e-12);
}

// A part of flipped tets only has no grid: the scans over all of them
// answer, as before.
TEST(PartLocator, NoPositiveTet) {
  Part part = jiggled_part(5);
  ElementBlock& tets = part.mesh.block(ElementType::Tetrahedron);
  std::swap(tets.nodes[4 * 3 + 1], tets.nodes[4 * 3 + 2]);
  const std::vector<Index> flipped{3, 17};
  const PartLocator l(part.mesh, flipped);
  Index found = kNoIndex;
  std::array<double, 4> w{};
  const double* q = part.mesh.point(tets.element(3)[0]);
  l.locate(q, found, w);
  EXPECT_NE(found, kNoIndex);
  expect_same(l, {q[0], q[1], q[2]});
}

}  // namespace
}  // namespace pam::remesh
