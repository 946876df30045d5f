#!/usr/bin/env bats
# The invariant checker (tests/tools/check_invariants.cpp) must catch what it
# is for: each test corrupts a good mesh in one way with a small python edit
# and asserts the check that fails and the line the user sees. The good mesh
# is a cube of Kuhn tets (two volume regions, split at x = L/2) generated
# here, with boundary triangles, edges and corners classified on a cube model.

bats_require_minimum_version 1.5.0

setup() {
  : "${PAM_BIN:?set PAM_BIN to the folder holding the pam executables}"
  CHECK="$PAM_BIN/pam_check_invariants"
  OUT="$BATS_TEST_TMPDIR/out"
  mkdir -p "$OUT"
  PY=/usr/bin/python3
  gen_cube "$OUT/good.mesh" 4
  gen_cube "$OUT/model.mesh" 1
}

# gen_cube PATH N: the cube [0,4]^3 as N^3 grid cubes of six Kuhn tets each
# (positively oriented), refs: tets 1 (x < 2) or 2, boundary triangles on
# face 1 + 2*axis + side, edges on edge 1 + 4*axis + offsets, corners =
# vertex 1 + ix + 2 iy + 4 iz. N = 1 is the model's geometry mesh.
gen_cube() {
  "$PY" - "$1" "$2" <<'EOF'
import sys, itertools
path, n = sys.argv[1], int(sys.argv[2])
L = 4.0
h = L / n
idx = lambda i, j, k: (k * (n + 1) + j) * (n + 1) + i
nodes = [(i * h, j * h, k * h) for k in range(n + 1) for j in range(n + 1) for i in range(n + 1)]
def det(a, b, c, d):
    u = [b[t] - a[t] for t in range(3)]; v = [c[t] - a[t] for t in range(3)]; w = [d[t] - a[t] for t in range(3)]
    return u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0])
tets = []
for i, j, k in itertools.product(range(n), repeat=3):
    for perm in itertools.permutations(range(3)):
        p = [i, j, k]; t = [idx(*p)]
        for a in perm:
            p[a] += 1; t.append(idx(*p))
        if det(*[nodes[v] for v in t]) < 0: t[2], t[3] = t[3], t[2]
        cx = sum(nodes[v][0] for v in t) / 4
        tets.append((t, 1 if cx < L / 2 or n == 1 else 2))
faces = {}
for t, r in tets:
    for f in ((t[1], t[2], t[3]), (t[0], t[3], t[2]), (t[0], t[1], t[3]), (t[0], t[2], t[1])):
        faces.setdefault(tuple(sorted(f)), []).append(f)
def on(v, a): return nodes[v][a] in (0.0, L)
tris = []
for key in sorted(faces):
    if len(faces[key]) != 1: continue
    f = faces[key][0]
    a = next(a for a in range(3) if all(nodes[v][a] == nodes[f[0]][a] for v in f) and on(f[0], a))
    tris.append((f, 1 + 2 * a + (nodes[f[0]][a] == L)))
edges = []
for a in range(3):
    b, c = [x for x in range(3) if x != a]
    for sb, sc in itertools.product((0, 1), repeat=2):
        for s in range(n):
            p = [0, 0, 0]; p[b] = sb * n; p[c] = sc * n; p[a] = s; q = list(p); q[a] += 1
            edges.append(((idx(*p), idx(*q)), 1 + 4 * a + sb + 2 * sc))
corners = [idx(i * n, j * n, k * n) for k in (0, 1) for j in (0, 1) for i in (0, 1)]
refs = [0] * len(nodes)
for c in corners:
    x, y, z = nodes[c]; refs[c] = 1 + int(x == L) + 2 * int(y == L) + 4 * int(z == L)
with open(path, "w") as out:
    out.write("MeshVersionFormatted 2\nDimension 3\nVertices\n%d\n" % len(nodes))
    for p, r in zip(nodes, refs): out.write("%r %r %r %d\n" % (p + (r,)))
    for name, elems in (("Edges", edges), ("Triangles", tris), ("Tetrahedra", tets)):
        out.write("%s\n%d\n" % (name, len(elems)))
        for e, r in elems: out.write(" ".join(str(v + 1) for v in e) + " %d\n" % r)
    out.write("Corners\n%d\n%s\nEnd\n" % (len(corners), "\n".join(str(c + 1) for c in corners)))
EOF
}

