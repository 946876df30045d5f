#include "geom/predicates.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace pam {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = Kernel::Point_3;
using P2 = Kernel::Point_2;

P3 p3(const double* p) { return P3(p[0], p[1], p[2]); }
P2 p2(const double* p) { return P2(p[0], p[1]); }

Sign to_sign(CGAL::Sign s) {
  return s == CGAL::NEGATIVE ? Sign::Negative : (s == CGAL::ZERO ? Sign::Zero : Sign::Positive);
}

}  // namespace

Sign orient3d(const double* a, const double* b, const double* c, const double* d) {
  // CGAL::orientation is POSITIVE when (a,b,c,d) is a positively oriented
  // tetrahedron, i.e. det[b-a, c-a, d-a] > 0.
  return to_sign(CGAL::orientation(p3(a), p3(b), p3(c), p3(d)));
}

Sign orient2d(const double* a, const double* b, const double* c) {
  return to_sign(CGAL::orientation(p2(a), p2(b), p2(c)));
}

Sign insphere(const double* a, const double* b, const double* c, const double* d, const double* e) {
  // CGAL::side_of_oriented_sphere: ON_POSITIVE_SIDE means inside for a
  // positively oriented (a,b,c,d).
  return to_sign(CGAL::side_of_oriented_sphere(p3(a), p3(b), p3(c), p3(d), p3(e)));
}

Sign incircle(const double* a, const double* b, const double* c, const double* d) {
  return to_sign(CGAL::side_of_oriented_circle(p2(a), p2(b), p2(c), p2(d)));
}

bool collinear3d(const double* a, const double* b, const double* c) {
  return CGAL::collinear(p3(a), p3(b), p3(c));
}

}  // namespace pam
