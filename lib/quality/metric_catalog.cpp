#include "quality/metric_catalog.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace pam {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNoIdeal = std::numeric_limits<double>::quiet_NaN();
constexpr ElementType kEdge = ElementType::Edge;
constexpr ElementType kTri = ElementType::Triangle;
constexpr ElementType kQuad = ElementType::Quadrilateral;
constexpr ElementType kTet = ElementType::Tetrahedron;
constexpr ElementType kHex = ElementType::Hexahedron;

const std::vector<MetricInfo> kInfos = {
    {Metric::RadiusEdge, "radius_edge", "circumradius / shortest edge (the paper's and TetGen's measure)", "", false, {0, 5, 25, false}, false},
    {Metric::RadiusRatio, "radius_ratio", "circumradius / (3 inradius), normalised to 1 for the regular tetrahedron", "", false, {1, 6, 25, false}, false},
    {Metric::AspectRatio, "aspect_ratio", "longest edge over the inradius, normalised to 1 for the regular element", "", false, {1, 6, 25, false}, false},
    {Metric::MeanRatio, "mean_ratio", "mean ratio (power 2/3 of the volume), 1 for the regular tetrahedron, negative when inverted", "", true, {0, 1, 20, false}, false},
    {Metric::ScaledJacobian, "scaled_jacobian", "minimum corner Jacobian over its edge lengths; negative when inverted", "", true, {-1, 1, 20, false}, false},
    {Metric::Jacobian, "jacobian", "minimum Jacobian determinant (dimensional); negative when inverted", "length^d", true, {0, 0, 20, true}, false},
    {Metric::MinDihedral, "min_dihedral", "smallest dihedral angle", "degrees", true, {0, 180, 36, false}, false},
    {Metric::MaxDihedral, "max_dihedral", "largest dihedral angle", "degrees", false, {0, 180, 36, false}, false},
    {Metric::EdgeRatio, "edge_ratio", "longest / shortest edge", "", false, {1, 6, 25, false}, false},
    {Metric::Volume, "volume", "signed volume", "length^3", true, {0, 0, 20, true}, false},
    {Metric::MinAngle, "min_angle", "smallest corner angle", "degrees", true, {0, 180, 36, false}, false},
    {Metric::MaxAngle, "max_angle", "largest corner angle", "degrees", false, {0, 180, 36, false}, false},
    {Metric::Area, "area", "area (signed for planar 2D elements)", "length^2", true, {0, 0, 20, true}, false},
    {Metric::Shape, "shape", "Verdict shape: d / condition number of the weighted corner Jacobians", "", true, {0, 1, 20, false}, false},
    {Metric::Skew, "skew", "largest |cos| between the principal axes", "", false, {0, 1, 20, false}, false},
    {Metric::Condition, "condition", "largest corner condition number, 1 for the square/cube", "", false, {1, 6, 25, false}, false},
    {Metric::Taper, "taper", "largest cross-derivative over principal axis length", "", false, {0, 2, 20, false}, false},
    {Metric::Stretch, "stretch", "sqrt(d) shortest edge / longest diagonal", "", true, {0, 1, 20, false}, false},
    {Metric::SizeMax, "size_max", "longest edge / target size (--size H or point array 'size')", "", false, {0, 4, 20, false}, true},
    {Metric::SizeMin, "size_min", "shortest edge / target size (--size H or point array 'size')", "", false, {0, 4, 20, false}, true},
};

