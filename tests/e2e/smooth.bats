#!/usr/bin/env bats
# The smooth tool end to end on small models generated here: a square (2D,
# quads and triangles) and a cube (hexes with boundary quads and edges).
# Checks the report, that vertices stay, that boundary nodes stay on their
# sides, that nothing is inverted, determinism, exit codes and messages;
# --keep and --changed-from also on the mesh booster's pipeline refines
# (needs `make -C examples booster`, run here incrementally).

bats_require_minimum_version 1.5.0

setup() {
  : "${PAM_BIN:?set PAM_BIN to the folder holding the pam executables}"
  OUT="$BATS_TEST_TMPDIR/out"
  mkdir -p "$OUT"
  PY=/usr/bin/python3
}

json_value() {
  "$PY" -c 'import json,sys; r=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))' "$1" "$2"
}

# gen KIND N: writes $OUT/model.mesh (the geometry mesh: corners 1..,
# edges, faces) and $OUT/mesh.mesh (a structured mesh of it, interior and
# face nodes displaced by a fixed pseudo-random pattern, boundary nodes
# classified by Edges/Quadrilaterals/Corners). KIND: quads, tris, hexes.
gen() {
  "$PY" - "$1" "$2" "$OUT" <<'EOF'
import sys, math
kind, n, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
L = 4.0
def wobble(i, k):  # deterministic, in (-0.5, 0.5)
    return math.sin(12.9898 * i + 78.233 * k) * 43758.5453 % 1.0 - 0.5
def write(path, dim, nodes, blocks, corners):
    with open(path, "w") as f:
        f.write("MeshVersionFormatted 2\nDimension %d\nVertices\n%d\n" % (dim, len(nodes)))
        for p, r in nodes:
            f.write(" ".join(repr(c) for c in p[:dim]) + " %d\n" % r)
        for name, elems in blocks:
            if elems:
                f.write("%s\n%d\n" % (name, len(elems)))
                for e, r in elems:
                    f.write(" ".join(str(v + 1) for v in e) + " %d\n" % r)
        f.write("Corners\n%d\n%s\n" % (len(corners), "\n".join(str(c + 1) for c in corners)))
        f.write("End\n")
h = L / n
if kind in ("quads", "tris"):
    # model: the square with corners 1..4, sides 1..4 (1: y=0, 2: x=L, 3: y=L, 4: x=0), face 1
    mn = [((0, 0, 0), 1), ((L, 0, 0), 2), ((L, L, 0), 3), ((0, L, 0), 4)]
    write(out + "/model.mesh", 2, mn,
          [("Edges", [((i, (i + 1) % 4), i + 1) for i in range(4)]),
           ("Triangles", [((0, 1, 2), 1), ((0, 2, 3), 1)])], [0, 1, 2, 3])
    idx = lambda i, j: j * (n + 1) + i
    nodes = []
    for j in range(n + 1):
        for i in range(n + 1):
            x, y = i * h, j * h
            if 0 < i < n and 0 < j < n:
                x += 0.6 * h * wobble(idx(i, j), 1)
                y += 0.6 * h * wobble(idx(i, j), 2)
            elif 0 < i < n:
                x += 0.6 * h * wobble(idx(i, j), 1)
            elif 0 < j < n:
                y += 0.6 * h * wobble(idx(i, j), 2)
            ref = {idx(0, 0): 1, idx(n, 0): 2, idx(n, n): 3, idx(0, n): 4}.get(idx(i, j), 0)
            nodes.append(((x, y, 0), ref))
    edges = []
    for i in range(n):
        edges += [((idx(i, 0), idx(i + 1, 0)), 1), ((idx(n, i), idx(n, i + 1)), 2),
                  ((idx(i + 1, n), idx(i, n)), 3), ((idx(0, i + 1), idx(0, i)), 4)]
    cells = []
    for j in range(n):
        for i in range(n):
            a, b, c, d = idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)
            cells += [((a, b, c, d), 1)] if kind == "quads" else [((a, b, c), 1), ((a, c, d), 1)]
    write(out + "/mesh.mesh", 2, nodes,
          [("Edges", edges), ("Quadrilaterals" if kind == "quads" else "Triangles", cells)],
          [idx(0, 0), idx(n, 0), idx(n, n), idx(0, n)])
