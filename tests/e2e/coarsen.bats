#!/usr/bin/env bats
# coarsen: edge contraction where the model shrank (paper §5.1.3): the
# outputs keep the invariants of ARCHITECTURE §5, the report follows its
# schema, the lineage accounts for every node, reruns are identical, and bad
# input is refused on one line with nothing written (ARCHITECTURE §3, §4).
bats_require_minimum_version 1.5.0

setup() {
  BIN="${PAM_BIN:-$BATS_TEST_DIRNAME/../../build/bin}"
  TOP=$(cd "$BATS_TEST_DIRNAME/../.." && pwd)
  PY=/usr/bin/python3
  SCHEMA="$TOP/schemas/coarsen-report.schema.json"
  cd "$BATS_TEST_TMPDIR"
  # A box of 5^3 Kuhn cubes and its copy squashed to 0.4 along z (same node
  # ids), with the squashed box's model.
  "$PY" "$TOP/tests/data/coarsen/make_box.py" original.mesh 5 1
  "$PY" "$TOP/tests/data/coarsen/make_box.py" model.mesh 1 0.4
  squashed original.mesh copy.mesh
}

# squashed IN OUT: the MEDIT mesh IN with z scaled by 0.4 (the same node ids).
squashed() {
  "$PY" - "$1" "$2" <<'PY'
import sys
lines = open(sys.argv[1]).read().split("\n")
out, i = [], 0
while i < len(lines):
    out.append(lines[i])
    if lines[i] == "Vertices":
        n = int(lines[i + 1]); out.append(lines[i + 1])
        for k in range(n):
            x, y, z, r = lines[i + 2 + k].split()
            out.append("%r %r %r %s" % (float(x), float(y), float(z) * 0.4, r))
        i += 2 + n
        continue
    i += 1
open(sys.argv[2], "w").write("\n".join(out))
PY
}

json_value() { "$PY" -c 'import json,sys; r=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' "$1" "$2"; }

# same_outputs A B EXT: runs A and B wrote the same mesh (A.EXT, B.EXT),
# lineage (A-l.json, B-l.json) and report (A.json, B.json) but for the
# output's name in the report.
same_outputs() {
  cmp "$1.$3" "$2.$3"
  cmp "$1-l.json" "$2-l.json"
  sed "s/$1\.$3/X/" "$1.json" > "$1-x.json"
  sed "s/$2\.$3/X/" "$2.json" > "$2-x.json"
  cmp "$1-x.json" "$2-x.json"
}

@test "a squashed box: fewer tets, the invariants kept, the report valid, the lineage whole" {
  run "$BIN/coarsen" -i copy.mesh --model model.mesh --size-from original.mesh -o out.mesh \
    --json report.json --lineage lineage.json
  [ "$status" -le 1 ]
  [ -s out.mesh ]
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$SCHEMA" report.json
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$TOP/schemas/lineage.schema.json" lineage.json
  "$PY" - <<'PY'
import json
r = json.load(open("report.json"))
assert r["tool"] == "coarsen" and r["mesh"] == "tetrahedra"
assert r["collapses"]["total"] > 0 and r["collapses"]["volume"] > 0 and r["collapses"]["face"] > 0, r["collapses"]
assert r["elements"]["after"] < 0.7 * r["elements"]["before"], r["elements"]
assert r["short_edges"]["after"] < r["short_edges"]["before"], r["short_edges"]
assert r["quality"]["after"]["inverted"] == 0
# Planar faces: the volume to rounding.
assert r["max_relative_change"] < 1e-12, r["max_relative_change"]
l = json.load(open("lineage.json"))
assert l["stages"] == ["coarsen"]
assert l["counts"]["nodes"]["merged"] == r["collapses"]["total"] == r["nodes"]["merged"]
assert l["output"]["nodes"] == r["nodes"]["after"] and l["input"]["nodes"] == r["nodes"]["before"]
assert l["counts"]["nodes"]["inserted"] == 0 and l["counts"]["nodes"]["deleted"] == 0
assert len(l["removed_nodes"]) == r["collapses"]["total"]
assert all(n["fate"] == "merged" and 0 <= n["into"] < l["output"]["nodes"] for n in l["removed_nodes"]), l["removed_nodes"][:3]
PY
  # Valid, conforming, boundary refs kept (compared through the lineage, the
  # nodes being renumbered), volumes to rounding, every node on its entity.
  run -0 "$BIN/pam_check_invariants" out.mesh --reference copy.mesh --lineage lineage.json \
    --volumes-preserved 1e-12 --model model.mesh
}

@test "two runs give byte-identical outputs" {
  run "$BIN/coarsen" -i copy.mesh --size-from original.mesh -o a.mesh --json a.json --lineage a-l.json
  run "$BIN/coarsen" -i copy.mesh --size-from original.mesh -o b.mesh --json b.json --lineage b-l.json
  same_outputs a b mesh
}

