#!/usr/bin/env bats
# The example models (examples/): a few small ones are built from a copy of
# the folder, and their outputs are checked with meshio and a plain reading
# of the MSH $Entities: element types, refs = mesh-model ids, corners, the
# same entity tags in the old and new design models, node counts near the
# paper's, nodes on the design geometry, and Make's incremental and
# failure behaviour. booster is not built here (it takes a minute); its
# counts are checked by its own Make run.

bats_require_minimum_version 1.5.0

PY=/usr/bin/python3

setup_file() {
  export EX="$BATS_FILE_TMPDIR/examples"
  mkdir -p "$EX"
  cp -r "$BATS_TEST_DIRNAME/../../examples/." "$EX/"
  rm -rf "$EX"/*/out
  make -s -C "$EX" plate2d dodecahedron notch lshape tube > "$BATS_FILE_TMPDIR/make.log" 2>&1 \
    || { cat "$BATS_FILE_TMPDIR/make.log" >&3; return 1; }
}

# check PYTHON-CODE: runs it with meshio and helpers defined; fails on assert.
check() {
  run "$PY" - "$EX" <<PYEOF
import sys, meshio, collections
ex = sys.argv[1]

def entities(path):
    """{dim: set of tags} from the \$Entities section of a MSH 4.1 file."""
    lines = open(path).read().split("\n")
    i = lines.index("\$Entities")
    counts = [int(w) for w in lines[i + 1].split()]
    out, k = {}, i + 2
    for dim in range(4):
        out[dim] = set(int(lines[k + j].split()[0]) for j in range(counts[dim]))
        k += counts[dim]
    return out

def refs(path):
    m = meshio.read(path, file_format="medit")
    by_type = collections.defaultdict(set)
    for block, r in zip(m.cells, m.cell_data["medit:ref"]):
        by_type[block.type].update(int(v) for v in r)
    return m, dict(by_type)

def corners(path):
    words = open(path).read().split()
    i = words.index("Corners")
    n = int(words[i + 1])
    return [int(w) for w in words[i + 2:i + 2 + n]]

$1
PYEOF
  [ "$status" -eq 0 ] || { echo "$output"; return 1; }
}

@test "every example builds its outputs" {
  for e in plate2d dodecahedron notch lshape tube; do
    for f in model-old.msh model-new.msh mesh-old.mesh tags.ok; do
      [ -s "$EX/$e/out/$f" ] || [ "$f" = tags.ok -a -e "$EX/$e/out/$f" ] || { echo "missing $e/out/$f"; return 1; }
    done
  done
  [ -s "$EX/notch/out/model-wide.msh" ]
}

@test "design models are MSH 4.1 with entities and parametric coordinates" {
  check '
for e in ("plate2d", "dodecahedron", "notch", "lshape", "tube"):
    text = open(f"{ex}/{e}/out/model-old.msh").read()
    assert text.startswith("$MeshFormat\n4.1 0 8\n"), e
    assert "$Entities" in text, e
    # some node blocks are parametric: header "dim tag 1 count"
    lines = text.split("$Nodes\n")[1].split("$EndNodes")[0].split("\n")
    nblocks = int(lines[0].split()[0])
    k, parametric = 1, 0
    for _ in range(nblocks):
        dim, tag, param, count = (int(w) for w in lines[k].split())
        parametric += param
        if param:
            assert len(lines[k + 1 + count].split()) == 3 + dim, (e, lines[k + 1 + count])
        k += 1 + 2 * count
    assert parametric > 0, e
'
}

@test "old and new design models have the same entity tags" {
  check '
for e, other in (("plate2d", "new"), ("dodecahedron", "new"), ("notch", "new"), ("notch", "wide"), ("lshape", "new"), ("tube", "new")):
    a = entities(f"{ex}/{e}/out/model-old.msh")
    b = entities(f"{ex}/{e}/out/model-{other}.msh")
    assert a == b, (e, other)
assert entities(f"{ex}/dodecahedron/out/model-old.msh")[2] == set(range(1, 13))
'
}

@test "check_tags.py refuses two models with different entities, naming the dimension" {
  run -1 --separate-stderr "$PY" "$EX/tools/check_tags.py" "$EX/plate2d/out/model-old.msh" "$EX/dodecahedron/out/model-old.msh"
  [[ "$stderr" == *"dimension 0 tags differ"* ]] || { echo "$stderr"; return 1; }
}

@test "plate2d: a 2D graded triangle mesh of about 169 nodes, faces and curves as refs" {
  check '
m, r = refs(f"{ex}/plate2d/out/mesh-old.mesh")
assert 169 * 0.75 <= len(m.points) <= 169 * 1.25, len(m.points)
assert set(r) == {"line", "triangle"}, r
assert r["triangle"] == entities(f"{ex}/plate2d/out/model-old.msh")[2]
assert r["line"] == entities(f"{ex}/plate2d/out/model-old.msh")[1]
assert "Dimension 2" in open(f"{ex}/plate2d/out/mesh-old.mesh").read()
import numpy as np
tri = m.cells_dict["triangle"]; p = m.points
e = np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]])
length = np.linalg.norm(p[e[:, 0]] - p[e[:, 1]], axis=1)
assert length.max() > 2.5 * length.min(), "not graded"
assert len(corners(f"{ex}/plate2d/out/mesh-old.mesh")) == 5  # 4 plate corners + 1 on the hole
'
}

@test "dodecahedron: a triangle surface mesh of about 290 nodes on 12 faces, 30 edges, 20 corners" {
  check '
m, r = refs(f"{ex}/dodecahedron/out/mesh-old.mesh")
assert 290 * 0.75 <= len(m.points) <= 290 * 1.25, len(m.points)
assert set(r) == {"line", "triangle"}, r
model = entities(f"{ex}/dodecahedron/out/model-old.msh")
assert r["triangle"] == model[2] == set(range(1, 13)) and r["line"] == model[1] and len(model[1]) == 30, r
c = corners(f"{ex}/dodecahedron/out/mesh-old.mesh")
assert len(c) == 20
import numpy as np
# every node on the dodecahedron: distance to the centre between inradius and circumradius
d = np.linalg.norm(m.points, axis=1)
assert d.max() <= 3 ** 0.5 + 1e-9 and d.min() >= 1.1135, (d.min(), d.max())
'
}

@test "notch: hexes on the mesh model, the slot's faces composed into face 100, no node inside the slot" {
  check '
m, r = refs(f"{ex}/notch/out/mesh-old.mesh")
assert set(r) == {"line", "quad", "hexahedron"}, r
assert r["hexahedron"] == {1}
assert r["quad"] == {1, 2, 4, 5, 6, 100}, r["quad"]
assert {200, 201} <= r["line"] and not (r["line"] & {6, 7, 8, 9, 10, 13, 22, 23, 24}), r["line"]
p = m.points
inside = (p[:, 0] > 4.35) & (p[:, 0] < 4.65) & (p[:, 2] > 2.2)
assert not inside.any(), p[inside]
assert len(corners(f"{ex}/notch/out/mesh-old.mesh")) == 8
'
}

@test "lshape: all-hex, fillet composed, every node of the composite face on the top face or the fillet" {
  check '
import numpy as np
m, r = refs(f"{ex}/lshape/out/mesh-old.mesh")
assert set(r) == {"line", "quad", "hexahedron"}, r
assert r["quad"] == {1, 2, 3, 6, 7, 8, 9, 100}, r["quad"]
assert {200, 201} <= r["line"] and not (r["line"] & {3, 4, 13, 14, 16})
p = m.points
quads = m.cells_dict["quad"]; qref = np.concatenate([x for x, b in zip(m.cell_data["medit:ref"], m.cells) if b.type == "quad"])
on = p[np.unique(quads[qref == 100])]
off = np.where(on[:, 0] >= 4.4, abs(on[:, 1] - 4), abs(np.hypot(on[:, 0] - 4.4, on[:, 1] - 4.4) - 0.4))
assert off.max() < 1e-9, off.max()
# no inverted hex: positive corner Jacobians
h = m.cells_dict["hexahedron"]
for c, (a, b, d) in {0: (1, 3, 4), 1: (2, 0, 5), 2: (3, 1, 6), 3: (0, 2, 7),
                     4: (7, 5, 0), 5: (4, 6, 1), 6: (5, 7, 2), 7: (6, 4, 3)}.items():
    v = np.einsum("ij,ij->i", np.cross(p[h[:, a]] - p[h[:, c]], p[h[:, b]] - p[h[:, c]]), p[h[:, d]] - p[h[:, c]])
    assert v.min() > 0, (c, v.min())
'
}

@test "msh2medit --decomposed: lshape's mapped mesh (three blocks) has the paved mesh's refs and corners, the cuts dropped; on the paved mesh it gives --match-bbox's file; --match-bbox refuses the blocks" {
  gmsh "$EX/lshape/lshape.geo" -nopopup -format msh41 -3 -setnumber h 1 -setnumber analysis 1 -setnumber mapped 0 \
    -o "$BATS_TEST_TMPDIR/paved.msh" > /dev/null 2>&1
  local to=(--model "$EX/lshape/out/model-old.msh" --vt "$EX/lshape/lshape.vt.json")
  run -0 "$PY" "$EX/tools/msh2medit.py" "$BATS_TEST_TMPDIR/paved.msh" "${to[@]}" --decomposed -o "$BATS_TEST_TMPDIR/d.mesh"
  run -0 "$PY" "$EX/tools/msh2medit.py" "$BATS_TEST_TMPDIR/paved.msh" "${to[@]}" --match-bbox -o "$BATS_TEST_TMPDIR/b.mesh"
  cmp "$BATS_TEST_TMPDIR/d.mesh" "$BATS_TEST_TMPDIR/b.mesh"
  run -0 "$PY" "$EX/tools/msh2medit.py" "$EX/lshape/out/mesh-old.msh" "${to[@]}" --decomposed -o "$BATS_TEST_TMPDIR/mapped.mesh"
  check "
m, r = refs('$BATS_TEST_TMPDIR/mapped.mesh')
_, paved = refs('$BATS_TEST_TMPDIR/d.mesh')
assert r == paved, (r, paved)
# A corner at every model vertex and none where the cuts meet the boundary.
assert len(corners('$BATS_TEST_TMPDIR/mapped.mesh')) == len(corners('$BATS_TEST_TMPDIR/d.mesh')) == 12
assert len(m.cells_dict['hexahedron']) == 216, len(m.cells_dict['hexahedron'])
"
  # Without --decomposed the blocks' cuts have no mesh-model entity.
  run -3 --separate-stderr "$PY" "$EX/tools/msh2medit.py" "$EX/lshape/out/mesh-old.msh" "${to[@]}" --match-bbox \
    -o "$BATS_TEST_TMPDIR/x.mesh"
  [[ "$stderr" == *"not the same shape"* ]] && [ ! -e "$BATS_TEST_TMPDIR/x.mesh" ]
  run -3 --separate-stderr "$PY" "$EX/tools/msh2medit.py" "$EX/lshape/out/mesh-old.msh" "${to[@]}" --match-bbox --decomposed \
    -o "$BATS_TEST_TMPDIR/x.mesh"
  [[ "$stderr" == *"give one"* ]] && [ ! -e "$BATS_TEST_TMPDIR/x.mesh" ]
}

@test "tube: two hex parts, the block composed into volume 100 with its bottom face 101" {
  check '
m, r = refs(f"{ex}/tube/out/mesh-old.mesh")
assert r["hexahedron"] == {3, 100}, r["hexahedron"]
assert 101 in r["quad"] and 5 in r["quad"] and not (r["quad"] & {2, 3, 4}), r["quad"]
'
}

@test "the build is incremental: a second make has nothing to do" {
  run -0 make -q -C "$EX/plate2d" -f ../example.mk
  touch "$EX/plate2d/plate2d.geo"
  run -1 make -q -C "$EX/plate2d" -f ../example.mk
}

@test "a broken .geo fails the build and leaves no analysis mesh behind" {
  cp -r "$EX/plate2d" "$EX/broken"
  rm -rf "$EX/broken/out"
  mv "$EX/broken/plate2d.geo" "$EX/broken/broken.geo"
  echo 'Rectangle(1) = {0, 0;' >> "$EX/broken/broken.geo"
  run make -s -C "$EX/broken" -f ../example.mk
  [ "$status" -ne 0 ]
  [ ! -e "$EX/broken/out/mesh-old.msh" ] && [ ! -e "$EX/broken/out/mesh-old.mesh" ]
}

@test "msh2medit rejects a file that is not MSH 4.1 with exit 3 and one error line" {
  printf '$MeshFormat\n2.2 0 8\n$EndMeshFormat\n' > "$BATS_TEST_TMPDIR/old.msh"
  run -3 --separate-stderr "$PY" "$EX/tools/msh2medit.py" "$BATS_TEST_TMPDIR/old.msh" -o "$BATS_TEST_TMPDIR/x.mesh"
  [[ "$stderr" == "msh2medit: error: '$BATS_TEST_TMPDIR/old.msh':2: expected MSH 4.1"* ]] || { echo "$stderr"; return 1; }
  [ ! -e "$BATS_TEST_TMPDIR/x.mesh" ]
}

@test "msh2medit refuses a volume mesh whose boundary faces were not saved, and says to save with -save_all" {
  cat > "$BATS_TEST_TMPDIR/box.geo" <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Physical Volume(1) = {1};
GEO
  gmsh "$BATS_TEST_TMPDIR/box.geo" -3 -format msh41 -o "$BATS_TEST_TMPDIR/box.msh" > /dev/null 2>&1
  run -3 --separate-stderr "$PY" "$EX/tools/msh2medit.py" "$BATS_TEST_TMPDIR/box.msh" -o "$BATS_TEST_TMPDIR/box.mesh"
  [[ "$stderr" == *"boundary or interface faces of the volume mesh have no triangle/quad"*"Physical groups"*"-save_all"* ]] || { echo "$stderr"; return 1; }
  [ ! -e "$BATS_TEST_TMPDIR/box.mesh" ]
  gmsh "$BATS_TEST_TMPDIR/box.geo" -3 -save_all -format msh41 -o "$BATS_TEST_TMPDIR/all.msh" > /dev/null 2>&1
  run -0 "$PY" "$EX/tools/msh2medit.py" "$BATS_TEST_TMPDIR/all.msh" -o "$BATS_TEST_TMPDIR/all.mesh"
}

@test "msh2medit converts a sphere: its degenerate pole curves, which gmsh does not mesh, are no mesh-model entities" {
  cat > "$BATS_TEST_TMPDIR/ball.geo" <<'GEO'
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 4, 4, 4};
Sphere(2) = {2, 2, 2, 1};
BooleanFragments{ Volume{1}; Delete; }{ Volume{2}; Delete; }
Mesh.MeshSizeMax = 0.8;
GEO
  gmsh "$BATS_TEST_TMPDIR/ball.geo" -2 -format msh41 -save_parametric -o "$BATS_TEST_TMPDIR/model.msh" > /dev/null 2>&1
  gmsh "$BATS_TEST_TMPDIR/ball.geo" -3 -format msh41 -o "$BATS_TEST_TMPDIR/ball.msh" > /dev/null 2>&1
  # The model's $Entities list curves that carry no line element (the poles).
  run -0 "$PY" - "$EX/tools" "$BATS_TEST_TMPDIR/model.msh" <<'PYEOF'
import sys
sys.path.insert(0, sys.argv[1])
import msh41
m = msh41.read(sys.argv[2])
meshed = {t for d, t, _, els in m.blocks if d == 1 and els}
bare = sorted(set(m.entities[1]) - meshed)
assert bare, "no curve without elements: the test no longer exercises degenerate curves"
print(" ".join(map(str, bare)))
PYEOF
  bare=$output
  run -0 "$PY" "$EX/tools/msh2medit.py" "$BATS_TEST_TMPDIR/ball.msh" --model "$BATS_TEST_TMPDIR/model.msh" \
    -o "$BATS_TEST_TMPDIR/ball.mesh"
  check "
m, r = refs('$BATS_TEST_TMPDIR/ball.mesh')
bare = {int(t) for t in '$bare'.split()}
curves = entities('$BATS_TEST_TMPDIR/model.msh')[1]
assert len(r['tetra']) == 2, r['tetra']
assert r['line'] == curves - bare, (r['line'], curves, bare)
"
}