else:
    # model: the cube [0,L]^3, corners 1..8, its 12 edges, faces 1..6 (x=0, x=L, y=0, y=L, z=0, z=L)
    cid = lambda a, b, c: a + 2 * b + 4 * c
    mn = [((L * (k & 1), L * ((k >> 1) & 1), L * (k >> 2)), k + 1) for k in range(8)]
    medges, eid = [], {}
    for k in range(8):
        for bit in (1, 2, 4):
            if not k & bit:
                eid[(k, k | bit)] = len(medges) + 1
                medges.append(((k, k | bit), len(medges) + 1))
    quads = {1: (0, 4, 6, 2), 2: (1, 3, 7, 5), 3: (0, 1, 5, 4), 4: (2, 6, 7, 3), 5: (0, 2, 3, 1), 6: (4, 5, 7, 6)}
    mtris = []
    for f, (a, b, c, d) in quads.items():
        mtris += [((a, b, c), f), ((a, c, d), f)]
    write(out + "/model.mesh", 3, mn, [("Edges", medges), ("Triangles", mtris)], list(range(8)))
    idx = lambda i, j, k: (k * (n + 1) + j) * (n + 1) + i
    def on(v): return 0 if v == 0 else (1 if v == n else -1)
    nodes, corners = [], []
    for k in range(n + 1):
        for j in range(n + 1):
            for i in range(n + 1):
                p = [i * h, j * h, k * h]
                for a, v in enumerate((i, j, k)):
                    if 0 < v < n:
                        p[a] += 0.5 * h * wobble(idx(i, j, k), a + 1)
                s = [on(i), on(j), on(k)]
                ref = 0
                if -1 not in s:
                    ref = cid(s[0], s[1], s[2]) + 1
                    corners.append(idx(i, j, k))
                nodes.append((tuple(p), ref))
    # edges of the cube: runs along one axis with the other two on walls
    edges = []
    for (ka, kb), r in [(e, eid[e]) for e in sorted(eid)]:
        a = [(ka >> t) & 1 for t in range(3)]
        b = [(kb >> t) & 1 for t in range(3)]
        axis = [t for t in range(3) if a[t] != b[t]][0]
        for s in range(n):
            p, q = [a[t] * n for t in range(3)], [a[t] * n for t in range(3)]
            p[axis], q[axis] = s, s + 1
            edges.append(((idx(*p), idx(*q)), r))
    bquads, hexes = [], []
    for k in range(n):
        for j in range(n):
            for i in range(n):
                hexes.append(((idx(i, j, k), idx(i + 1, j, k), idx(i + 1, j + 1, k), idx(i, j + 1, k),
                               idx(i, j, k + 1), idx(i + 1, j, k + 1), idx(i + 1, j + 1, k + 1), idx(i, j + 1, k + 1)), 1))
    for u in range(n):
        for v in range(n):
            bquads += [((idx(0, u, v), idx(0, u, v + 1), idx(0, u + 1, v + 1), idx(0, u + 1, v)), 1),
                       ((idx(n, u, v), idx(n, u + 1, v), idx(n, u + 1, v + 1), idx(n, u, v + 1)), 2),
                       ((idx(u, 0, v), idx(u + 1, 0, v), idx(u + 1, 0, v + 1), idx(u, 0, v + 1)), 3),
                       ((idx(u, n, v), idx(u, n, v + 1), idx(u + 1, n, v + 1), idx(u + 1, n, v)), 4),
                       ((idx(u, v, 0), idx(u, v + 1, 0), idx(u + 1, v + 1, 0), idx(u + 1, v, 0)), 5),
                       ((idx(u, v, n), idx(u + 1, v, n), idx(u + 1, v + 1, n), idx(u, v + 1, n)), 6)]
    write(out + "/mesh.mesh", 3, nodes, [("Edges", edges), ("Quadrilaterals", bquads), ("Hexahedra", hexes)], corners)
EOF
}

# check_boundary IN OUT L: vertices unchanged, nodes of each boundary
# element still on its wall (x, y or z exactly 0 or L where the input had it).
check_boundary() {
  "$PY" - "$1" "$2" "$3" <<'EOF'
import sys
def read(path):
    toks = open(path).read().split()
    i, dim, pts, corners = 0, 3, [], []
    while i < len(toks):
        t = toks[i]
        if t == "Dimension": dim = int(toks[i + 1]); i += 2
        elif t == "Vertices":
            n = int(toks[i + 1]); i += 2
            for _ in range(n):
                pts.append([float(v) for v in toks[i:i + dim]]); i += dim + 1
        elif t == "Corners":
            n = int(toks[i + 1]); corners = [int(v) - 1 for v in toks[i + 2:i + 2 + n]]; i += 2 + n
        else: i += 1
    return pts, corners
a, ca = read(sys.argv[1])
b, cb = read(sys.argv[2])
L = float(sys.argv[3])
assert len(a) == len(b) and ca == cb
for c in ca:
    assert a[c] == b[c], ("vertex moved", c, a[c], b[c])
walls = 0
for p, q in zip(a, b):
    for x, y in zip(p, q):
        if x in (0.0, L):
            walls += 1
            assert y == x, ("left its wall", p, q)
print(walls)
EOF
}

