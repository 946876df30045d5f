#include "quality/requirement.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace pam {
namespace {

TEST(QualityRequirement, ParsesEveryOperatorAndCounts) {
  const Requirement a = parse_requirement("radius_edge<=2.5");
  EXPECT_EQ(a.subject, RequirementSubject::Metric);
  EXPECT_EQ(a.metric, Metric::RadiusEdge);
  EXPECT_EQ(a.op, CompareOp::LessEqual);
  EXPECT_EQ(a.bound, 2.5);
  EXPECT_EQ(parse_requirement("min_dihedral>=10").op, CompareOp::GreaterEqual);
  EXPECT_EQ(parse_requirement("scaled_jacobian > 0.3").op, CompareOp::Greater);
  EXPECT_EQ(parse_requirement("edge_ratio<3").op, CompareOp::Less);
  EXPECT_EQ(parse_requirement("degenerate != 1").op, CompareOp::NotEqual);
  const Requirement inv = parse_requirement(" inverted == 0 ");
  EXPECT_EQ(inv.subject, RequirementSubject::InvertedCount);
  EXPECT_EQ(inv.op, CompareOp::Equal);
  EXPECT_EQ(parse_requirement("volume>=-1e-3").bound, -1e-3);
  EXPECT_EQ(parse_requirement("volume>=+2").bound, 2);
}

TEST(QualityRequirement, RejectsBadSyntaxListingTheValidNames) {
  for (const char* bad : {"radius_edge", "radius_edge<=", "<=2", "radius_edge=2", "radius_edge<=abc",
                          "radius_edge<=2.5x", "foo<=1", "radius_edge=>2", "min_dihedral>=nan", ""}) {
    try {
      parse_requirement(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput) << bad;
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
  try {
    parse_requirement("foo<=1");
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("radius_edge"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("inverted"), std::string::npos);
  }
}

TEST(QualityRequirement, EvaluatesMetricAndCountGates) {
  MeshQuality q;
  TypeQuality& tets = q.types[static_cast<int>(ElementType::Tetrahedron)];
  tets.type = ElementType::Tetrahedron;
  tets.count = 4;
  tets.metrics = {Metric::RadiusEdge};
  tets.values = {{0.7, 1.0, 2.6, 3.0}};
  q.inverted = 2;

  const RequirementResult r = evaluate(parse_requirement("radius_edge<=2.5"), q);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.evaluated, 4u);
  EXPECT_EQ(r.failing, 2u);
  EXPECT_EQ(r.worst, 3.0);
  EXPECT_TRUE(evaluate(parse_requirement("radius_edge<=3"), q).passed);
  const RequirementResult low = evaluate(parse_requirement("radius_edge>=0.8"), q);
  EXPECT_EQ(low.failing, 1u);
  EXPECT_EQ(low.worst, 0.7);

  const RequirementResult inv = evaluate(parse_requirement("inverted==0"), q);
  EXPECT_FALSE(inv.passed);
  EXPECT_EQ(inv.failing, 2u);
  EXPECT_TRUE(evaluate(parse_requirement("inverted<=2"), q).passed);
  // A metric nobody computed: vacuously true, with nothing evaluated.
  const RequirementResult none = evaluate(parse_requirement("min_angle>=30"), q);
  EXPECT_TRUE(none.passed);
  EXPECT_EQ(none.evaluated, 0u);
}

TEST(QualityRequirement, ParsesElementTypeQualifiers) {
  const Requirement hex = parse_requirement("hex:scaled_jacobian>=0.2");
  ASSERT_TRUE(hex.type.has_value());
  EXPECT_EQ(*hex.type, ElementType::Hexahedron);
  EXPECT_EQ(hex.metric, Metric::ScaledJacobian);
  EXPECT_EQ(hex.op, CompareOp::GreaterEqual);
  EXPECT_EQ(hex.bound, 0.2);
  EXPECT_EQ(hex.expr, "hex:scaled_jacobian>=0.2");
  EXPECT_EQ(*parse_requirement("tet:radius_edge<=2.5").type, ElementType::Tetrahedron);
  EXPECT_EQ(*parse_requirement(" tri : radius_edge <= 2").type, ElementType::Triangle);
  EXPECT_EQ(*parse_requirement("quad:edge_ratio<4").type, ElementType::Quadrilateral);
  EXPECT_EQ(*parse_requirement("edge:size_max<=1.5").type, ElementType::Edge);
  // The full names, singular and plural (the report's keys), work too.
  EXPECT_EQ(*parse_requirement("tetrahedron:min_dihedral>=5").type, ElementType::Tetrahedron);
  EXPECT_EQ(*parse_requirement("hexahedra:edge_ratio<=4").type, ElementType::Hexahedron);
  const Requirement inv = parse_requirement("quad:inverted==0");
  EXPECT_EQ(inv.subject, RequirementSubject::InvertedCount);
  EXPECT_EQ(*inv.type, ElementType::Quadrilateral);
  EXPECT_EQ(*parse_requirement("tet:degenerate==0").type, ElementType::Tetrahedron);
  EXPECT_FALSE(parse_requirement("radius_edge<=2.5").type.has_value());
  for (ElementType t : kAllElementTypes)
    EXPECT_EQ(*parse_requirement(std::string(element_type_qualifier(t)) + ":inverted==0").type, t);
}

TEST(QualityRequirement, RejectsBadQualifiers) {
  const auto message = [](const std::string& text) -> std::string {
    try {
      parse_requirement(text);
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput) << text;
      return e.what();
    }
    ADD_FAILURE() << "accepted '" << text << "'";
    return "";
  };
  const std::string unknown = message("prism:radius_edge<=2");
  EXPECT_NE(unknown.find("unknown element type 'prism'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("tet"), std::string::npos) << unknown;
  EXPECT_NE(message(":radius_edge<=2").find("no element type"), std::string::npos);
  EXPECT_NE(message("tet:<=2").find("no metric name"), std::string::npos);
  EXPECT_NE(message("tet:foo<=2").find("unknown metric 'foo'"), std::string::npos);
  // A qualified metric that is not defined on its type could never measure
  // anything: a typo, refused with the types it does apply to.
  const std::string na = message("tri:min_dihedral>=10");
  EXPECT_NE(na.find("'min_dihedral' does not apply to triangles"), std::string::npos) << na;
  EXPECT_NE(na.find("tetrahedra"), std::string::npos) << na;
  EXPECT_NE(message("hex:radius_edge<=2").find("does not apply to hexahedra"), std::string::npos);
  EXPECT_NE(message("edge:scaled_jacobian>=0").find("does not apply to edges"), std::string::npos);
}

TEST(QualityRequirement, QualifiedGatesMeasureOnlyTheirType) {
  MeshQuality q;
  TypeQuality& tris = q.types[static_cast<int>(ElementType::Triangle)];
  tris.type = ElementType::Triangle;
  tris.count = 3;
  tris.metrics = {Metric::RadiusEdge, Metric::ScaledJacobian};
  tris.values = {{0.6, 3.5, 0.7}, {0.9, 0.1, 0.8}};
  tris.inverted = 1;
  TypeQuality& tets = q.types[static_cast<int>(ElementType::Tetrahedron)];
  tets.type = ElementType::Tetrahedron;
  tets.count = 2;
  tets.metrics = {Metric::RadiusEdge, Metric::ScaledJacobian};
  tets.values = {{0.7, 2.6}, {0.5, 0.6}};
  tets.degenerate = 1;
  q.inverted = 1;
  q.degenerate = 1;

  const RequirementResult all = evaluate(parse_requirement("radius_edge<=2.5"), q);
  EXPECT_EQ(all.evaluated, 5u);
  EXPECT_EQ(all.failing, 2u);
  EXPECT_EQ(all.worst, 3.5);
  const RequirementResult tet = evaluate(parse_requirement("tet:radius_edge<=2.5"), q);
  EXPECT_FALSE(tet.passed);
  EXPECT_EQ(tet.evaluated, 2u);
  EXPECT_EQ(tet.failing, 1u);
  EXPECT_EQ(tet.worst, 2.6);
  const RequirementResult tri = evaluate(parse_requirement("tri:radius_edge<=3"), q);
  EXPECT_FALSE(tri.passed);
  EXPECT_EQ(tri.evaluated, 3u);
  EXPECT_EQ(tri.worst, 3.5);
  EXPECT_TRUE(evaluate(parse_requirement("tet:radius_edge<=3"), q).passed);
  // The unqualified gate fails on the triangle at 0.1 the tet gate never sees.
  EXPECT_FALSE(evaluate(parse_requirement("scaled_jacobian>=0.4"), q).passed);
  EXPECT_TRUE(evaluate(parse_requirement("tet:scaled_jacobian>=0.4"), q).passed);

  // A type the mesh does not have: passes, nothing evaluated.
  const RequirementResult hex = evaluate(parse_requirement("hex:scaled_jacobian>=0.9"), q);
  EXPECT_TRUE(hex.passed);
  EXPECT_EQ(hex.evaluated, 0u);
  EXPECT_EQ(hex.failing, 0u);

  // Counts per type.
  const RequirementResult tri_inv = evaluate(parse_requirement("tri:inverted==0"), q);
  EXPECT_FALSE(tri_inv.passed);
  EXPECT_EQ(tri_inv.evaluated, 3u);
  EXPECT_EQ(tri_inv.failing, 1u);
  EXPECT_TRUE(evaluate(parse_requirement("tet:inverted==0"), q).passed);
  EXPECT_FALSE(evaluate(parse_requirement("tet:degenerate==0"), q).passed);
  EXPECT_TRUE(evaluate(parse_requirement("tri:degenerate==0"), q).passed);
  const RequirementResult hex_inv = evaluate(parse_requirement("hex:inverted==0"), q);
  EXPECT_TRUE(hex_inv.passed);
  EXPECT_EQ(hex_inv.evaluated, 0u);
  EXPECT_EQ(evaluate(parse_requirement("inverted==0"), q).evaluated, 5u);
}

}  // namespace
}  // namespace pam
