"""The old design model of a user's own part: the .geo as given (its
DefineConstant values are the old design) meshed by gmsh as the examples'
design models are (-2, -save_parametric, MSH 4.1), at --hgeo, or, when none
is given, at a quarter of the old mesh's mean boundary edge length (the
examples use about a quarter of the analysis size). Copies the old mesh
beside it and writes the size used."""

import argparse
import shutil
import subprocess
import sys

import meshio
import numpy as np


def mean_boundary_edge(path):
    m = meshio.read(path)
    faces = [c.data for c in m.cells if c.type in ("triangle", "quad")]
    if not faces:
        faces = [c.data for c in m.cells if c.type == "line"]
    lengths = []
    for f in faces:
        k = f.shape[1]
        for i in range(k):
            a, b = f[:, i], f[:, (i + 1) % k] if k > 2 else f[:, 1]
            lengths.append(np.linalg.norm(m.points[a] - m.points[b], axis=1))
    if not lengths:
        raise SystemExit("old_model: error: '%s' has no boundary elements to measure its size by; give hgeo=H" % path)
    return float(np.concatenate(lengths).mean())


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--geo", required=True)
    ap.add_argument("--mesh", required=True)
    ap.add_argument("--hgeo", default="")
    ap.add_argument("--gmsh", default="gmsh")
    ap.add_argument("--out-mesh", required=True)
    ap.add_argument("--out-model", required=True)
    ap.add_argument("--out-hgeo", required=True)
    a = ap.parse_args()
    hgeo = float(a.hgeo) if a.hgeo else mean_boundary_edge(a.mesh) / 4
    rc = subprocess.run([a.gmsh, a.geo, "-nopopup", "-format", "msh41", "-2", "-setnumber", "h", "%g" % hgeo,
                         "-save_parametric", "-o", a.out_model]).returncode
    if rc != 0:
        print("old_model: error: gmsh could not mesh '%s' (exit %d)" % (a.geo, rc), file=sys.stderr)
        return 1
    shutil.copyfile(a.mesh, a.out_mesh)
    with open(a.out_hgeo, "w") as f:
        f.write("%g\n" % hgeo)
    return 0


if __name__ == "__main__":
    sys.exit(main())