@test "quads of a square: better worst mean ratio, vertices fixed, sides kept, exit 0" {
  gen quads 6
  run -0 --separate-stderr "$PAM_BIN/smooth" -i "$OUT/mesh.mesh" --model "$OUT/model.mesh" -o "$OUT/s.mesh" --json "$OUT/r.json"
  [ "$(json_value "$OUT/r.json" "r['schema']")" = "pam.report/1" ]
  [ "$(json_value "$OUT/r.json" "r['tool']")" = "smooth" ]
  [ "$(json_value "$OUT/r.json" "r['status']")" = "done" ]
  [ "$(json_value "$OUT/r.json" "r['after']['inverted']")" = 0 ]
  [ "$(json_value "$OUT/r.json" "r['after']['worst_mean_ratio'] > r['before']['worst_mean_ratio'] + 0.05")" = True ]
  [ "$(json_value "$OUT/r.json" "r['nodes']['fixed']")" = 4 ]
  [ "$(json_value "$OUT/r.json" "r['nodes']['curve']")" = 20 ]
  [ "$(json_value "$OUT/r.json" "r['nodes']['free']")" = 25 ]
  [ "$(json_value "$OUT/r.json" "'seconds' in r")" = False ]
  [[ "$stderr" == *"smooth: "*"mean ratio: worst"* ]]
  run -0 check_boundary "$OUT/mesh.mesh" "$OUT/s.mesh" 4.0
  [ "$output" -ge 28 ]  # coordinates on a wall: 2 per corner, 1 per side node
}

@test "every method on triangles: no inverted element, worst never worse for smart and optimize" {
  gen tris 6
  for m in laplace smart optimize regularized; do
    run -0 "$PAM_BIN/smooth" -q -i "$OUT/mesh.mesh" --model "$OUT/model.mesh" -o "$OUT/$m.mesh" --method "$m" \
      --iterations 5 --json "$OUT/$m.json"
    [ "$(json_value "$OUT/$m.json" "r['after']['inverted']")" = 0 ]
    [ "$(json_value "$OUT/$m.json" "r['method']")" = "$m" ]
    run -0 check_boundary "$OUT/mesh.mesh" "$OUT/$m.mesh" 4.0
    [ "$output" -ge 28 ]
  done
  for m in smart optimize; do
    [ "$(json_value "$OUT/$m.json" "r['after']['worst_mean_ratio'] >= r['before']['worst_mean_ratio']")" = True ]
  done
}

@test "hexes of a cube: face nodes stay on their faces, edge nodes on their edges" {
  gen hexes 4
  run -0 "$PAM_BIN/smooth" -q -i "$OUT/mesh.mesh" --model "$OUT/model.mesh" -o "$OUT/s.vtk" --json "$OUT/r.json"
  [ "$(json_value "$OUT/r.json" "r['after']['inverted']")" = 0 ]
  [ "$(json_value "$OUT/r.json" "r['after']['worst_mean_ratio'] > r['before']['worst_mean_ratio']")" = True ]
  [ "$(json_value "$OUT/r.json" "(r['nodes']['fixed'], r['nodes']['curve'], r['nodes']['surface'], r['nodes']['free'])")" = "(8, 36, 54, 27)" ]
  run -0 "$PAM_BIN/smooth" -q -i "$OUT/mesh.mesh" --model "$OUT/model.mesh" -o "$OUT/s.mesh"
  run -0 check_boundary "$OUT/mesh.mesh" "$OUT/s.mesh" 4.0
  [ "$output" -ge 98 ]
}