@test "--threads 1 and 2 give byte-identical outputs (a box large enough for two workers)" {
  # 26^3 Kuhn cubes (105,456 tets) squashed to 0.4 along z, as setup's box.
  "$PY" "$TOP/tests/data/coarsen/make_box.py" big.mesh 26 1
  squashed big.mesh big-copy.mesh
  for t in 1 2; do
    run "$BIN/coarsen" -q --threads "$t" -i big-copy.mesh --model model.mesh --size-from big.mesh -o "t$t.meshb" \
      --json "t$t.json" --lineage "t$t-l.json"
    [ "$status" -le 1 ]
  done
  [ "$(json_value t1.json 'r["collapses"]["total"] > 1000')" = True ]
  same_outputs t1 t2 meshb
}

@test "--progress says each pass's collapses as it ends; without it no pass is named" {
  run --separate-stderr "$BIN/coarsen" --progress -i copy.mesh --model model.mesh --size-from original.mesh \
    -o p.mesh --json p.json
  [ "$status" -le 1 ]
  [ "${stderr_lines[0]}" = "coarsen: coarsening copy.mesh" ] || { echo "$stderr" >&2; return 1; }
  [[ "${stderr_lines[1]}" =~ ^coarsen:\ pass\ 1:\ [0-9]+\ of\ [0-9]+\ edges\ collapsed,\ [0-9]+\ elements$ ]] ||
    { echo "$stderr" >&2; return 1; }
  # The passes' collapses add up to the report's.
  total=$(printf '%s\n' "${stderr_lines[@]}" |
    awk '/^coarsen: (quality )?pass [0-9]+: / { n += $(NF - 6) } END { print n }')
  [ "$total" = "$(json_value p.json 'r["collapses"]["total"]')" ]
  run --separate-stderr "$BIN/coarsen" -i copy.mesh --model model.mesh --size-from original.mesh -o q.mesh
  [ "$status" -le 1 ]
  [[ "$stderr" != *"pass 1"* ]]
  cmp p.mesh q.mesh
}

@test "the original against itself: nothing is short, the mesh comes back as it was" {
  run -0 "$BIN/coarsen" -i original.mesh --size-from original.mesh -o same.mesh --json r.json
  [ "$(json_value r.json 'r["collapses"]["total"]')" = 0 ]
  run -0 "$BIN/pam_check_invariants" same.mesh --reference original.mesh --same-connectivity
  run -0 "$PY" "$TOP/tests/tools/same_mesh.py" original.mesh same.mesh
}

@test "the shrink example (Figure 10) halved along Y gets about a fresh mesh's triangle count back" {
  ex="$TOP/examples/shrink/out"
  [ -f "$ex/mesh-old.mesh" ] || { echo "missing $ex/mesh-old.mesh: run make -C examples shrink" >&2; false; }
  "$PY" - "$ex/mesh-old.mesh" <<'PY'
import sys
lines = open(sys.argv[1]).read().split("\n")
out, i = [], 0
while i < len(lines):
    out.append(lines[i])
    if lines[i].strip() == "Vertices":
        n = int(lines[i + 1]); out.append(lines[i + 1])
        for k in range(n):
            x, y, r = lines[i + 2 + k].split()
            out.append("%r %r %s" % (float(x), float(y) * 0.5, r))
        i += 2 + n
        continue
    i += 1
open("shrunk.mesh", "w").write("\n".join(out))
PY
  run "$BIN/coarsen" -i shrunk.mesh --size-from "$ex/mesh-old.mesh" -o out.mesh --json r.json --lineage l.json \
    --radius-edge 2.5
  [ "$status" -le 1 ]
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$SCHEMA" r.json
  "$PY" - <<'PY'
import json
r = json.load(open("r.json"))
assert r["mesh"] == "planar triangles"
assert r["elements"]["before"] == 223, r["elements"]
# gmsh meshes the halved plate at the original size with 120 triangles
# (docs/coarsen.md); within 15%.
assert abs(r["elements"]["after"] - 120) <= 18, r["elements"]
assert r["collapses"]["edge"] > 0 and r["collapses"]["face"] > 0, r["collapses"]
assert r["quality"]["after"]["worst_radius_edge"] <= 2.5
PY
  run -0 "$BIN/pam_check_invariants" out.mesh --reference shrunk.mesh --lineage l.json
}

