#include "remesh/part_locator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geom/predicates.h"
#include "simplex/simplex_geometry.h"

namespace pam::remesh {

// A point is first tried against the positive tets whose box, widened by
// 1e-6 of its diagonal, holds it: a tet whose box does not is one the point
// lies outside of, its smallest weight below 0 by far more than rounding,
// so where one of those holds the point (a smallest weight >= 0) it is the
// tet the whole scan finds, and only a point no old tet holds is scanned
// against all (a whole-mesh region, one scan per TetGen node, was a large
// share of remesh-region's time; docs/remesh.md has the figures).
// The boxed tets are found through a grid of cells over the boxes, each
// cell listing in part order the positive tets whose box meets it: a box
// that holds the point meets the point's cell (the cell of a coordinate is
// monotone in it), so that list, tried in order, gives the tet the boxed
// scan over every box gave.
PartLocator::PartLocator(const Mesh& mesh, std::span<const Index> tets)
    : mesh_(mesh), tets_(tets.begin(), tets.end()) {
  const ElementBlock& block = mesh.block(ElementType::Tetrahedron);
  positive_.resize(tets_.size());
  box_.resize(6 * tets_.size());
  for (std::size_t i = 0; i < tets_.size(); ++i) {
    const Index* v = block.element(static_cast<std::size_t>(tets_[i]));
    positive_[i] = orient3d(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3])) == Sign::Positive;
    double* b = box_.data() + 6 * i;
    for (int k = 0; k < 3; ++k) {
      b[k] = std::numeric_limits<double>::infinity();
      b[3 + k] = -std::numeric_limits<double>::infinity();
    }
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 3; ++k) {
        b[k] = std::min(b[k], mesh.point(v[j])[k]);
        b[3 + k] = std::max(b[3 + k], mesh.point(v[j])[k]);
      }
    double d2 = 0;
    for (int k = 0; k < 3; ++k) d2 += (b[3 + k] - b[k]) * (b[3 + k] - b[k]);
    const double pad = 1e-6 * std::sqrt(d2);
    for (int k = 0; k < 3; ++k) {
      b[k] -= pad;
      b[3 + k] += pad;
    }
  }
  build_grid();
}

void PartLocator::locate(const double* p, Index& tet, std::array<double, 4>& w) const { finish(p, true, tet, w); }

void PartLocator::locate_by_scan(const double* p, Index& tet, std::array<double, 4>& w) const {
  finish(p, false, tet, w);
}

void PartLocator::finish(const double* p, bool grid, Index& tet, std::array<double, 4>& w) const {
  tet = kNoIndex;
  double best = -std::numeric_limits<double>::infinity();
  if (grid && !start_.empty())
    scan_cell(p, best, tet, w);
  else
    scan(p, true, true, best, tet, w);
  if (tet == kNoIndex || !(best >= 0)) {
    best = -std::numeric_limits<double>::infinity();
    tet = kNoIndex;
    for (int pass = 0; pass < 2 && tet == kNoIndex; ++pass) scan(p, pass == 0, false, best, tet, w);
  }
  double sum = 0;
  for (double& x : w) sum += (x = std::clamp(x, 0.0, 1.0));
  if (sum > 0) {
    for (double& x : w) x /= sum;
  } else {
    w = {0.25, 0.25, 0.25, 0.25};
  }
}

