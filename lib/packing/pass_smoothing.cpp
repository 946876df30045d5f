#include "packing/pass_smoothing.h"

#include "quality/requirement.h"
#include "smooth/smooth_run.h"

namespace pam::packing {

namespace {

Requirement bound(ElementType type, Metric metric, CompareOp op, double value, const char* expr) {
  Requirement r;
  r.expr = expr;
  r.type = type;
  r.subject = RequirementSubject::Metric;
  r.metric = metric;
  r.op = op;
  r.bound = value;
  return r;
}

}  // namespace

PassSmoothing smooth_past_bounds(Mesh& mesh, const MeshModel& model, const PassSmoothingOptions& o) {
  using enum CompareOp;
  smooth::SmoothRunOptions ro;
  ro.only_below = {bound(ElementType::Triangle, Metric::RadiusEdge, Greater, o.radius_edge, "tri:radius_edge>B"),
                   bound(ElementType::Tetrahedron, Metric::RadiusEdge, Greater, o.radius_edge, "tet:radius_edge>B")};
  ro.smoothing.keep = {bound(ElementType::Triangle, Metric::RadiusEdge, LessEqual, o.radius_edge, "tri:radius_edge<=B"),
                       bound(ElementType::Tetrahedron, Metric::RadiusEdge, LessEqual, o.radius_edge, "tet:radius_edge<=B")};
  if (o.min_dihedral > 0) {
    ro.only_below.push_back(bound(ElementType::Tetrahedron, Metric::MinDihedral, Less, o.min_dihedral, "tet:min_dihedral<D"));
    ro.smoothing.keep.push_back(
        bound(ElementType::Tetrahedron, Metric::MinDihedral, GreaterEqual, o.min_dihedral, "tet:min_dihedral>=D"));
  }
  ro.smoothing.method = smooth::SmoothMethod::Optimize;
  ro.smoothing.iterations = o.iterations;
  ro.smoothing.layers = o.layers;
  ro.smoothing.threads = o.threads;
  smooth::SmoothRun run(mesh, [&]() -> const MeshModel& { return model; }, ro);
  run.constrain();
  const smooth::SmoothReport r = run.smooth(mesh);
  return PassSmoothing{r.elements_selected, r.nodes_moved};
}

}  // namespace pam::packing
