#include "quality/requirement.h"

#include <cctype>
#include <charconv>
#include <cmath>

#include "core/error.h"

namespace pam {

namespace {

[[noreturn]] void bad(const std::string& expr, const std::string& why) {
  throw_bad_input("bad requirement '" + expr + "'", "", 0, why);
}

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::string valid_names() { return "expected [TYPE:]NAME OP NUMBER with OP one of < <= > >= == !=, NAME one of: " +
                                   metric_names_list() + ", inverted, degenerate"; }

std::string valid_types() {
  std::string s;
  for (ElementType t : kAllElementTypes) s += std::string(s.empty() ? "" : ", ") + element_type_qualifier(t);
  return "expected TYPE one of: " + s + " (or the full name: triangle, tetrahedra, ...)";
}

std::optional<ElementType> type_from_qualifier(const std::string& name) {
  for (ElementType t : kAllElementTypes)
    if (name == element_type_qualifier(t)) return t;
  return element_type_from_name(name);
}

// "tetrahedra, hexahedra": the types a metric is defined on, for the error
// that a qualified metric does not apply to its type.
std::string types_of(Metric m) {
  std::string s;
  for (ElementType t : kAllElementTypes)
    if (find_definition(m, t)) s += std::string(s.empty() ? "" : ", ") + element_type_plural(t);
  return s;
}

}  // namespace

const char* element_type_qualifier(ElementType t) {
  switch (t) {
    case ElementType::Edge: return "edge";
    case ElementType::Triangle: return "tri";
    case ElementType::Quadrilateral: return "quad";
    case ElementType::Tetrahedron: return "tet";
    case ElementType::Hexahedron: return "hex";
  }
  return "?";
}

const char* compare_op_text(CompareOp op) {
  switch (op) {
    case CompareOp::Less: return "<";
    case CompareOp::LessEqual: return "<=";
    case CompareOp::Greater: return ">";
    case CompareOp::GreaterEqual: return ">=";
    case CompareOp::Equal: return "==";
    case CompareOp::NotEqual: return "!=";
  }
  return "?";
}

bool compare(double value, CompareOp op, double bound) {
  switch (op) {
    case CompareOp::Less: return value < bound;
    case CompareOp::LessEqual: return value <= bound;
    case CompareOp::Greater: return value > bound;
    case CompareOp::GreaterEqual: return value >= bound;
    case CompareOp::Equal: return value == bound;
    case CompareOp::NotEqual: return value != bound;
  }
  return false;
}

Requirement parse_requirement(const std::string& expr) {
  Requirement r;
  r.expr = expr;
  const std::size_t at = expr.find_first_of("<>=!");
  if (at == std::string::npos) bad(expr, "no comparison; " + valid_names());
  std::string name = trim(expr.substr(0, at));
  if (const std::size_t colon = name.find(':'); colon != std::string::npos) {
    const std::string qualifier = trim(name.substr(0, colon));
    name = trim(name.substr(colon + 1));
    if (qualifier.empty()) bad(expr, "no element type before ':'; " + valid_types());
    r.type = type_from_qualifier(qualifier);
    if (!r.type) bad(expr, "unknown element type '" + qualifier + "'; " + valid_types());
  }
  std::size_t op_len = 1;
  const char c0 = expr[at];
  const char c1 = at + 1 < expr.size() ? expr[at + 1] : '\0';
  if (c0 == '<') r.op = c1 == '=' ? (op_len = 2, CompareOp::LessEqual) : CompareOp::Less;
  else if (c0 == '>') r.op = c1 == '=' ? (op_len = 2, CompareOp::GreaterEqual) : CompareOp::Greater;
  else if (c0 == '=' && c1 == '=') { r.op = CompareOp::Equal; op_len = 2; }
  else if (c0 == '!' && c1 == '=') { r.op = CompareOp::NotEqual; op_len = 2; }
  else bad(expr, "unknown comparison; " + valid_names());

  if (name.empty()) bad(expr, "no metric name; " + valid_names());
  if (name == "inverted") r.subject = RequirementSubject::InvertedCount;
  else if (name == "degenerate") r.subject = RequirementSubject::DegenerateCount;
  else if (auto m = metric_from_name(name)) r.metric = *m;
  else bad(expr, "unknown metric '" + name + "'; " + valid_names());
  if (r.type && r.subject == RequirementSubject::Metric && !find_definition(r.metric, *r.type))
    bad(expr, "'" + name + "' does not apply to " + element_type_plural(*r.type) + "; it applies to: " +
                  types_of(r.metric));

  const std::string number = trim(expr.substr(at + op_len));
  if (number.empty()) bad(expr, "no number after '" + std::string(compare_op_text(r.op)) + "'");
  const char* first = number.data();
  const char* last = number.data() + number.size();
  if (*first == '+') ++first;  // from_chars does not take a leading '+'
  auto [ptr, ec] = std::from_chars(first, last, r.bound);
  if (ec != std::errc() || ptr != last || !std::isfinite(r.bound))
    bad(expr, "'" + number + "' is not a finite number");
  return r;
}

RequirementResult evaluate(const Requirement& requirement, const MeshQuality& quality) {
  RequirementResult out;
  out.requirement = requirement;
  const auto counted = [&](ElementType t) { return !requirement.type || *requirement.type == t; };
  if (requirement.subject != RequirementSubject::Metric) {
    const bool inverted = requirement.subject == RequirementSubject::InvertedCount;
    std::size_t count = 0;
    for (ElementType t : kAllElementTypes) {
      if (!counted(t)) continue;
      const TypeQuality& tq = quality.of(t);
      out.evaluated += tq.count;
      count += inverted ? tq.inverted : tq.degenerate;
    }
    // Unqualified, the mesh's totals are the count (they are the sums of the
    // per-type counts wherever mesh_quality filled both).
    if (!requirement.type) count = inverted ? quality.inverted : quality.degenerate;
    out.worst = static_cast<double>(count);
    out.passed = compare(static_cast<double>(count), requirement.op, requirement.bound);
    out.failing = out.passed ? 0 : count;
    return out;
  }
  // "Worst" is the value furthest on the failing side of the bound.
  const bool want_low = requirement.op == CompareOp::Less || requirement.op == CompareOp::LessEqual;
  bool first = true;
  for (ElementType t : kAllElementTypes) {
    if (!counted(t)) continue;
    const std::vector<double>* v = quality.of(t).find(requirement.metric);
    if (!v) continue;
    for (double x : *v) {
      ++out.evaluated;
      if (!compare(x, requirement.op, requirement.bound)) ++out.failing;
      if (first || (want_low ? x > out.worst : x < out.worst)) out.worst = x;
      first = false;
    }
  }
  out.passed = out.failing == 0;
  return out;
}

}  // namespace pam
