// The checks every mesh read goes through (check_read_mesh, read_mesh):
// here, an element listed twice.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <random>
#include <set>
#include <string>

#include "core/error.h"
#include "core/file_bytes.h"
#include "io/mesh_io.h"
#include "mesh/generated_meshes_test_support.h"

namespace pam {
namespace {

// The message check_read_mesh throws for `m`, or "" when it accepts it.
std::string check_message(const Mesh& m) {
  try {
    check_read_mesh(m, "t.mesh");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_EQ(e.path(), "t.mesh");
    return e.what();
  }
  return "";
}

// Five nodes: two tets on the face 0 1 2, one on each side.
Mesh two_tets() {
  Mesh m;
  m.add_node(0, 0, 0, 0);
  m.add_node(1, 0, 0, 0);
  m.add_node(0, 1, 0, 0);
  m.add_node(0, 0, 1, 0);
  m.add_node(0, 0, -1, 0);
  const Index a[] = {0, 1, 2, 3}, b[] = {0, 2, 1, 4};
  m.block(ElementType::Tetrahedron).add(a, 1);
  m.block(ElementType::Tetrahedron).add(b, 1);
  return m;
}

TEST(CheckReadMesh, AcceptsElementsThatShareAFaceOrTheNodesOfAnotherType) {
  Mesh m = two_tets();
  const Index quad[] = {0, 1, 2, 3}, tri[] = {0, 1, 2}, edges[] = {0, 1, 1, 0};
  m.block(ElementType::Quadrilateral).add(quad, 1);  // the nodes of tet 1, but a quad
  m.block(ElementType::Triangle).add(tri, 1);
  m.block(ElementType::Edge).add(edges, 1);
  EXPECT_EQ(check_message(m), "");
  m.block(ElementType::Edge).add(edges + 2, 2);  // the same edge the other way
  EXPECT_EQ(check_message(m), "cannot read mesh 't.mesh': edges 1 and 2 have the same nodes (an element listed twice)");
}

TEST(CheckReadMesh, RejectsAnElementListedTwiceInAnyNodeOrder) {
  Mesh m = two_tets();
  const Index again[] = {3, 2, 0, 1};  // tet 1's nodes in another order
  m.block(ElementType::Tetrahedron).add(again, 7);
  EXPECT_EQ(check_message(m),
            "cannot read mesh 't.mesh': tetrahedra 1 and 3 have the same nodes (an element listed twice)");
}

TEST(CheckReadMesh, NamesTheFirstElementThatRepeatsAnEarlierOne) {
  // Tets a b b a: b's copy (element 3) comes before a's (element 4).
  Mesh m = two_tets();
  const Index a[] = {0, 1, 2, 3}, b[] = {4, 1, 2, 0};
  m.block(ElementType::Tetrahedron).add(b, 1);
  m.block(ElementType::Tetrahedron).add(a, 1);
  EXPECT_NE(check_message(m).find("tetrahedra 2 and 3 have the same nodes"), std::string::npos) << check_message(m);

  // Three copies: the first two are named.
  Mesh tris;
  for (int i = 0; i < 3; ++i) tris.add_node(i, i * i, 0, 0);
  const Index t[] = {0, 1, 2}, u[] = {1, 2, 0}, w[] = {2, 0, 1};
  tris.block(ElementType::Triangle).add(t, 1);
  tris.block(ElementType::Triangle).add(u, 2);
  tris.block(ElementType::Triangle).add(w, 3);
  EXPECT_NE(check_message(tris).find("triangles 1 and 2 have"), std::string::npos) << check_message(tris);
}

// Elements are compared among those with the same smallest node; a node in
// many of them (a fan's centre) takes another path, which must agree.
TEST(CheckReadMesh, FindsTheFirstRepeatAroundANodeOfManyElements) {
  for (const int fan : {5, 16, 17, 40}) {
    Mesh m;
    m.add_node(0, 0, 0, 0);
    for (int i = 0; i <= fan; ++i) m.add_node(std::cos(i * 0.1), std::sin(i * 0.1), 0, 0);
    auto& tris = m.block(ElementType::Triangle);
    for (Index i = 1; i <= fan; ++i) {
      const Index t[] = {0, i, static_cast<Index>(i + 1)};
      tris.add(t, 1);
    }
    EXPECT_EQ(check_message(m), "") << fan;
    const Index late[] = {4, 3, 0}, early[] = {2, 0, 1};  // triangles 3 and 1 again
    tris.add(late, 1);
    tris.add(early, 1);
    tris.add(late, 1);
    EXPECT_NE(check_message(m).find("triangles 3 and " + std::to_string(fan + 1) + " have the same nodes"),
              std::string::npos)
        << fan << ": " << check_message(m);
  }
}

// Against a brute-force search over every pair, on random tets over few
// nodes (buckets of every size, many elements sharing their smallest node,
// many pairs of the same node sum) with repeats put in at random.
TEST(CheckReadMesh, NamesTheSameRepeatAsAPairByPairSearch) {
  std::mt19937 rng(5);
  for (int round = 0; round < 40; ++round) {
    Mesh m;
    const int nodes = 6 + round % 20;
    for (int i = 0; i < nodes; ++i) m.add_node(i, i % 3, i % 5, 0);
    auto& tets = m.block(ElementType::Tetrahedron);
    std::set<std::array<Index, 4>> used;
    const std::size_t distinct = static_cast<std::size_t>(nodes) * (nodes - 1) * (nodes - 2) * (nodes - 3) / 24;
    const std::size_t wanted = std::min<std::size_t>(static_cast<std::size_t>((2 + round % 5 * 3) * nodes), distinct / 2);
    while (tets.size() < wanted) {
      std::array<Index, 4> t;
      for (Index& v : t) v = static_cast<Index>(rng() % nodes);
      std::array<Index, 4> key = t;
      std::sort(key.begin(), key.end());
      if (std::adjacent_find(key.begin(), key.end()) != key.end() || !used.insert(key).second) continue;
      tets.add(t.data(), 1);
    }
    EXPECT_EQ(check_message(m), "") << round;
    for (int r = 0; r < 1 + round % 3; ++r) {  // copies of earlier tets, their nodes shuffled
      std::array<Index, 4> t;
      std::copy_n(tets.element(rng() % tets.size()), 4, t.begin());
      std::shuffle(t.begin(), t.end(), rng);
      tets.add(t.data(), 1);
    }
    std::string expected;
    for (std::size_t later = 1; later < tets.size() && expected.empty(); ++later)
      for (std::size_t earlier = 0; earlier < later && expected.empty(); ++earlier)
        if (std::is_permutation(tets.element(earlier), tets.element(earlier) + 4, tets.element(later)))
          expected = "tetrahedra " + std::to_string(earlier + 1) + " and " + std::to_string(later + 1) + " have";
    ASSERT_FALSE(expected.empty());
    EXPECT_NE(check_message(m).find(expected), std::string::npos) << round << ": " << check_message(m);
  }
}

TEST(CheckReadMesh, TheSearchOnThreadsNamesWhatOnePassNames) {
  // A mesh large enough for several workers, with repeats whose later
  // element and whose bucket fall in different workers' runs: every thread
  // count names the repeat with the earliest later element, as one pass
  // does, and a mesh without repeats passes at every count.
  Mesh m = test::tet_grid(36, 36, 36);
  ElementBlock& tets = m.block(ElementType::Tetrahedron);
  ASSERT_GT(tets.size(), 4u * 65536u);
  const auto check_on = [&](int threads) {
    ReadOptions o;
    o.threads = threads;
    try {
      check_read_mesh(m, "t.mesh", o);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  for (int threads : {1, 2, 3, 4}) EXPECT_EQ(check_on(threads), "") << threads;
  const auto copy_into = [&](std::size_t from, std::size_t to) {
    std::array<Index, 4> t;
    std::copy_n(tets.element(from), 4, t.begin());
    std::rotate(t.begin(), t.begin() + 1, t.end());
    std::copy(t.begin(), t.end(), tets.element(to));
  };
  copy_into(10, 250000);      // an early element's nodes, late in the file
  copy_into(150000, 200000);  // the first repeat: the earliest later element
  copy_into(260000, 270000);
  const std::string expected = "tetrahedra 150001 and 200001 have the same nodes";
  for (int threads : {1, 2, 3, 4}) {
    const std::string message = check_on(threads);
    EXPECT_NE(message.find(expected), std::string::npos) << threads << ": " << message;
  }
}

TEST(CheckReadMesh, RejectsARepeatedHexahedron) {
  Mesh m;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) m.add_node(i, j, k, 0);
  const Index hex[] = {0, 1, 3, 2, 4, 5, 7, 6}, turned[] = {4, 5, 7, 6, 0, 1, 3, 2};
  m.block(ElementType::Hexahedron).add(hex, 1);
  EXPECT_EQ(check_message(m), "");
  m.block(ElementType::Hexahedron).add(turned, 1);
  EXPECT_NE(check_message(m).find("hexahedra 1 and 2 have the same nodes"), std::string::npos) << check_message(m);
}

TEST(ReadMesh, RejectsARepeatedTetrahedraSectionNamingTheFile) {
  const std::string path = (std::filesystem::path(::testing::TempDir()) /
                            ("pam_mesh_io_" + std::to_string(::getpid()) + ".mesh"))
                               .string();
  const std::string tets = "Tetrahedra\n1\n1 2 3 4 1\n";
  write_file_atomically(path, "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n" +
                                  tets + tets + "End\n");
  try {
    (void)read_mesh(path);
    ADD_FAILURE() << "a tet listed twice was read";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_EQ(std::string(e.what()),
              "cannot read mesh '" + path + "': tetrahedra 1 and 2 have the same nodes (an element listed twice)");
  }
  std::filesystem::remove(path);
}

// A mesh read only to be compared with skips the search for an element
// listed twice, and only it: an index out of range is refused either way.
TEST(ReadMesh, AMeshReadToCompareWithSkipsOnlyTheRepeatSearch) {
  const std::string path = (std::filesystem::path(::testing::TempDir()) /
                            ("pam_mesh_io_compared_" + std::to_string(::getpid()) + ".mesh"))
                               .string();
  const std::string head = "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n";
  const std::string tet = "Tetrahedra\n1\n1 2 3 4 1\n";
  ReadOptions compared;
  compared.check_repeated_elements = false;
  write_file_atomically(path, head + tet + tet + "End\n");
  EXPECT_THROW((void)read_mesh(path), Error);
  EXPECT_EQ(read_mesh(path, compared).block(ElementType::Tetrahedron).size(), 2u);
  write_file_atomically(path, head + "Tetrahedra\n1\n1 2 3 5 1\nEnd\n");
  try {
    (void)read_mesh(path, compared);
    ADD_FAILURE() << "a tet naming node 5 of 4 was read";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace pam
