#!/bin/sh
# Regenerates the MSH 4.1 samples the reader tests use (gmsh 4.8).
# Mesh.SaveParametric=1 writes each node's u (on curves) or u v (on surfaces).
set -eu
cd "$(dirname "$0")"
gmsh tiny.geo -3 -format msh41 -save_parametric -o tiny_ascii.msh >/dev/null
gmsh tiny.geo -3 -format msh41 -save_parametric -bin -o tiny_binary.msh >/dev/null
gmsh tiny2d.geo -2 -format msh41 -save_parametric -o tiny2d_ascii.msh >/dev/null
gmsh tiny2d.geo -2 -format msh41 -save_parametric -bin -o tiny2d_binary.msh >/dev/null
gmsh tiny2d.geo -2 -format msh22 -o tiny2d_v22.msh >/dev/null
