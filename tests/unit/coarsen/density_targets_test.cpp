#include "coarsen/density_targets.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <string>

#include "core/error.h"
#include "core/output_set.h"
#include "../core/damaged_file_test_support.h"
#include "mesh/generated_meshes_test_support.h"

namespace pam::coarsen {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("pam_targets_" + std::to_string(::getpid()) + "_" + name)).string();
}

std::string write_targets_file(const Mesh& original, const std::string& name) {
  const std::string path = temp_path(name);
  OutputSet outputs;
  write_density_targets(outputs.open(path), original);
  outputs.commit();
  return path;
}

// A copy that only moved nodes: squeezed along y where y > 1, pushed
// along x elsewhere, so that some edges shrink, some stretch and some
// keep their length.
Mesh moved_copy(Mesh m) {
  for (std::size_t v = 0; v < m.node_count(); ++v) {
    double* p = m.point(static_cast<Index>(v));
    if (p[1] > 1) p[1] = 1 + 0.4 * (p[1] - 1);
    else p[0] *= 1.0 + 0.7 * p[1];
  }
  return m;
}

void expect_same(const DensityCheck& a, const DensityCheck& b) {
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.short_edges, b.short_edges);
  EXPECT_EQ(a.long_edges, b.long_edges);
  // Bit for bit: the same divisions of the same numbers.
  EXPECT_EQ(std::memcmp(&a.shortest_ratio, &b.shortest_ratio, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&a.longest_ratio, &b.longest_ratio, sizeof(double)), 0);
  EXPECT_EQ(a.fraction, b.fraction);
  EXPECT_EQ(a.max_length, b.max_length);
}

TEST(DensityTargets, ACopysCheckIsTheSizeFromCheck) {
  // Tets, triangles and hexes: the targets file gives what --size-from
  // gives, for the counts and the ratios, at any min length, share and max
  // length.
  for (const Mesh& original : {test::tet_grid(3, 3, 2), test::triangle_grid(4, 3), test::hex_grid(2, 3, 2)}) {
    const std::string path = write_targets_file(original, "copy");
    const StoredDensityTargets stored(path);
    const Mesh copy = moved_copy(original);
    CoarsenOptions o;
    o.size_from = &original;
    for (double min_length : {0.7071067811865476, 0.9}) {
      o.min_length = min_length;
      expect_same(stored.check(copy, "the copy", min_length, 0, kDefaultMaxLength), check_density(copy, o));
      expect_same(stored.check(copy, "the copy", min_length, 0.05, 1.2), check_density(copy, o, 0.05, 1.2));
    }
    const DensityCheck d = stored.check(copy, "the copy", o.min_length, 0, kDefaultMaxLength);
    EXPECT_GT(d.short_edges, 0);
    EXPECT_LT(d.short_edges, d.edges);
    EXPECT_EQ(stored.edges(), static_cast<std::size_t>(d.edges));
    // The original against its own targets: nothing short, nothing long.
    const DensityCheck itself = stored.check(original, "the original", 0.7071067811865476, 0, kDefaultMaxLength);
    EXPECT_EQ(itself.short_edges, 0);
    EXPECT_EQ(itself.long_edges, 0);
    std::filesystem::remove(path);
  }
}

TEST(DensityTargets, AMeshWithOtherElementsIsRefused) {
  // The targets stand for the original's edges; a mesh whose elements are
  // not the original's (one element less, the same count renumbered, more
  // nodes) is refused, naming the file and the mesh.
  const Mesh original = test::tet_grid(2, 2, 2);
  const std::string path = write_targets_file(original, "other");
  const StoredDensityTargets stored(path);
  Mesh fewer = original;
  ElementBlock& tets = fewer.block(ElementType::Tetrahedron);
  tets.nodes.resize(tets.nodes.size() - 4);
  tets.refs.resize(tets.refs.size() - 1);
  Mesh flipped = original;
  std::swap(flipped.block(ElementType::Tetrahedron).nodes[0], flipped.block(ElementType::Tetrahedron).nodes[1]);
  Mesh more_nodes = original;
  more_nodes.add_node(9, 9, 9);
  for (const Mesh* other : {&fewer, &flipped, &more_nodes}) {
    try {
      (void)stored.check(*other, "'copy.meshb'", 0.7071067811865476, 0, kDefaultMaxLength);
      ADD_FAILURE() << "accepted a mesh with other elements";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput);
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("'copy.meshb'"), std::string::npos) << e.what();
    }
  }
  // Moved nodes and other boundary elements are the same elements.
  Mesh moved = moved_copy(original);
  moved.block(ElementType::Triangle).clear();
  EXPECT_EQ(elements_signature(moved), elements_signature(original));
  EXPECT_NE(elements_signature(flipped), elements_signature(original));
  std::filesystem::remove(path);
}

TEST(DensityTargets, ADamagedFileIsBadInput) {
  const Mesh original = test::tet_grid(1, 1, 1);
  const std::string path = write_targets_file(original, "damaged");
  const std::string bytes = test::file_bytes(path);
  const auto expect_bad = [&](const std::string& content, const std::string& why) {
    test::expect_refused(path, content, "bad density targets file", [](const std::string& p) { const StoredDensityTargets stored(p); });
    test::expect_refused(path, content, why, [](const std::string& p) { const StoredDensityTargets stored(p); });
  };
  expect_bad("MeshVersionFormatted 2\n", "no PAMDTG1 header");
  expect_bad(bytes.substr(0, 20), "ends inside");
  expect_bad(bytes.substr(0, bytes.size() - 8), "edge count does not match");
  expect_bad(bytes + "12345678", "edge count does not match");
  std::string other_order = bytes;
  std::reverse(other_order.begin() + 8, other_order.begin() + 12);
  expect_bad(other_order, "other byte order");
  std::string other_version = bytes;
  other_version[12] = static_cast<char>(other_version[12] + 1);
  expect_bad(other_version, "another version of coarsen");
  // The first edge's second node past the node count (the edges begin
  // after the 48-byte header).
  std::string out_of_range = bytes;
  const Index far = 1000;
  std::memcpy(out_of_range.data() + 48 + sizeof(Index), &far, sizeof far);
  expect_bad(out_of_range, "out of range");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace pam::coarsen
