// Cross-format round trips through write_mesh/read_mesh: coordinates must
// survive bit-exactly, connectivity and refs unchanged, and writing the same
// mesh twice must give byte-identical files.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/file_bytes.h"
#include "io/mesh_io.h"

namespace pam {
namespace {

namespace fs = std::filesystem;

class RoundTrip : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) /
           ("pam_roundtrip_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

// All five element types on a 2x1x1 block of nodes, refs of both signs,
// node refs, corners, ridges, required vertices and doubles that do not
// print exactly in a fixed number of digits.
Mesh mixed_mesh() {
  Mesh m;
  const double awkward[] = {0.1, 1e-300, -0.0, 123456789.123456789, 1.0 / 3.0, -2.5e-7, 6.02214076e23,
                            std::numeric_limits<double>::epsilon(), 0.30000000000000004, -1e300, 7.0, 2.0 / 3.0};
  int a = 0;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) {
        double x = i + awkward[a % 12] * 1e-3, y = j + awkward[(a + 5) % 12] * 1e-9, z = k;
        if (a == 0) x = 0.1, y = 1e-300, z = -0.0;
        if (a == 1) x = 123456789.123456789;
        m.add_node(x, y, z, a % 3 == 0 ? a : -a);
        ++a;
      }
  auto n = [](int i, int j, int k) { return static_cast<Index>(k * 6 + j * 3 + i); };
  Index hex[] = {n(0, 0, 0), n(1, 0, 0), n(1, 1, 0), n(0, 1, 0), n(0, 0, 1), n(1, 0, 1), n(1, 1, 1), n(0, 1, 1)};
  m.block(ElementType::Hexahedron).add(hex, 1);
  Index tets[][4] = {{n(1, 0, 0), n(2, 0, 0), n(2, 1, 0), n(2, 1, 1)},
                     {n(1, 0, 0), n(2, 1, 0), n(1, 1, 0), n(2, 1, 1)},
                     {n(1, 0, 0), n(2, 0, 0), n(2, 1, 1), n(2, 0, 1)}};
  for (auto& t : tets) m.block(ElementType::Tetrahedron).add(t, 2);
  Index quads[][4] = {{n(0, 0, 0), n(0, 1, 0), n(1, 1, 0), n(1, 0, 0)}, {n(0, 0, 1), n(1, 0, 1), n(1, 1, 1), n(0, 1, 1)}};
  m.block(ElementType::Quadrilateral).add(quads[0], 10);
  m.block(ElementType::Quadrilateral).add(quads[1], -11);
  Index tris[][3] = {{n(1, 0, 0), n(2, 1, 0), n(2, 0, 0)}, {n(1, 0, 0), n(1, 1, 0), n(2, 1, 0)}};
  m.block(ElementType::Triangle).add(tris[0], 12);
  m.block(ElementType::Triangle).add(tris[1], 12);
  Index edges[][2] = {{n(0, 0, 0), n(1, 0, 0)}, {n(1, 0, 0), n(2, 0, 0)}, {n(0, 0, 0), n(0, 1, 0)}};
  for (int e = 0; e < 3; ++e) m.block(ElementType::Edge).add(edges[e], 20 + e);
  m.corners = {n(0, 0, 0), n(2, 0, 0)};
  m.ridges = {0, 2};
  m.required_vertices = {n(2, 1, 1)};
  return m;
}

void expect_same_geometry_and_refs(const Mesh& got, const Mesh& want, const std::string& step) {
  SCOPED_TRACE(step);
  ASSERT_EQ(got.coords.size(), want.coords.size());
  for (std::size_t i = 0; i < want.coords.size(); ++i)
    ASSERT_EQ(std::memcmp(&got.coords[i], &want.coords[i], sizeof(double)), 0)
        << "coordinate " << i << ": " << got.coords[i] << " vs " << want.coords[i];
  EXPECT_EQ(got.node_refs, want.node_refs);
  for (auto t : kAllElementTypes) {
    EXPECT_EQ(got.block(t).nodes, want.block(t).nodes) << element_type_plural(t);
    EXPECT_EQ(got.block(t).refs, want.block(t).refs) << element_type_plural(t);
  }
  std::vector<Index> got_corners = got.corners, want_corners = want.corners;
  std::sort(got_corners.begin(), got_corners.end());
  std::sort(want_corners.begin(), want_corners.end());
  EXPECT_EQ(got_corners, want_corners);
}

void expect_same_medit_lists(const Mesh& got, const Mesh& want) {
  EXPECT_EQ(got.corners, want.corners);
  EXPECT_EQ(got.ridges, want.ridges);
  EXPECT_EQ(got.required_vertices, want.required_vertices);
}

TEST_F(RoundTrip, MeditAsciiToBinaryAndBackKeepsEverything) {
  const Mesh m = mixed_mesh();
  write_mesh(m, file("a.mesh"));
  Mesh a = read_mesh(file("a.mesh"));
  expect_same_geometry_and_refs(a, m, ".mesh");
  expect_same_medit_lists(a, m);
  for (int version : {2, 3, 4}) {
    WriteOptions o;
    o.medit_version = version;
    write_mesh(a, file("b.meshb"), o);
    Mesh b = read_mesh(file("b.meshb"));
    expect_same_geometry_and_refs(b, m, ".meshb v" + std::to_string(version));
    expect_same_medit_lists(b, m);
  }
  write_mesh(read_mesh(file("b.meshb")), file("c.mesh"));
  EXPECT_EQ(read_file_bytes(file("c.mesh")), read_file_bytes(file("a.mesh")));
}

TEST_F(RoundTrip, MeshToVtkToMeshbToMeshIsBitExact) {
  const Mesh m = mixed_mesh();
  write_mesh(m, file("a.mesh"));
  Mesh a = read_mesh(file("a.mesh"));
  expect_same_geometry_and_refs(a, m, ".mesh");
  for (bool binary : {false, true}) {
    WriteOptions vtk;
    vtk.vtk_binary = binary;
    const std::string v = file(binary ? "b_binary.vtk" : "b_ascii.vtk");
    write_mesh(a, v, vtk);
    Mesh b = read_mesh(v);
    expect_same_geometry_and_refs(b, m, binary ? ".vtk BINARY" : ".vtk ASCII");
    write_mesh(b, file("c.meshb"));
    Mesh c = read_mesh(file("c.meshb"));
    expect_same_geometry_and_refs(c, m, ".meshb");
    write_mesh(c, file("d.mesh"));
    Mesh d = read_mesh(file("d.mesh"));
    expect_same_geometry_and_refs(d, m, "final .mesh");
  }
}

TEST_F(RoundTrip, WritingTwiceGivesIdenticalBytes) {
  const Mesh m = mixed_mesh();
  for (const char* ext : {".mesh", ".meshb", ".vtk"}) {
    write_mesh(m, file(std::string("x1") + ext));
    write_mesh(m, file(std::string("x2") + ext));
    EXPECT_EQ(read_file_bytes(file(std::string("x1") + ext)), read_file_bytes(file(std::string("x2") + ext))) << ext;
  }
}

// write_mesh_to writes what write_mesh writes, and nothing is left behind
// until the caller commits (quality writes its output while it measures).
TEST_F(RoundTrip, WriteMeshToGivesWriteMeshsBytesOnlyOnCommit) {
  const Mesh m = mixed_mesh();
  for (MeshFormat f : {MeshFormat::MeditAscii, MeshFormat::MeditBinary, MeshFormat::Vtk}) {
    const std::string ext = std::string(".") + format_name(f);
    write_mesh(m, file("whole" + ext));
    {
      AtomicFile dropped(file("dropped" + ext));
      write_mesh_to(m, f, {}, dropped);
    }
    EXPECT_FALSE(fs::exists(file("dropped" + ext))) << ext;
    AtomicFile kept(file("kept" + ext));
    write_mesh_to(m, f, {}, kept);
    kept.commit();
    EXPECT_EQ(read_file_bytes(file("kept" + ext)), read_file_bytes(file("whole" + ext))) << ext;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 6);
  AtomicFile msh(file("x.msh"));
  EXPECT_THROW(write_mesh_to(m, MeshFormat::Msh, {}, msh), Error);
  EXPECT_TRUE(stores_cell_data(MeshFormat::Vtk));
  EXPECT_FALSE(stores_cell_data(MeshFormat::MeditAscii));
  EXPECT_FALSE(stores_cell_data(MeshFormat::MeditBinary));
}

}  // namespace
}  // namespace pam