// The grid: about one cell per positive tet, over the boxes' extent.
// Without one (no positive tet, or a box or extent not finite), the boxed
// scan runs over every tet.
void PartLocator::build_grid() {
  lo_.fill(std::numeric_limits<double>::infinity());
  hi_.fill(-std::numeric_limits<double>::infinity());
  std::size_t boxes = 0;
  for (std::size_t i = 0; i < tets_.size(); ++i) {
    if (!positive_[i]) continue;
    const double* b = box_.data() + 6 * i;
    for (std::size_t k = 0; k < 3; ++k) {
      if (!std::isfinite(b[k]) || !std::isfinite(b[3 + k])) return;
      lo_[k] = std::min(lo_[k], b[k]);
      hi_[k] = std::max(hi_[k], b[3 + k]);
    }
    ++boxes;
  }
  if (boxes == 0) return;
  const int per_axis = std::max(1, static_cast<int>(std::cbrt(static_cast<double>(boxes))));
  for (std::size_t k = 0; k < 3; ++k) {
    const double extent = hi_[k] - lo_[k];
    const double scale = extent > 0 ? per_axis / extent : 0.0;
    const bool split = per_axis > 1 && std::isfinite(extent) && std::isfinite(scale) && scale > 0;
    cells_[k] = split ? per_axis : 1;
    scale_[k] = split ? scale : 0.0;
  }
  const std::size_t total =
      static_cast<std::size_t>(cells_[0]) * static_cast<std::size_t>(cells_[1]) * static_cast<std::size_t>(cells_[2]);
  start_.assign(total + 1, 0);
  // Two passes over the boxes' cell ranges: the counts, then the lists,
  // each in part order.
  std::vector<std::size_t> fill;
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      for (std::size_t c = 0; c < total; ++c) start_[c + 1] += start_[c];
      listed_.resize(start_[total]);
      fill.assign(start_.begin(), start_.end() - 1);
    }
    for (std::size_t i = 0; i < tets_.size(); ++i) {
      if (!positive_[i]) continue;
      const double* b = box_.data() + 6 * i;
      std::array<int, 3> c0{}, c1{};
      for (std::size_t k = 0; k < 3; ++k) {
        c0[k] = cell_of(b[k], k);
        c1[k] = cell_of(b[3 + k], k);
      }
      for (int z = c0[2]; z <= c1[2]; ++z)
        for (int y = c0[1]; y <= c1[1]; ++y)
          for (int x = c0[0]; x <= c1[0]; ++x) {
            const std::size_t c = cell_index(x, y, z);
            if (pass == 0)
              ++start_[c + 1];
            else
              listed_[fill[c]++] = static_cast<Index>(i);
          }
    }
  }
}

// The cell of coordinate x (finite) along axis k, clamped to the grid:
// monotone in x (a difference, a product by a positive scale, floor and
// clamp each are), and never NaN (the scale is finite and positive).
int PartLocator::cell_of(double x, std::size_t k) const {
  if (cells_[k] == 1) return 0;
  const double c = std::floor((x - lo_[k]) * scale_[k]);
  return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(cells_[k] - 1)));
}

std::size_t PartLocator::cell_index(int x, int y, int z) const {
  return (static_cast<std::size_t>(z) * static_cast<std::size_t>(cells_[1]) + static_cast<std::size_t>(y)) *
             static_cast<std::size_t>(cells_[0]) +
         static_cast<std::size_t>(x);
}

// The tets in order (only the positive ones, only those whose box holds
// p): the first with the largest smallest weight.
void PartLocator::try_tet(std::size_t i, const double* p, double& best, Index& tet, std::array<double, 4>& w) const {
  const Index* v = mesh_.block(ElementType::Tetrahedron).element(static_cast<std::size_t>(tets_[i]));
  const auto bw = simplex::tet_barycentric(mesh_.point(v[0]), mesh_.point(v[1]), mesh_.point(v[2]), mesh_.point(v[3]), p);
  const double m = std::min({bw[0], bw[1], bw[2], bw[3]});
  if (m > best) {
    best = m;
    tet = tets_[i];
    w = bw;
  }
}

void PartLocator::scan(const double* p, bool positive_only, bool boxed, double& best, Index& tet,
                       std::array<double, 4>& w) const {
  for (std::size_t i = 0; i < tets_.size(); ++i) {
    if (positive_only && !positive_[i]) continue;
    if (boxed) {
      const double* b = box_.data() + 6 * i;
      if (p[0] < b[0] || p[1] < b[1] || p[2] < b[2] || p[0] > b[3] || p[1] > b[4] || p[2] > b[5]) continue;
    }
    try_tet(i, p, best, tet, w);
  }
}

// The boxed scan of the positive tets through p's cell: the same tests on
// the same tets in the same order, less those whose box misses the cell.
// A point not finite has no box holding it (or, NaN, no weight that
// compares), as the boxed scan found.
void PartLocator::scan_cell(const double* p, double& best, Index& tet, std::array<double, 4>& w) const {
  if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) return;
  const std::size_t c = cell_index(cell_of(p[0], 0), cell_of(p[1], 1), cell_of(p[2], 2));
  for (std::size_t j = start_[c]; j < start_[c + 1]; ++j) {
    const std::size_t i = static_cast<std::size_t>(listed_[j]);
    const double* b = box_.data() + 6 * i;
    if (p[0] < b[0] || p[1] < b[1] || p[2] < b[2] || p[0] > b[3] || p[1] > b[4] || p[2] > b[5]) continue;
    try_tet(i, p, best, tet, w);
  }
}

}  // namespace pam::remesh
