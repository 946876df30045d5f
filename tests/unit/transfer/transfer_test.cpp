#include "transfer/transfer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "lineage/compose.h"
#include "mesh/generated_meshes_test_support.h"
#include "refine/refine_tets.h"
#include "simplex/simplex_test_support.h"
#include "transfer/node_mixes.h"

namespace pam::transfer {
namespace {

double linear(const double* p) { return 0.7 * p[0] - 1.3 * p[1] + 2.1 * p[2] + 5.0; }

DataArray linear_field(const Mesh& m) {
  DataArray a;
  a.name = "u";
  for (std::size_t n = 0; n < m.node_count(); ++n) a.values.push_back(linear(m.point(static_cast<Index>(n))));
  return a;
}

// The booster pipeline in small: the model stretched (every node moved),
// refined, its lineage composed; the old mesh's linear field carried over.
struct Chain {
  Mesh original, moved;
  refine::RefineResult refined;
  lineage::Lineage all;
  Chain() {
    original = test::displaced_box(3, 0.2, 2);
    moved = original;
    for (std::size_t k = 0; k < moved.coords.size(); k += 3) moved.coords[k] *= 1.5;
    refine::RefineOptions o;
    o.radius_edge = 1.2;
    refined = refine::refine_tets(moved, nullptr, o);
    all = lineage::compose(lineage::same_connectivity("reassign", original, moved),
                           lineage::with_insertions("refine", moved, refined.mesh, refined.insertions,
                                                    refined.element_source));
  }
};

TEST(TransferFields, ALinearFieldThroughTheLineageIsItsValueAtEachNodesMaterialPoint) {
  const Chain c;
  ASSERT_GT(c.refined.insertions.size(), 0u);
  const TransferResult r = transfer_fields(c.original, c.refined.mesh, &c.all, {linear_field(c.original)}, {}, {});
  ASSERT_EQ(r.fields.size(), 1u);
  const DataArray& u = r.fields[0].field;
  ASSERT_EQ(u.values.size(), c.refined.mesh.node_count());
  EXPECT_EQ(r.lineage.copied, static_cast<std::int64_t>(c.original.node_count()));
  EXPECT_EQ(r.lineage.interpolated, static_cast<std::int64_t>(c.refined.insertions.size()));
  // A moved node keeps its old value exactly; an inserted node is the
  // linear field at its point in the old mesh: the stretch undone (x / 1.5),
  // since refine placed it by barycentric coordinates of a stretched tet.
  std::size_t next = 0, at_insertion_point = 0;
  for (Index n = 0; n < static_cast<Index>(u.values.size()); ++n) {
    const double* p = c.refined.mesh.point(n);
    if (c.all.node_fate[static_cast<std::size_t>(n)] != lineage::NodeFate::Inserted) {
      EXPECT_EQ(u.values[static_cast<std::size_t>(n)], linear(c.original.point(c.all.node_source[static_cast<std::size_t>(n)])));
      continue;
    }
    const lineage::InsertedNode& in = c.all.inserted[next++];
    double material[3] = {0, 0, 0};
    for (std::size_t k = 0; k < in.from.size(); ++k)
      for (int d = 0; d < 3; ++d) material[d] += in.weights[k] * c.original.point(in.from[k])[d];
    const double want = linear(material);
    EXPECT_NEAR(u.values[static_cast<std::size_t>(n)], want, 1e-12 * std::abs(want)) << n;
    // Where refine inserted it, the stretch undone: the same point, except
    // for a node refine moved after inserting it (its sliver and floor
    // moves), which the lineage does not follow (docs/transfer.md).
    const double unstretched[3] = {p[0] / 1.5, p[1], p[2]};
    if (std::abs(u.values[static_cast<std::size_t>(n)] - linear(unstretched)) <= 1e-9) ++at_insertion_point;
  }
  EXPECT_GT(at_insertion_point, c.refined.insertions.size() / 2);
}

TEST(TransferFields, ProbeReproducesALinearFieldEvenOutsideTheOldMesh) {
  const Mesh old_mesh = test::displaced_box(3, 0.2, 5);
  Mesh new_mesh = test::tet_grid(4, 4, 4);
  for (double& x : new_mesh.coords) x = x * 0.8 - 0.1;  // [-0.1, 3.1]: some nodes outside
  TransferOptions o;
  o.threads = 1;
  const TransferResult one = transfer_fields(old_mesh, new_mesh, nullptr, {linear_field(old_mesh)}, {}, o);
  o.threads = 3;
  const TransferResult three = transfer_fields(old_mesh, new_mesh, nullptr, {linear_field(old_mesh)}, {}, o);
  EXPECT_GT(one.probe.extrapolated, 0);
  EXPECT_GT(one.probe.inside, 0);
  EXPECT_EQ(one.probe.inside + one.probe.extrapolated, static_cast<std::int64_t>(new_mesh.node_count()));
  EXPECT_EQ(one.fields[0].field.values, three.fields[0].field.values);
  for (Index n = 0; n < static_cast<Index>(new_mesh.node_count()); ++n) {
    const double want = linear(new_mesh.point(n));
    EXPECT_NEAR(one.fields[0].field.values[static_cast<std::size_t>(n)], want, 1e-12 * std::abs(want)) << n;
  }
}

TEST(TransferFields, CellsKeptKeepTheirValueAndCreatedOnesInheritTheOldElementHoldingTheirMaterialCentroid) {
  const Chain c;
  DataArray id;
  id.name = "id";
  for (std::size_t e = 0; e < c.original.element_count(); ++e) id.values.push_back(static_cast<double>(e) + 0.5);
  const TransferResult r = transfer_fields(c.original, c.refined.mesh, &c.all, {}, {id}, {});
  ASSERT_EQ(r.fields.size(), 1u);
  EXPECT_TRUE(r.fields[0].on_cells);
  const DataArray& out = r.fields[0].field;
  ASSERT_GT(r.cells_inherited, 0);
  EXPECT_EQ(r.cells_kept + r.cells_inherited, static_cast<std::int64_t>(c.refined.mesh.element_count()));
  const ElementBlock& tets = c.refined.mesh.block(ElementType::Tetrahedron);
  const std::size_t offset = c.refined.mesh.cell_offset(ElementType::Tetrahedron);
  const std::size_t old_offset = c.original.cell_offset(ElementType::Tetrahedron);
  const NodeMixes mixes = lineage_mixes(c.all, MergedNodes::Keep);
  const std::vector<double> material = mixed_coordinates(c.original, mixes);
  for (std::size_t e = 0; e < tets.size(); ++e) {
    const Index s = c.all.element_source[offset + e];
    const double v = out.values[offset + e];
    if (s != kNoIndex) {
      EXPECT_EQ(v, id.values[static_cast<std::size_t>(s)]);
      continue;
    }
    // The old tet it inherits from holds the tet's material centroid.
    const auto from = static_cast<std::size_t>(v - 0.5);
    ASSERT_GE(from, old_offset);
    const Index* on = c.original.block(ElementType::Tetrahedron).element(from - old_offset);
    double centroid[3] = {0, 0, 0};
    for (int k = 0; k < 4; ++k)
      for (int d = 0; d < 3; ++d) centroid[d] += material[3 * static_cast<std::size_t>(tets.element(e)[k]) + d] / 4;
    // Inside: every face plane has the centroid on the tet's side.
    const Vec3 a = to_vec3(c.original.point(on[0])), b = to_vec3(c.original.point(on[1])),
               cc = to_vec3(c.original.point(on[2])), d = to_vec3(c.original.point(on[3])), p = to_vec3(centroid);
    const double whole = det3(b - a, cc - a, d - a);
    for (double part : {det3(b - p, cc - p, d - p), det3(p - a, cc - a, d - a), det3(b - a, p - a, d - a), det3(b - a, cc - a, p - a)})
      EXPECT_GE(part / whole, -1e-12) << e;
  }
}

TEST(TransferFields, RefusesALineageOfOtherMeshesAndFieldsOfTheWrongLength) {
  const Chain c;
  const DataArray u = linear_field(c.original);
  // Counts: the lineage's output is not this mesh.
  EXPECT_THROW(transfer_fields(c.original, c.moved, &c.all, {u}, {}, {}), Error);
  // Ids: the same counts, a kept element whose nodes are other nodes.
  Mesh shuffled = c.refined.mesh;
  ElementBlock& tets = shuffled.block(ElementType::Tetrahedron);
  const std::size_t offset = shuffled.cell_offset(ElementType::Tetrahedron);
  std::size_t kept = 0;
  while (c.all.element_source[offset + kept] == kNoIndex) ++kept;
  tets.element(kept)[0] = tets.element(kept + 1)[0] == tets.element(kept)[0] ? tets.element(kept + 2)[1] : tets.element(kept + 1)[0];
  try {
    transfer_fields(c.original, shuffled, &c.all, {u}, {}, {});
    ADD_FAILURE() << "accepted a kept element with other nodes";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("kept from input element"), std::string::npos) << e.what();
  }
  DataArray short_field = u;
  short_field.values.pop_back();
  EXPECT_THROW(transfer_fields(c.original, c.refined.mesh, &c.all, {short_field}, {}, {}), Error);
  DataArray cells;
  cells.name = "c";
  cells.values.assign(c.original.element_count() + 1, 1.0);
  EXPECT_THROW(transfer_fields(c.original, c.refined.mesh, &c.all, {}, {cells}, {}), Error);
}

}  // namespace
}  // namespace pam::transfer
