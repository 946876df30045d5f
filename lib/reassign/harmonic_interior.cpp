#include "reassign/harmonic_interior.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <deque>

#include "core/error.h"

namespace pam {

std::size_t harmonic_displacement(const std::vector<NodeRole>& roles, const std::vector<Index>& edges,
                                  std::vector<double>& displacement) {
  const std::size_t n = roles.size();
  // Node -> neighbours among the nodes that take part, CSR.
  std::vector<Index> offsets(n + 1, 0);
  auto takes_part = [&](Index a) { return roles[static_cast<std::size_t>(a)] != NodeRole::Ignored; };
  for (std::size_t e = 0; e + 1 < edges.size(); e += 2)
    if (takes_part(edges[e]) && takes_part(edges[e + 1]) && edges[e] != edges[e + 1]) {
      ++offsets[static_cast<std::size_t>(edges[e]) + 1];
      ++offsets[static_cast<std::size_t>(edges[e + 1]) + 1];
    }
  for (std::size_t i = 0; i < n; ++i) offsets[i + 1] += offsets[i];
  std::vector<Index> neighbours(static_cast<std::size_t>(offsets[n]));
  std::vector<Index> fill(offsets.begin(), offsets.end() - 1);
  for (std::size_t e = 0; e + 1 < edges.size(); e += 2)
    if (takes_part(edges[e]) && takes_part(edges[e + 1]) && edges[e] != edges[e + 1]) {
      neighbours[static_cast<std::size_t>(fill[static_cast<std::size_t>(edges[e])]++)] = edges[e + 1];
      neighbours[static_cast<std::size_t>(fill[static_cast<std::size_t>(edges[e + 1])]++)] = edges[e];
    }

  // Free nodes reachable from a Known node; the others are left in place
  // (their block of the Laplacian would be singular).
  std::vector<std::uint8_t> reached(n, 0);
  std::deque<Index> queue;
  for (std::size_t i = 0; i < n; ++i)
    if (roles[i] == NodeRole::Known) {
      reached[i] = 1;
      queue.push_back(static_cast<Index>(i));
    }
  while (!queue.empty()) {
    const Index a = queue.front();
    queue.pop_front();
    for (Index k = offsets[static_cast<std::size_t>(a)]; k < offsets[static_cast<std::size_t>(a) + 1]; ++k) {
      const Index b = neighbours[static_cast<std::size_t>(k)];
      if (!reached[static_cast<std::size_t>(b)]) {
        reached[static_cast<std::size_t>(b)] = 1;
        queue.push_back(b);
      }
    }
  }

  std::vector<Index> node2unknown(n, kNoIndex);
  std::vector<Index> unknown2node;
  std::size_t unreached = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (roles[i] != NodeRole::Free) continue;
    if (!reached[i]) {
      ++unreached;
      for (std::size_t d = 0; d < 3; ++d) displacement[3 * i + d] = 0;
      continue;
    }
    node2unknown[i] = static_cast<Index>(unknown2node.size());
    unknown2node.push_back(static_cast<Index>(i));
  }
  if (unknown2node.empty()) return unreached;

  const Eigen::Index m = static_cast<Eigen::Index>(unknown2node.size());
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m, 3);
  for (Eigen::Index r = 0; r < m; ++r) {
    const std::size_t a = static_cast<std::size_t>(unknown2node[static_cast<std::size_t>(r)]);
    triplets.emplace_back(r, r, static_cast<double>(offsets[a + 1] - offsets[a]));
    for (Index k = offsets[a]; k < offsets[a + 1]; ++k) {
      const std::size_t b = static_cast<std::size_t>(neighbours[static_cast<std::size_t>(k)]);
      if (roles[b] == NodeRole::Known)
        for (int d = 0; d < 3; ++d) rhs(r, d) += displacement[3 * b + static_cast<std::size_t>(d)];
      else
        triplets.emplace_back(r, node2unknown[b], -1.0);
    }
  }
  Eigen::SparseMatrix<double> laplacian(m, m);
  laplacian.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(laplacian);
  if (solver.info() != Eigen::Success) throw_internal("the harmonic placement's Laplacian could not be factored");
  const Eigen::MatrixXd x = solver.solve(rhs);
  if (solver.info() != Eigen::Success) throw_internal("the harmonic placement's Laplace solve failed");
  for (Eigen::Index r = 0; r < m; ++r) {
    const std::size_t a = static_cast<std::size_t>(unknown2node[static_cast<std::size_t>(r)]);
    for (int d = 0; d < 3; ++d) displacement[3 * a + static_cast<std::size_t>(d)] = x(r, d);
  }
  return unreached;
}

}  // namespace pam
