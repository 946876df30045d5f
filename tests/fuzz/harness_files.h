#pragma once
// What the harnesses of pam's own binary files (figures, density targets)
// share: the mesh their seeds were measured on, and the input written to a
// file, since those readers map a file rather than parse bytes.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "fuzz_verdict.h"
#include "mesh/mesh.h"

namespace pam::fuzz {

// The unit cube's six Kuhn tets along the diagonal 0-7, and one boundary
// triangle, with corner 4 at x = corner_4_x (in two of the tets);
// make_corpus.sh writes the same mesh (corner_4_x 0).
inline Mesh kuhn_cube(double corner_4_x) {
  Mesh m;
  for (int i = 0; i < 8; ++i) m.add_node(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  m.point(4)[0] = corner_4_x;
  const Index tets[6][4] = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
  for (const auto& t : tets) m.block(ElementType::Tetrahedron).add(t, 1);
  const Index tri[3] = {0, 1, 3};
  m.block(ElementType::Triangle).add(tri, 2);
  return m;
}

// Writes the input to /tmp/pam_NAME_fuzz.PID and returns that path.
inline std::string write_input_file(const char* name, const std::uint8_t* data, std::size_t size) {
  const std::string path = std::string("/tmp/pam_") + name + "_fuzz." + std::to_string(::getpid());
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) finding("cannot write " + path);
  if (size && std::fwrite(data, 1, size, f) != size) finding("cannot write " + path);
  std::fclose(f);
  return path;
}

}  // namespace pam::fuzz
