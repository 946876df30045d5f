#include "geom/curve_order.h"

#include <algorithm>
#include <array>
#include <limits>

namespace pam {
namespace {

// The low 21 bits of v spread to every third bit (bit i to bit 3i).
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

// 21 bits of each coordinate of p (scaled to [0, 1] in the box) interleaved.
std::uint64_t morton_code(const double* p, const double lo[3], const double scale[3]) {
  std::uint64_t q[3];
  for (int k = 0; k < 3; ++k) {
    const double t = (p[k] - lo[k]) * scale[k];
    q[k] = t > 0 ? static_cast<std::uint64_t>(std::min(t, 2097151.0)) : 0;  // NaN: 0
  }
  return spread_bits(q[0]) << 2 | spread_bits(q[1]) << 1 | spread_bits(q[2]);
}

}  // namespace

CurveOrder curve_order(const double* xyz, std::size_t n) {
  double lo[3], hi[3], scale[3];
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::numeric_limits<double>::infinity();
    hi[k] = -lo[k];
  }
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], xyz[3 * i + k]);
      hi[k] = std::max(hi[k], xyz[3 * i + k]);
    }
  for (int k = 0; k < 3; ++k) scale[k] = hi[k] > lo[k] ? 2097151.0 / (hi[k] - lo[k]) : 0.0;
  struct Keyed {
    std::uint64_t code;
    std::int32_t index;
  };
  std::vector<Keyed> keys(n), spare(n);
  for (std::size_t i = 0; i < n; ++i) keys[i] = {morton_code(xyz + 3 * i, lo, scale), static_cast<std::int32_t>(i)};
  // A stable least-significant-digit radix sort, 6 passes of 11 bits: linear
  // in the count, and ties keep index order.
  constexpr int kDigitBits = 11;
  constexpr std::size_t kBuckets = std::size_t{1} << kDigitBits;
  std::vector<std::size_t> start(kBuckets + 1);
  for (int shift = 0; shift < 63; shift += kDigitBits) {
    std::fill(start.begin(), start.end(), 0);
    for (const Keyed& k : keys) ++start[(k.code >> shift & (kBuckets - 1)) + 1];
    for (std::size_t b = 1; b <= kBuckets; ++b) start[b] += start[b - 1];
    for (const Keyed& k : keys) spare[start[k.code >> shift & (kBuckets - 1)]++] = k;
    keys.swap(spare);
  }
  CurveOrder sorted;
  sorted.order.resize(n);
  sorted.code.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    sorted.order[i] = keys[i].index;
    sorted.code[i] = keys[i].code;
  }
  return sorted;
}

}  // namespace pam