@test "a size map of the wrong length is bad input: exit 3, one line, nothing written" {
  printf 'MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n3\n1 1\n1\n1\n1\nEnd\n' > short.sol
  run -3 --separate-stderr "$BIN/coarsen" -i copy.mesh --size-field short.sol -o out.mesh --json r.json --lineage l.json
  [ "${#lines[@]}" -eq 0 ]
  [ "$(printf '%s\n' "$stderr" | wc -l)" -eq 1 ]
  [[ "$stderr" == "coarsen: error:"*"short.sol"* ]]
  [ ! -e out.mesh ] && [ ! -e r.json ] && [ ! -e l.json ]
}

@test "a negative size in the map is bad input: exit 3, one line naming its line, nothing written" {
  n=$(awk '/^Vertices/{getline; print; exit}' copy.mesh)
  { printf 'MeshVersionFormatted 2\nDimension 3\nSolAtVertices\n%s\n1 1\n' "$n"
    printf '%s\n' -1; for _ in $(seq 2 "$n"); do echo 1; done; echo End; } > negative.sol
  run -3 --separate-stderr "$BIN/coarsen" -i copy.mesh --size-field negative.sol -o out.mesh --json r.json
  [ "$(printf '%s\n' "$stderr" | wc -l)" -eq 1 ]
  [[ "$stderr" == "coarsen: error:"*"negative.sol"*":6"* ]]
  [ ! -e out.mesh ] && [ ! -e r.json ]
  # --size given negative on the command line is a usage error (CLI11, exit 2).
  run -2 "$BIN/coarsen" -i copy.mesh --size -1 -o out.mesh
  [ ! -e out.mesh ]
}

@test "a mesh whose refs the model lacks is bad input: exit 3, one line naming the ref, nothing written" {
  # Face ref 6 (z = top) renamed 99 in every triangle.
  "$PY" - <<'PY'
lines = open("copy.mesh").read().split("\n")
i = lines.index("Triangles")
n = int(lines[i + 1])
for k in range(i + 2, i + 2 + n):
    parts = lines[k].split()
    if parts[-1] == "6":
        parts[-1] = "99"
    lines[k] = " ".join(parts)
open("badref.mesh", "w").write("\n".join(lines))
PY
  run -3 --separate-stderr "$BIN/coarsen" -i badref.mesh --model model.mesh --size-from original.mesh -o out.mesh \
    --json r.json --lineage l.json
  [ "$(printf '%s\n' "$stderr" | wc -l)" -eq 1 ]
  [[ "$stderr" == "coarsen: error:"*"ref 99"*"face 99"* ]]
  [ ! -e out.mesh ] && [ ! -e r.json ] && [ ! -e l.json ]
}

@test "--size-from a mesh of another node count is bad input naming it" {
  "$PY" "$TOP/tests/data/coarsen/make_box.py" other.mesh 3 1
  run -3 --separate-stderr "$BIN/coarsen" -i copy.mesh --size-from other.mesh -o out.mesh
  [[ "$stderr" == "coarsen: error:"*"other.mesh"*"64 nodes"*"216"* ]]
  [ ! -e out.mesh ]
}

@test "no target size, or no output, is a usage error" {
  run -2 "$BIN/coarsen" -i copy.mesh -o out.mesh
  [ ! -e out.mesh ]
  run -2 "$BIN/coarsen" -i copy.mesh --size 1
}

@test "a missing input exits 3 with one error line and writes nothing" {
  run -3 --separate-stderr "$BIN/coarsen" -i nope.mesh --size 1 -o out.mesh
  [ ! -e out.mesh ]
  [[ "$stderr" == "coarsen: error:"*"nope.mesh"* ]]
}

@test "--check counts the short edges: exit 1 over-dense, 0 not, and writes only its report" {
  run -1 --separate-stderr "$BIN/coarsen" --check -i copy.mesh --size-from original.mesh --json check.json
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$TOP/schemas/coarsen-check-report.schema.json" check.json
  [ "$(json_value check.json 'r["over_dense"], r["short_edges"] > 0')" = "(True, True)" ]
  run -0 "$BIN/coarsen" --check -i original.mesh --size-from original.mesh --json same.json
  [ "$(json_value same.json 'r["short_edges"], r["long_edges"], r["under_dense"]')" = "(0, 0, False)" ]
  # The original against the squashed copy's sizes: its z edges are 2.5x
  # their target, long; under-dense, which the exit code does not say.
  run -0 --separate-stderr "$BIN/coarsen" --check -i original.mesh --size-from copy.mesh --json long.json
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$TOP/schemas/coarsen-check-report.schema.json" long.json
  [ "$(json_value long.json 'r["over_dense"], r["under_dense"], r["long_edges"] > 0, round(r["longest_ratio"], 6)')" = "(False, True, True, 2.5)" ]
  [[ "$stderr" == *"longer than 1.414: under-dense"* ]]
  run -0 "$BIN/coarsen" --check -i original.mesh --size-from copy.mesh --max-length 3 --json long3.json
  [ "$(json_value long3.json 'r["long_edges"], r["options"]["max_length"]')" = "(0, 3.0)" ]
  run -2 "$BIN/coarsen" -i copy.mesh --size-from original.mesh --max-length 2 -o out.mesh
  # Over-dense only above a share of the edges.
  run -0 "$BIN/coarsen" --check -i copy.mesh --size-from original.mesh --min-fraction 0.9
  run -2 "$BIN/coarsen" --check -i copy.mesh --size-from original.mesh -o out.mesh
  [ ! -e out.mesh ]
}

