// coarsen's density targets files (coarsen/density_targets.h: `coarsen
// --targets-out`, `coarsen --check --targets`), read from a file as the
// tool does, then, when they are the targets of the harness's mesh (a cube
// of six tets with a boundary triangle, as tests/fuzz/make_corpus.sh
// writes it), checked against that mesh with one node moved, so that the
// counting behind the signature check is reached too.
#include "coarsen/density_targets.h"
#include "fuzz_verdict.h"
#include "harness_files.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const pam::Mesh moved = pam::fuzz::kuhn_cube(0.2);
  const std::string path = pam::fuzz::write_input_file("density_targets", data, size);
  pam::fuzz::accepted([&] {
    const pam::coarsen::StoredDensityTargets stored(path);
    (void)stored.check(moved, "the cube", 0.7071067811865476, 0.02, 1.4142135623730951);
  });
  return 0;
}
