#!/usr/bin/env bats
# The lineage (pam.lineage/1) as each tool writes it and as compose-lineage
# chains it, on the bracket example (reassign, smooth) and a refined
# cylinder: schema, VTK arrays, composition, and bad input.

bats_require_minimum_version 1.5.0

setup() {
  : "${PAM_BIN:?set PAM_BIN to the folder holding the pam executables}"
  TOP=$(cd "$BATS_TEST_DIRNAME/../.." && pwd)
  BR="$TOP/examples/bracket/out"
  OUT="$BATS_TEST_TMPDIR/out"
  mkdir -p "$OUT"
  PY=/usr/bin/python3
  SCHEMA="$TOP/schemas/lineage.schema.json"
  [ -f "$BR/mesh-old.mesh" ] || make -C "$TOP/examples" bracket >/dev/null
}

valid() { run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$SCHEMA" "$1"; }

copy_and_smooth() {
  run -0 "$PAM_BIN/reassign" -q -i "$BR/mesh-old.mesh" --from "$BR/model-old.msh" --to "$BR/model-new.msh" \
    -o "$OUT/copied.meshb" --lineage "$OUT/reassign-lineage.json"
  run -0 "$PAM_BIN/smooth" -q -i "$OUT/copied.meshb" --model "$BR/model-new.msh" -o "$OUT/smoothed.meshb" \
    --lineage "$OUT/smooth-lineage.json"
}

@test "reassign and smooth write lineages that follow the schema and compose to the old -> smoothed lineage" {
  copy_and_smooth
  valid "$OUT/reassign-lineage.json"
  valid "$OUT/smooth-lineage.json"
  run -0 "$PAM_BIN/compose-lineage" -q -i "$OUT/reassign-lineage.json" -i "$OUT/smooth-lineage.json" \
    --check-meshes "$BR/mesh-old.mesh" "$OUT/smoothed.meshb" -o "$OUT/lineage.json" --json "$OUT/report.json"
  valid "$OUT/lineage.json"
  run -0 "$PY" - "$OUT" <<'PY'
import json, sys
out = sys.argv[1]
a, b, c = (json.load(open(f"{out}/{n}.json")) for n in ("reassign-lineage", "smooth-lineage", "lineage"))
assert c["stages"] == ["reassign", "smooth"]
# kept through both only where both kept; ids and elements unchanged
assert c["node_fate"] == [0 if x == 0 and y == 0 else 1 for x, y in zip(a["node_fate"], b["node_fate"])]
assert c["node_source"] == list(range(c["input"]["nodes"])) and c["inserted"] == []
r = json.load(open(f"{out}/report.json"))
assert r["tool"] == "compose-lineage" and r["checked_against_meshes"] is True
assert r["nodes"]["kept"] + r["nodes"]["moved"] == c["output"]["nodes"]
PY
}

@test "a lineage as VTK arrays on the output mesh" {
  copy_and_smooth
  run -0 "$PAM_BIN/smooth" -q -i "$OUT/copied.meshb" --model "$BR/model-new.msh" -o "$OUT/s.vtk" \
    --lineage "$OUT/smooth-lineage.vtk"
  run -0 "$PY" - "$OUT" <<'PY'
import json, sys, meshio, numpy as np
out = sys.argv[1]
v = meshio.read(f"{out}/smooth-lineage.vtk")
j = json.load(open(f"{out}/smooth-lineage.json"))
assert (v.point_data["lineage:fate"] == np.array(j["node_fate"])).all()
assert (v.point_data["lineage:source"] == np.arange(len(v.points))).all()
PY
}

@test "compose-lineage refuses stages that do not chain, and meshes the lineage does not describe" {
  copy_and_smooth
  run -0 "$PAM_BIN/refine" -q -i "$OUT/smoothed.meshb" --model "$BR/model-new.msh" --radius-edge 1.2 --size 1 \
    -o "$OUT/refined.meshb" --lineage "$OUT/refine-lineage.json"
  valid "$OUT/refine-lineage.json"
  run -3 --separate-stderr "$PAM_BIN/compose-lineage" -i "$OUT/refine-lineage.json" -i "$OUT/smooth-lineage.json" \
    -o "$OUT/l.json"
  [[ "$stderr" == "compose-lineage: error: cannot compose lineages '$OUT/smooth-lineage.json': this stage starts from "*" nodes and "*" elements, but the stages before end with "* ]]
  [ ! -e "$OUT/l.json" ]
  # Smooth's lineage has the old mesh's counts, but its kept nodes are where
  # reassign put them, not where the old mesh had them.
  run -3 --separate-stderr "$PAM_BIN/compose-lineage" -i "$OUT/smooth-lineage.json" \
    --check-meshes "$BR/mesh-old.mesh" "$OUT/smoothed.meshb" -o "$OUT/l.json"
  [[ "$stderr" == "compose-lineage: error: the lineage does not describe these meshes '$OUT/smoothed.meshb': node "*" is kept from input node "*" but not at its position" ]]
  [ ! -e "$OUT/l.json" ]
  printf '{"schema": "pam.refine-lineage/1"}' > "$OUT/old.json"
  run -3 --separate-stderr "$PAM_BIN/compose-lineage" -i "$OUT/old.json" -o "$OUT/l.json"
  [ "$stderr" = "compose-lineage: error: bad lineage file '$OUT/old.json': not a pam.lineage/1 file (\"schema\" is \"pam.refine-lineage/1\")" ]
  [ ! -e "$OUT/l.json" ]
}