@test "the same inputs give byte-identical outputs and reports" {
  gen hexes 3
  run -0 "$PAM_BIN/smooth" -q -i "$OUT/mesh.mesh" --model "$OUT/model.mesh" -o "$OUT/a.mesh" --json "$OUT/a.json"
  run -0 "$PAM_BIN/smooth" -q -i "$OUT/mesh.mesh" --model "$OUT/model.mesh" -o "$OUT/b.mesh" --json "$OUT/b.json"
  cmp "$OUT/a.mesh" "$OUT/b.mesh"
  sed 's/"output": ".*"/X/' "$OUT/a.json" > "$OUT/a.cmp"
  sed 's/"output": ".*"/X/' "$OUT/b.json" > "$OUT/b.cmp"
  cmp "$OUT/a.cmp" "$OUT/b.cmp"
}

@test "--only-below with --layers smooths only the poor region" {
  gen quads 8
  run -0 "$PAM_BIN/smooth" -q -i "$OUT/mesh.mesh" --model "$OUT/model.mesh" -o "$OUT/all.mesh" --json "$OUT/all.json"
  run -0 "$PAM_BIN/smooth" -q -i "$OUT/mesh.mesh" --model "$OUT/model.mesh" -o "$OUT/r.mesh" \
    --only-below "shape<0.7" --layers 1 --json "$OUT/r.json"
  [ "$(json_value "$OUT/r.json" "r['only_below'] == ['shape<0.7']")" = True ]
  [ "$(json_value "$OUT/r.json" "0 < r['elements_selected'] < 64")" = True ]
  [ "$(json_value "$OUT/r.json" "r['nodes']['moved'] < r['nodes']['total'] - 4")" = True ]
  [ "$(json_value "$OUT/r.json" "r['after']['worst_mean_ratio'] > r['before']['worst_mean_ratio']")" = True ]
  [ "$(json_value "$OUT/all.json" "r['elements_selected']")" = 64 ]
}

@test "an inverted element that cannot be untangled: exit 1, mesh and report written" {
  gen quads 2
  # Reverse the corner quad at the origin: all its corners lie on the
  # boundary, two of them on vertices, so no move can fix it.
  "$PY" - "$OUT/mesh.mesh" <<'EOF'
import sys
p = sys.argv[1]
lines = open(p).read().split("\n")
q = lines.index("Quadrilaterals")
a, b, c, d, r = lines[q + 2].split()
lines[q + 2] = " ".join([a, d, c, b, r])
open(p, "w").write("\n".join(lines))
EOF
  run -1 --separate-stderr "$PAM_BIN/smooth" -i "$OUT/mesh.mesh" --model "$OUT/model.mesh" -o "$OUT/s.mesh" --json "$OUT/r.json"
  [ -f "$OUT/s.mesh" ]
  [ "$(json_value "$OUT/r.json" "r['status']")" = "inverted elements remain" ]
  [ "$(json_value "$OUT/r.json" "r['exit_code']")" = 1 ]
  [ "$(json_value "$OUT/r.json" "r['after']['inverted'] >= 1")" = True ]
  # Where: the reversed quad is the file's first, listed 1-based with its ref.
  [ "$(json_value "$OUT/r.json" "len(r['inverted_elements']) == r['after']['inverted']")" = True ]
  [ "$(json_value "$OUT/r.json" "[(e['type'], e['index'], e['ref']) for e in r['inverted_elements']][0]")" = "('quadrilateral', 1, 1)" ]
  [[ "$stderr" == *"smooth: warning: "*" inverted elements remain; the first: quadrilateral 1 (ref 1) at ("* ]]
}

@test "a mesh classified on an entity the model lacks: exit 3, one error line, nothing written" {
  gen quads 3
  sed -i 's/^\(.*\) 4$/\1 9/' "$OUT/mesh.mesh"  # side 4 -> side 9 (and corner 4 -> 9)
  run -3 --separate-stderr "$PAM_BIN/smooth" -i "$OUT/mesh.mesh" --model "$OUT/model.mesh" -o "$OUT/s.mesh" --json "$OUT/r.json"
  [[ "$stderr" == "smooth: error: "*"which the model does not have"* ]]
  [ "$(printf '%s\n' "$stderr" | wc -l)" = 1 ]
  [ ! -e "$OUT/s.mesh" ]
  [ ! -e "$OUT/r.json" ]
}

