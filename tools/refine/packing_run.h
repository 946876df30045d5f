#pragma once
// refine --packing: the sphere-packing maintenance of lib/packing (paper
// §5.1.2), run from refine's main with its flags; writes the mesh, the
// lineage and the report as the other engines do and returns the exit code.

#include <string>

#include "engines.h"
#include "packing/packing.h"

namespace pam::refine {

struct PackingFlags {
  packing::PackingOptions options;
  std::string size_from;       // --size-from ORIGINAL
  std::string spacing_source;  // for the report
};

int run_packing(const EngineRun& run, PackingFlags& flags);

}  // namespace pam::refine
