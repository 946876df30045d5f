#include "io/medit_sol.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"

namespace pam {
namespace {

namespace fs = std::filesystem;

class MeditSol : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / ("pam_sol_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& text) const {
    const std::string path = (dir_ / "s.sol").string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  // Reading `text` fails with BadInput at `line`, naming the file and `why`.
  void expect_bad(const std::string& text, const std::string& why, std::int64_t line, SolReadOptions o = {}) {
    const std::string path = write(text);
    try {
      read_medit_sol_scalars(path, o);
      FAIL() << "no error; expected: " << why;
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput) << e.what();
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(std::string(e.what()).find("s.sol"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  }
  fs::path dir_;
};

const std::string kHead = "MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n";

TEST_F(MeditSol, ReadsOneScalarPerVertexWithComments) {
  const std::string path = write("# sizes\n" + kHead + "3\n1 1\n0.5\n2 # a comment\n1e-3\nEnd\n");
  EXPECT_EQ(read_medit_sol_scalars(path), (std::vector<double>{0.5, 2, 1e-3}));
  EXPECT_EQ(read_medit_sol_scalars(path, {.expected_count = 3, .positive = true}).size(), 3u);
}

TEST_F(MeditSol, WrittenValuesReadBackBitExactly) {
  const std::vector<double> v{0.1, 1.0 / 3.0, 6.02214076e23, std::numeric_limits<double>::denorm_min(), 7};
  const std::string path = (dir_ / "w.sol").string();
  write_medit_sol_scalars(path, 2, v);
  EXPECT_EQ(read_medit_sol_scalars(path), v);
}

TEST_F(MeditSol, MalformedFilesAreBadInputAtTheirLine) {
  expect_bad("", "empty file", 1);
  expect_bad("Dimension 3\n", "MeshVersionFormatted", 1);
  expect_bad("MeshVersionFormatted 2\nSolAtVertices\n1\n1 1\n1\n", "before Dimension", 2);
  expect_bad(kHead + "3\n1 1\n1\n2    ", "unexpected end of file", 7);
  expect_bad(kHead + "2\n1 1\n1", "does not fit", 4);
  expect_bad(kHead + "2\n1 1\n1\nnan\n", "non-finite", 7);
  expect_bad(kHead + "2\n1 1\n1\nx\n", "expected a vertex value", 7);
  expect_bad(kHead + "1\n1 3\n1 0 0 1 0 1\n", "symmetric tensor", 5);
  expect_bad(kHead + "1\n2 1 1\n1 1\n", "2 solution fields", 5);
  expect_bad(kHead + "-1\n1 1\n", "negative vertex count", 4);
  expect_bad(kHead + "1000000000000\n1 1\n1\n", "does not fit", 4);
  expect_bad("MeshVersionFormatted 2\nDimension 3\nSolAtTetrahedra\n1\n1 1\n1\n", "only SolAtVertices", 3);
  expect_bad("MeshVersionFormatted 2\nDimension 3\nVertices\n", "unknown keyword 'Vertices'", 3);
  expect_bad("MeshVersionFormatted 2\nDimension 3\nEnd\n", "no SolAtVertices before End", 3);
  expect_bad(kHead + "2\n1 1\n1\n2\n", "the mesh has 3 nodes", 4, {.expected_count = 3});
  expect_bad(kHead + "2\n1 1\n1\n0\n", "must be positive, found 0", 7, {.positive = true});
  expect_bad(kHead + "2\n1 1\n1\n-2\n", "must be positive, found -2", 7, {.positive = true});
}

TEST_F(MeditSol, BinarySolbIsRefusedByName) {
  const std::string path = (dir_ / "s.solb").string();
  std::ofstream(path, std::ios::binary) << "\x01\x00\x00\x00";
  try {
    read_medit_sol_scalars(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(std::string(e.what()).find("binary .solb"), std::string::npos) << e.what();
  }
}

TEST_F(MeditSol, AMissingFileIsAnIoError) {
  try {
    read_medit_sol_scalars((dir_ / "none.sol").string());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Io);
  }
}

}  // namespace
}  // namespace pam
