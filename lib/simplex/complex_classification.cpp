#include "simplex/complex_classification.h"

#include <algorithm>
#include <cstdint>

namespace pam::simplex {

namespace {

// One ref seen at a node, and whether another was seen too.
struct RefSeen {
  Ref ref = 0;
  std::uint8_t count = 0;  // 0, 1, or 2 for "two or more"
  bool differ = false;
  void see(Ref r) {
    if (count && r != ref) differ = true;
    ref = r;
    count = static_cast<std::uint8_t>(std::min(count + 1, 2));
  }
};

// Segments at a node: how many (up to 3) and whether their refs differ.
struct SegmentsSeen {
  Ref ref = 0;
  std::uint8_t count = 0;
  bool differ = false;
  void see(Ref r) {
    if (count && r != ref) differ = true;
    ref = r;
    count = static_cast<std::uint8_t>(std::min(count + 1, 3));
  }
};

EntityKey classified(const SegmentsSeen& segments, const RefSeen& faces, const RefSeen* volumes) {
  if (segments.count) return segments.count == 2 && !segments.differ ? EntityKey{1, segments.ref} : EntityKey{0, 0};
  if (faces.count) return faces.differ ? EntityKey{-1, 0} : EntityKey{2, faces.ref};
  if (volumes && volumes->count && !volumes->differ) return {3, volumes->ref};
  return {-1, 0};
}

}  // namespace

std::vector<EntityKey> classify_complex_nodes(const TetComplex& c) {
  const std::size_t n = static_cast<std::size_t>(c.node_count());
  std::vector<SegmentsSeen> segments(n);
  std::vector<RefSeen> faces(n), volumes(n);
  for (const ConstrainedEdge& e : c.edges)
    if (e.alive)
      for (Index v : e.nodes) segments[static_cast<std::size_t>(v)].see(e.ref);
  for (const SurfaceTriangle& t : c.triangles)
    if (t.alive)
      for (Index v : t.nodes) faces[static_cast<std::size_t>(v)].see(t.ref);
  for (Index t = 0; t < c.tet_slots(); ++t)
    if (c.alive(t))
      for (int k = 0; k < 4; ++k) volumes[static_cast<std::size_t>(c.tet(t)[k])].see(c.tet_refs[t]);
  std::vector<EntityKey> on(n, EntityKey{-1, 0});
  for (std::size_t i = 0; i < n; ++i)
    if (c.node_alive(static_cast<Index>(i)) && volumes[i].count) on[i] = classified(segments[i], faces[i], &volumes[i]);
  return on;
}

std::vector<EntityKey> classify_complex_nodes(const TriComplex& c) {
  const std::size_t n = static_cast<std::size_t>(c.node_count());
  std::vector<SegmentsSeen> segments(n);
  std::vector<RefSeen> faces(n);
  for (const TriSegment& s : c.segments())
    if (s.alive)
      for (Index v : s.nodes) segments[static_cast<std::size_t>(v)].see(s.ref);
  for (Index t = 0; t < c.slots(); ++t)
    if (c.alive(t))
      for (Index v : c.tri(t).nodes) faces[static_cast<std::size_t>(v)].see(c.tri(t).ref);
  std::vector<EntityKey> on(n, EntityKey{-1, 0});
  for (std::size_t i = 0; i < n; ++i)
    if (c.node_alive(static_cast<Index>(i)) && faces[i].count) on[i] = classified(segments[i], faces[i], nullptr);
  return on;
}

}  // namespace pam::simplex
