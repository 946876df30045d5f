#include "remesh/fill_hole.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <tetgen.h>

#include "core/error.h"
#include "geom/predicates.h"
#include "geom/vec3.h"
#include "quality/simplex_metrics.h"
#include "refine/tetgen_child.h"
#include "remesh/orientation.h"
#include "remesh/surface_crossings.h"
#include "remesh/surface_shells.h"

namespace pam::remesh {

namespace {

std::string switches_for(const FillOptions& o) {
  // p: a piecewise linear complex; Y: its triangles as they are; q: the
  // quality bound; m: sizes at the points; Q: quiet (the library never
  // prints).
  std::string s = "pYq" + refine::tetgen_number(o.radius_edge);
  if (o.min_dihedral > 0) s += "/" + refine::tetgen_number(o.min_dihedral);
  return s + "mQ";
}

// The checks of fill_hole.h on a filling; the first problem, or "".
std::string filling_problem(const Mesh& mesh, const RegionPart& part, const HoleFilling& f, Index first_new_node) {
  const auto point = [&](Index n) {
    return n < first_new_node ? mesh.point(n) : f.new_points.data() + 3 * static_cast<std::size_t>(n - first_new_node);
  };
  double volume = 0, scale = 0;
  for (const auto& t : f.tets) {
    if (orient3d(point(t[0]), point(t[1]), point(t[2]), point(t[3])) != Sign::Positive)
      return "tetgen made a tetrahedron that is not positively oriented";
    const double v = signed_volume(point(t[0]), point(t[1]), point(t[2]), point(t[3]));
    volume += v;
    scale += std::abs(v);
  }
  double part_volume = 0;
  const ElementBlock& tets = mesh.block(ElementType::Tetrahedron);
  for (Index t : part.tets) {
    const Index* v = tets.element(static_cast<std::size_t>(t));
    const double tv = signed_volume(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3]));
    part_volume += tv;
    scale += std::abs(tv);
  }
  part_volume += part.volume_change;
  if (std::abs(volume - part_volume) > 1e-9 * scale)
    return "the filling's volume is not the hole's (the surface is folded or encloses kept tets)";

  std::vector<std::array<Index, 3>> faces;
  faces.reserve(4 * f.tets.size());
  for (const auto& t : f.tets)
    for (int k = 0; k < 4; ++k) faces.push_back(sorted_face(tet_face(t.data(), k)));
  std::sort(faces.begin(), faces.end());
  std::vector<std::array<Index, 3>> surface, embedded;
  for (const auto& s : part.surface) surface.push_back(sorted_face(s));
  for (const auto& s : part.embedded) embedded.push_back(sorted_face(s));
  std::sort(surface.begin(), surface.end());
  std::sort(embedded.begin(), embedded.end());
  std::size_t on_surface = 0, on_embedded = 0;
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i;
    while (j < faces.size() && faces[j] == faces[i]) ++j;
    const bool s = std::binary_search(surface.begin(), surface.end(), faces[i]);
    const bool e = std::binary_search(embedded.begin(), embedded.end(), faces[i]);
    if (j - i > 2) return "a face of the filling has three tetrahedra or more";
    if (s && j - i != 1) return "a surface triangle has a new tetrahedron on its outer side";
    if (!s && j - i != 2) return "the filling has a boundary that is not the hole's surface";
    on_surface += s ? 1 : 0;
    on_embedded += e ? 1 : 0;
    i = j;
  }
  if (on_surface != surface.size()) return "a surface triangle is no face of the filling (tetgen changed the surface)";
  if (on_embedded != embedded.size()) return "an embedded triangle is no face of the filling";
  return "";
}

// A point inside each cavity of the part, for TetGen's hole list (it
// would fill a cavity too, and the volume check would refuse the filling):
// every shell of the surface but the outer one (surface_shells.h), a
// thousandth of its largest triangle's inradius behind that triangle.
std::vector<double> cavity_points(const Mesh& mesh, const RegionPart& part) {
  const std::vector<std::array<Index, 3>>& tris = part.surface;
  std::vector<double> points;
  const SurfaceShells shells = surface_shells(mesh, tris);
  if (shells.volume.size() < 2) return points;
  std::vector<std::size_t> largest(shells.volume.size(), tris.size());
  std::vector<double> largest_area(shells.volume.size(), -1);
  for (std::size_t t = 0; t < tris.size(); ++t) {
    const auto& f = tris[t];
    const double area = norm(cross(to_vec3(mesh.point(f[1])) - to_vec3(mesh.point(f[0])),
                                   to_vec3(mesh.point(f[2])) - to_vec3(mesh.point(f[0]))));
    const std::size_t k = static_cast<std::size_t>(shells.shell[t]);
    if (area > largest_area[k]) largest_area[k] = area, largest[k] = t;
  }
  for (std::size_t k = 0; k < shells.volume.size(); ++k) {
    if (k == shells.outer || !(shells.volume[k] < 0)) continue;
    const auto& f = tris[largest[k]];
    const Vec3 a = to_vec3(mesh.point(f[0])), b = to_vec3(mesh.point(f[1])), c = to_vec3(mesh.point(f[2]));
    // |n| is twice the area and the inradius twice the area over the
    // perimeter: n / perimeter is the inradius along the normal.
    const Vec3 n = cross(b - a, c - a);
    const double perimeter = distance(a, b) + distance(b, c) + distance(c, a);
    if (!(norm(n) > 0) || !(perimeter > 0)) continue;
    const Vec3 p = (1.0 / 3.0) * (a + b + c) - (1e-3 / perimeter) * n;
    points.insert(points.end(), p.begin(), p.end());
  }
  return points;
}

}  // namespace

