#include "io/medit_sol_fields.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace pam {
namespace {

TEST(MeditSolFields, ScalarsVectorsAndSymmetricTensorsRoundTripBitExactly) {
  DataArray s{"t", 1, false, {0.1, 1.0 / 3}};
  DataArray v{"v", 3, false, {1, 2, 3, 4, 5, 6.000000000000001}};
  DataArray m{"m", 6, false, {1, 0, 1, 0, 0, 1, 2e-300, 3, 4, 5, 6, 7}};
  const std::vector<DataArray> fields{s, v, m};
  const std::string text = medit_sol_fields_text(3, 2, fields);
  EXPECT_NE(text.find("SolAtVertices\n2\n3 1 2 3\n"), std::string::npos) << text;
  const SolFields back = parse_medit_sol_fields(text, "x.sol", 2);
  ASSERT_EQ(back.fields.size(), 3u);
  EXPECT_EQ(back.types, (std::vector<SolFieldType>{SolFieldType::Scalar, SolFieldType::Vector, SolFieldType::SymmetricTensor}));
  EXPECT_EQ(back.fields[0].values, s.values);
  EXPECT_EQ(back.fields[1].values, v.values);
  EXPECT_EQ(back.fields[2].values, m.values);
  EXPECT_EQ(back.fields[2].name, "sol:3");
  // 2D: a vector has 2 components, a tensor 3.
  const SolFields flat = parse_medit_sol_fields(
      "MeshVersionFormatted 2\nDimension 2\nSolAtVertices\n1\n2 2 3\n1 2 3 4 5\nEnd\n", "y.sol");
  EXPECT_EQ(flat.fields[0].components, 2);
  EXPECT_EQ(flat.fields[1].components, 3);
}

TEST(MeditSolFields, RefusesWrongCountsFullTensorsAndElementValuesNamingTheLine) {
  auto why = [](const std::string& text, std::int64_t expected = -1) {
    try {
      parse_medit_sol_fields(text, "bad.sol", expected);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string count = why("MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n2\n1 1\n1\n2\nEnd\n", 3);
  EXPECT_NE(count.find("'bad.sol':4"), std::string::npos) << count;
  EXPECT_NE(why("MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n1\n1 4\n1 2 3 4 5 6 7 8 9\nEnd\n").find("full tensor"),
            std::string::npos);
  EXPECT_NE(why("MeshVersionFormatted 2\nDimension 3\nSolAtTetrahedra\n1\n1 1\n1\nEnd\n").find("SolAtTetrahedra"),
            std::string::npos);
  EXPECT_NE(why("MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n3\n1 2\n1 2 3\n").find("bad.sol"), std::string::npos);
  DataArray odd{"q", 4, false, {1, 2, 3, 4}};
  EXPECT_THROW(sol_type_for(odd, 3), Error);
}

}  // namespace
}  // namespace pam
