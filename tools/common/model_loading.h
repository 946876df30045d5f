#pragma once
// A design model, and the mesh model over it, loaded on a thread of its own
// while the tool reads its mesh: neither needs the other, and on a large
// model the load is a good part of a run. An error in the mesh is still the
// one reported first: the model's waits in its future until the tool asks
// for the model.

#include <exception>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/tool.h"
#include "model/design_model.h"
#include "vt/mesh_model.h"

namespace pam::cli {

// Logs (-v) what loading a design model noted, each note prefixed with
// `prefix` (a tool that loads several models names the file).
void log_notes(const Log& log, const std::vector<std::string>& notes, const std::string& prefix = "");

struct LoadedModel {
  std::optional<DesignModel> design;
  // Over `design` (which it refers to by address: a LoadedModel stays where
  // it was made); none when only the design model was asked for.
  std::unique_ptr<MeshModel> mesh_model;
  std::vector<std::string> notes;  // what loading the design model noted
};

class ModelLoading {
 public:
  enum class What { DesignModel, MeshModel };

  // Starts loading the design model at `design_path` and, for What::MeshModel,
  // the mesh model over it: the virtual topology at `vt_path`, or the design
  // model itself when `vt_path` is empty.
  ModelLoading(std::string design_path, What what, std::string vt_path = "");

  // Waits for the load; rethrows its error.
  const LoadedModel& wait();
  // The same, and logs its notes (-v) the first time, each prefixed with
  // `note_prefix`. The notes of a design model that loaded come before an
  // error in the mesh model over it, as when the two were read in turn.
  const LoadedModel& get(const Log& log, const std::string& note_prefix = "");

  // What the loading thread hands over: the design model loaded, the mesh
  // model's error kept apart.
  struct Loaded {
    std::unique_ptr<LoadedModel> model;
    std::exception_ptr mesh_model_error;
  };

 private:
  void take();  // waits for the thread; rethrows the design model's error

  std::future<Loaded> loading_;
  Loaded loaded_;
  bool notes_logged_ = false;
};

}  // namespace pam::cli
