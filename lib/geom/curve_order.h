#pragma once
// Points in order along a Z-order (Morton) curve over their bounding box.
// Any run of points along the curve is a compact cluster, so work done in
// this order touches nearby memory one item after another: the closest-point
// trees are cut along it, and tools renumber meshes by it for their own use
// (mesh/working_order.h). Deterministic: ties go by index.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pam {

struct CurveOrder {
  std::vector<std::int32_t> order;  // point indices along the curve
  std::vector<std::uint64_t> code;  // their Morton codes (21 bits per axis), ascending
};

// The n points at xyz[3i], xyz[3i + 1], xyz[3i + 2] (i < n < 2^31). NaN
// coordinates are taken as the box's low side.
CurveOrder curve_order(const double* xyz, std::size_t n);

}  // namespace pam
