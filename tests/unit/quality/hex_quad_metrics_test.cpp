#include "quality/hex_quad_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pam {
namespace {

struct Points {
  double xyz[8][3];
  const double* p[8];
  Points(const Points&) = delete;  // p points into xyz
  Points(std::initializer_list<std::array<double, 3>> pts) {
    int i = 0;
    for (const auto& q : pts) {
      for (int k = 0; k < 3; ++k) xyz[i][k] = q[k];
      p[i] = xyz[i];
      ++i;
    }
  }
};

const Points kSquare{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
const Points kCube{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

TEST(QualityHexQuadMetrics, UnitSquareHasTheDocumentedIdealValues) {
  for (bool planar : {true, false}) {
    const QuadMetrics m = quad_metrics(kSquare.p, planar);
    EXPECT_EQ(m.validity, Validity::Valid);
    EXPECT_NEAR(m.scaled_jacobian, 1, 1e-15);
    EXPECT_NEAR(m.shape, 1, 1e-15);
    EXPECT_NEAR(m.skew, 0, 1e-15);
    EXPECT_NEAR(m.condition, 1, 1e-15);
    EXPECT_NEAR(m.edge_ratio, 1, 1e-15);
    EXPECT_NEAR(m.taper, 0, 1e-15);
    EXPECT_NEAR(m.stretch, 1, 1e-15);
    EXPECT_NEAR(m.jacobian, 1, 1e-15);
    EXPECT_NEAR(m.area, 1, 1e-15);
  }
}

TEST(QualityHexQuadMetrics, ClockwisePlanarQuadIsInverted) {
  const Points cw{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}};
  const QuadMetrics m = quad_metrics(cw.p, true);
  EXPECT_EQ(m.validity, Validity::Inverted);
  EXPECT_LT(m.jacobian, 0);
  EXPECT_LT(m.scaled_jacobian, 0);
  EXPECT_EQ(m.shape, 0);
}

TEST(QualityHexQuadMetrics, ParallelogramSkewAndScaledJacobian) {
  // 45-degree parallelogram: corner sines sqrt(2)/2, principal axes at 45 degrees.
  const Points par{{0, 0, 0}, {1, 0, 0}, {2, 1, 0}, {1, 1, 0}};
  const QuadMetrics m = quad_metrics(par.p, true);
  EXPECT_NEAR(m.scaled_jacobian, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(m.skew, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(m.taper, 0, 1e-12);
  EXPECT_NEAR(m.area, 1, 1e-12);
}

TEST(QualityHexQuadMetrics, UnitCubeHasTheDocumentedIdealValues) {
  const HexMetrics m = hex_metrics(kCube.p);
  EXPECT_EQ(m.validity, Validity::Valid);
  EXPECT_NEAR(m.scaled_jacobian, 1, 1e-15);
  EXPECT_NEAR(m.shape, 1, 1e-15);
  EXPECT_NEAR(m.skew, 0, 1e-15);
  EXPECT_NEAR(m.condition, 1, 1e-15);
  EXPECT_NEAR(m.edge_ratio, 1, 1e-15);
  EXPECT_NEAR(m.taper, 0, 1e-15);
  EXPECT_NEAR(m.stretch, 1, 1e-15);
  EXPECT_NEAR(m.jacobian, 1, 1e-15);
  EXPECT_NEAR(m.volume, 1, 1e-15);
}

TEST(QualityHexQuadMetrics, MirroredHexIsInvertedWithNegativeJacobian) {
  // Top and bottom swapped: every corner frame is left-handed.
  const Points flipped{{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const HexMetrics m = hex_metrics(flipped.p);
  EXPECT_EQ(m.validity, Validity::Inverted);
  EXPECT_LT(m.jacobian, 0);
  EXPECT_NEAR(m.scaled_jacobian, -1, 1e-15);
  EXPECT_LT(m.volume, 0);
  EXPECT_EQ(m.shape, 0);
}

TEST(QualityHexQuadMetrics, OneCornerPushedThroughIsInverted) {
  // Node 6 pushed through the cell, past the opposite corner.
  const Points bad{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {-0.5, -0.5, -0.5}, {0, 1, 1}};
  const HexMetrics m = hex_metrics(bad.p);
  EXPECT_EQ(m.validity, Validity::Inverted);
  EXPECT_LT(m.scaled_jacobian, 0);
}

TEST(QualityHexQuadMetrics, BoxVolumeAndStretch) {
  const Points box{{0, 0, 0}, {2, 0, 0}, {2, 3, 0}, {0, 3, 0}, {0, 0, 4}, {2, 0, 4}, {2, 3, 4}, {0, 3, 4}};
  const HexMetrics m = hex_metrics(box.p);
  EXPECT_NEAR(m.volume, 24, 1e-12);
  EXPECT_NEAR(m.jacobian, 24, 1e-12);
  EXPECT_NEAR(m.scaled_jacobian, 1, 1e-15);
  EXPECT_NEAR(m.edge_ratio, 2, 1e-15);
  EXPECT_NEAR(m.stretch, std::sqrt(3.0) * 2 / std::sqrt(29.0), 1e-12);
}

}  // namespace
}  // namespace pam