@test "usage errors exit 2 and name the problem" {
  gen quads 2
  run -2 --separate-stderr "$PAM_BIN/smooth" -i "$OUT/mesh.mesh" --model "$OUT/model.mesh"
  [[ "$stderr" == *"no output mesh"* ]]
  run -2 --separate-stderr "$PAM_BIN/smooth" -i "$OUT/mesh.mesh" -o "$OUT/s.mesh"
  [[ "$stderr" == *"no model"* ]]
  run -2 --separate-stderr "$PAM_BIN/smooth" -i "$OUT/mesh.mesh" --model "$OUT/model.mesh" -o "$OUT/s.mesh" --method jiggle
  [[ "$stderr" == *"--method"* ]]
  run -2 --separate-stderr "$PAM_BIN/smooth" -i "$OUT/mesh.mesh" --model "$OUT/model.mesh" -o "$OUT/s.mesh" --only-below "inverted==0"
  [[ "$stderr" == *"--only-below needs a metric"* ]]
  [ ! -e "$OUT/s.mesh" ]
}

@test "a bad --only-below expression or a missing model file: exit 3" {
  gen quads 2
  run -3 --separate-stderr "$PAM_BIN/smooth" -i "$OUT/mesh.mesh" --model "$OUT/model.mesh" -o "$OUT/s.mesh" --only-below "wobble<2"
  [[ "$stderr" == "smooth: error: bad requirement 'wobble<2'"* ]]
  run -3 --separate-stderr "$PAM_BIN/smooth" -i "$OUT/mesh.mesh" --model "$OUT/missing.mesh" -o "$OUT/s.mesh"
  [[ "$stderr" == "smooth: error: "*"missing.mesh"* ]]
  [ ! -e "$OUT/s.mesh" ]
}

# need_booster: the booster cases smooth the mesh the pipeline's refine
# made, against the mesh refine started from. The pipeline runs once per
# file, at the first case that needs it; the example is built by an
# incremental make (instant when it is already built).
need_booster() {
  [ -f "$BATS_FILE_TMPDIR/booster/summary.json" ] && return 0
  local top ex
  top=$(cd "$BATS_TEST_DIRNAME/../.." && pwd)
  ex="$top/examples/booster/out"
  make -s -C "$top/examples" booster > "$BATS_FILE_TMPDIR/make.log" 2>&1 || { cat "$BATS_FILE_TMPDIR/make.log"; return 1; }
  env BIN="$PAM_BIN" "$top/scripts/adapt" --mesh "$ex/mesh-old.mesh" --from "$ex/model-old.msh" \
    --to "$ex/model-new.msh" -o "$BATS_FILE_TMPDIR/booster" -- BIN="$PAM_BIN" > "$BATS_FILE_TMPDIR/adapt.log" 2>&1 || true
  [ -f "$BATS_FILE_TMPDIR/booster/summary.json" ] || { cat "$BATS_FILE_TMPDIR/adapt.log"; return 1; }
}

# booster_stage STAGE KEY: a field of a stage's report in the pipeline's summary.
booster_stage() {
  "$PY" -c 'import json,sys
s = json.load(open(sys.argv[1]))
print(next(x["report"][sys.argv[3]] for x in s["stages"] if x["stage"] == sys.argv[2]))' \
    "$BATS_FILE_TMPDIR/booster/summary.json" "$1" "$2"
}

# booster_smooth ARGS...: smooth refine's output on the new booster model.
booster_smooth() {
  run --separate-stderr "$PAM_BIN/smooth" -q -i "$(booster_stage refine output)" --model "$(booster_stage smooth model)" \
    --vt "$(booster_stage smooth vt)" --method optimize --iterations 2 "$@"
}

GATE=(--require "inverted==0" --require "radius_edge<=2.5" --require "min_dihedral>=5")

