#include "mesh/validate.h"

#include <algorithm>
#include <numeric>

#include "core/parallel_chunks.h"
#include "geom/predicates.h"
#include "mesh/topology.h"

namespace pam {

namespace {

// The corner tets of a hex (VTK order): each corner with its three
// neighbours, ordered so that the tet is positive on the unit cube.
constexpr int kHexCornerTets[8][4] = {{0, 1, 3, 4}, {1, 2, 0, 5}, {2, 3, 1, 6}, {3, 0, 2, 7},
                                      {4, 7, 5, 0}, {5, 4, 6, 1}, {6, 5, 7, 2}, {7, 6, 4, 3}};

enum class Shape { Fine, Degenerate, Inverted };

// Worst of a set of orientation signs: any negative inverts, else any zero degenerates.
struct WorstSign {
  Shape shape = Shape::Fine;
  void add(Sign s) {
    if (s == Sign::Negative)
      shape = Shape::Inverted;
    else if (s == Sign::Zero && shape == Shape::Fine)
      shape = Shape::Degenerate;
  }
};

Shape element_shape(const Mesh& mesh, ElementType type, const Index* v, bool planar) {
  auto p = [&](int k) { return mesh.point(v[k]); };
  WorstSign worst;
  switch (type) {
    case ElementType::Edge: {
      const double *a = p(0), *b = p(1);
      return a[0] == b[0] && a[1] == b[1] && a[2] == b[2] ? Shape::Degenerate : Shape::Fine;
    }
    case ElementType::Triangle:
      if (!planar) return collinear3d(p(0), p(1), p(2)) ? Shape::Degenerate : Shape::Fine;
      worst.add(orient2d(p(0), p(1), p(2)));
      return worst.shape;
    case ElementType::Quadrilateral:
      for (int c = 0; c < 4; ++c) {
        const double *prev = p((c + 3) % 4), *at = p(c), *next = p((c + 1) % 4);
        if (planar)
          worst.add(orient2d(at, next, prev));
        else if (collinear3d(prev, at, next))
          return Shape::Degenerate;
      }
      return worst.shape;
    case ElementType::Tetrahedron:
      worst.add(orient3d(p(0), p(1), p(2), p(3)));
      return worst.shape;
    case ElementType::Hexahedron:
      for (const auto& t : kHexCornerTets) worst.add(orient3d(p(t[0]), p(t[1]), p(t[2]), p(t[3])));
      return worst.shape;
  }
  return Shape::Fine;
}

// The element findings of elements [begin, end) of block b, in order.
void check_block_elements(const Mesh& mesh, const ElementBlock& b, std::size_t begin, std::size_t end,
                          Validation& report) {
  const Index n = static_cast<Index>(mesh.node_count());
  const int m = b.stride();
  for (std::size_t e = begin; e < end; ++e) {
    const Index* v = b.element(e);
    const ElementId id{b.type, static_cast<Index>(e)};
    if (std::any_of(v, v + m, [&](Index x) { return x < 0 || x >= n; })) {
      report.out_of_range.add(id);
      continue;
    }
    bool repeated = false;
    for (int i = 0; i < m && !repeated; ++i)
      for (int j = i + 1; j < m && !repeated; ++j) repeated = v[i] == v[j];
    if (repeated) {
      report.repeated_nodes.add(id);
      continue;
    }
    const Shape s = element_shape(mesh, b.type, v, report.planar);
    if (s == Shape::Inverted) report.inverted.add(id);
    if (s == Shape::Degenerate) report.degenerate.add(id);
  }
}

template <class Id>
void append(Findings<Id>& to, const Findings<Id>& from) {
  to.count += from.count;
  for (const Id& id : from.first)
    if (to.first.size() < kFindingsListed) to.first.push_back(id);
}

// Each block in chunks on `threads` threads, each chunk's findings kept
// apart and appended in the chunks' order: the counts and the first
// offenders in mesh order are those of one pass, for any thread count.
void check_elements(const Mesh& mesh, Validation& report, int threads = 1) {
  constexpr std::size_t kMinPerThread = 16384;
  for (ElementType t : kAllElementTypes) {
    const ElementBlock& b = mesh.block(t);
    const std::size_t workers = std::max<std::size_t>(
        1, std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), b.size() / kMinPerThread));
    std::vector<Validation> parts(workers);
    for (Validation& part : parts) part.planar = report.planar;
    parallel_chunks(b.size(), static_cast<int>(workers), kMinPerThread,
                    [&](std::size_t begin, std::size_t end, int w) {
                      check_block_elements(mesh, b, begin, end, parts[static_cast<std::size_t>(w)]);
                    });
    for (const Validation& part : parts) {
      append(report.out_of_range, part.out_of_range);
      append(report.repeated_nodes, part.repeated_nodes);
      append(report.inverted, part.inverted);
      append(report.degenerate, part.degenerate);
    }
  }
}

