#include "quality/metric_selection.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.h"

namespace pam {
namespace {

TEST(MetricSelection, NamesGiveTheirMetricsInOrder) {
  EXPECT_EQ(metrics_from_names({"min_dihedral", "radius_edge", "min_dihedral"}),
            (std::vector<Metric>{Metric::MinDihedral, Metric::RadiusEdge, Metric::MinDihedral}));
  EXPECT_TRUE(metrics_from_names({}).empty());
}

TEST(MetricSelection, AnUnknownNameIsBadInputListingTheValidOnes) {
  try {
    metrics_from_names({"radius_edge", "foo"});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    const std::string message = e.what();
    EXPECT_NE(message.find("unknown metric 'foo'"), std::string::npos) << message;
    EXPECT_NE(message.find(metric_names_list()), std::string::npos) << message;
  }
}

TEST(MetricSelection, AddUniqueKeepsTheFirstPlace) {
  std::vector<Metric> list{Metric::MeanRatio};
  add_unique(list, Metric::RadiusEdge);
  add_unique(list, Metric::MeanRatio);
  add_unique(list, Metric::RadiusEdge);
  EXPECT_EQ(list, (std::vector<Metric>{Metric::MeanRatio, Metric::RadiusEdge}));
}

TEST(MetricSelection, GatedMetricsAreTheMetricGatesEachOnce) {
  const std::vector<Requirement> gates{parse_requirement("inverted==0"), parse_requirement("tet:min_dihedral>=10"),
                                       parse_requirement("radius_edge<=2.5"), parse_requirement("min_dihedral>=5"),
                                       parse_requirement("degenerate==0")};
  EXPECT_EQ(gated_metrics(gates), (std::vector<Metric>{Metric::MinDihedral, Metric::RadiusEdge}));
  EXPECT_TRUE(gated_metrics({parse_requirement("inverted==0")}).empty());
}

TEST(MetricSelection, PlottedMetricsAreTheChosenOrElseTheMainOnes) {
  EXPECT_EQ(plotted_metrics({Metric::Volume, Metric::RadiusEdge}),
            (std::vector<Metric>{Metric::Volume, Metric::RadiusEdge}));
  const std::vector<Metric> main = plotted_metrics({});
  ASSERT_FALSE(main.empty());
  for (std::size_t i = 0; i < main.size(); ++i)
    for (std::size_t k = i + 1; k < main.size(); ++k) EXPECT_NE(main[i], main[k]);
  // Every main definition's metric is there, in the order of its first definition.
  std::vector<Metric> expected;
  for (const MetricDefinition& d : metric_definitions())
    if (d.main) add_unique(expected, d.metric);
  EXPECT_EQ(main, expected);
  for (Metric m : main) {
    bool is_main = false;
    for (const MetricDefinition& d : metric_definitions()) is_main = is_main || (d.metric == m && d.main);
    EXPECT_TRUE(is_main) << metric_name(m);
  }
}

}  // namespace
}  // namespace pam
