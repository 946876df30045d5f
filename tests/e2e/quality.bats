#!/usr/bin/env bats
# The quality tool end to end: documented ideal values, inverted elements,
# requirements and their exit codes, the report against its schema, the SVG,
# determinism, and what is (not) written on errors.

bats_require_minimum_version 1.5.0

setup() {
  : "${PAM_BIN:?set PAM_BIN to the folder holding the pam executables}"
  DATA="$BATS_TEST_DIRNAME/../data/quality"
  TOOLS="$BATS_TEST_DIRNAME/../tools"
  SCHEMA="$BATS_TEST_DIRNAME/../../schemas/quality-report.schema.json"
  OUT="$BATS_TEST_TMPDIR/out"  # bats keeps its own files in BATS_TEST_TMPDIR
  mkdir -p "$OUT"
  PY=/usr/bin/python3
}

# json_value FILE EXPR: prints the python expression EXPR evaluated on the report `r`.
json_value() {
  "$PY" -c 'import json,sys; r=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' "$1" "$2"
}

# near VALUE EXPECTED [TOL]
near() {
  "$PY" -c 'import sys; a,b,t=float(sys.argv[1]),float(sys.argv[2]),float(sys.argv[3]); sys.exit(0 if abs(a-b)<=t else 1)' \
    "$1" "$2" "${3:-1e-9}" || { echo "$1 is not $2"; return 1; }
}

@test "regular tetrahedron gives the documented ideal values" {
  run -0 "$PAM_BIN/quality" -q -i "$DATA/regular_tet.mesh" --json "$OUT/r.json"
  near "$(json_value "$OUT/r.json" "r['metrics']['tetrahedra']['radius_edge']['min']")" 0.6123724356957945
  for m in radius_ratio aspect_ratio mean_ratio scaled_jacobian edge_ratio; do
    near "$(json_value "$OUT/r.json" "r['metrics']['tetrahedra']['$m']['max']")" 1
  done
  near "$(json_value "$OUT/r.json" "r['metrics']['tetrahedra']['min_dihedral']['min']")" 70.52877936550931
  [ "$(json_value "$OUT/r.json" "r['inverted']")" = 0 ]
}

@test "equilateral triangle, unit square and unit cube give the documented ideal values" {
  run -0 "$PAM_BIN/quality" -q -i "$DATA/equilateral_triangle.mesh" --json "$OUT/t.json"
  near "$(json_value "$OUT/t.json" "r['metrics']['triangles']['radius_edge']['min']")" 0.5773502691896258
  near "$(json_value "$OUT/t.json" "r['metrics']['triangles']['min_angle']['min']")" 60 1e-7
  near "$(json_value "$OUT/t.json" "r['metrics']['triangles']['max_angle']['max']")" 60 1e-7
  near "$(json_value "$OUT/t.json" "r['metrics']['triangles']['aspect_ratio']['max']")" 1 1e-12
  near "$(json_value "$OUT/t.json" "r['metrics']['triangles']['scaled_jacobian']['min']")" 1 1e-12
  [ "$(json_value "$OUT/t.json" "r['planar']")" = True ]

  run -0 "$PAM_BIN/quality" -q -i "$DATA/unit_square.mesh" --json "$OUT/q.json"
  run -0 "$PAM_BIN/quality" -q -i "$DATA/unit_cube.mesh" --json "$OUT/h.json"
  for pair in q.json:quadrilaterals h.json:hexahedra; do
    f="$OUT/${pair%%:*}"; t="${pair##*:}"
    for m in scaled_jacobian shape condition edge_ratio stretch jacobian; do
      near "$(json_value "$f" "r['metrics']['$t']['$m']['min']")" 1
    done
    for m in skew taper; do
      near "$(json_value "$f" "r['metrics']['$t']['$m']['max']")" 0
    done
  done
  near "$(json_value "$OUT/q.json" "r['metrics']['quadrilaterals']['area']['min']")" 1
  near "$(json_value "$OUT/h.json" "r['metrics']['hexahedra']['volume']['min']")" 1
}