using Key = std::array<Index, 4>;

// Sorted nodes, kNoIndex-padded at the end, so that one face has one key
// whatever its orientation.
Key sorted_key(const Index* v, int n) {
  Key k{kNoIndex, kNoIndex, kNoIndex, kNoIndex};
  std::copy(v, v + n, k.begin());
  for (int i = 1; i < n; ++i)
    for (int j = i; j > 0 && k[j - 1] > k[j]; --j) std::swap(k[j - 1], k[j]);
  return k;
}

FaceNodes face_nodes(const Faces& faces, Index f) {
  FaceNodes out{kNoIndex, kNoIndex, kNoIndex, kNoIndex};
  std::copy(faces.nodes(f), faces.nodes(f) + faces.node_count(f), out.begin());
  return out;
}

// Conformity of the top-dimension elements against their boundary elements
// (one dimension lower).
void check_conformity(const Mesh& mesh, const ElementSet& top, const Faces& faces, Validation& report) {
  for (Index f = 0; f < faces.size(); ++f)
    if (faces.faces2elems.row_size(f) > 2) report.nonmanifold_faces.add(face_nodes(faces, f));

  const std::vector<ElementType> boundary_types =
      top.dimension() == 3 ? std::vector<ElementType>{ElementType::Triangle, ElementType::Quadrilateral}
                           : std::vector<ElementType>{ElementType::Edge};
  std::vector<Key> boundary_keys;
  for (ElementType t : boundary_types) {
    const ElementBlock& b = mesh.block(t);
    for (std::size_t e = 0; e < b.size(); ++e) boundary_keys.push_back(sorted_key(b.element(e), b.stride()));
  }
  std::vector<Key> face_keys(static_cast<std::size_t>(faces.size()));
  for (Index f = 0; f < faces.size(); ++f) face_keys[f] = sorted_key(faces.nodes(f), faces.node_count(f));
  // unique_faces numbers faces by sorted key already; keep the sort as a
  // guarantee that does not lean on that.
  std::vector<Key> sorted_faces = face_keys;
  std::sort(sorted_faces.begin(), sorted_faces.end());
  std::sort(boundary_keys.begin(), boundary_keys.end());

  for (Index f = 0; f < faces.size(); ++f)
    if (faces.is_boundary(f) && !std::binary_search(boundary_keys.begin(), boundary_keys.end(), face_keys[f]))
      report.unreferenced_boundary_faces.add(face_nodes(faces, f));

  // Quad boundary faces covered by boundary triangles on three of their corners.
  if (faces.stride == 4) {
    std::vector<Key> boundary_triangles;
    for (Index f = 0; f < faces.size(); ++f)
      if (faces.is_boundary(f) && faces.node_count(f) == 3) boundary_triangles.push_back(face_keys[f]);
    std::sort(boundary_triangles.begin(), boundary_triangles.end());
    for (Index f = 0; f < faces.size(); ++f) {
      if (!faces.is_boundary(f) || faces.node_count(f) != 4) continue;
      const Index* q = faces.nodes(f);
      for (int left_out = 0; left_out < 4; ++left_out) {
        Index corner[3];
        for (int j = 0, c = 0; j < 4; ++j)
          if (j != left_out) corner[c++] = q[j];
        if (std::binary_search(boundary_triangles.begin(), boundary_triangles.end(), sorted_key(corner, 3))) {
          report.nonconforming_faces.add(face_nodes(faces, f));
          break;
        }
      }
    }
  }
  for (ElementType t : boundary_types) {
    const ElementBlock& b = mesh.block(t);
    for (std::size_t e = 0; e < b.size(); ++e)
      if (!std::binary_search(sorted_faces.begin(), sorted_faces.end(), sorted_key(b.element(e), b.stride())))
        report.detached_boundary_elements.add(ElementId{t, static_cast<Index>(e)});
  }
}

