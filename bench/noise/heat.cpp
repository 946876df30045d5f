// bench_noise: the P1 heat problem of bench/noise on one booster mesh, not a
// product feature. Steady conduction in the propellant (the region that
// holds the outer surface: the tets of the ref whose boundary reaches
// farthest from the axis), conductivity 1: T = 1 on the propellant's
// interface with the cavity, T = 0 on the rest of its boundary (the outer
// cylinder and the end faces). The objective is the heat flux through the
// interface: the sum of the assembled residual at its nodes (the consistent
// reaction). Conjugate gradients (Eigen, diagonal preconditioner, relative
// residual 1e-10) from zero (cold) or from an initial guess: the point field
// T of a VTK file (a transferred solution), its Dirichlet values reset.
//
//   bench_noise MESH OUT.vtk [--guess GUESS.vtk]   prints one JSON line

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "core/error.h"
#include "geom/vec3.h"
#include "io/mesh_io.h"

namespace {

using namespace pam;  // Vec3's operators

struct Problem {
  std::vector<int> kind;  // per node: -1 not in the propellant, 0 free, 1 hot (interface), 2 cold
  Eigen::SparseMatrix<double> k;
};

Problem assemble(const pam::Mesh& m) {
  const pam::ElementBlock& tets = m.block(pam::ElementType::Tetrahedron);
  const std::size_t n = m.node_count();
  // The propellant: the ref whose nodes reach farthest from the axis.
  std::map<pam::Ref, double> reach;
  for (std::size_t e = 0; e < tets.size(); ++e)
    for (int k = 0; k < 4; ++k) {
      const double* p = m.point(tets.element(e)[k]);
      double& r = reach[tets.refs[e]];
      r = std::max(r, std::hypot(p[0], p[1]));
    }
  pam::Ref solid = reach.begin()->first;
  for (const auto& [ref, r] : reach)
    if (r > reach[solid]) solid = ref;
  // Faces of the propellant's tets: a face used once is on its boundary;
  // a boundary node that also belongs to another region's tet is on the interface.
  std::vector<std::uint8_t> in_solid(n, 0), in_other(n, 0), on_boundary(n, 0);
  std::map<std::array<Index, 3>, int> faces;
  for (std::size_t e = 0; e < tets.size(); ++e) {
    const Index* t = tets.element(e);
    const bool s = tets.refs[e] == solid;
    for (int k = 0; k < 4; ++k) (s ? in_solid : in_other)[static_cast<std::size_t>(t[k])] = 1;
    if (!s) continue;
    for (int skip = 0; skip < 4; ++skip) {
      std::array<Index, 3> f{};
      int at = 0;
      for (int k = 0; k < 4; ++k)
        if (k != skip) f[static_cast<std::size_t>(at++)] = t[k];
      std::sort(f.begin(), f.end());
      ++faces[f];
    }
  }
  for (const auto& [f, count] : faces)
    if (count == 1)
      for (Index v : f) on_boundary[static_cast<std::size_t>(v)] = 1;
  Problem p;
  p.kind.assign(n, -1);
  for (std::size_t v = 0; v < n; ++v)
    if (in_solid[v]) p.kind[v] = !on_boundary[v] ? 0 : in_other[v] ? 1 : 2;
  std::vector<Eigen::Triplet<double>> entries;
  for (std::size_t e = 0; e < tets.size(); ++e) {
    if (tets.refs[e] != solid) continue;
    const Index* t = tets.element(e);
    const pam::Vec3 a = pam::to_vec3(m.point(t[0])), b = pam::to_vec3(m.point(t[1])), c = pam::to_vec3(m.point(t[2])),
                    d = pam::to_vec3(m.point(t[3]));
    const double six_v = pam::det3(b - a, c - a, d - a);
    // Gradients of the barycentric coordinates: the face normals over 6V.
    std::array<pam::Vec3, 4> g = {pam::Vec3{}, (1 / six_v) * pam::cross(c - a, d - a), (1 / six_v) * pam::cross(d - a, b - a),
                                  (1 / six_v) * pam::cross(b - a, c - a)};
    g[0] = -1.0 * (g[1] + g[2] + g[3]);
    const double vol = std::abs(six_v) / 6;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) entries.emplace_back(t[i], t[j], vol * pam::dot(g[static_cast<std::size_t>(i)], g[static_cast<std::size_t>(j)]));
  }
  p.k.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  p.k.setFromTriplets(entries.begin(), entries.end());
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && argc != 5) {
    std::fprintf(stderr, "usage: bench_noise MESH OUT.vtk [--guess GUESS.vtk]\n");
    return 2;
  }
  try {
    pam::Mesh m = pam::read_mesh(argv[1]);
    const Problem p = assemble(m);
    const std::size_t n = m.node_count();
    std::vector<Eigen::Index> free_id(n, -1);
    Eigen::Index nf = 0;
    for (std::size_t v = 0; v < n; ++v)
      if (p.kind[v] == 0) free_id[v] = nf++;
    Eigen::VectorXd full = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
    for (std::size_t v = 0; v < n; ++v)
      if (p.kind[v] == 1) full[static_cast<Eigen::Index>(v)] = 1;
    // K_ff x = -K_fd T_d.
    std::vector<Eigen::Triplet<double>> kff;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nf);
    for (Eigen::Index col = 0; col < p.k.outerSize(); ++col)
      for (Eigen::SparseMatrix<double>::InnerIterator it(p.k, col); it; ++it) {
        const Eigen::Index r = free_id[static_cast<std::size_t>(it.row())];
        if (r < 0) continue;
        const Eigen::Index c = free_id[static_cast<std::size_t>(it.col())];
        if (c >= 0) kff.emplace_back(r, c, it.value());
        else rhs[r] -= it.value() * full[it.col()];
      }
    Eigen::SparseMatrix<double> a(nf, nf);
    a.setFromTriplets(kff.begin(), kff.end());
    Eigen::VectorXd guess = Eigen::VectorXd::Zero(nf);
    if (argc == 5) {
      const pam::Mesh g = pam::read_mesh(argv[4]);
      const pam::DataArray* t = g.find_point_data("T");
      if (!t || g.node_count() != n) throw pam::Error(pam::ErrorKind::BadInput, "no point field T of the mesh's length", argv[4], 0, "");
      for (std::size_t v = 0; v < n; ++v)
        if (free_id[v] >= 0) guess[free_id[v]] = t->values[v];
    }
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
    cg.setTolerance(1e-10);
    cg.setMaxIterations(100000);
    cg.compute(a);
    const Eigen::VectorXd x = cg.solveWithGuess(rhs, guess);
    for (std::size_t v = 0; v < n; ++v)
      if (free_id[v] >= 0) full[static_cast<Eigen::Index>(v)] = x[free_id[v]];
    const Eigen::VectorXd residual = p.k * full;
    double flux = 0;
    std::size_t hot = 0;
    for (std::size_t v = 0; v < n; ++v)
      if (p.kind[v] == 1) {
        flux += residual[static_cast<Eigen::Index>(v)];
        ++hot;
      }
    pam::DataArray t;
    t.name = "T";
    t.values.assign(full.data(), full.data() + n);
    m.point_data.clear();
    m.cell_data.clear();
    m.set_point_data(std::move(t));
    pam::WriteOptions w;
    w.vtk_binary = true;
    pam::write_mesh(m, argv[2], w);
    std::printf("{\"nodes\": %zu, \"free\": %lld, \"hot\": %zu, \"flux\": %.17g, \"iterations\": %lld, \"error\": %.3g}\n", n,
                static_cast<long long>(nf), hot, flux, static_cast<long long>(cg.iterations()), cg.error());
    return cg.info() == Eigen::Success ? 0 : 1;
  } catch (const pam::Error& e) {
    std::fprintf(stderr, "bench_noise: error: %s\n", e.what());
    return 3;
  }
}
