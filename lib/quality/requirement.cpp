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

std::string valid_names() { return "expected NAME OP NUMBER with OP one of < <= > >= == !=, NAME one of: " +
                                   metric_names_list() + ", inverted, degenerate"; }

}  // namespace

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
  const std::string name = trim(expr.substr(0, at));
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
  if (requirement.subject != RequirementSubject::Metric) {
    const std::size_t count =
        requirement.subject == RequirementSubject::InvertedCount ? quality.inverted : quality.degenerate;
    for (const TypeQuality& tq : quality.types) out.evaluated += tq.count;
    out.worst = static_cast<double>(count);
    out.passed = compare(static_cast<double>(count), requirement.op, requirement.bound);
    out.failing = out.passed ? 0 : count;
    return out;
  }
  // "Worst" is the value furthest on the failing side of the bound.
  const bool want_low = requirement.op == CompareOp::Less || requirement.op == CompareOp::LessEqual;
  bool first = true;
  for (const TypeQuality& tq : quality.types) {
    const std::vector<double>* v = tq.find(requirement.metric);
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