@test "--targets-out once, then --check --targets: the counts --size-from gives, the original not read" {
  run -0 --separate-stderr "$BIN/coarsen" --targets-out original.targets -i original.mesh
  [ -s original.targets ]
  run -1 "$BIN/coarsen" --check -i copy.mesh --size-from original.mesh --json from.json
  run -1 "$BIN/coarsen" --check -i copy.mesh --targets original.targets --json targets.json
  run -0 "$PY" "$TOP/tests/tools/check_json_schema.py" "$TOP/schemas/coarsen-check-report.schema.json" targets.json
  keys='[r[k] for k in ("edges", "short_edges", "shortest_ratio", "long_edges", "longest_ratio", "over_dense", "under_dense", "status", "exit_code")]'
  [ "$(json_value from.json "$keys")" = "$(json_value targets.json "$keys")" ]
  [ "$(json_value targets.json 'r["options"]["targets"], r["options"]["size_from"]')" = "('original.targets', '')" ]
  # The original is not read: moved away, the check gives the same.
  mv original.mesh elsewhere.mesh
  run -1 "$BIN/coarsen" --check -i copy.mesh --targets original.targets --json again.json
  [ "$(json_value again.json "$keys")" = "$(json_value targets.json "$keys")" ]
  run -0 "$BIN/coarsen" --check -i copy.mesh --targets original.targets --min-fraction 0.9
}

@test "--targets of another mesh, or a file that is none, is bad input: exit 3, one line naming it" {
  "$PY" "$TOP/tests/data/coarsen/make_box.py" other.mesh 4 1
  run -0 "$BIN/coarsen" -q --targets-out other.targets -i other.mesh
  run -3 --separate-stderr "$BIN/coarsen" --check -i copy.mesh --targets other.targets --json r.json
  [ "${#lines[@]}" -eq 0 ]
  [[ "$stderr" == "coarsen: error: density targets of another mesh 'other.targets': "*"'copy.mesh'"* ]]
  [ "$(printf '%s\n' "$stderr" | wc -l)" -eq 1 ]
  [ ! -e r.json ]
  printf 'MeshVersionFormatted 2\n' > none.targets
  run -3 --separate-stderr "$BIN/coarsen" --check -i copy.mesh --targets none.targets --json r.json
  [[ "$stderr" == "coarsen: error: bad density targets file 'none.targets': not a pam density targets file"* ]]
  [ ! -e r.json ]
  # A mesh without edges to measure writes no targets file.
  printf 'MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 0 0 0\nEnd\n' > point.mesh
  run -3 --separate-stderr "$BIN/coarsen" --targets-out point.targets -i point.mesh
  [[ "$stderr" == "coarsen: error:"*"point.mesh"* ]]
  [ ! -e point.targets ]
}

@test "--targets and --targets-out refuse options they do not take: exit 2" {
  run -0 "$BIN/coarsen" -q --targets-out original.targets -i original.mesh
  run -2 "$BIN/coarsen" --targets-out t2.targets -i original.mesh -o out.mesh
  run -2 "$BIN/coarsen" --targets-out t2.targets -i original.mesh --check
  run -2 "$BIN/coarsen" --targets-out t2.targets -i original.mesh --size-from original.mesh
  [ ! -e t2.targets ]
  run -2 "$BIN/coarsen" -i copy.mesh --targets original.targets -o out.mesh
  run -2 "$BIN/coarsen" --check -i copy.mesh --targets original.targets --size-from original.mesh
  run -2 "$BIN/coarsen" --check -i copy.mesh --targets original.targets --size 1
  [ ! -e out.mesh ]
}

@test "--size-lineage that does not join the two meshes is bad input naming it" {
  printf '{"schema": "pam.lineage/1"}\n' > bad-lineage.json
  run -3 --separate-stderr "$BIN/coarsen" -i copy.mesh --size-from original.mesh --size-lineage bad-lineage.json -o out.mesh
  [[ "$stderr" == "coarsen: error:"*"bad-lineage.json"* ]]
  [ ! -e out.mesh ]
  run -2 "$BIN/coarsen" -i copy.mesh --size 1 --size-lineage bad-lineage.json -o out.mesh
}
