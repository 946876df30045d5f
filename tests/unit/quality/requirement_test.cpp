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

}  // namespace
}  // namespace pam
