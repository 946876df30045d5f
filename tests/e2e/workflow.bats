#!/usr/bin/env bats
# The design-study workflow (workflow/Snakefile) on plate2d: four variants,
# one of which changes the plate's topology (a hole wider than the plate,
# which vtcopy refuses), run with --cores 2; the CSV against each variant's
# summary.json; a second run does nothing; a changed row reruns only its
# variant. And scripts/render's pictures: not blank, and different where
# the mesh changed.

bats_require_minimum_version 1.5.0

setup_file() {
  : "${PAM_BIN:?set PAM_BIN to the folder holding the pam executables}"
  export TOP=$(cd "$BATS_TEST_DIRNAME/../.." && pwd)
  export PY=/usr/bin/python3
  export STUDY="$BATS_FILE_TMPDIR/study"
  # sx 0.5: coarsen runs; sx 6: refine runs; radius 1.6: the copy passes;
  # radius 4.5: the hole cuts the plate in two, vtcopy refuses.
  printf 'sx\tradius\n0.5\t1.2\n6\t1.2\n1\t1.6\n1\t4.5\n' > "$BATS_FILE_TMPDIR/params.tsv"
  # A field on the old mesh, carried to each final mesh (field=).
  make -s -C "$TOP/examples" plate2d >&2
  "$PY" - "$TOP/examples/plate2d/out/mesh-old.mesh" "$BATS_FILE_TMPDIR/u.vtk" <<'PY'
import sys, meshio
m = meshio.read(sys.argv[1])
u = 2 * m.points[:, 0] + 3 * m.points[:, 1] + 1
meshio.write(sys.argv[2], meshio.Mesh(m.points, m.cells, point_data={"u": u}), file_format="vtk", binary=False)
PY
  export FIELD="$BATS_FILE_TMPDIR/u.vtk"
  snakemake -s "$TOP/workflow/Snakefile" --cores 2 --keep-going --directory "$STUDY" \
    --config example=plate2d params="$BATS_FILE_TMPDIR/params.tsv" bin="$PAM_BIN" field="$FIELD" -q \
    > "$BATS_FILE_TMPDIR/first.log" 2>&1 || { cat "$BATS_FILE_TMPDIR/first.log" >&3; return 1; }
}

@test "a four-variant study: every variant ends, one CSV row each with the figures of its summary.json, the refused one as refused" {
  run -0 "$PY" - "$STUDY" <<'PY'
import csv, json, os, sys
study = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(study, "results.csv"))))
assert [(r["sx"], r["radius"]) for r in rows] == [("0.5", "1.2"), ("6.0", "1.2"), ("1.0", "1.6"), ("1.0", "4.5")], rows
by = {r["radius"] + "/" + r["sx"]: r for r in rows}
refused = by["4.5/1.0"]
assert refused["ended"] == "vtcopy refused" and refused["exit"] == "1" and refused["failed_stage"] == "vtcopy", refused
assert refused["elements"] == "" and refused["final_gate_passed"] == "", refused
assert refused["transfer"] == "no final mesh", refused
for r in rows:
    if r is refused:
        continue
    summary = json.load(open(os.path.join(study, "variants", r["variant"], "run", "summary.json")))
    reports = {s["stage"]: s["report"] for s in summary["stages"]}
    assert r["ended"] == "passed" and r["exit"] == "0", r
    assert r["final_gate_passed"] == str(summary["final_gate_passed"]), (r, summary["final_gate_passed"])
    refine, coarsen = reports.get("refine"), reports.get("coarsen")
    assert r["insertions"] == (str(refine["insertions"]["total"]) if refine else ""), (r, refine)
    assert r["collapses"] == (str(coarsen["collapses"]["total"]) if coarsen else ""), (r, coarsen)
    final = reports["final-gate"]
    assert int(r["elements"]) == final["counts"]["triangles"], (r, final["counts"])
    assert float(r["triangles_radius_edge_max"]) == final["metrics"]["triangles"]["radius_edge"]["max"], r
    assert r["invariants"] == "ok", r
    assert r["stages"].split() == [s["stage"] for s in summary["stages"]], r
    assert r["transfer"] == "done", r
    # The original was read once for the study: each run was given its
    # .meshb, and wrote no copy of it.
    run = os.path.join(study, "variants", r["variant"], "run")
    assert not os.path.exists(os.path.join(run, "old.meshb")), r["variant"]
    # Its density gate read the original's targets, measured once.
    density = reports.get("density")
    assert density["options"]["targets"].endswith("old/mesh-old.targets"), density["options"]
    assert density["options"]["size_from"] == "", density["options"]
    import meshio
    f = meshio.read(os.path.join(study, "variants", r["variant"], "field.vtk"))
    assert len(f.point_data["u"]) == len(f.points), r["variant"]
