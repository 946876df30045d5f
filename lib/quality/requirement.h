#pragma once
// Quality gates: "radius_edge<=2.5", "min_dihedral>=10", "inverted==0",
// "scaled_jacobian>=0.3". A metric gate holds when every element the metric
// applies to satisfies it; a count gate (inverted, degenerate) compares the
// count itself.

#include <cstddef>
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
  RequirementSubject subject = RequirementSubject::Metric;
  Metric metric = Metric::RadiusEdge;  // when subject is Metric
  CompareOp op = CompareOp::LessEqual;
  double bound = 0;
};

// Accepts "<name><op><number>" with optional blanks around the parts.
// Throws BadInput ("bad requirement '...': ...") naming the valid metrics.
Requirement parse_requirement(const std::string& expr);

struct RequirementResult {
  Requirement requirement;
  bool passed = true;
  std::size_t evaluated = 0;  // elements measured (for counts: all elements)
  std::size_t failing = 0;    // elements that break it (for counts: the count when it fails, else 0)
  double worst = 0;           // the worst value seen (for counts: the count)
};

RequirementResult evaluate(const Requirement& requirement, const MeshQuality& quality);

}  // namespace pam