const std::vector<MetricDefinition> kDefinitions = {
    // edges: sizing only
    {Metric::SizeMax, kEdge, "l / h, h the target at the edge (mean of its two nodes' sizes)", 0, kInf, 1, 0, 1.41421356, "pam", false},
    {Metric::SizeMin, kEdge, "l / h", 0, kInf, 1, 0.70710678, kInf, "pam", false},
    // triangles
    {Metric::RadiusEdge, kTri, "R / l_min, R = l_a l_b l_c / (4 A)", 0.57735027, kInf, 0.57735027, 0.57735027, 1.41421356, "pam (Ruppert's bound sqrt(2) as acceptable)", true},
    {Metric::MinAngle, kTri, "min corner angle", 0, 60, 60, 30, 60, "Verdict tri_minimum_angle", true},
    {Metric::MaxAngle, kTri, "max corner angle", 60, 180, 60, 60, 90, "Verdict tri_maximum_angle", false},
    {Metric::AspectRatio, kTri, "l_max (l_a + l_b + l_c) / (4 sqrt(3) A)", 1, kInf, 1, 1, 1.3, "Verdict tri_aspect_ratio", false},
    {Metric::ScaledJacobian, kTri, "(2/sqrt(3)) 2A / max_corner(l_i l_j); signed only for planar 2D meshes", -1.15470054, 1.15470054, 1, 0.5, 1.15470054, "Verdict tri_scaled_jacobian", true},
    {Metric::EdgeRatio, kTri, "l_max / l_min", 1, kInf, 1, 1, 1.3, "Verdict tri_edge_ratio", false},
    {Metric::Area, kTri, "|(b-a) x (c-a)| / 2, signed by orient2d for planar 2D meshes", -kInf, kInf, kNoIdeal, 0, kInf, "Verdict tri_area", false},
    {Metric::SizeMax, kTri, "max over edges of l / h", 0, kInf, 1, 0, 1.41421356, "pam", false},
    {Metric::SizeMin, kTri, "min over edges of l / h", 0, kInf, 1, 0.70710678, kInf, "pam", false},
    // quadrilaterals
    {Metric::ScaledJacobian, kQuad, "min_i J_i / (l_i l_{i-1}), J_i = n . (e_{i-1} x e_i)", -1, 1, 1, 0.3, 1, "Verdict quad_scaled_jacobian", true},
    {Metric::Shape, kQuad, "min_i 2 J_i / (l_i^2 + l_{i-1}^2); 0 when any J_i <= 0", 0, 1, 1, 0.3, 1, "Verdict quad_shape", false},
    {Metric::Skew, kQuad, "|X1 . X2| / (|X1| |X2|), X1, X2 the principal axes", 0, 1, 0, 0, 0.5, "Verdict quad_skew", false},
    {Metric::Condition, kQuad, "max_i (l_i^2 + l_{i-1}^2) / (2 J_i)", 1, kInf, 1, 1, 4, "Verdict quad_condition", false},
    {Metric::EdgeRatio, kQuad, "l_max / l_min", 1, kInf, 1, 1, 1.3, "Verdict quad_edge_ratio", false},
    {Metric::Taper, kQuad, "|X12| / min(|X1|, |X2|), X12 = x0 - x1 + x2 - x3", 0, kInf, 0, 0, 0.7, "Verdict quad_taper", false},
    {Metric::Stretch, kQuad, "sqrt(2) l_min / d_max", 0, 1, 1, 0.25, 1, "Verdict quad_stretch", false},
    {Metric::Jacobian, kQuad, "min_i J_i", -kInf, kInf, kNoIdeal, 0, kInf, "Verdict quad_jacobian", false},
    {Metric::Area, kQuad, "(J_0 + J_1 + J_2 + J_3) / 4", -kInf, kInf, kNoIdeal, 0, kInf, "Verdict quad_area", false},
    {Metric::SizeMax, kQuad, "max over edges of l / h", 0, kInf, 1, 0, 1.41421356, "pam", false},
    {Metric::SizeMin, kQuad, "min over edges of l / h", 0, kInf, 1, 0.70710678, kInf, "pam", false},
    // tetrahedra
    {Metric::RadiusEdge, kTet, "R / l_min", 0.61237244, kInf, 0.61237244, 0.61237244, 2.0, "pam (TetGen -q; acceptable bound 2 as TetGen's default)", true},
    {Metric::RadiusRatio, kTet, "R / (3 r)", 1, kInf, 1, 1, 3, "Verdict tet_radius_ratio", false},
    {Metric::AspectRatio, kTet, "l_max / (2 sqrt(6) r), r = 3V / (sum of face areas)", 1, kInf, 1, 1, 3, "Verdict tet_aspect_ratio", false},
    {Metric::MeanRatio, kTet, "sign(V) 12 (3|V|)^(2/3) / sum l_i^2 (equals Verdict tet_shape when V > 0)", -1, 1, 1, 0.3, 1, "Verdict tet_shape", true},
    {Metric::ScaledJacobian, kTet, "sqrt(2) det / max(max_corner(l_i l_j l_k), |det|)", -1.41421356, 1.41421356, 1, 0.5, 1, "Verdict tet_scaled_jacobian", true},
    {Metric::Jacobian, kTet, "det[b-a, c-a, d-a] = 6V", -kInf, kInf, kNoIdeal, 0, kInf, "Verdict tet_jacobian", false},
    {Metric::MinDihedral, kTet, "min dihedral angle over the 6 edges", 0, 70.528779, 70.528779, 40, 70.528779, "Verdict tet_minimum_angle", true},
    {Metric::MaxDihedral, kTet, "max dihedral angle over the 6 edges", 70.528779, 180, 70.528779, 70.528779, 160, "pam", false},
    {Metric::EdgeRatio, kTet, "l_max / l_min", 1, kInf, 1, 1, 3, "Verdict tet_edge_ratio", false},
    {Metric::Volume, kTet, "det / 6", -kInf, kInf, kNoIdeal, 0, kInf, "Verdict tet_volume", false},
    {Metric::SizeMax, kTet, "max over edges of l / h", 0, kInf, 1, 0, 1.41421356, "pam", false},
    {Metric::SizeMin, kTet, "min over edges of l / h", 0, kInf, 1, 0.70710678, kInf, "pam", false},
    // hexahedra
    {Metric::ScaledJacobian, kHex, "min over 8 corners and the centre of det / (|a| |b| |c|)", -1, 1, 1, 0.5, 1, "Verdict hex_scaled_jacobian", true},
    {Metric::Shape, kHex, "min over corners of 3 det^(2/3) / (|a|^2 + |b|^2 + |c|^2); 0 when any det <= 0", 0, 1, 1, 0.3, 1, "Verdict hex_shape", false},
    {Metric::Skew, kHex, "max |cos| between the principal axes X1, X2, X3", 0, 1, 0, 0, 0.5, "Verdict hex_skew", false},
    {Metric::Condition, kHex, "max over corners of |A|_F |A^-1|_F / 3", 1, kInf, 1, 1, 8, "Verdict hex_condition", false},
    {Metric::EdgeRatio, kHex, "l_max / l_min over the 12 edges", 1, kInf, 1, 1, 4, "Verdict hex_edge_ratio (see docs: VTK 9.1 differs)", false},
    {Metric::Taper, kHex, "max over axis pairs of |X_ij| / min(|X_i|, |X_j|)", 0, kInf, 0, 0, 0.5, "Verdict hex_taper", false},
    {Metric::Stretch, kHex, "sqrt(3) l_min / d_max", 0, 1, 1, 0.25, 1, "Verdict hex_stretch", false},
    {Metric::Jacobian, kHex, "min(det(X1, X2, X3) / 64, corner dets)", -kInf, kInf, kNoIdeal, 0, kInf, "Verdict hex_jacobian", false},
    {Metric::Volume, kHex, "24 tetrahedra through the face and cell centres", -kInf, kInf, kNoIdeal, 0, kInf, "Verdict hex_volume", false},
    {Metric::SizeMax, kHex, "max over edges of l / h", 0, kInf, 1, 0, 1.41421356, "pam", false},
    {Metric::SizeMin, kHex, "min over edges of l / h", 0, kInf, 1, 0.70710678, kInf, "pam", false},
};

