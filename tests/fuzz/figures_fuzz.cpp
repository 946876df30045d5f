// Quality's figures files (quality/element_figures.h: `quality
// --reuse-figures`, `reassign --old-figures`, `smooth --figures`), read
// from a file as the tools do, then, when they are the figures of the
// harness's mesh (a cube of six tets with a boundary triangle, as
// tests/fuzz/make_corpus.sh writes it), taken by mesh_quality for that
// mesh with one node moved, so that the reuse behind the signature check
// is reached too.
#include <unistd.h>

#include <cstdio>
#include <string>

#include "fuzz_verdict.h"
#include "quality/element_figures.h"
#include "quality/metric_selection.h"

namespace {

// The unit cube's six Kuhn tets along the diagonal 0-7, and one boundary
// triangle; make_corpus.sh writes the same mesh.
pam::Mesh cube(double corner_4_x) {
  pam::Mesh m;
  for (int i = 0; i < 8; ++i) m.add_node(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  m.point(4)[0] = corner_4_x;  // in two of the tets
  const pam::Index tets[6][4] = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
  for (const auto& t : tets) m.block(pam::ElementType::Tetrahedron).add(t, 1);
  const pam::Index tri[3] = {0, 1, 3};
  m.block(pam::ElementType::Triangle).add(tri, 2);
  return m;
}

const std::string& scratch_path() {
  static const std::string path = "/tmp/pam_figures_fuzz." + std::to_string(::getpid());
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const pam::Mesh measured_on = cube(0.0);
  static const pam::Mesh moved = cube(0.2);
  {
    std::FILE* f = std::fopen(scratch_path().c_str(), "wb");
    if (!f) pam::fuzz::finding("cannot write " + scratch_path());
    if (size && std::fwrite(data, 1, size, f) != size) pam::fuzz::finding("cannot write " + scratch_path());
    std::fclose(f);
  }
  pam::fuzz::accepted([&] {
    const pam::StoredFigures stored(scratch_path());
    const pam::EarlierFigures earlier = stored.figures_of(measured_on, "the cube");
    pam::QualityOptions o;  // every metric that needs no size
    (void)pam::mesh_quality(moved, o, "", &earlier);
    o.metrics = pam::metrics_from_names({"radius_edge", "min_dihedral"});
    (void)pam::mesh_quality(measured_on, o, "", &earlier);
  });
  return 0;
}