# edit IN OUT CODE: runs CODE with M = {keyword: rows} of a MEDIT ASCII file
# (rows are lists of strings, indices 1-based as in the file) and writes OUT.
edit() {
  "$PY" - "$1" "$2" "$3" <<'EOF'
import sys
src, dst, code = sys.argv[1:4]
tok = open(src).read().split("\n")
M, order, i = {}, [], 0
lines = [l.split() for l in tok if l.strip()]
dim = None
while i < len(lines):
    key = lines[i][0]
    if key in ("MeshVersionFormatted", "Dimension"):
        if key == "Dimension": dim = int(lines[i][1])
        order.append((key, lines[i][1])); i += 1; continue
    if key == "End": break
    count = int(lines[i + 1][0]); M[key] = [list(r) for r in lines[i + 2:i + 2 + count]]
    order.append((key, None)); i += 2 + count
exec(code)
with open(dst, "w") as f:
    for key, value in order:
        if value is not None: f.write("%s %s\n" % (key, value)); continue
        f.write("%s\n%d\n" % (key, len(M[key])))
        for r in M[key]: f.write(" ".join(r) + "\n")
    f.write("End\n")
EOF
}

@test "the good mesh passes every check, with its model, against itself" {
  run -0 "$CHECK" "$OUT/good.mesh" --model "$OUT/model.mesh" --reference "$OUT/good.mesh" \
    --same-connectivity --volumes-preserved 1e-12 --kept-fraction-min 1
  [ -z "$output" ]
}

@test "--json - reports every check in a stable order, on stdout" {
  run -0 --separate-stderr "$CHECK" "$OUT/good.mesh" --model "$OUT/model.mesh" --reference "$OUT/good.mesh" \
    --volumes-preserved 1e-12 --kept-fraction-min 1 --json -
  echo "$output" > "$OUT/report.json"
  run -0 "$PY" -c '
import json, sys
r = json.load(open(sys.argv[1]))
assert r["schema"] == "pam.check_invariants/1" and r["failures"] == 0 and r["exit_code"] == 0, r
names = [c["check"] for c in r["checks"]]
for n in ("inverted", "conformity", "boundary-faces-referenced", "boundary-ref-set", "boundary-refs-kept",
          "volumes-preserved", "kept-fraction", "nodes-on-model"):
    assert n in names, n
assert all(c["passed"] for c in r["checks"])
values = {c["check"]: c["value"] for c in r["checks"]}
assert values["nodes-on-model"] == 0 and values["volumes-preserved"] == 0 and values["kept-fraction"] == 1, values
assert values["inverted"] is None
print(names)' "$OUT/report.json"
}

@test "a flipped tet is inverted" {
  edit "$OUT/good.mesh" "$OUT/bad.mesh" 't = M["Tetrahedra"][17]; t[2], t[3] = t[3], t[2]'
  run -1 "$CHECK" "$OUT/bad.mesh"
  [[ "$output" == *"FAIL inverted: 1 found; first: tetrahedron 17"* ]]
}

@test "a removed boundary triangle leaves a boundary face without its ref" {
  edit "$OUT/good.mesh" "$OUT/bad.mesh" 'del M["Triangles"][5]'
  run -1 "$CHECK" "$OUT/bad.mesh"
  [[ "$output" == *"FAIL boundary-faces-referenced: 1 found"* ]]
  # Against a reference that covered its boundary, the same loss fails too.
  run -1 "$CHECK" "$OUT/bad.mesh" --reference "$OUT/good.mesh"
  [[ "$output" == *"FAIL boundary-faces-referenced: 1 found"* ]]
}

@test "a boundary triangle whose ref changed is caught against the reference" {
  # Triangle 0 lies on some face; give it the ref of another face.
  edit "$OUT/good.mesh" "$OUT/bad.mesh" 'r = M["Triangles"][0]; r[3] = "6" if r[3] != "6" else "5"'
  run -0 "$CHECK" "$OUT/bad.mesh"
  run -1 "$CHECK" "$OUT/bad.mesh" --reference "$OUT/good.mesh"
  [[ "$output" == *"FAIL boundary-refs-kept: 1 unchanged boundary elements changed ref; first: triangle 0 has ref"* ]]
  # On the model, its nodes are now claimed by a face they are not on.
  run -1 "$CHECK" "$OUT/bad.mesh" --model "$OUT/model.mesh"
  [[ "$output" == *"FAIL nodes-on-model:"* ]]
}

@test "a face ref lost or invented changes the set of boundary refs" {
  edit "$OUT/good.mesh" "$OUT/bad.mesh" '
for r in M["Triangles"]:
    if r[3] == "4": r[3] = "40"'
  run -1 "$CHECK" "$OUT/bad.mesh" --reference "$OUT/good.mesh"
  [[ "$output" == *"FAIL boundary-ref-set: refs lost: 4; refs added: 40"* ]]
  run -1 "$CHECK" "$OUT/bad.mesh" --model "$OUT/model.mesh"
  [[ "$output" == *"FAIL entities-in-model: 1 entities the model lacks: face 40"* ]]
}

