#pragma once
// Quality gates: "radius_edge<=2.5", "min_dihedral>=10", "inverted==0",
// "scaled_jacobian>=0.3". A metric gate holds when every element the metric
// applies to satisfies it; a count gate (inverted, degenerate) compares the
// count itself. An element-type qualifier narrows a gate to one type:
// "hex:scaled_jacobian>=0.2", "tet:radius_edge<=2.5", "quad:inverted==0".
// A qualified gate holds trivially on a mesh without that type, so one list
// of qualified gates serves simplex and hexahedral meshes alike.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "quality/mesh_quality.h"
#include "quality/metric_catalog.h"

namespace pam {

enum class CompareOp { Less, LessEqual, Greater, GreaterEqual, Equal, NotEqual };

// "<", "<=", ">", ">=", "==", "!="
const char* compare_op_text(CompareOp op);
bool compare(double value, CompareOp op, double bound);

enum class RequirementSubject { Metric, InvertedCount, DegenerateCount };

struct Requirement {
  std::string expr;  // as given
  std::optional<ElementType> type;  // the qualifier; none: every element type
  RequirementSubject subject = RequirementSubject::Metric;
  Metric metric = Metric::RadiusEdge;  // when subject is Metric
  CompareOp op = CompareOp::LessEqual;
  double bound = 0;
};

// Accepts "[<type>:]<name><op><number>" with optional blanks around the
// parts; <type> is edge, tri, quad, tet or hex (or the full singular or
// plural name: triangle, triangles, ...). Throws BadInput ("bad requirement
// '...': ...") naming the valid metrics or types, and when a qualified
// metric does not apply to its type (a gate that could never measure
// anything is a typo, not a pass).
Requirement parse_requirement(const std::string& expr);

// The qualifier's short name: "edge", "tri", "quad", "tet", "hex".
const char* element_type_qualifier(ElementType t);

struct RequirementResult {
  Requirement requirement;
  bool passed = true;
  std::size_t evaluated = 0;  // elements measured (for counts: all elements, or all of the qualified type)
  std::size_t failing = 0;    // elements that break it (for counts: the count when it fails, else 0)
  double worst = 0;           // the worst value seen (for counts: the count)
};

RequirementResult evaluate(const Requirement& requirement, const MeshQuality& quality);

}  // namespace pam
