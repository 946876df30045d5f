#pragma once
// Sorts a vector and drops its repeats: the set of ids a walk over elements
// collected (the nodes of a star, the triangles at a node).

#include <algorithm>
#include <vector>

namespace pam {

template <class T>
void sort_unique(std::vector<T>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace pam