assert by["1.2/0.5"]["collapses"] not in ("", "0"), by["1.2/0.5"]
assert by["1.2/6.0"]["insertions"] not in ("", "0"), by["1.2/6.0"]
for name in ("kept", "worst-quality"):
    assert os.path.getsize(os.path.join(study, "plots", name + ".png")) > 1000, name
table = open(os.path.join(study, "table.md")).read().splitlines()
assert len(table) == 2 + 4 and "vtcopy refused" in table[-1], table
PY
}

@test "a second run of the same study does nothing" {
  run -0 snakemake -s "$TOP/workflow/Snakefile" --cores 2 --directory "$STUDY" -n \
    --config example=plate2d params="$BATS_FILE_TMPDIR/params.tsv" bin="$PAM_BIN" field="$FIELD"
  [[ "$output" == *"Nothing to be done"* ]]
}

@test "changing one row of the table reruns that variant only" {
  cp "$BATS_FILE_TMPDIR/params.tsv" "$BATS_TEST_TMPDIR/params.tsv"
  sed -i 's/^6\t1.2$/5\t1.2/' "$BATS_TEST_TMPDIR/params.tsv"
  grep -q '^5' "$BATS_TEST_TMPDIR/params.tsv"
  before=$(stat -c %Y "$STUDY/variants/sx~0.5+radius~1.2/result.json")
  run -0 snakemake -s "$TOP/workflow/Snakefile" --cores 2 --directory "$STUDY" \
    --config example=plate2d params="$BATS_TEST_TMPDIR/params.tsv" bin="$PAM_BIN" field="$FIELD"
  # One model, one pipeline run, one row, one picture, then the collection.
  [ "$(grep -c '^rule adapt:' <<< "$output")" -eq 1 ]
  [ "$(grep -c '^rule variant_model:' <<< "$output")" -eq 1 ]
  [[ "$output" == *"sx~5.0+radius~1.2"* ]]
  [[ "$output" != *"rule compile_old:"* ]]
  [ "$(stat -c %Y "$STUDY/variants/sx~0.5+radius~1.2/result.json")" = "$before" ]
  [ "$(grep -c '^sx~5.0+radius~1.2,' "$STUDY/results.csv")" -eq 1 ]
}

