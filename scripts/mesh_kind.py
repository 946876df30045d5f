#!/usr/bin/python3
"""Prints what a MEDIT mesh is made of, for the pipeline's branches:
'hex' (hexahedra or quadrilaterals, no simplices), 'tet', 'tri' (triangles
only). Reads only the keyword lines and counts, so it is quick."""
import sys

KEYS = {"Tetrahedra": "tet", "Hexahedra": "hex", "Hexaedra": "hex", "Triangles": "tri", "Quadrilaterals": "quad"}


def kinds(path):
    found = {}
    with open(path, "rb") as f:
        expect_count = None
        for raw in f:
            line = raw.strip()
            if expect_count is not None:
                found[expect_count] = found.get(expect_count, 0) + int(line.split()[0])
                expect_count = None
                continue
            word = line.split(maxsplit=1)[0].decode(errors="replace") if line else ""
            if word in KEYS:
                rest = line.split()[1:]
                if rest:
                    found[KEYS[word]] = found.get(KEYS[word], 0) + int(rest[0])
                else:
                    expect_count = KEYS[word]
    return {k: v for k, v in found.items() if v > 0}


def main():
    k = kinds(sys.argv[1])
    if "hex" in k and "tet" not in k:
        print("hex")
    elif "tet" in k:
        print("tet")
    elif "quad" in k and "tri" not in k:
        print("hex")  # quadrilateral meshes take the sheet route too
    else:
        print("tri")


if __name__ == "__main__":
    main()
