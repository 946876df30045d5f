#include "quality/quality_gate.h"

#include <gtest/gtest.h>

#include <vector>

namespace pam {
namespace {

// The corner tet of the unit cube and one boundary triangle; no quads, no
// hexes.
Mesh corner_tet() {
  Mesh m;
  m.add_node(0, 0, 0);
  m.add_node(1, 0, 0);
  m.add_node(0, 1, 0);
  m.add_node(0, 0, 1);
  const Index t[4] = {0, 1, 2, 3};
  m.block(ElementType::Tetrahedron).add(t, 1);
  const Index tri[3] = {0, 1, 3};
  m.block(ElementType::Triangle).add(tri, 7);
  return m;
}

TEST(QualityGate, EvaluatesEveryRequirementInOrderAndRefersToTheMesh) {
  const Mesh mesh = corner_tet();
  const MeshQuality q = mesh_quality(mesh, {});
  const std::vector<Requirement> gates{parse_requirement("inverted==0"), parse_requirement("radius_edge<=100"),
                                       parse_requirement("hex:scaled_jacobian>=0.2")};
  const MeasuredMesh m = gate_mesh("corner.mesh", mesh, q, gates);
  EXPECT_EQ(m.path, "corner.mesh");
  EXPECT_EQ(m.mesh, &mesh);
  EXPECT_EQ(m.quality, &q);
  ASSERT_EQ(m.requirements.size(), 3u);
  for (std::size_t k = 0; k < gates.size(); ++k) {
    EXPECT_EQ(m.requirements[k].requirement.expr, gates[k].expr);
    EXPECT_TRUE(m.requirements[k].passed);
  }
  EXPECT_TRUE(gates_passed(m));
  // The hex gate measured nothing and passes quietly: it is qualified.
  EXPECT_EQ(m.requirements[2].evaluated, 0u);
  EXPECT_FALSE(measures_nothing(m.requirements[2]));
}

TEST(QualityGate, OneFailingRequirementFailsTheGate) {
  const Mesh mesh = corner_tet();
  const MeshQuality q = mesh_quality(mesh, {});
  const MeasuredMesh m =
      gate_mesh("corner.mesh", mesh, q, {parse_requirement("inverted==0"), parse_requirement("radius_edge<=0.1")});
  EXPECT_TRUE(m.requirements[0].passed);
  EXPECT_FALSE(m.requirements[1].passed);
  // radius_edge measures the tet and the triangle; both are over 0.1.
  EXPECT_EQ(m.requirements[1].evaluated, 2u);
  EXPECT_EQ(m.requirements[1].failing, 2u);
  EXPECT_FALSE(gates_passed(m));
  EXPECT_TRUE(gates_passed(gate_mesh("corner.mesh", mesh, q, {})));
}

TEST(QualityGate, AnUnqualifiedGateThatMeasuresNothingIsFlagged) {
  const Mesh mesh = corner_tet();
  const MeshQuality q = mesh_quality(mesh, {});
  // min_angle applies to triangles and quads: measured on the triangle, not on a tet-only mesh.
  EXPECT_FALSE(measures_nothing(gate_mesh("m", mesh, q, {parse_requirement("min_angle>=1")}).requirements[0]));
  Mesh tets_only = corner_tet();
  tets_only.block(ElementType::Triangle).clear();
  const MeshQuality tq = mesh_quality(tets_only, {});
  const MeasuredMesh m = gate_mesh("t", tets_only, tq, {parse_requirement("min_angle>=30")});
  EXPECT_EQ(m.requirements[0].evaluated, 0u);
  EXPECT_TRUE(measures_nothing(m.requirements[0]));
  EXPECT_TRUE(gates_passed(m));
}

}  // namespace
}  // namespace pam