@test "booster: --keep holds the gate a refined mesh passes, whole or only where refine changed it" {
  need_booster
  refined=$(booster_stage refine output)
  run -0 "$PAM_BIN/quality" -q -i "$refined" "${GATE[@]}"
  booster_smooth --keep "radius_edge<=2.5" --keep "min_dihedral>=5" -o "$OUT/whole.mesh" --json "$OUT/whole.json"
  [ "$status" -eq 0 ]
  run -0 "$PAM_BIN/quality" -q -i "$OUT/whole.mesh" "${GATE[@]}"
  [ "$(json_value "$OUT/whole.json" "r['keep']")" = "['radius_edge<=2.5', 'min_dihedral>=5']" ]
  [ "$(json_value "$OUT/whole.json" "r['changed_from'], r['changed_elements']")" = "(None, None)" ]
  [ "$(json_value "$OUT/whole.json" "r['moves_refused_by_keep'] >= 0 and r['nodes']['moved'] > 0")" = True ]

  booster_smooth --changed-from "$(booster_stage refine input)" --layers 2 \
    --keep "radius_edge<=2.5" --keep "min_dihedral>=5" -o "$OUT/local.mesh" --json "$OUT/local.json"
  [ "$status" -eq 0 ]
  run -0 "$PAM_BIN/quality" -q -i "$OUT/local.mesh" "${GATE[@]}"
  # refine changed some elements, the region is them and two rings, smaller than the mesh
  [ "$(json_value "$OUT/local.json" "0 < r['changed_elements'] < r['elements_selected'] < r['before']['elements']")" = True ]
  [ "$(json_value "$OUT/local.json" "0 < r['nodes']['moved'] <= r['nodes']['movable'] < r['nodes']['total']")" = True ]
  [ "$(json_value "$OUT/local.json" "r['after']['inverted']")" = 0 ]
  for j in whole local; do
    run -0 "$PY" "$BATS_TEST_DIRNAME/../tools/check_json_schema.py" "$BATS_TEST_DIRNAME/../../schemas/smooth-report.schema.json" "$OUT/$j.json"
  done
}

@test "booster: one thread, two or three give byte-identical meshes and reports" {
  # The optimisation sweeps move the nodes of one colour at once
  # (node_colouring.h); no element holds two of them, so the thread count
  # cannot change the result.
  need_booster
  for t in 1 2 3; do
    booster_smooth --threads "$t" -o "$OUT/t$t.meshb" --json "$OUT/t$t.json"
    [ "$status" -eq 0 ]
    sed "s|t$t\\.meshb|tN.meshb|" "$OUT/t$t.json" > "$OUT/t$t.norm.json"
  done
  [ "$(json_value "$OUT/t1.json" "r['nodes']['moved'] > 1000")" = True ]
  cmp "$OUT/t1.meshb" "$OUT/t2.meshb"
  cmp "$OUT/t1.meshb" "$OUT/t3.meshb"
  cmp "$OUT/t1.norm.json" "$OUT/t2.norm.json"
  cmp "$OUT/t1.norm.json" "$OUT/t3.norm.json"
  run -2 --separate-stderr "$PAM_BIN/smooth" -i "$OUT/t1.meshb" --model "$(booster_stage smooth model)" \
    --threads 0 -o "$OUT/t0.meshb"
  [[ "$stderr" == *"--threads"* ]]
  [ ! -e "$OUT/t0.meshb" ]
}

# booster_keep_copy: examples/booster's mesh reassigned onto the 1.5x
# stretch with --interior keep (the interior nodes where they were), which
# leaves 1890 of its 31708 tets inverted; writes $OUT/copied.meshb and the
# compiled models.
booster_example() { echo "$(cd "$BATS_TEST_DIRNAME/../.." && pwd)/examples/booster/out"; }
booster_keep_copy() {
  local ex
  ex=$(booster_example)
  make -s -C "$ex/../.." booster > "$BATS_FILE_TMPDIR/make.log" 2>&1 || { cat "$BATS_FILE_TMPDIR/make.log"; return 1; }
  "$PAM_BIN/compile-model" -q -i "$ex/model-old.msh" -o "$OUT/old.pamodel"
  "$PAM_BIN/compile-model" -q -i "$ex/model-new.msh" -o "$OUT/new.pamodel"
  "$PAM_BIN/vtcopy" -q --from "$OUT/old.pamodel" --to "$OUT/new.pamodel" -o "$OUT/new.vt.json" --map "$OUT/map.json"
  run -1 "$PAM_BIN/reassign" -q -i "$ex/mesh-old.mesh" --from "$OUT/old.pamodel" --to "$OUT/new.pamodel" \
    --map "$OUT/map.json" --vt "$OUT/new.vt.json" --interior keep -o "$OUT/copied.meshb" --json "$OUT/reassign.json"
}