@test "an inverted tetrahedron has a negative Jacobian and is counted" {
  run -0 "$PAM_BIN/quality" -q -i "$DATA/inverted_tet.mesh" --json "$OUT/r.json" -o "$OUT/m.vtk"
  [ "$(json_value "$OUT/r.json" "r['inverted']")" = 1 ]
  [ "$(json_value "$OUT/r.json" "r['validity']['tetrahedra']['inverted']")" = 1 ]
  near "$(json_value "$OUT/r.json" "r['metrics']['tetrahedra']['scaled_jacobian']['min']")" -1
  [ "$(json_value "$OUT/r.json" "r['metrics']['tetrahedra']['scaled_jacobian']['min_element']")" = 2 ]
  "$PY" -c 'import sys,json; r=json.load(open(sys.argv[1])); assert r["metrics"]["tetrahedra"]["jacobian"]["min"] < 0 and r["metrics"]["tetrahedra"]["volume"]["min"] < 0' "$OUT/r.json"
  grep -q "quality:status" "$OUT/m.vtk"
}

@test "a failed requirement exits 1 and still writes the report, mesh and plot" {
  run -1 --separate-stderr "$PAM_BIN/quality" -i "$DATA/inverted_tet.mesh" --require "inverted==0" \
    --require "radius_edge<=2.5" --json "$OUT/r.json" -o "$OUT/m.mesh" --plot "$OUT/p.svg"
  [ -s "$OUT/r.json" ] && [ -s "$OUT/m.mesh" ] && [ -s "$OUT/p.svg" ]
  [ "$(json_value "$OUT/r.json" "r['status']")" = requirements_failed ]
  [ "$(json_value "$OUT/r.json" "r['exit_code']")" = 1 ]
  [ "$(json_value "$OUT/r.json" "[q['passed'] for q in r['requirements']]")" = "[False, True]" ]
  [ "$(json_value "$OUT/r.json" "r['requirements'][0]['failing']")" = 1 ]
  [[ "$stderr" == *"requirement inverted==0: FAILED"* ]]
}

@test "one thread or three give the same report" {
  # Each element's figures are its own; --threads only splits the blocks
  # (booster's 31.7k tets: several chunks). make e2e builds the example.
  mesh="$BATS_TEST_DIRNAME/../../examples/booster/out/mesh-old.mesh"
  [ -f "$mesh" ]
  run -0 "$PAM_BIN/quality" -q -i "$mesh" --threads 1 --json "$OUT/t1.json"
  run -0 "$PAM_BIN/quality" -q -i "$mesh" --threads 3 --json "$OUT/t3.json"
  cmp "$OUT/t1.json" "$OUT/t3.json"
}

@test "passing requirements exit 0" {
  run -0 "$PAM_BIN/quality" -q -i "$DATA/regular_tet.mesh" --require "radius_edge<=2.5" --require "min_dihedral>=10" \
    --require "inverted==0" --require "scaled_jacobian>=0.3" --json "$OUT/r.json"
  [ "$(json_value "$OUT/r.json" "r['status']")" = ok ]
}

@test "a malformed requirement is bad input: exit 3, one line naming the valid metrics, nothing written" {
  run -3 --separate-stderr "$PAM_BIN/quality" -i "$DATA/regular_tet.mesh" --require "radius_edge=<2" \
    --json "$OUT/r.json" -o "$OUT/m.vtk"
  [ "${#stderr_lines[@]}" -eq 1 ]
  [[ "$stderr" == "quality: error: bad requirement 'radius_edge=<2'"* ]]
  run -3 --separate-stderr "$PAM_BIN/quality" -i "$DATA/regular_tet.mesh" --require "sliver<=2"
  [[ "$stderr" == *"unknown metric 'sliver'"*"radius_edge"*"min_dihedral"*"inverted"* ]]
  [ ! -e "$OUT/r.json" ] && [ ! -e "$OUT/m.vtk" ]
}

