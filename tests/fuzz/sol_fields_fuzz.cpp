// MEDIT .sol fields (io/medit_sol_fields.cpp), as transfer --sol reads them:
// any number of scalars, vectors and symmetric tensors per vertex, with the
// vertex count checked against a node count taken from the input's size,
// and unchecked; what is read is written back and must read the same.
#include "fuzz_verdict.h"
#include "io/medit_sol_fields.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes = pam::fuzz::bytes_of(data, size);
  pam::fuzz::accepted([&] {
    const pam::SolFields f = pam::parse_medit_sol_fields(bytes, "fuzz.sol");
    const std::string text = pam::medit_sol_fields_text(f.dimension, f.vertices, f.fields);
    const pam::SolFields back = pam::parse_medit_sol_fields(text, "again.sol", f.vertices);
    if (back.types != f.types) pam::fuzz::finding("field types differ after writing and reading back");
    for (std::size_t k = 0; k < f.fields.size(); ++k)
      if (back.fields[k].values != f.fields[k].values) pam::fuzz::finding("values differ after writing and reading back");
  });
  pam::fuzz::accepted([&] { pam::parse_medit_sol_fields(bytes, "fuzz.sol", static_cast<std::int64_t>(size % 8)); });
  return 0;
}
