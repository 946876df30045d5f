#!/usr/bin/python3
"""List the entities of a MSH 4.1 file with their bounding boxes and
boundaries: what one reads to write a .vt.json by hand."""

import sys

import msh41

msh = msh41.read(sys.argv[1])
for dim in range(4):
    for tag, e in sorted(msh.entities[dim].items()):
        box = " ".join("%.4g" % v for v in e.bbox)
        print(f"dim {dim} tag {tag:4d} bbox [{box}] bounded by {e.bounding}")