@test "unknown --metrics name and unknown output format are bad input with nothing written" {
  run -3 --separate-stderr "$PAM_BIN/quality" -i "$DATA/regular_tet.mesh" --metrics radius_edge,foo --json "$OUT/r.json"
  [[ "$stderr" == *"unknown metric 'foo'"*"expected one of: radius_edge"* ]]
  run -3 --separate-stderr "$PAM_BIN/quality" -i "$DATA/regular_tet.mesh" -o "$OUT/m.stl" --json "$OUT/r.json"
  [[ "$stderr" == *"unknown format"* ]]
  [ ! -e "$OUT/r.json" ] && [ ! -e "$OUT/m.stl" ]
  # No temporary file left behind either.
  [ -z "$(ls -A "$OUT")" ] || { ls -la "$OUT"; return 1; }
}

@test "an unreadable mesh is exit 3 and writes nothing" {
  echo "garbage" > "$OUT/bad.mesh"
  run -3 --separate-stderr "$PAM_BIN/quality" -i "$OUT/bad.mesh" --json "$OUT/r.json" --plot "$OUT/p.svg"
  [ "${#stderr_lines[@]}" -eq 1 ]
  [[ "$stderr" == "quality: error: "*"'$OUT/bad.mesh'"* ]]
  [ ! -e "$OUT/r.json" ] && [ ! -e "$OUT/p.svg" ]
}

@test "--list-metrics works without -i; a missing -i is a usage error" {
  run -0 --separate-stderr "$PAM_BIN/quality" --list-metrics
  [[ "$output" == *"radius_edge"*"formula:"*"ideal:"*"acceptable:"* ]]
  [[ "$output" == *"mean ratio uses power 2/3"* ]]
  run -2 --separate-stderr "$PAM_BIN/quality" --json "$OUT/r.json"
  [[ "$stderr" == *"no input mesh"* ]]
  [ ! -e "$OUT/r.json" ]
}

@test "plain run prints a short summary on stderr and nothing on stdout" {
  run -0 --separate-stderr "$PAM_BIN/quality" -i "$DATA/regular_tet.mesh"
  [ -z "$output" ]
  [[ "$stderr" == *"4 nodes, 1 tetrahedra"* ]]
  [[ "$stderr" == *"radius_edge: min 0.6124, median 0.6124, max 0.6124"* ]]
  [[ "$stderr" == *"inverted 0, degenerate 0"* ]]
}

@test "--json - puts the report alone on stdout" {
  run -0 --separate-stderr "$PAM_BIN/quality" -i "$DATA/unit_cube.mesh" --json -
  echo "$output" > "$OUT/r.json"
  "$PY" "$TOOLS/check_json_schema.py" "$SCHEMA" "$OUT/r.json"
}

@test "reports validate against the schema (one input, --by-ref, --size; and before/after)" {
  "$PY" "$TOOLS/make_random_meshes.py" "$OUT" 3
  run -0 "$PAM_BIN/quality" -q -i "$OUT/tets.vtk" --by-ref --size 0.3 --json "$OUT/r1.json" --require "size_max<=10"
  run "$PY" "$TOOLS/check_json_schema.py" "$SCHEMA" "$OUT/r1.json"
  [ "$status" -eq 0 ] || { echo "$output"; return 1; }
  [ "$(json_value "$OUT/r1.json" "'size_max' in r['metrics']['tetrahedra']")" = True ]
  [ "$(json_value "$OUT/r1.json" "r['by_ref']['tetrahedra'][0]['count']")" -gt 0 ]
  run -0 "$PAM_BIN/quality" -q -i "$OUT/tris.vtk" -i "$OUT/surface_tris.vtk" --json "$OUT/r2.json"
  run "$PY" "$TOOLS/check_json_schema.py" "$SCHEMA" "$OUT/r2.json"
  [ "$status" -eq 0 ] || { echo "$output"; return 1; }
  [ "$(json_value "$OUT/r2.json" "r['after']['input']")" = "$OUT/surface_tris.vtk" ]
  # A report that breaks the schema is caught by the checker.
  "$PY" -c 'import json,sys; r=json.load(open(sys.argv[1])); del r["counts"]; r["status"]="maybe"; json.dump(r,open(sys.argv[2],"w"))' \
    "$OUT/r1.json" "$OUT/broken.json"
  run -1 "$PY" "$TOOLS/check_json_schema.py" "$SCHEMA" "$OUT/broken.json"
  [[ "$output" == *"missing required key 'counts'"* ]]
}