std::string number_text(double v) {
  if (std::isnan(v)) return "-";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string interval_text(double lo, double hi) {
  return (std::isinf(lo) ? "(" : "[") + number_text(lo) + ", " + number_text(hi) + (std::isinf(hi) ? ")" : "]");
}

}  // namespace

const std::vector<MetricInfo>& metric_infos() { return kInfos; }

const MetricInfo& metric_info(Metric m) { return kInfos[static_cast<int>(m)]; }

const char* metric_name(Metric m) { return metric_info(m).name; }

std::optional<Metric> metric_from_name(const std::string& name) {
  for (const MetricInfo& info : kInfos)
    if (name == info.name) return info.metric;
  return std::nullopt;
}

std::string metric_names_list() {
  std::string s;
  for (const MetricInfo& info : kInfos) {
    if (!s.empty()) s += ", ";
    s += info.name;
  }
  return s;
}

const std::vector<MetricDefinition>& metric_definitions() { return kDefinitions; }

const MetricDefinition* find_definition(Metric m, ElementType t) {
  for (const MetricDefinition& d : kDefinitions)
    if (d.metric == m && d.type == t) return &d;
  return nullptr;
}

std::string metric_catalog_text() {
  std::string out;
  out += "Metrics (Verdict definitions where Verdict has the metric; mean ratio uses power 2/3 of the volume).\n";
  out += "Inverted elements have negative jacobian, scaled_jacobian, mean_ratio, volume (and area in 2D).\n";
  out += "Counts usable in --require: inverted, degenerate.\n";
  ElementType current = ElementType::Edge;
  bool first = true;
  for (const MetricDefinition& d : kDefinitions) {
    if (first || d.type != current) {
      out += std::string("\n") + element_type_plural(d.type) + ":\n";
      current = d.type;
      first = false;
    }
    const MetricInfo& info = metric_info(d.metric);
    out += std::string("  ") + info.name + "\n";
    out += std::string("    formula:    ") + d.formula + "\n";
    out += "    range:      " + interval_text(d.range_lo, d.range_hi) + (info.unit[0] ? std::string(" ") + info.unit : "") + "\n";
    out += "    ideal:      " + number_text(d.ideal) + "\n";
    out += "    acceptable: " + interval_text(d.acceptable_lo, d.acceptable_hi) + "\n";
    out += std::string("    better:     ") + (info.higher_is_better ? "higher" : "lower") + "\n";
    out += std::string("    definition: ") + d.reference + "\n";
  }
  return out;
}

}  // namespace pam