@test "render: old and final mesh side by side, not blank, different where the mesh changed" {
  run="$STUDY/variants/sx~0.5+radius~1.2/run"
  run -0 "$TOP/scripts/render" "$STUDY/old/mesh-old.mesh" "$run/final.mesh" --lineage "$run/lineage.json" \
    -o "$BATS_TEST_TMPDIR/lineage.png"
  run -0 "$TOP/scripts/render" "$STUDY/old/mesh-old.mesh" "$run/final.mesh" --quality radius_edge --bin "$PAM_BIN" \
    -o "$BATS_TEST_TMPDIR/quality.png"
  # The old mesh against itself: the two halves the same picture, but for
  # the odd pixel of an edge that falls between two (a few hundred of the
  # 264,000 here).
  run -0 "$TOP/scripts/render" "$STUDY/old/mesh-old.mesh" "$STUDY/old/mesh-old.mesh" --title-new "old mesh" \
    -o "$BATS_TEST_TMPDIR/same.png"
  run -0 "$PY" - "$BATS_TEST_TMPDIR" <<'PY'
import os, sys
from PIL import Image
d = sys.argv[1]
def halves(name):
    im = Image.open(os.path.join(d, name)).convert("RGB")
    w, h = im.size
    # The titles and the legend are left out: the meshes only.
    band = (0, 40, w // 2, h - 40)
    return im.crop(band), im.crop((w // 2, 40, w, h - 40))
def drawn(im):
    px = im.getdata()
    return sum(1 for p in px if p != (255, 255, 255)) / len(px)
def differing(a, b):
    return sum(1 for p, q in zip(a.getdata(), b.getdata()) if p != q) / (a.size[0] * a.size[1])
for name in ("lineage.png", "quality.png"):
    old, new = halves(name)
    assert drawn(old) > 0.01 and drawn(new) > 0.01, (name, drawn(old), drawn(new))
    assert differing(old, new) > 0.01, (name, differing(old, new))
old, new = halves("same.png")
assert drawn(old) > 0.01 and differing(old, new) < 0.002, differing(old, new)
PY
}

@test "render: an unreadable mesh is bad input, named on one line, and nothing is written" {
  printf 'MeshVersionFormatted 2\nDimension 3\nVertices\nx\n' > "$BATS_TEST_TMPDIR/bad.mesh"
  run -3 --separate-stderr "$TOP/scripts/render" "$BATS_TEST_TMPDIR/bad.mesh" -o "$BATS_TEST_TMPDIR/bad.png"
  [[ "$stderr" == "render: error: cannot read '$BATS_TEST_TMPDIR/bad.mesh'"* ]]
  [ "$(wc -l <<< "$stderr")" -eq 1 ]
  [ ! -e "$BATS_TEST_TMPDIR/bad.png" ]
}

@test "a study of a user's own .geo and old mesh (geo= mesh=): the .geo as given is the old design, the geometry size from the mesh" {
  printf 'sx\n1.5\n' > "$BATS_TEST_TMPDIR/own.tsv"
  run -0 snakemake -s "$TOP/workflow/Snakefile" --cores 2 --directory "$BATS_TEST_TMPDIR/own" -q \
    --config params="$BATS_TEST_TMPDIR/own.tsv" geo="$TOP/examples/plate2d/plate2d.geo" \
    mesh="$TOP/examples/plate2d/out/mesh-old.mesh" bin="$PAM_BIN"
  # A quarter of the old mesh's mean boundary edge.
  run -0 "$PY" - "$BATS_TEST_TMPDIR/own" <<'PY'
import csv, os, sys
d = sys.argv[1]
h = float(open(os.path.join(d, "old", "hgeo")).read())
assert 0.1 < h < 0.5, h
rows = list(csv.DictReader(open(os.path.join(d, "results.csv"))))
assert len(rows) == 1 and rows[0]["ended"] == "passed" and rows[0]["invariants"] == "ok", rows
assert os.path.getsize(os.path.join(d, "variants", rows[0]["variant"], "before-after.png")) > 1000
PY
}

@test "a study without a parameter table, or with an example pam does not have, says so in one line" {
  run snakemake -s "$TOP/workflow/Snakefile" --cores 1 --directory "$BATS_TEST_TMPDIR/none" -n --config example=plate2d
  [ "$status" -ne 0 ]
  [[ "$output" == *"workflow: error: give --config params=TSV"* ]]
  printf 'sx\n1.5\n' > "$BATS_TEST_TMPDIR/p.tsv"
  run snakemake -s "$TOP/workflow/Snakefile" --cores 1 --directory "$BATS_TEST_TMPDIR/none" -n \
    --config example=nosuch params="$BATS_TEST_TMPDIR/p.tsv"
  [ "$status" -ne 0 ]
  [[ "$output" == *"workflow: error: no bundled example 'nosuch'"* ]]
}