@test "a node moved off its face, and a corner moved off its vertex, are off the model" {
  # Node 6 (0-based; grid point (1, 1, 0)) lies inside face 5 (z = 0).
  edit "$OUT/good.mesh" "$OUT/bad.mesh" 'M["Vertices"][6][2] = "0.01"'
  run -1 "$CHECK" "$OUT/bad.mesh" --model "$OUT/model.mesh"
  [[ "$output" == *"FAIL nodes-on-model: 1 nodes off their entities; first: node 6 is 0.01 from face 5"* ]]
  # Within a looser tolerance (0.01 / diagonal 6.93 = 0.0014) it passes.
  run -0 "$CHECK" "$OUT/bad.mesh" --model "$OUT/model.mesh" --geometry-tol 0.002
  # A corner slid along edge 1 stays on it and on faces 3 and 5, but leaves
  # its vertex, the other two edges and the face x = 0 it was on.
  edit "$OUT/good.mesh" "$OUT/bad.mesh" 'M["Vertices"][0][0] = "0.5"'
  run -1 "$CHECK" "$OUT/bad.mesh" --model "$OUT/model.mesh"
  [[ "$output" == *"FAIL nodes-on-model: 1 nodes off their entities; first: node 0 is 0.5 from vertex 1, "*"edge 5, "*"edge 9, "*"face 1;"* ]]
  [[ "$output" != *"edge 1,"* && "$output" != *"face 3"* && "$output" != *"face 5"* ]]
}

@test "a node moved across the region interface changes both region volumes" {
  # Node (2, 1, 1) in grid units is inside the cube on the plane x = 2 between
  # regions 1 and 2: moving it along x keeps the total and the boundary, so
  # only the per-region check can see it.
  edit "$OUT/good.mesh" "$OUT/bad.mesh" 'M["Vertices"][(1 * 5 + 1) * 5 + 2][0] = "2.3"'
  run -0 "$CHECK" "$OUT/bad.mesh" --reference "$OUT/good.mesh" --same-connectivity --model "$OUT/model.mesh"
  run -1 "$CHECK" "$OUT/bad.mesh" --reference "$OUT/good.mesh" --volumes-preserved 1e-9
  [[ "$output" == *"FAIL volumes-preserved: region 1: "*"; region 2: "*"(tolerance 1e-09)"* ]]
  [[ "${#lines[@]}" -eq 1 ]]
}

@test "changed connectivity and elements not kept are caught" {
  # Two tets renumbered onto a new node: connectivity differs, kept fraction drops.
  edit "$OUT/good.mesh" "$OUT/bad.mesh" '
M["Vertices"].append(["1.5", "1.5", "1.5", "0"])
M["Tetrahedra"][3][0] = str(len(M["Vertices"]))'
  run -1 "$CHECK" "$OUT/bad.mesh" --reference "$OUT/good.mesh" --same-connectivity
  [[ "$output" == *"FAIL same-connectivity: 126 nodes, reference 125"* ]]
  run -1 "$CHECK" "$OUT/bad.mesh" --reference "$OUT/good.mesh" --kept-fraction-min 1
  [[ "$output" == *"FAIL kept-fraction: 383 of 384 reference elements kept"* ]]
  run -0 "$CHECK" "$OUT/good.mesh" --reference "$OUT/good.mesh" --kept-fraction-min 1
}

@test "a tet ref changed is another connectivity and another set of regions" {
  edit "$OUT/good.mesh" "$OUT/bad.mesh" 'M["Tetrahedra"][0][4] = "7"'
  run -1 "$CHECK" "$OUT/bad.mesh" --reference "$OUT/good.mesh" --same-connectivity --volumes-preserved 1e-9
  [[ "$output" == *"FAIL same-connectivity: tetrahedron 0 has ref 7, reference 1"* ]]
  [[ "$output" == *"region 7 added"* ]]
}

@test "unreadable input exits 3 with the tool's error line; usage errors exit 2" {
  run -3 "$CHECK" "$OUT/missing.mesh"
  [[ "$output" == "pam_check_invariants: error: "*"missing.mesh"* ]]
  printf 'MeshVersionFormatted 2\nDimension 3\nVertices\n2\n0 0 0 0\n' > "$OUT/truncated.mesh"
  run -3 "$CHECK" "$OUT/truncated.mesh"
  run -3 "$CHECK" "$OUT/good.mesh" --reference "$OUT/missing.mesh"
  run -2 "$CHECK" "$OUT/good.mesh" --same-connectivity
  [[ "$output" == *"need --reference"* ]]
  run -2 "$CHECK"
}
