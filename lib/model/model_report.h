#pragma once
// What the tools' JSON reports say about a design model: its entities per
// dimension (vtcopy, compile-model) and, for compile-model, the size of
// what it compiled. ordered_json keeps the key order stable.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "model/design_model.h"

namespace pam {

// {"vertices": n, "edges": n, "faces": n, "volumes": n}: the model's ids per dimension.
nlohmann::ordered_json entity_counts_json(const DesignModel& model);

// The keys of compile-model's report after its envelope: counts
// (entity_counts_json), nodes (the geometry mesh's), segments (of the
// edges' polylines), triangles (of the faces), bytes (of the compiled file,
// as write_compiled returned) and notes (what loading the model noted).
nlohmann::ordered_json compile_report(const DesignModel& model, std::uint64_t bytes,
                                      const std::vector<std::string>& notes);

}  // namespace pam