HoleFilling fill_hole(const Mesh& mesh, const RegionPart& part, std::span<const double> node_size,
                      const FillOptions& options, Index first_new_node) {
  HoleFilling result;
  result.switches = switches_for(options);

  // A surface that crosses itself is no hole TetGen can fill, and it may
  // die on one (a segmentation fault on holeblock xlarge's region): said
  // here instead, with where.
  {
    std::vector<std::array<Index, 3>> all = part.surface;
    all.insert(all.end(), part.embedded.begin(), part.embedded.end());
    std::vector<std::uint8_t> made(all.size(), 0);
    for (std::size_t k = 0; k < all.size(); ++k)
      for (Index n : all[k]) made[k] = made[k] || n >= options.check_from_node;
    const auto crossings = surface_crossings(mesh, all, made);
    if (!crossings.empty()) {
      const double* p = mesh.point(all[crossings.front().first][0]);
      char at[96];
      std::snprintf(at, sizeof at, "(%.4g, %.4g, %.4g)", p[0], p[1], p[2]);
      result.failure = "its surface crosses itself (" + std::to_string(crossings.size()) +
                       (crossings.size() == 1 ? " pair" : " pairs") + " of triangles, the first at node " + at +
                       "), so tetgen was not asked to fill it";
      return result;
    }
  }

  // The surface's nodes, numbered for TetGen in the order of their ids.
  std::vector<Index> nodes;
  for (const auto* list : {&part.surface, &part.embedded})
    for (const auto& f : *list) nodes.insert(nodes.end(), f.begin(), f.end());
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  const auto local = [&nodes](Index n) {
    return static_cast<int>(std::lower_bound(nodes.begin(), nodes.end(), n) - nodes.begin());
  };

  tetgenio in;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(nodes.size());
  std::vector<double> coords, sizes;
  coords.reserve(3 * nodes.size());
  for (Index n : nodes) {
    coords.insert(coords.end(), mesh.point(n), mesh.point(n) + 3);
    sizes.push_back(node_size[static_cast<std::size_t>(n)]);
  }
  in.pointlist = refine::tetgen_array(coords);
  in.numberofpointmtrs = 1;
  in.pointmtrlist = refine::tetgen_array(sizes);
  const std::size_t facet_count = part.surface.size() + part.embedded.size();
  in.numberoffacets = static_cast<int>(facet_count);
  in.facetlist = new tetgenio::facet[facet_count];
  in.facetmarkerlist = new int[facet_count];
  std::size_t i = 0;
  for (const auto* list : {&part.surface, &part.embedded}) {
    for (const auto& f : *list) {
      tetgenio::facet& facet = in.facetlist[i];
      tetgenio::init(&facet);
      facet.numberofpolygons = 1;
      facet.polygonlist = new tetgenio::polygon[1];
      tetgenio::init(&facet.polygonlist[0]);
      facet.polygonlist[0].numberofvertices = 3;
      facet.polygonlist[0].vertexlist = new int[3]{local(f[0]), local(f[1]), local(f[2])};
      in.facetmarkerlist[i] = 1;
      ++i;
    }
  }

  const std::vector<double> holes = cavity_points(mesh, part);
  if (!holes.empty()) {
    in.numberofholes = static_cast<int>(holes.size() / 3);
    in.holelist = refine::tetgen_array(holes);
  }

  refine::TetgenOutput out;
  int code = 0;
  try {
    code = refine::tetrahedralize_in_child(result.switches, in, out);
  } catch (const Error& e) {
    // TetGen died on this surface (an assertion, a crash): a hole it cannot
    // fill, which a larger region may avoid.
    if (e.kind() != ErrorKind::Internal) throw;
    result.failure = e.why();
    return result;
  }
  if (code != 0) {
    if (code == 1) throw_internal("tetgen: out of memory");
    result.failure = std::string("tetgen: ") + refine::tetgen_failure(code) + " (code " + std::to_string(code) + ")";
    return result;
  }
  if (out.point_count() < in.numberofpoints || out.corners < 4) {
    result.failure = "tetgen returned fewer points than it was given";
    return result;
  }
  const int given = in.numberofpoints;
  for (std::size_t p = 3 * static_cast<std::size_t>(given); p < out.points.size(); ++p) result.new_points.push_back(out.points[p]);
  const auto global = [&](int l) {
    return l < given ? nodes[static_cast<std::size_t>(l)] : first_new_node + static_cast<Index>(l - given);
  };
  const std::size_t tet_count = out.tets.size() / static_cast<std::size_t>(out.corners);
  for (std::size_t t = 0; t < tet_count; ++t) {
    const int* v = out.tets.data() + static_cast<std::size_t>(out.corners) * t;
    result.tets.push_back({global(v[0]), global(v[1]), global(v[2]), global(v[3])});
  }
  result.failure = filling_problem(mesh, part, result, first_new_node);
  return result;
}

}  // namespace pam::remesh
