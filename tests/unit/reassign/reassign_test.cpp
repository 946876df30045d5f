#include "reassign/reassign.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <future>
#include <optional>

#include "core/error.h"
#include "geom/vec3.h"
#include "mesh/generated_meshes_test_support.h"

namespace pam {
namespace {

// A 3 x 3 x 3 box as the design model (coarse geometry mesh, refs as
// generated_meshes_test_support.h gives them), optionally stretched along x.
DesignModel box_model(double stretch_x, const std::string& name) {
  Mesh g = test::tet_grid(2, 2, 2, {.h = 1.5});
  for (std::size_t n = 0; n < g.node_count(); ++n) g.coords[3 * n] *= stretch_x;
  return DesignModel::from_mesh(std::move(g), name);
}

// The box stretched and its x+ side pushed out further at the top: a
// non-affine change.
DesignModel warped_box_model() {
  Mesh g = test::tet_grid(2, 2, 2, {.h = 1.5});
  for (std::size_t n = 0; n < g.node_count(); ++n) g.coords[3 * n] *= 1.0 + 0.2 * g.coords[3 * n + 2];
  return DesignModel::from_mesh(std::move(g), "warped.mesh");
}

// The analysis mesh: finer, the same refs, slightly shaken inside so that
// the interior is not a lattice the placement could get right by accident.
Mesh analysis_mesh() {
  Mesh m = test::tet_grid(3, 3, 3, {.h = 1.0});
  for (std::size_t n = 0; n < m.node_count(); ++n) {
    double* p = m.point(static_cast<Index>(n));
    bool inside = true;
    for (int k = 0; k < 3; ++k) inside = inside && p[k] > 0.5 && p[k] < 2.5;
    if (inside) {
      p[0] += 0.11;
      p[1] -= 0.07;
      p[2] += 0.05;
    }
  }
  return m;
}

double max_distance_to_stretch(const Mesh& old_mesh, const Mesh& copy, double stretch_x) {
  double worst = 0;
  for (std::size_t n = 0; n < old_mesh.node_count(); ++n) {
    const double* a = old_mesh.point(static_cast<Index>(n));
    const double* b = copy.point(static_cast<Index>(n));
    worst = std::max(worst, distance(Vec3{a[0] * stretch_x, a[1], a[2]}, Vec3{b[0], b[1], b[2]}));
  }
  return worst;
}

TEST(ReassignMesh, AMapThatTurnsTheMeshInsideOutIsRefused) {
  // The box mirrored in x under the same ids: face x- of the new model lies
  // where x+ was, as when a map swaps a symmetric pair. Every tet of the copy
  // would be inverted; reassign refuses, naming the map.
  Mesh mirrored = test::tet_grid(2, 2, 2, {.h = 1.5});
  for (std::size_t n = 0; n < mirrored.node_count(); ++n) mirrored.coords[3 * n] = 3.0 - mirrored.coords[3 * n];
  mirrored.block(ElementType::Tetrahedron).clear();  // a geometry mesh: its surface is what counts
  ElementBlock& tris = mirrored.block(ElementType::Triangle);
  for (std::size_t e = 0; e < tris.size(); ++e) std::swap(tris.element(e)[1], tris.element(e)[2]);
  const DesignModel old_design = box_model(1.0, "old.mesh");
  const DesignModel new_design = DesignModel::from_mesh(std::move(mirrored), "mirrored.mesh");
  const MeshModel old_model(old_design), new_model(new_design);
  ReassignOptions options;
  options.map_path = "swapped.map.json";
  try {
    reassign_mesh(analysis_mesh(), old_model, new_model, DesignIdMap{}, options, nullptr);
    ADD_FAILURE() << "a mirrored copy was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_EQ(e.path(), "swapped.map.json");
    EXPECT_NE(e.why().find("162 of 162 elements of the copy are inverted"), std::string::npos) << e.why();
  }
}

TEST(ReassignMesh, OntoItsOwnModelMovesNothing) {
  const DesignModel design = box_model(1.0, "box.mesh");
  const MeshModel model(design);
  const Mesh old_mesh = analysis_mesh();
  for (InteriorMethod m : {InteriorMethod::Background, InteriorMethod::Harmonic, InteriorMethod::Keep}) {
    ReassignReport report;
    const Mesh copy = reassign_mesh(old_mesh, model, model, DesignIdMap{}, {.interior = m}, &report);
    EXPECT_LE(report.max_displacement, 1e-12 * design.diagonal()) << interior_method_name(m);
    EXPECT_EQ(report.validation.inverted.count, 0u);
  }
}

TEST(ReassignMesh, AnAffineStretchIsReproducedByTheBackgroundMeshes) {
  const DesignModel old_design = box_model(1.0, "old.mesh");
  const DesignModel new_design = box_model(2.0, "new.mesh");
  const MeshModel old_model(old_design), new_model(new_design);
  const Mesh old_mesh = analysis_mesh();
  ReassignReport report;
  const Mesh copy = reassign_mesh(old_mesh, old_model, new_model, DesignIdMap{}, {}, &report);
  EXPECT_LE(max_distance_to_stretch(old_mesh, copy, 2.0), 1e-12);
  EXPECT_EQ(report.nodes_by_method[static_cast<int>(PlacementMethod::Vertex)], 8u);
  EXPECT_EQ(report.nodes_by_method[static_cast<int>(PlacementMethod::ArcLength)], 12u * 2u);
  EXPECT_EQ(report.nodes_by_method[static_cast<int>(PlacementMethod::FaceBackground)], 6u * 4u);
  EXPECT_EQ(report.nodes_by_method[static_cast<int>(PlacementMethod::VolumeBackground)], 8u);
  EXPECT_EQ(report.faces_background, 6u);
  ASSERT_TRUE(report.built_background.has_value());
  EXPECT_EQ(report.built_background->placements.size(), 8u);
}

TEST(ReassignMesh, KeepsConnectivityRefsAndPutsBoundaryNodesOnTheNewGeometry) {
  // A non-affine change: the new box is stretched and its x+ side pushed out
  // further at the top, so nodes must land on the new faces, not on an
  // affine image.
  const DesignModel new_design = warped_box_model();
  const DesignModel old_design = box_model(1.0, "old.mesh");
  const MeshModel old_model(old_design), new_model(new_design);
  const Mesh old_mesh = analysis_mesh();
  for (InteriorMethod m : {InteriorMethod::Background, InteriorMethod::Harmonic, InteriorMethod::Keep}) {
    ReassignReport report;
    const Mesh copy = reassign_mesh(old_mesh, old_model, new_model, DesignIdMap{}, {.interior = m}, &report);
    for (std::size_t t = 0; t < kElementTypeCount; ++t) {
      EXPECT_EQ(copy.blocks[t].nodes, old_mesh.blocks[t].nodes);
      EXPECT_EQ(copy.blocks[t].refs, old_mesh.blocks[t].refs);
    }
    EXPECT_EQ(copy.node_refs, old_mesh.node_refs);
    for (std::size_t n = 0; n < copy.node_count(); ++n) {
      const EntityKey e = report.node_entities[n];
      if (e.dim == 3) continue;
      const double* p = copy.point(static_cast<Index>(n));
      EXPECT_LE(new_model.project(e, {p[0], p[1], p[2]}).distance, 1e-12 * new_design.diagonal())
          << "node " << n << " on " << entity_name(e);
    }
    if (m != InteriorMethod::Keep) {
      EXPECT_EQ(report.validation.inverted.count, 0u) << interior_method_name(m);
    }
  }
}

// The box with its top bulged up by `bulge` sin(pi x / 3): a curved face
// (z = 3 + bulge sin(pi x / 3)) and two curved top edges, tessellated as a
// tet grid of `cells` cubes a side; the nodes are on the surface, the facets
// its chords.
DesignModel bulged_box_model(double bulge, int cells, const std::string& name) {
  Mesh g = test::tet_grid(cells, cells, cells, {.h = 3.0 / cells});
  for (std::size_t n = 0; n < g.node_count(); ++n) {
    double* p = g.point(static_cast<Index>(n));
    p[2] += bulge * std::sin(M_PI * p[0] / 3.0) * p[2] / 3.0;
  }
  return DesignModel::from_mesh(std::move(g), name);
}

TEST(ReassignMesh, AnUnchangedCurvedFaceTessellatedAgainKeepsItsNodes) {
  // The changed part's design model tessellates the unchanged surface with
  // other facets (3 cubes a side against 2): the nodes stay bit for bit,
  // though the new chords lie up to 0.04 from the old ones there. With the
  // same surface bulged twice as far, the top's nodes move onto it.
  const DesignModel old_design = bulged_box_model(0.3, 2, "old.mesh");
  const DesignModel again_design = bulged_box_model(0.3, 3, "again.mesh");
  const DesignModel changed_design = bulged_box_model(0.6, 3, "changed.mesh");
  const MeshModel old_model(old_design), again_model(again_design), changed_model(changed_design);
  Mesh old_mesh = test::tet_grid(3, 3, 3, {.h = 1.0});
  for (std::size_t n = 0; n < old_mesh.node_count(); ++n) {
    double* p = old_mesh.point(static_cast<Index>(n));
    p[2] += 0.3 * std::sin(M_PI * p[0] / 3.0) * p[2] / 3.0;
  }
  ReassignReport report;
  const Mesh copy = reassign_mesh(old_mesh, old_model, again_model, DesignIdMap{}, {}, &report);
  EXPECT_EQ(copy.coords, old_mesh.coords);
  EXPECT_EQ(report.max_displacement, 0.0);
  EXPECT_EQ(report.nodes_moved, 0u);
  EXPECT_EQ(report.elements_touched, 0u);
  const Mesh moved = reassign_mesh(old_mesh, old_model, changed_model, DesignIdMap{}, {}, &report);
  std::size_t top_moved = 0;
  for (std::size_t n = 0; n < old_mesh.node_count(); ++n) {
    const double* a = old_mesh.point(static_cast<Index>(n));
    const double* b = moved.point(static_cast<Index>(n));
    if (a[2] > 3.0 + 1e-9 && std::abs(b[2] - a[2]) > 0.1) ++top_moved;
  }
  EXPECT_EQ(top_moved, 2u * 4u);  // the nodes at x = 1 and 2 on the top's four rows
  // The report counts every node that moved (the top's and the interior
  // ones the background moved with them) and the tets on them.
  std::size_t any_moved = 0;
  for (std::size_t i = 0; i < moved.coords.size(); i += 3)
    if (moved.coords[i] != old_mesh.coords[i] || moved.coords[i + 1] != old_mesh.coords[i + 1] ||
        moved.coords[i + 2] != old_mesh.coords[i + 2])
      ++any_moved;
  EXPECT_EQ(report.nodes_moved, any_moved);
  EXPECT_GE(report.nodes_moved, top_moved);
  EXPECT_GT(report.elements_touched, 0u);
  EXPECT_LT(report.elements_touched, old_mesh.block(ElementType::Tetrahedron).size());
}

// A bar 12 long, its x+ end pushed out by 0.1 (the geometry's x scaled by
// 12.1 / 12; the analysis mesh 12 x 2 x 2 unit cells).
struct LongBar {
  DesignModel old_design = scaled_bar(1.0, "bar.mesh");
  DesignModel new_design = scaled_bar(12.1 / 12.0, "longer.mesh");
  MeshModel old_model{old_design}, new_model{new_design};
  Mesh old_mesh = test::tet_grid(12, 2, 2, {.h = 1.0});
  static DesignModel scaled_bar(double sx, const std::string& name) {
    Mesh g = test::tet_grid(6, 1, 1, {.h = 2.0});
    for (std::size_t n = 0; n < g.node_count(); ++n) g.coords[3 * n] *= sx;
    return DesignModel::from_mesh(std::move(g), name);
  }
  // Nodes off the bar's twelve edges with x <= 6 that moved.
  std::size_t far_nodes_moved(const Mesh& copy) const {
    std::size_t moved = 0;
    for (std::size_t n = 0; n < old_mesh.node_count(); ++n) {
      const double* a = old_mesh.point(static_cast<Index>(n));
      const int on_sides = (a[1] == 0 || a[1] == 2) + (a[2] == 0 || a[2] == 2);
      if (a[0] > 6 || on_sides == 2) continue;
      const double* b = copy.point(static_cast<Index>(n));
      if (a[0] != b[0] || a[1] != b[1] || a[2] != b[2]) ++moved;
    }
    return moved;
  }
};

TEST(ReassignMesh, WithAReachNodesFarFromTheChangeKeepTheirPlace) {
  // The paper's whole-entity backgrounds stretch the bar affinely: every
  // node with x > 0 moves. With a reach of 20 (2 from the end face, whose
  // nodes move by 0.1; 20 x 0.05 = 1 from an edge node halfway, which the
  // arc length moves by 0.05), the nodes off the edges with x <= 6 stay bit
  // for bit, and those next to the end still follow it.
  const LongBar bar;
  ReassignReport whole, local;
  const Mesh stretched = reassign_mesh(bar.old_mesh, bar.old_model, bar.new_model, DesignIdMap{}, {}, &whole);
  EXPECT_GT(bar.far_nodes_moved(stretched), 20u);
  EXPECT_LE(max_distance_to_stretch(bar.old_mesh, stretched, 12.1 / 12.0), 1e-12);
  const Mesh copy = reassign_mesh(bar.old_mesh, bar.old_model, bar.new_model, DesignIdMap{}, {.reach = 20}, &local);
  EXPECT_EQ(bar.far_nodes_moved(copy), 0u);
  EXPECT_EQ(local.validation.inverted.count, 0u);
  EXPECT_LT(local.nodes_moved, whole.nodes_moved);
  EXPECT_GT(local.face_nodes_beyond_reach, 0u);
  EXPECT_GT(local.interior_nodes_beyond_reach, 0u);
  // The interior node one cell from the end face moved along with it, by
  // less than the end did.
  for (std::size_t n = 0; n < bar.old_mesh.node_count(); ++n) {
    const double* a = bar.old_mesh.point(static_cast<Index>(n));
    if (a[0] != 11 || a[1] != 1 || a[2] != 1) continue;
    const double dx = copy.point(static_cast<Index>(n))[0] - a[0];
    EXPECT_GT(dx, 0.0);
    EXPECT_LT(dx, 0.1);
  }
  // A reach long enough for every node is the whole-entity placement.
  ReassignReport far;
  const Mesh same = reassign_mesh(bar.old_mesh, bar.old_model, bar.new_model, DesignIdMap{}, {.reach = 1e6}, &far);
  EXPECT_EQ(same.coords, stretched.coords);
  // On two threads (where a change that moves 90% of the edge nodes has its
  // whole-volume background built while the faces are placed) the copies
  // are those of one thread.
  ReassignReport ahead;
  const Mesh threaded =
      reassign_mesh(bar.old_mesh, bar.old_model, bar.new_model, DesignIdMap{}, {.threads = 2, .reach = 1e6}, &ahead);
  EXPECT_EQ(threaded.coords, stretched.coords);
  ASSERT_TRUE(ahead.built_background.has_value());
  const Mesh local_threaded =
      reassign_mesh(bar.old_mesh, bar.old_model, bar.new_model, DesignIdMap{}, {.threads = 2, .reach = 20}, nullptr);
  EXPECT_EQ(local_threaded.coords, copy.coords);
}

TEST(ReassignMesh, AGivenBackgroundGivesTheSameCopy) {
  const DesignModel old_design = box_model(1.0, "old.mesh");
  const DesignModel new_design = box_model(1.7, "new.mesh");
  const MeshModel old_model(old_design), new_model(new_design);
  const Mesh old_mesh = analysis_mesh();
  ReassignReport built;
  const Mesh first = reassign_mesh(old_mesh, old_model, new_model, DesignIdMap{}, {}, &built);
  ASSERT_TRUE(built.built_background);
  ReassignReport reused;
  const Mesh second =
      reassign_mesh(old_mesh, old_model, new_model, DesignIdMap{}, {.background = &*built.built_background}, &reused);
  EXPECT_EQ(first.coords, second.coords);
  EXPECT_FALSE(reused.built_background);

  VolumeBackground wrong = *built.built_background;
  wrong.placements.pop_back();
  EXPECT_THROW(reassign_mesh(old_mesh, old_model, new_model, DesignIdMap{}, {.background = &wrong}, nullptr), Error);
}

// With more than one thread the volume background is built on its own
// thread while the boundary is placed, from the nodes the classification
// says will be placed (placement_context.h); with one, in turn. Same copy,
// same background.
TEST(ReassignMesh, TheBackgroundBuiltAheadIsTheOneBuiltInTurn) {
  const DesignModel new_design = warped_box_model();
  const DesignModel old_design = box_model(1.0, "old.mesh");
  const MeshModel old_model(old_design), new_model(new_design);
  const Mesh old_mesh = analysis_mesh();
  ReassignReport in_turn;
  const Mesh serial = reassign_mesh(old_mesh, old_model, new_model, DesignIdMap{}, {.threads = 1}, &in_turn);
  ASSERT_TRUE(in_turn.built_background);
  for (int threads : {2, 3}) {
    ReassignReport ahead;
    const Mesh copy = reassign_mesh(old_mesh, old_model, new_model, DesignIdMap{}, {.threads = threads}, &ahead);
    EXPECT_EQ(copy.coords, serial.coords) << threads << " threads";
    ASSERT_TRUE(ahead.built_background);
    EXPECT_EQ(ahead.built_background->tets, in_turn.built_background->tets);
    ASSERT_EQ(ahead.built_background->placements.size(), in_turn.built_background->placements.size());
    for (std::size_t k = 0; k < ahead.built_background->placements.size(); ++k) {
      EXPECT_EQ(ahead.built_background->placements[k].of, in_turn.built_background->placements[k].of);
      EXPECT_EQ(ahead.built_background->placements[k].weights, in_turn.built_background->placements[k].weights);
    }
  }
}

// Started from the old mesh alone (the tool does it while the models load),
// the background is taken when its predicted split holds; a background built
// for another split is ignored and the right one built in turn.
TEST(ReassignMesh, ABackgroundStartedFromTheMeshAloneIsTakenOnlyWhenItFits) {
  const DesignModel old_design = box_model(1.0, "old.mesh");
  const DesignModel new_design = box_model(1.7, "new.mesh");
  const MeshModel old_model(old_design), new_model(new_design);
  const Mesh old_mesh = analysis_mesh();
  ReassignReport in_turn;
  const Mesh serial = reassign_mesh(old_mesh, old_model, new_model, DesignIdMap{}, {.threads = 1}, &in_turn);

  ReassignOptions options{.threads = 2};
  EXPECT_FALSE(start_background_ahead(old_mesh, {.threads = 1}));
  EXPECT_FALSE(start_background_ahead(old_mesh, {.interior = InteriorMethod::Harmonic, .threads = 2}));
  std::optional<BackgroundAhead> ahead = start_background_ahead(old_mesh, options);
  ASSERT_TRUE(ahead);
  EXPECT_EQ(ahead->split.interior.size(), 8u);
  options.ahead = &*ahead;
  ReassignReport taken;
  EXPECT_EQ(reassign_mesh(old_mesh, old_model, new_model, DesignIdMap{}, options, &taken).coords, serial.coords);
  EXPECT_FALSE(ahead->built.valid());  // moved from
  ASSERT_TRUE(taken.built_background);
  EXPECT_EQ(taken.built_background->tets, in_turn.built_background->tets);

  // A wrong prediction: one interior node counted as boundary.
  BackgroundAhead wrong;
  wrong.split = start_background_ahead(old_mesh, {.threads = 2})->split;
  wrong.split.boundary.push_back(wrong.split.interior.back());
  wrong.split.interior.pop_back();
  std::sort(wrong.split.boundary.begin(), wrong.split.boundary.end());
  wrong.built = std::async(std::launch::deferred, [&] {
    return volume_background(old_mesh.coords, wrong.split.boundary, wrong.split.interior);
  });
  ReassignReport rebuilt;
  const Mesh copy = reassign_mesh(old_mesh, old_model, new_model, DesignIdMap{}, {.threads = 2, .ahead = &wrong}, &rebuilt);
  EXPECT_EQ(copy.coords, serial.coords);
  ASSERT_TRUE(rebuilt.built_background);
  EXPECT_EQ(rebuilt.built_background->placements.size(), 8u);
}

TEST(ReassignMesh, AMeshOnEntitiesTheModelLacksIsBadInput) {
  const DesignModel design = box_model(1.0, "box.mesh");
  const MeshModel model(design);
  Mesh old_mesh = analysis_mesh();
  old_mesh.block(ElementType::Triangle).refs[0] = 99;
  try {
    reassign_mesh(old_mesh, model, model, DesignIdMap{}, {.mesh_path = "old.mesh"}, nullptr);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_EQ(e.path(), "old.mesh");
    EXPECT_NE(e.why().find("face 99"), std::string::npos) << e.why();
  }
}

TEST(ReassignMesh, AnEntityWithoutCounterpartInTheNewModelIsBadInput) {
  const DesignModel old_design = box_model(1.0, "old.mesh");
  const DesignModel new_design = box_model(1.0, "new.mesh");
  const MeshModel old_model(old_design), new_model(new_design);
  DesignIdMap map;
  map.identity = false;
  map.path = "m.map.json";
  for (int d = 0; d < 4; ++d)
    for (int id : old_design.ids(d)) map.old_to_new[static_cast<std::size_t>(d)][id] = id;
  map.old_to_new[2][3] = 42;  // face 3 -> a face the new model lacks
  EXPECT_THROW(reassign_mesh(analysis_mesh(), old_model, new_model, map, {}, nullptr), Error);
}

TEST(ReassignMesh, NamesOfMethods) {
  EXPECT_EQ(interior_method_from_name("harmonic"), InteriorMethod::Harmonic);
  EXPECT_FALSE(interior_method_from_name("magic"));
  EXPECT_STREQ(placement_method_name(PlacementMethod::ArcLength), "arc_length");
}

}  // namespace
}  // namespace pam