@test "the before/after SVG is well-formed XML with bars of both meshes" {
  "$PY" "$TOOLS/make_random_meshes.py" "$OUT" 3
  run -0 "$PAM_BIN/quality" -q -i "$OUT/tets.vtk" -i "$OUT/hexes.vtk" --plot "$OUT/cmp.svg"
  run -0 "$PAM_BIN/quality" -q -i "$OUT/tets.vtk" -i "$OUT/tets.vtk" --metrics radius_edge,min_dihedral --plot "$OUT/same.svg"
  "$PY" - "$OUT/same.svg" <<'PY'
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
ns = "{http://www.w3.org/2000/svg}"
assert root.tag == ns + "svg", root.tag
fills = {r.get("fill") for r in root.iter(ns + "rect")}
assert {"#4c78a8", "#f58518"} <= fills, fills
titles = [t.text for t in root.iter(ns + "text")]
assert any("tetrahedra: radius_edge" in (t or "") for t in titles), titles
assert any("tetrahedra: min_dihedral (degrees)" in (t or "") for t in titles), titles
PY
  "$PY" -c 'import sys, xml.etree.ElementTree as ET; ET.parse(sys.argv[1])' "$OUT/cmp.svg"
}

@test "reruns give byte-identical report, plot and mesh" {
  "$PY" "$TOOLS/make_random_meshes.py" "$OUT" 3
  for k in 1 2; do
    run -0 "$PAM_BIN/quality" -q -i "$OUT/hexes.vtk" --by-ref --json "$OUT/r.json" --plot "$OUT/p.svg" -o "$OUT/m.vtk"
    for f in r.json p.svg m.vtk; do mv "$OUT/$f" "$OUT/$k.$f"; done
  done
  mv "$OUT/1.r.json" "$OUT/r1.json"; mv "$OUT/2.r.json" "$OUT/r2.json"
  mv "$OUT/1.p.svg" "$OUT/p1.svg"; mv "$OUT/2.p.svg" "$OUT/p2.svg"
  mv "$OUT/1.m.vtk" "$OUT/m1.vtk"; mv "$OUT/2.m.vtk" "$OUT/m2.vtk"
  cmp "$OUT/r1.json" "$OUT/r2.json"
  cmp "$OUT/p1.svg" "$OUT/p2.svg"
  cmp "$OUT/m1.vtk" "$OUT/m2.vtk"
}

@test "a gate on size_max without a target size is bad input" {
  run -3 --separate-stderr "$PAM_BIN/quality" -i "$DATA/regular_tet.mesh" --require "size_max<=1.5" --json "$OUT/r.json"
  [[ "$stderr" == *"needs a target size"* ]]
  [ ! -e "$OUT/r.json" ]
  run -1 "$PAM_BIN/quality" -q -i "$DATA/regular_tet.mesh" --require "size_max<=1.5" --size 1
}

@test "-o with two inputs is a usage error" {
  run -2 --separate-stderr "$PAM_BIN/quality" -i "$DATA/unit_cube.mesh" -i "$DATA/unit_cube.mesh" -o "$OUT/m.vtk"
  [ ! -e "$OUT/m.vtk" ]
}

