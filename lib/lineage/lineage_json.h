#pragma once
// The lineage file, schema "pam.lineage/1" (schemas/lineage.schema.json),
// written by every tool's --lineage FILE.json and by the pipeline as
// OUT/lineage.json:
//   {"schema": "pam.lineage/1", "stages": ["refine"],
//    "input": {"nodes": N, "elements": E}, "output": {"nodes": M, "elements": F},
//    "counts": {"nodes": {"kept": .., "moved": .., "inserted": .., "merged": .., "deleted": ..},
//               "elements": {"kept": .., "created": .., "removed": ..}},
//    "node_fates": ["kept", "moved", "inserted"],
//    "node_fate": [0, 1, 2, ...],     per output node, an index into node_fates
//    "node_source": [0, 1, -1, ...],  per output node, its input node (-1: inserted)
//    "inserted": [{"node": 7, "element": 12, "from": [3, 4, 5, 6], "weights": [...],
//                  "kind": "interior", "entity": 1, "projected": false}, ...],
//    "removed_nodes": [{"node": 9, "fate": "merged", "into": 4}, ...],
//    "element_source": [0, 1, -1, ...], per output element, its input element (-1: created)
//    ...}
// Nodes by index, elements in cell order (all blocks: edges, triangles,
// quadrilaterals, tetrahedra, hexahedra), 0-based. A tool may add an object
// of its own after these keys (reassign: each node's displacement and
// placement method).

#include <nlohmann/json.hpp>
#include <string>

#include "lineage/lineage.h"

namespace pam::lineage {

// The file's text, ending in a newline. `tool_data`, when not null, is
// written under the key `tool_data_key`.
std::string lineage_json_text(const Lineage& l, const char* tool_data_key = nullptr,
                              const nlohmann::ordered_json* tool_data = nullptr);

// The same with the tool's object given as its JSON text (written as it is,
// under `tool_data_key`).
std::string lineage_json_text(const Lineage& l, const std::string& tool_data_key, const std::string& tool_data_text);

// Reads a lineage file's text; BadInput naming `path` when it is not one.
Lineage lineage_from_json_text(const std::string& text, const std::string& path);

}  // namespace pam::lineage
