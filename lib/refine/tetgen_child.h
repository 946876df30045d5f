#pragma once
// TetGen run in a child process. TetGen 1.5 aborts on a failed assertion,
// or crashes while freeing its memory, on some valid inputs (booster's
// copy stretched 3x along X: `tetgen -rq2.5` stops at tetgen.cxx:4879,
// "Assertion `oriB != 0.0' failed", and the library, built without
// assertions, then dies of SIGSEGV in tetgenmesh::freememory). In the
// tool's own process that took refine down with it, without a word; in a
// child it is an error refine reports. The child only runs
// tetrahedralize and sends back what it made through a pipe.

#include <algorithm>
#include <string>
#include <vector>

class tetgenio;

namespace pam::refine {

// The parts of TetGen's output refine reads, as tetgenio holds them.
struct TetgenOutput {
  std::vector<double> points;       // 3 per point
  int corners = 4;
  std::vector<int> tets;            // `corners` per tet
  int tet_attributes = 0;
  std::vector<double> attributes;   // `tet_attributes` per tet
  std::vector<int> trifaces;        // 3 per face
  std::vector<int> triface_markers; // one per face, or empty
  std::vector<int> edges;           // 2 per edge
  std::vector<int> edge_markers;    // one per edge, or empty

  int point_count() const { return static_cast<int>(points.size() / 3); }
};

// tetrahedralize(switches, &in, &out) in a child process. Returns 0 with
// `out` filled, or the error code TetGen threw (its terminatetetgen code).
// A child that dies or cannot be started throws an internal error (exit 4)
// naming the signal and TetGen's last line on stderr.
int tetrahedralize_in_child(const std::string& switches, tetgenio& in, TetgenOutput& out);

// What TetGen's error code means ("the boundary intersects itself"...).
const char* tetgen_failure(int code);

// The shortest decimal that reads back as v (1.6, not 1.6000000000000001),
// in fixed notation: TetGen reads a switch's number as digits and a point
// only, so "%g"'s "1e+01" for 10 gave it "-q2.5/1" (a 1 degree bound) and
// then "-e" and three unknown switches.
std::string tetgen_number(double v);

// A copy of v for a tetgenio field: tetgenio frees its arrays with delete[],
// so they are allocated with new[]; nullptr for an empty v.
template <class T>
T* tetgen_array(const std::vector<T>& v) {
  if (v.empty()) return nullptr;
  T* p = new T[v.size()];
  std::copy(v.begin(), v.end(), p);
  return p;
}

}  // namespace pam::refine