@test "element-type qualifiers: one gate list for tet and hex meshes, each gate measuring only its type" {
  # The adapt pipeline's gate: simplex bounds on tri/tet, hex bounds on quad/hex.
  gate=(--require "inverted==0" --require "tri:radius_edge<=2.5" --require "tet:radius_edge<=2.5"
        --require "tet:min_dihedral>=10" --require "quad:scaled_jacobian>=0.2" --require "hex:scaled_jacobian>=0.2"
        --require "hex:edge_ratio<=4")
  # A gate on a type the mesh lacks passes quietly (no "measures no element" warning).
  run -0 --separate-stderr "$PAM_BIN/quality" -i "$DATA/regular_tet.mesh" "${gate[@]}" --json "$OUT/tet.json"
  [[ "$stderr" != *"measures no element"* ]]
  [ "$(json_value "$OUT/tet.json" "[q['expr'] for q in r['requirements']][2]")" = "tet:radius_edge<=2.5" ]
  [ "$(json_value "$OUT/tet.json" "[q['evaluated'] for q in r['requirements']]")" = "[1, 0, 1, 1, 0, 0, 0]" ]
  run -0 "$PAM_BIN/quality" -q -i "$DATA/unit_cube.mesh" "${gate[@]}" --json "$OUT/hex.json"
  [ "$(json_value "$OUT/hex.json" "[q['evaluated'] for q in r['requirements']]")" = "[1, 0, 0, 0, 0, 1, 1]" ]
  "$PY" "$TOOLS/check_json_schema.py" "$SCHEMA" "$OUT/hex.json"
  # The unit cube's scaled Jacobian is 1: a floor above it fails for hexes only.
  run -1 "$PAM_BIN/quality" -q -i "$DATA/unit_cube.mesh" --require "hex:scaled_jacobian>1" --json "$OUT/f.json"
  [ "$(json_value "$OUT/f.json" "r['requirements'][0]['failing']")" = 1 ]
  run -0 "$PAM_BIN/quality" -q -i "$DATA/regular_tet.mesh" --require "hex:scaled_jacobian>1"
  # On a mixed mesh a qualified gate sees its own block: the counts in the report.
  mixed="$BATS_TEST_DIRNAME/../data/mixed_small.mesh"
  run "$PAM_BIN/quality" -q -i "$mixed" --require "tri:min_angle>=0" --require "quad:edge_ratio>=1" \
    --require "tet:volume>-1e30" --require "hex:inverted==0" --require "scaled_jacobian>=-2" --json "$OUT/m.json"
  [ "$status" -eq 0 ]
  [ "$(json_value "$OUT/m.json" "[q['evaluated'] for q in r['requirements']]")" = \
    "$(json_value "$OUT/m.json" "[r['counts'][k] for k in ('triangles', 'quadrilaterals', 'tetrahedra', 'hexahedra')] + [sum(r['counts'][k] for k in ('triangles', 'quadrilaterals', 'tetrahedra', 'hexahedra'))]")" ]
  # An unqualified gate that measures nothing still warns.
  run -0 --separate-stderr "$PAM_BIN/quality" -i "$DATA/regular_tet.mesh" --require "min_angle>=30"
  [[ "$stderr" == *"requirement 'min_angle>=30' measures no element"* ]]
}

@test "a bad element-type qualifier, or a metric its type does not have, is bad input with nothing written" {
  run -3 --separate-stderr "$PAM_BIN/quality" -i "$DATA/regular_tet.mesh" --require "prism:radius_edge<=2" \
    --json "$OUT/r.json"
  [ "${#stderr_lines[@]}" -eq 1 ]
  [[ "$stderr" == "quality: error: bad requirement 'prism:radius_edge<=2'"*"unknown element type 'prism'"*"tet"*"hex"* ]]
  run -3 --separate-stderr "$PAM_BIN/quality" -i "$DATA/regular_tet.mesh" --require "tri:min_dihedral>=10" \
    --json "$OUT/r.json"
  [[ "$stderr" == *"'min_dihedral' does not apply to triangles; it applies to: tetrahedra"* ]]
  [ ! -e "$OUT/r.json" ]
}

# kuhn_cube FILE [DX]: the unit cube as 2x2x2 cubes of six tets each, in
# MEDIT, its centre node moved by DX along x.
kuhn_cube() {
  "$PY" - "$1" "${2:-0}" <<'PYEOF'
import itertools, sys
n, dx = 2, float(sys.argv[2])
node = lambda i, j, k: (k * (n + 1) + j) * (n + 1) + i + 1
pts = [(i / n + (dx if (i, j, k) == (1, 1, 1) else 0), j / n, k / n)
       for k in range(n + 1) for j in range(n + 1) for i in range(n + 1)]
tets = []
for i, j, k in itertools.product(range(n), repeat=3):
    c = [node(i + (b & 1), j + (b >> 1 & 1), k + (b >> 2 & 1)) for b in range(8)]
    for p in itertools.permutations((1, 2, 4)):
        t = [c[0], c[p[0]], c[p[0] | p[1]], c[7]]
        a, b, d, e = (pts[v - 1] for v in t)
        u, v, w = ([b[x] - a[x] for x in range(3)], [d[x] - a[x] for x in range(3)], [e[x] - a[x] for x in range(3)])
        det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0])
        if det < 0: t[1], t[2] = t[2], t[1]
        tets.append(t)