@test "booster after reassign --interior keep: the regularized untangler leaves nothing inverted, beta leaves half" {
  booster_keep_copy
  [ "$(json_value "$OUT/reassign.json" "r['validity']['inverted']")" = 1890 ]
  run -0 --separate-stderr "$PAM_BIN/smooth" -q -i "$OUT/copied.meshb" --model "$OUT/new.pamodel" --vt "$OUT/new.vt.json" \
    --method optimize --iterations 2 -o "$OUT/regularized.meshb" --json "$OUT/regularized.json"
  [ "$(json_value "$OUT/regularized.json" "r['untangler'], r['before']['inverted'], r['inverted_after_untangling'], r['after']['inverted'], r['inverted_elements']")" = "('regularized', 1890, 0, 0, [])" ]
  [ "$(json_value "$OUT/regularized.json" "0 < r['untangling_sweeps'] <= 10 and r['after']['worst_mean_ratio'] > 0.2")" = True ]
  run -0 "$PAM_BIN/quality" -q -i "$OUT/regularized.meshb" --require "inverted==0"
  # Untangling moves the nodes of a colour at once, too: any thread count, the same mesh.
  for t in 1 3; do
    run -0 "$PAM_BIN/smooth" -q -i "$OUT/copied.meshb" --model "$OUT/new.pamodel" --vt "$OUT/new.vt.json" \
      --method optimize --iterations 2 --threads "$t" -o "$OUT/t$t.meshb"
    cmp "$OUT/t$t.meshb" "$OUT/regularized.meshb"
  done
  # The copy's elements, valid and conforming; and the boundary nodes moved
  # on their faces and edges: of the copy's 2352 nodes off their entities
  # (reassign's placement measured on the geometry mesh), the few left are
  # nodes smoothing did not move.
  for m in copied regularized; do
    "$PAM_BIN/pam_check_invariants" "$OUT/$m.meshb" --model "$(booster_example)/model-new.msh" \
      --vt "$OUT/new.vt.json" --reference "$OUT/copied.meshb" --same-connectivity --json - > "$OUT/$m.invariants.json" || true
  done
  off='int((next(c["detail"] for c in r["checks"] if c["check"] == "nodes-on-model").split() or ["0"])[0])'
  [ "$(json_value "$OUT/regularized.invariants.json" "[c['check'] for c in r['checks'] if not c['passed'] and c['check'] != 'nodes-on-model']")" = "[]" ]
  [ "$(json_value "$OUT/copied.invariants.json" "$off")" = 2352 ]
  [ "$(json_value "$OUT/regularized.invariants.json" "$off < 24")" = True ]
  run -1 --separate-stderr "$PAM_BIN/smooth" -i "$OUT/copied.meshb" --model "$OUT/new.pamodel" --vt "$OUT/new.vt.json" \
    --untangler beta --method optimize --iterations 2 -o "$OUT/beta.meshb" --json "$OUT/beta.json"
  [ "$(json_value "$OUT/beta.json" "r['untangler'], r['status']")" = "('beta', 'inverted elements remain')" ]
  [ "$(json_value "$OUT/beta.json" "500 < r['after']['inverted'] < 1890")" = True ]
  [ "$(json_value "$OUT/beta.json" "len(r['inverted_elements']) == 100 and all(e['type'] == 'tetrahedron' and 1 <= e['index'] <= 31708 for e in r['inverted_elements'])")" = True ]
  [[ "$stderr" == *"smooth: warning: "*" inverted elements remain; the first: tetrahedron "* ]]
  for j in regularized beta; do
    run -0 "$PY" "$BATS_TEST_DIRNAME/../tools/check_json_schema.py" "$BATS_TEST_DIRNAME/../../schemas/smooth-report.schema.json" "$OUT/$j.json"
  done
}

@test "booster: --changed-from the mesh itself selects no element and moves nothing" {
  need_booster
  refined=$(booster_stage refine output)
  booster_smooth --changed-from "$refined" --layers 2 -o "$OUT/same.mesh" --json "$OUT/same.json"
  [ "$status" -eq 0 ]
  [ "$(json_value "$OUT/same.json" "r['changed_from'] == '$refined'")" = True ]
  [ "$(json_value "$OUT/same.json" "(r['changed_elements'], r['elements_selected'], r['nodes']['movable'], r['nodes']['moved'])")" = "(0, 0, 0, 0)" ]
  [ "$(json_value "$OUT/same.json" "r['moves_refused_by_keep'], r['keep']")" = "(0, [])" ]
}

