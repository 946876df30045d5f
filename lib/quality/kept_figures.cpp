#include "quality/kept_figures.h"

#include <filesystem>

namespace pam {

KeptFigures::KeptFigures(const std::string& path, const Mesh& mesh, const std::string& mesh_name, int threads,
                         OutputSet& outputs) {
  if (std::filesystem::exists(path)) {
    stored_.emplace(path);
    figures_ = stored_->figures_of(mesh, mesh_name);
    return;
  }
  QualityOptions every;  // an empty list: every metric that needs no size
  every.threads = threads;
  measured_ = mesh_quality(mesh, every, mesh_name);
  write_figures(outputs.open(path), mesh, measured_);
  figures_ = earlier_figures(mesh, measured_);
}

}  // namespace pam
