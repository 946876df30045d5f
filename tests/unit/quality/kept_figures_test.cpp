#include "quality/kept_figures.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "../smooth/smoothing_fixtures.h"

namespace pam {
namespace {

using smooth::testing::cube_grid;

TEST(QualityKeptFigures, MeasuredAndWrittenOnceThenReadWithTheSameFigures) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("pam_kept_" + std::to_string(::getpid()) + ".figures")).string();
  std::filesystem::remove(path);
  const Mesh mesh = cube_grid(2, ElementType::Tetrahedron);
  {
    OutputSet outputs;
    const KeptFigures first(path, mesh, "the cube", 2, outputs);
    EXPECT_FALSE(std::filesystem::exists(path));  // written with the run's outputs
    outputs.commit();
    ASSERT_TRUE(std::filesystem::exists(path));
    // Every metric that needs no size, the full tet kernel's.
    EXPECT_NE(first.figures().types[static_cast<int>(ElementType::Tetrahedron)].find(Metric::MeanRatio), nullptr);
  }
  const auto size = std::filesystem::file_size(path);
  OutputSet outputs;
  const KeptFigures second(path, mesh, "the cube", 2, outputs);
  outputs.commit();
  EXPECT_EQ(std::filesystem::file_size(path), size);
  const MeshQuality measured = mesh_quality(mesh, {});
  const MeshQuality taken = mesh_quality(mesh, {}, "", &second.figures());
  const TypeQuality& a = measured.of(ElementType::Tetrahedron);
  const TypeQuality& b = taken.of(ElementType::Tetrahedron);
  EXPECT_EQ(b.reused, b.count);
  ASSERT_EQ(a.metrics, b.metrics);
  for (std::size_t k = 0; k < a.values.size(); ++k)
    EXPECT_EQ(std::memcmp(a.values[k].data(), b.values[k].data(), a.count * sizeof(double)), 0) << k;
  // Another mesh is refused.
  Mesh moved = mesh;
  moved.point(13)[1] += 0.01;
  OutputSet more;
  EXPECT_THROW(KeptFigures(path, moved, "the moved cube", 2, more), Error);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace pam
