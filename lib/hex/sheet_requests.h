#pragma once
// Sheet operations asked for by id (hexsheet --remove ID, --split ID[:K]),
// ids of the input mesh's sheets: removals first, then splits, each in the
// order given. An operation changes the ids of the sheets after it, so each
// request is held by one axis edge of its sheet in the input, followed
// through the merges of earlier removals (node ids are stable while
// editing; a split adds nodes only on its own sheet's edges).

#include <string>
#include <vector>

#include "hex/hex_mesh.h"
#include "hex/sheet_auto.h"
#include "hex/whisker_sheets.h"
#include "vt/mesh_model.h"

namespace pam::hex {

struct SheetRequest {
  int sheet = 0;  // input id
  int parts = 0;  // 0: remove; 2 or more: split into that many
};

// "ID" or "ID:N" (hexsheet --split ID[:K], --resweep VOLUME[:LAYERS]): the
// id and N, `default_count` without ":N"; false unless both are whole
// numbers and N is within [min_count, max_count].
bool parse_id_count(const std::string& text, int& id, int& count, int default_count, int min_count, int max_count);

// The first request naming a sheet `input_sheets` does not have, or -1.
int first_missing_sheet(const SheetSet& input_sheets, const std::vector<SheetRequest>& requests);

// Applies the requests to `h` (whose sheets are `input_sheets`); a request
// refused, or whose sheet an earlier one removed or split, is reported
// refused and the rest go on.
std::vector<SheetOperation> apply_requests(HexMesh& h, const SheetSet& input_sheets,
                                           const std::vector<SheetRequest>& requests, const MeshModel* model);

}  // namespace pam::hex
