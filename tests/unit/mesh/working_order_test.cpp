#include "mesh/working_order.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mesh/generated_meshes_test_support.h"

namespace pam {
namespace {

// A shuffled tet grid with everything a mesh can carry per node and per cell.
Mesh decorated_grid() {
  Mesh m = test::shuffled(test::tet_grid(3, 2, 2));
  for (std::size_t n = 0; n < m.node_count(); ++n) m.node_refs[n] = static_cast<Ref>(n % 5);
  m.required_vertices = {m.corners[0], m.corners[3]};
  m.ridges = {0, 5, 7};
  DataArray p{"node_id", 1, true, {}}, c{"cell_pair", 2, false, {}};
  for (std::size_t n = 0; n < m.node_count(); ++n) p.values.push_back(static_cast<double>(n));
  for (std::size_t e = 0; e < m.element_count(); ++e) c.values.insert(c.values.end(), {double(e), -double(e)});
  m.point_data.push_back(p);
  m.cell_data.push_back(c);
  MshModel msh;
  for (std::size_t n = 0; n < m.node_count(); ++n) {
    msh.node_entity_dim.push_back(static_cast<std::int8_t>(n % 4));
    msh.node_entity_tag.push_back(static_cast<std::int32_t>(n));
    msh.node_param.insert(msh.node_param.end(), {double(n), 0.5 * double(n)});
  }
  m.msh = msh;
  return m;
}

TEST(WorkingOrder, RenumberedMeshIsTheSameMeshInAnotherNumbering) {
  const Mesh m = decorated_grid();
  const WorkingOrder order(m);
  const Mesh w = order.renumbered(m);
  ASSERT_EQ(w.node_count(), m.node_count());
  ASSERT_EQ(w.element_count(), m.element_count());
  std::vector<int> seen(m.node_count(), 0);
  for (std::size_t n = 0; n < w.node_count(); ++n) {
    const Index o = order.original_node(static_cast<Index>(n));
    ++seen[static_cast<std::size_t>(o)];
    EXPECT_EQ(order.working_node(o), static_cast<Index>(n));
    for (int k = 0; k < 3; ++k) EXPECT_EQ(w.point(static_cast<Index>(n))[k], m.point(o)[k]);
    EXPECT_EQ(w.node_refs[n], m.node_refs[static_cast<std::size_t>(o)]);
    EXPECT_EQ(w.point_data[0].values[n], static_cast<double>(o));
    EXPECT_EQ(w.msh->node_entity_tag[n], o);
    EXPECT_EQ(w.msh->node_entity_dim[n], m.msh->node_entity_dim[static_cast<std::size_t>(o)]);
    EXPECT_EQ(w.msh->node_param[2 * n + 1], 0.5 * o);
  }
  for (int s : seen) EXPECT_EQ(s, 1);
  for (std::size_t i = 0; i < m.corners.size(); ++i) EXPECT_EQ(order.original_node(w.corners[i]), m.corners[i]);
  for (std::size_t i = 0; i < m.required_vertices.size(); ++i)
    EXPECT_EQ(order.original_node(w.required_vertices[i]), m.required_vertices[i]);

  // Each working cell is its original cell with renumbered nodes, in the
  // same block, with its ref and cell data; blocks stay in their order.
  std::size_t cell = 0;
  for (ElementType t : kAllElementTypes) {
    const ElementBlock& b = w.block(t);
    const std::size_t offset = m.cell_offset(t);
    EXPECT_EQ(w.cell_offset(t), offset);
    Index previous_lowest = 0;
    for (std::size_t e = 0; e < b.size(); ++e, ++cell) {
      const std::size_t o = order.original_cell(cell);
      ASSERT_GE(o, offset);
      ASSERT_LT(o - offset, m.block(t).size());
      const Index* original = m.block(t).element(o - offset);
      Index lowest = b.element(e)[0];
      for (int k = 0; k < b.stride(); ++k) {
        EXPECT_EQ(order.original_node(b.element(e)[k]), original[k]);
        lowest = std::min(lowest, b.element(e)[k]);
      }
      EXPECT_EQ(b.refs[e], m.block(t).refs[o - offset]);
      EXPECT_EQ(w.cell_data[0].values[2 * cell], static_cast<double>(o));
      EXPECT_GE(lowest, previous_lowest) << "elements go by their lowest node";
      previous_lowest = lowest;
    }
  }
  // Ridges name the same edges.
  ASSERT_EQ(w.ridges.size(), m.ridges.size());
  for (std::size_t i = 0; i < m.ridges.size(); ++i) {
    const Index* we = w.block(ElementType::Edge).element(static_cast<std::size_t>(w.ridges[i]));
    const Index* me = m.block(ElementType::Edge).element(static_cast<std::size_t>(m.ridges[i]));
    EXPECT_EQ(order.original_node(we[0]), me[0]);
    EXPECT_EQ(order.original_node(we[1]), me[1]);
  }
}

TEST(WorkingOrder, FollowsSpaceNotTheFileAndMapsResultsBack) {
  const Mesh m = decorated_grid();
  const WorkingOrder order(m);
  Mesh w = order.renumbered(m);
  // On the shuffled grid, file order jumps across the box; the working
  // order steps between nearby nodes: its mean step is much shorter.
  auto mean_step = [](const Mesh& mesh) {
    double sum = 0;
    for (std::size_t n = 1; n < mesh.node_count(); ++n) {
      double d2 = 0;
      for (int k = 0; k < 3; ++k) {
        const double d = mesh.point(static_cast<Index>(n))[k] - mesh.point(static_cast<Index>(n - 1))[k];
        d2 += d * d;
      }
      sum += std::sqrt(d2);
    }
    return sum / static_cast<double>(mesh.node_count() - 1);
  };
  EXPECT_LT(mean_step(w), 0.6 * mean_step(m));
  // The same mesh gets the same numbering.
  const WorkingOrder again(m);
  for (std::size_t n = 0; n < m.node_count(); ++n)
    EXPECT_EQ(again.original_node(static_cast<Index>(n)), order.original_node(static_cast<Index>(n)));

  // Positions found on the working copy land on the right original nodes.
  for (std::size_t n = 0; n < w.node_count(); ++n) w.point(static_cast<Index>(n))[2] += 0.001 * static_cast<double>(n);
  Mesh back = m;
  order.copy_positions_back(w, &back);
  for (std::size_t n = 0; n < m.node_count(); ++n) {
    const Index wn = order.working_node(static_cast<Index>(n));
    EXPECT_EQ(back.point(static_cast<Index>(n))[0], m.point(static_cast<Index>(n))[0]);
    EXPECT_EQ(back.point(static_cast<Index>(n))[2], m.point(static_cast<Index>(n))[2] + 0.001 * static_cast<double>(wn));
  }
  // Per-cell flags follow their cells.
  std::vector<std::uint8_t> flags(m.element_count(), 0);
  flags[3] = flags[m.element_count() - 1] = 1;
  const std::vector<std::uint8_t> working = order.cells_to_working(flags);
  for (std::size_t c = 0; c < working.size(); ++c) EXPECT_EQ(working[c], flags[order.original_cell(c)]);
  EXPECT_EQ(std::count(working.begin(), working.end(), 1), 2);
}

TEST(WorkingOrder, EmptyMesh) {
  const Mesh m;
  const WorkingOrder order(m);
  const Mesh w = order.renumbered(m);
  EXPECT_EQ(w.node_count(), 0u);
  EXPECT_EQ(w.element_count(), 0u);
}

}  // namespace
}  // namespace pam
