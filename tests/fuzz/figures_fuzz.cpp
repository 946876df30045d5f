// Quality's figures files (quality/element_figures.h: `quality
// --reuse-figures`, `reassign --old-figures`, `smooth --figures`), read
// from a file as the tools do, then, when they are the figures of the
// harness's mesh (a cube of six tets with a boundary triangle, as
// tests/fuzz/make_corpus.sh writes it), taken by mesh_quality for that
// mesh with one node moved, so that the reuse behind the signature check
// is reached too.
#include "fuzz_verdict.h"
#include "harness_files.h"
#include "quality/element_figures.h"
#include "quality/metric_selection.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const pam::Mesh measured_on = pam::fuzz::kuhn_cube(0.0);
  static const pam::Mesh moved = pam::fuzz::kuhn_cube(0.2);
  const std::string path = pam::fuzz::write_input_file("figures", data, size);
  pam::fuzz::accepted([&] {
    const pam::StoredFigures stored(path);
    const pam::EarlierFigures earlier = stored.figures_of(measured_on, "the cube");
    pam::QualityOptions o;  // every metric that needs no size
    (void)pam::mesh_quality(moved, o, "", &earlier);
    o.metrics = pam::metrics_from_names({"radius_edge", "min_dihedral"});
    (void)pam::mesh_quality(measured_on, o, "", &earlier);
  });
  return 0;
}
