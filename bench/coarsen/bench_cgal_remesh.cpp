// bench_coarsen: CGAL 5.5's tetrahedral_isotropic_remeshing (which splits,
// collapses, flips and smooths toward a target edge length) on a copied tet
// mesh, for bench/coarsen/run's comparison with pam's pipeline. The target
// at a point is the original mesh's local edge length (pam's
// size/local_edge_length.h, what coarsen --size-from aims at) at the copy's
// node nearest to it, so both aim at the same density. Subdomains are the
// tets' refs; the boundaries are remeshed too (CGAL's default), corners and
// feature edges (where three subdomains meet) kept.
//
//   bench_coarsen COPY.mesh ORIGINAL.mesh OUT.mesh [ITERATIONS]
//
// Prints "seconds <remeshing wall time> tets <count>" on stdout. Not a pam
// tool: a benchmark, with no report and plain error messages.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/File_medit.h>
#include <CGAL/Tetrahedral_remeshing/Remeshing_triangulation_3.h>
#include <CGAL/tetrahedral_remeshing.h>

#include <chrono>
#include <cstdio>
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "io/mesh_io.h"
#include "size/local_edge_length.h"

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Remeshing = CGAL::Tetrahedral_remeshing::Remeshing_triangulation_3<K>;
using Point3 = K::Point_3;

// The copy's nodes and tets as MEDIT text with only what CGAL's reader takes.
std::string medit_tets(const pam::Mesh& m) {
  std::ostringstream s;
  s.precision(17);
  s << "MeshVersionFormatted 1\nDimension 3\nVertices\n" << m.node_count() << "\n";
  for (std::size_t n = 0; n < m.node_count(); ++n) {
    const double* p = m.point(static_cast<pam::Index>(n));
    s << p[0] << " " << p[1] << " " << p[2] << " 0\n";
  }
  const pam::ElementBlock& t = m.block(pam::ElementType::Tetrahedron);
  s << "Tetrahedra\n" << t.size() << "\n";
  for (std::size_t e = 0; e < t.size(); ++e) {
    const pam::Index* v = t.element(e);
    s << v[0] + 1 << " " << v[1] + 1 << " " << v[2] + 1 << " " << v[3] + 1 << " " << t.refs[e] << "\n";
  }
  s << "End\n";
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: bench_coarsen COPY.mesh ORIGINAL.mesh OUT.mesh [ITERATIONS]\n");
    return 2;
  }
  try {
    const pam::Mesh copy = pam::read_mesh(argv[1]);
    const pam::Mesh original = pam::read_mesh(argv[2]);
    const int iterations = argc > 4 ? std::stoi(argv[4]) : 3;
    if (copy.node_count() != original.node_count()) {
      std::fprintf(stderr, "bench_coarsen: the copy and the original differ in node count\n");
      return 3;
    }
    const std::vector<double> sizes = pam::sizing::local_edge_length(original);
    // Nearest copy node of a point, by a uniform grid of buckets over the
    // copy's nodes (rings of buckets searched outward until one holds a node,
    // then one ring more, which covers the nearest).
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (std::size_t n = 0; n < copy.node_count(); ++n)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], copy.coords[3 * n + k]);
        hi[k] = std::max(hi[k], copy.coords[3 * n + k]);
      }
    const double cell = std::cbrt((hi[0] - lo[0] + 1e-12) * (hi[1] - lo[1] + 1e-12) * (hi[2] - lo[2] + 1e-12) /
                                  static_cast<double>(copy.node_count())) * 2;
    int dims[3];
    for (int k = 0; k < 3; ++k) dims[k] = std::max(1, static_cast<int>((hi[k] - lo[k]) / cell) + 1);
    std::vector<std::vector<std::size_t>> buckets(static_cast<std::size_t>(dims[0]) * dims[1] * dims[2]);
    const auto cell_of = [&](const double* p, int* c) {
      for (int k = 0; k < 3; ++k) c[k] = std::clamp(static_cast<int>((p[k] - lo[k]) / cell), 0, dims[k] - 1);
    };
    for (std::size_t n = 0; n < copy.node_count(); ++n) {
      int c[3];
      cell_of(&copy.coords[3 * n], c);
      buckets[(static_cast<std::size_t>(c[2]) * dims[1] + c[1]) * dims[0] + c[0]].push_back(n);
    }
    const auto sizing = [&](const Point3& q) {
      const double p[3] = {q.x(), q.y(), q.z()};
      int c[3];
      cell_of(p, c);
      double best = 1e300;
      std::size_t found = 0;
      int last = -1;
      for (int r = 0; r <= std::max({dims[0], dims[1], dims[2]}) && (last < 0 || r <= last + 1); ++r) {
        for (int i = c[0] - r; i <= c[0] + r; ++i)
          for (int j = c[1] - r; j <= c[1] + r; ++j)
            for (int k = c[2] - r; k <= c[2] + r; ++k) {
              if (i < 0 || j < 0 || k < 0 || i >= dims[0] || j >= dims[1] || k >= dims[2]) continue;
              if (std::max({std::abs(i - c[0]), std::abs(j - c[1]), std::abs(k - c[2])}) != r) continue;
              for (std::size_t n : buckets[(static_cast<std::size_t>(k) * dims[1] + j) * dims[0] + i]) {
                const double* x = &copy.coords[3 * n];
                const double d = (x[0] - p[0]) * (x[0] - p[0]) + (x[1] - p[1]) * (x[1] - p[1]) + (x[2] - p[2]) * (x[2] - p[2]);
                if (d < best) {
                  best = d;
                  found = n;
                  if (last < 0) last = r;
                }
              }
            }
      }
      return sizes[found];
    };

    Remeshing tr;
    std::istringstream in(medit_tets(copy));
    if (!CGAL::IO::read_MEDIT(in, tr)) {
      std::fprintf(stderr, "bench_coarsen: CGAL could not build a triangulation from '%s'\n", argv[1]);
      return 3;
    }
    const auto t0 = std::chrono::steady_clock::now();
    CGAL::tetrahedral_isotropic_remeshing(tr, sizing, CGAL::parameters::number_of_iterations(iterations));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::ofstream out(argv[3]);
    CGAL::IO::write_MEDIT(out, tr);
    std::size_t tets = 0;
    for (auto c = tr.finite_cells_begin(); c != tr.finite_cells_end(); ++c)
      if (c->subdomain_index() != 0) ++tets;
    std::printf("seconds %.3f tets %zu\n", seconds, tets);
    return out ? 0 : 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_coarsen: error: %s\n", e.what());
    return 3;
  }
}
