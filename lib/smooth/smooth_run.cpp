#include "smooth/smooth_run.h"

#include <algorithm>
#include <cstdint>
#include <exception>
#include <future>

#include "io/mesh_io.h"
#include "mesh/classification.h"
#include "quality/element_figures.h"
#include "smooth/cells_matching.h"
#include "smooth/changed_elements.h"

namespace pam::smooth {

SmoothRun::SmoothRun(const Mesh& input, const std::function<const MeshModel&()>& model,
                     const SmoothRunOptions& options)
    : order_(input), only_below_(options.only_below), options_(options.smoothing) {
  // The changed elements (a read of the reference and a serial pass) are
  // found beside the classification and the boundary flags. Their error
  // waits until the model's is known, since the model is named first.
  std::vector<std::uint8_t> changed;
  std::exception_ptr reference_error;
  std::future<void> comparing;
  if (!options.changed_from.empty())
    comparing = std::async(std::launch::async, [&] {
      try {
        // Only compared with, so an element listed twice is not looked for (io/mesh_io.h).
        ReadOptions compared;
        compared.check_repeated_elements = false;
        const Mesh reference = read_mesh(options.changed_from, compared, &reference_warnings_);
        changed = order_.cells_to_working(changed_cells(input, reference));
      } catch (...) {
        reference_error = std::current_exception();
      }
    });
  mesh_ = order_.renumbered(input);
  // With the input's own figures the region needs no measuring: every
  // element is one of the mesh they were measured on.
  if (!options.input_figures.empty() && !only_below_.empty()) {
    const StoredFigures stored(options.input_figures);
    const EarlierFigures earlier = stored.figures_of(input, "the input mesh");
    matching_ = order_.cells_to_working(cells_matching_any(input, only_below_, options_.threads, &earlier));
  }
  const Classification classification = node_classification(mesh_);
  const std::vector<std::uint8_t> on_boundary = boundary_nodes(mesh_, options_.threads);
  if (comparing.valid()) comparing.get();
  model_ = &model();
  if (reference_error) std::rethrow_exception(reference_error);
  entities_ = node_entities(mesh_, classification, *model_, on_boundary);
  if (!options.changed_cells.empty()) {
    std::vector<std::uint8_t> given = order_.cells_to_working(options.changed_cells);
    if (changed.empty())
      changed = std::move(given);
    else
      for (std::size_t e = 0; e < changed.size(); ++e) changed[e] |= given[e];
  }
  if (!options.changed_from.empty() || !options.changed_cells.empty()) options_.changed_cells = std::move(changed);
}

void SmoothRun::constrain() {
  constraints_.emplace(*model_, entities_.entities, mesh_.dimension == 2, &mesh_);
  if (!only_below_.empty()) {
    const std::vector<std::uint8_t> matching =
        !matching_.empty() ? std::move(matching_) : cells_matching_any(mesh_, only_below_, options_.threads);
    if (options_.poor_cells.empty())
      options_.poor_cells = matching;
    else
      for (std::size_t e = 0; e < matching.size(); ++e) options_.poor_cells[e] |= matching[e];
  }
}

SmoothReport SmoothRun::smooth(Mesh& input) {
  if (!constraints_) constrain();
  SmoothReport report = smooth_mesh(mesh_, *constraints_, options_);
  order_.copy_positions_back(mesh_, &input);
  // The report speaks of the input's elements, not the working copy's
  // (a block keeps its elements, in another order).
  for (InvertedElement& e : report.inverted)
    e.index = order_.original_cell(mesh_.cell_offset(e.type) + e.index) - input.cell_offset(e.type);
  std::sort(report.inverted.begin(), report.inverted.end(), [](const InvertedElement& a, const InvertedElement& b) {
    return a.type != b.type ? a.type < b.type : a.index < b.index;
  });
  return report;
}

}  // namespace pam::smooth
