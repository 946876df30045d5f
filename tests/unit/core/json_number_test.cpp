#include "core/json_number.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <vector>

namespace pam {
namespace {

std::string dumped(double v) { return nlohmann::ordered_json(v).dump(); }

std::string appended(double v) {
  std::string s = "x";
  append_json_number(s, v);
  return s.substr(1);
}

TEST(JsonNumber, GivesTheBytesDumpGives) {
  std::vector<double> values = {0.0,     -0.0,    1.0,    -1.0,   0.1,       1.0 / 3.0, 1e-5,     1e-7,
                                123456789.0, 1e15, 1e16, 1e17, 1e21, 1e22, -2.5e-300, 6.4031242374328485,
                                std::numeric_limits<double>::min(), std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest()};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> exponent(-320, 308);
  for (int i = 0; i < 20000; ++i) values.push_back(unit(rng) * std::pow(10.0, exponent(rng)));
  for (double v : values) EXPECT_EQ(appended(v), dumped(v)) << v;
}

TEST(JsonNumber, NotFiniteIsNullAsInDump) {
  for (double v : {std::nan(""), std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()})
    EXPECT_EQ(appended(v), dumped(v));
  EXPECT_EQ(appended(std::nan("")), "null");
}

}  // namespace
}  // namespace pam
