#pragma once
// Shape of one element as the smoother sees it: its corner Jacobian
// determinants, its mean ratio, the barrier objective the optimiser
// minimises, and the exact validity test every accepted move must pass.
//
// Orientation needs a reference: tetrahedra and hexahedra have a sign of
// their own; triangles and quadrilaterals in the xy plane use
// counter-clockwise; triangles and quadrilaterals on a surface in 3D have no
// sign of their own and are measured against a reference normal (the
// surface normal of their entity), which the caller supplies.

#include "geom/vec3.h"
#include "mesh/mesh.h"

namespace pam::smooth {

enum class OrientationFrame : std::int8_t {
  Volume,   // tetrahedra, hexahedra
  Plane,    // triangles, quadrilaterals of a 2D mesh (z ignored)
  Surface,  // triangles, quadrilaterals in 3D, against a reference normal
};

// An element's nodes and its reference normal (used in the Surface frame).
struct ElementView {
  ElementType type = ElementType::Tetrahedron;
  const Index* nodes = nullptr;
  Vec3 normal{0, 0, 1};
};

// Most corners an element has (a hexahedron's 8).
constexpr int kMaxCorners = 8;

// Corner Jacobian determinants and squared Frobenius norms of the corner
// matrices, in VTK corner order. Returns the number of corners: 1 for a
// simplex (the whole element is one corner: 6*volume, 2*area, and its
// "squared norm" is the sum of its squared edge lengths), 4 for a
// quadrilateral, 8 for a hexahedron.
int corner_jacobians(const Mesh& mesh, OrientationFrame frame, const ElementView& element,
                     double* determinants, double* squared_norms);

// Signed mean ratio: 1 for the ideal shape (equilateral simplex, square,
// cube), towards 0 as it degenerates, negative when inverted. Simplices use
// the classical 12(3V)^(2/3)/sum(l^2) and 4*sqrt(3)*A/sum(l^2);
// quadrilaterals and hexahedra take the worst corner's mean ratio against a
// right-angled corner, so any inverted corner makes the element negative.
double mean_ratio(const Mesh& mesh, OrientationFrame frame, const ElementView& element);

// The shape-distortion barrier (Knupp's inverse mean ratio): 1 for the ideal
// shape, growing without bound as a corner flattens, +infinity once any
// corner determinant is <= 0. Averaged over the corners of quads and hexes.
double inverse_mean_ratio(const Mesh& mesh, OrientationFrame frame, const ElementView& element);

// inverse_mean_ratio() and its gradient with respect to the position of the
// element's node `local` (0 .. corners-1), analytically. In the Plane frame
// the gradient has no z part. Returns false (and leaves the outputs alone)
// where the barrier is infinite.
bool inverse_mean_ratio_gradient(const Mesh& mesh, OrientationFrame frame, const ElementView& element, int local,
                                 double* value, Vec3* gradient);

// Exact orientation (lib/geom/predicates.h): true when every corner of the
// element is strictly positively oriented in its frame.
bool is_valid(const Mesh& mesh, OrientationFrame frame, const ElementView& element);

}  // namespace pam::smooth