with open(sys.argv[1], "w") as f:
    f.write("MeshVersionFormatted 2\nDimension 3\nVertices\n%d\n" % len(pts))
    f.writelines("%r %r %r 0\n" % p for p in pts)
    f.write("Tetrahedra\n%d\n" % len(tets))
    f.writelines("%d %d %d %d 1\n" % tuple(t) for t in tets)
    f.write("End\n")
PYEOF
}

@test "--reuse-figures: the same report as measuring every element, with how many were taken" {
  kuhn_cube "$OUT/before.mesh"
  kuhn_cube "$OUT/after.mesh" 0.1
  run -0 "$PAM_BIN/quality" -q -i "$OUT/before.mesh" --metrics radius_edge,min_dihedral,scaled_jacobian \
    --figures-out "$OUT/before.figures"
  [ -s "$OUT/before.figures" ]
  run -0 "$PAM_BIN/quality" -q -i "$OUT/after.mesh" --metrics radius_edge,min_dihedral --json "$OUT/whole.json"
  run -0 "$PAM_BIN/quality" -q -i "$OUT/after.mesh" --metrics radius_edge,min_dihedral --json "$OUT/reused.json" \
    --reuse-figures "$OUT/before.figures" --figures-of "$OUT/before.mesh"
  # The centre node is in 24 of the 48 tets: the other 24 are taken.
  [ "$(json_value "$OUT/reused.json" "r['figures']")" = "{'reused_from': '$OUT/before.figures', 'reused': 24, 'measured': 24}" ]
  "$PY" -c 'import json,sys; a,b=(json.load(open(f)) for f in sys.argv[1:]); b.pop("figures"); sys.exit(a != b)' \
    "$OUT/whole.json" "$OUT/reused.json"
  "$PY" "$TOOLS/check_json_schema.py" "$SCHEMA" "$OUT/reused.json"
  # Of the mesh itself (no --figures-of): every element is taken; with a
  # metric the file lacks, none.
  run -0 "$PAM_BIN/quality" -q -i "$OUT/before.mesh" --metrics min_dihedral,scaled_jacobian --json "$OUT/self.json" \
    --reuse-figures "$OUT/before.figures"
  [ "$(json_value "$OUT/self.json" "r['figures']['reused']")" = 48 ]
  run -0 "$PAM_BIN/quality" -q -i "$OUT/before.mesh" --metrics radius_edge,mean_ratio --json "$OUT/more.json" \
    --reuse-figures "$OUT/before.figures"
  [ "$(json_value "$OUT/more.json" "r['figures']['reused']")" = 0 ]
}

@test "--reuse-figures of another mesh, or of a damaged file, is exit 3 in one line with nothing written" {
  kuhn_cube "$OUT/before.mesh"
  kuhn_cube "$OUT/after.mesh" 0.1
  run -0 "$PAM_BIN/quality" -q -i "$OUT/before.mesh" --figures-out "$OUT/before.figures"
  run -3 --separate-stderr "$PAM_BIN/quality" -q -i "$OUT/after.mesh" --json "$OUT/r.json" \
    --reuse-figures "$OUT/before.figures" --figures-of "$OUT/after.mesh"
  [ "${#stderr_lines[@]}" -eq 1 ]
  [[ "$stderr" == "quality: error: figures of another mesh '$OUT/before.figures': they were not measured on $OUT/after.mesh" ]]
  head -c 100 "$OUT/before.figures" > "$OUT/cut.figures"
  run -3 --separate-stderr "$PAM_BIN/quality" -q -i "$OUT/before.mesh" --json "$OUT/r.json" --reuse-figures "$OUT/cut.figures"
  [ "${#stderr_lines[@]}" -eq 1 ]
  [[ "$stderr" == "quality: error: bad figures file '$OUT/cut.figures': it ends inside"* ]]
  [ ! -e "$OUT/r.json" ]
  run -2 --separate-stderr "$PAM_BIN/quality" -q -i "$OUT/before.mesh" --figures-of "$OUT/before.mesh"
  [[ "$stderr" == *"give --reuse-figures too"* ]]
}