@test "--changed-from unions with --only-below; --keep on a square holds a shape floor" {
  gen quads 8
  run -0 "$PAM_BIN/smooth" -q -i "$OUT/mesh.mesh" --model "$OUT/model.mesh" -o "$OUT/poor.mesh" \
    --only-below "shape<0.7" --json "$OUT/poor.json"
  run -0 "$PAM_BIN/smooth" -q -i "$OUT/mesh.mesh" --model "$OUT/model.mesh" -o "$OUT/both.mesh" \
    --only-below "shape<0.7" --changed-from "$OUT/mesh.mesh" --json "$OUT/both.json"
  [ "$(json_value "$OUT/both.json" "r['changed_elements']")" = 0 ]
  [ "$(json_value "$OUT/both.json" "r['elements_selected']")" = "$(json_value "$OUT/poor.json" "r['elements_selected']")" ]
  cmp "$OUT/poor.mesh" "$OUT/both.mesh"
  # a floor on the input's worst shape: held by every method
  "$PAM_BIN/quality" -q -i "$OUT/mesh.mesh" --require "shape>=0" --json "$OUT/q.json"
  worst=$(json_value "$OUT/q.json" "repr(r['requirements'][0]['worst'])")
  for m in laplace smart optimize regularized; do
    run -0 "$PAM_BIN/smooth" -q -i "$OUT/mesh.mesh" --model "$OUT/model.mesh" -o "$OUT/$m.mesh" --method "$m" \
      --keep "shape>=$worst" --json "$OUT/$m.json"
    run -0 "$PAM_BIN/quality" -q -i "$OUT/$m.mesh" --require "shape>=$worst"
  done
}

@test "--keep and --changed-from: bad expressions and files exit 3 and say why, counts are accepted" {
  gen quads 3
  run -3 --separate-stderr "$PAM_BIN/smooth" -i "$OUT/mesh.mesh" --model "$OUT/model.mesh" -o "$OUT/s.mesh" --keep "wobble<2"
  [[ "$stderr" == "smooth: error: bad requirement 'wobble<2'"* ]]
  run -3 --separate-stderr "$PAM_BIN/smooth" -i "$OUT/mesh.mesh" --model "$OUT/model.mesh" -o "$OUT/s.mesh" --keep "size_max<=1.4"
  [[ "$stderr" == "smooth: error: bad requirement 'size_max<=1.4'"*"target size"* ]]
  run -3 --separate-stderr "$PAM_BIN/smooth" -i "$OUT/mesh.mesh" --model "$OUT/model.mesh" -o "$OUT/s.mesh" \
    --changed-from "$OUT/missing.mesh"
  [[ "$stderr" == "smooth: error: "*"missing.mesh"* ]]
  [ ! -e "$OUT/s.mesh" ]
  run -0 "$PAM_BIN/smooth" -q -i "$OUT/mesh.mesh" --model "$OUT/model.mesh" -o "$OUT/s.mesh" --keep "inverted==0" \
    --json "$OUT/r.json"
  [ "$(json_value "$OUT/r.json" "r['keep'], r['moves_refused_by_keep']")" = "(['inverted==0'], 0)" ]
}

@test "booster: --figures gives --only-below the region it measures, and figures of another mesh are refused" {
  need_booster
  refined=$(booster_stage refine output)
  run -0 "$PAM_BIN/quality" -q -i "$refined" --metrics radius_edge,min_dihedral --figures-out "$OUT/refined.figures"
  region=(--only-below "tet:radius_edge>2" --only-below "tet:min_dihedral<15" --layers 1)
  booster_smooth "${region[@]}" -o "$OUT/measured.meshb" --json "$OUT/measured.json"
  [ "$status" -eq 0 ]
  booster_smooth "${region[@]}" --figures "$OUT/refined.figures" -o "$OUT/taken.meshb" --json "$OUT/taken.json"
  [ "$status" -eq 0 ]
  cmp "$OUT/measured.meshb" "$OUT/taken.meshb"
  [ "$(json_value "$OUT/taken.json" "r['elements_selected'] > 0")" = True ]
  "$PY" -c 'import json,sys; a,b=(json.load(open(f)) for f in sys.argv[1:]); a["output"]=b["output"]; sys.exit(a != b)' \
    "$OUT/measured.json" "$OUT/taken.json"
  # The copy's figures are not the refined mesh's.
  run -0 "$PAM_BIN/quality" -q -i "$(booster_stage smooth output)" --metrics radius_edge,min_dihedral \
    --figures-out "$OUT/other.figures"
  booster_smooth "${region[@]}" --figures "$OUT/other.figures" -o "$OUT/other.meshb"
  [ "$status" -eq 3 ]
  [ "${#stderr_lines[@]}" -eq 1 ]
  [[ "$stderr" == "smooth: error: figures of another mesh '$OUT/other.figures': they were not measured on the input mesh" ]]
  [ ! -e "$OUT/other.meshb" ]
}