// Union-find over the few faces around one node.
Index find_root(std::vector<Index>& parent, Index i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// Non-manifold edges and vertices of a surface given as triangles and quads.
// `closed`: the surface bounds a volume, so a border edge (one face) is also
// non-manifold.
void check_surface(const ElementSet& surface, Index node_count, bool closed, Validation& report) {
  if (surface.empty()) return;
  const Edges edges = unique_edges(surface, node_count);
  for (Index e = 0; e < edges.size(); ++e) {
    const Index uses = edges.edges2elems.row_size(e);
    if (uses > 2 || (closed && uses != 2))
      report.nonmanifold_edges.add(EdgeNodes{edges.ev2v[2 * e], edges.ev2v[2 * e + 1]});
  }
  const Csr n2f = nodes2elements(surface, node_count);
  const Csr n2edges = invert_adjacency(edges.ev2v, 2, node_count);
  std::vector<Index> parent;
  for (Index v = 0; v < node_count; ++v) {
    const auto around = n2f.row(v);
    if (around.size() < 2) continue;
    parent.resize(around.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto local = [&](Index f) { return static_cast<Index>(std::lower_bound(around.begin(), around.end(), f) - around.begin()); };
    // Faces are one fan when they are joined through the manifold edges at v.
    for (Index e : n2edges.row(v)) {
      const auto pair = edges.edges2elems.row(e);
      if (pair.size() != 2) continue;
      const Index a = find_root(parent, local(pair[0])), b = find_root(parent, local(pair[1]));
      if (a != b) parent[a] = b;
    }
    Index fans = 0;
    for (Index i = 0; i < static_cast<Index>(parent.size()); ++i) fans += find_root(parent, i) == i;
    if (fans > 1) report.nonmanifold_vertices.add(v);
  }
}

// The boundary of a planar mesh is curves: more than two boundary sides at
// a node is a non-manifold vertex.
void check_boundary_curves(const Faces& sides, Index node_count, Validation& report) {
  std::vector<Index> degree(static_cast<std::size_t>(node_count), 0);
  for (Index f : sides.boundary_faces())
    for (int j = 0; j < 2; ++j) ++degree[sides.nodes(f)[j]];
  for (Index v = 0; v < node_count; ++v)
    if (degree[v] > 2) report.nonmanifold_vertices.add(v);
}

}  // namespace

bool Validation::valid() const {
  return out_of_range.empty() && repeated_nodes.empty() && inverted.empty() && degenerate.empty() &&
         nonmanifold_faces.empty() && nonconforming_faces.empty() && detached_boundary_elements.empty() && nonmanifold_edges.empty() &&
         nonmanifold_vertices.empty();
}

Validation validate_elements(const Mesh& mesh, int threads) {
  Validation report;
  report.planar = mesh.dimension == 2;
  check_elements(mesh, report, threads);
  return report;
}

Validation validate(const Mesh& mesh) {
  Validation report;
  report.planar = mesh.dimension == 2;
  check_elements(mesh, report);
  if (!report.out_of_range.empty()) return report;

  const Index n = static_cast<Index>(mesh.node_count());
  const int top = mesh.top_dimension();
  if (top == 3) {
    const ElementSet volumes = volume_elements(mesh);
    const Faces faces = unique_faces(volumes, n);
    check_conformity(mesh, volumes, faces, report);
    // The boundary surface, as triangles and quads of its own.
    std::vector<Index> tris, quads;
    for (Index f : faces.boundary_faces()) {
      std::vector<Index>& into = faces.node_count(f) == 3 ? tris : quads;
      into.insert(into.end(), faces.nodes(f), faces.nodes(f) + faces.node_count(f));
    }
    ElementSet boundary;
    boundary.add(ElementType::Triangle, tris);
    boundary.add(ElementType::Quadrilateral, quads);
    check_surface(boundary, n, /*closed=*/true, report);
  } else if (top == 2 && report.planar) {
    const ElementSet cells = surface_elements(mesh);
    const Faces sides = unique_faces(cells, n);
    check_conformity(mesh, cells, sides, report);
    check_boundary_curves(sides, n, report);
  } else if (top == 2) {
    check_surface(surface_elements(mesh), n, /*closed=*/false, report);
  }
  return report;
}

}  // namespace pam
