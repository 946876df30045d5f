#!/usr/bin/python3
"""Writes the MEDIT bad-input corpus (tests/data/bad/medit-*.mesh, *.meshb).

Each file is small and wrong in exactly one way; tests/e2e/bad_input_medit.bats
checks that every tool rejects it with exit 3 and one line naming the file
(and, for ASCII, the line). Rerun after editing: python3 make_medit_cases.py
"""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))

# A valid tetrahedron; the ASCII cases change one thing in it.
GOOD = """MeshVersionFormatted 2
Dimension 3
Vertices
4
0.000000 0.000000 0.000000 1
1.000000 0.000000 0.000000 2
0.000000 1.000000 0.000000 3
0.000000 0.000000 1.000000 4
Triangles
2
1 2 3 10
1 2 4 11
Tetrahedra
1
1 2 3 4 100
End
"""


def ascii_cases():
    lines = GOOD.splitlines(keepends=True)
    yield "medit-empty.mesh", b""
    # Cut in the middle of the third vertex (line 7): the count still fits.
    yield "medit-truncated-vertices.mesh", "".join(lines[:6]).encode() + b"0.000000 1.00"
    # Cut inside the second triangle (line 12) of two.
    yield "medit-truncated-elements.mesh", "".join(lines[:11]).encode() + b"1 2 4  "
    yield "medit-negative-count.mesh", GOOD.replace("Triangles\n2\n", "Triangles\n-2\n").encode()
    yield "medit-huge-count.mesh", GOOD.replace("Tetrahedra\n1\n", "Tetrahedra\n1000000000000\n").encode()
    yield "medit-index-zero.mesh", GOOD.replace("1 2 4 11", "0 2 4 11").encode()
    yield "medit-index-past-count.mesh", GOOD.replace("1 2 3 4 100", "1 2 3 5 100").encode()
    yield "medit-nan.mesh", GOOD.replace("1.000000 0.000000 0.000000 2", "1.000000 nan 0.000000 2").encode()
    yield "medit-inf.mesh", GOOD.replace("0.000000 0.000000 1.000000 4", "0.000000 0.000000 inf 4").encode()
    yield "medit-no-version.mesh", GOOD.replace("MeshVersionFormatted 2\n", "").encode()
    yield "medit-garbage.mesh", bytes((i * 97 + 13) % 256 for i in range(200))


def meshb(version=2, offsets=None, count=None, cut=None, code=1):
    """A version-2 .meshb of one tetrahedron, optionally broken."""
    out = bytearray()

    def i32(v):
        out.extend(struct.pack("<i", v))

    i32(code)
    i32(version)
    i32(3), i32(20), i32(3)  # Dimension at 8, next at 20
    n = 4
    vertices_next = 20 + 12 + n * 28
    i32(4), i32(vertices_next if offsets is None else offsets), i32(n if count is None else count)
    for k in range(n):
        xyz = [0.0, 0.0, 0.0]
        if k:
            xyz[k - 1] = 1.0
        out.extend(struct.pack("<3d", *xyz))
        i32(k + 1)
    i32(8), i32(vertices_next + 12 + 20), i32(1)
    for v in (1, 2, 3, 4, 100):
        i32(v)
    i32(54), i32(0)
    return bytes(out[:cut] if cut else out)


def meshb_huge_count():
    """Version 4 (64-bit counts): 10^12 vertices announced in a tiny file."""
    out = bytearray(struct.pack("<ii", 1, 4))
    out += struct.pack("<iqi", 3, 24, 3)
    out += struct.pack("<iqq", 4, 0, 10**12)
    out += struct.pack("<4d", 0, 0, 0, 0)
    return bytes(out)


def binary_cases():
    yield "medit-bad-code.meshb", meshb(code=7)
    yield "medit-truncated.meshb", meshb(cut=80)
    yield "medit-offset-past-end.meshb", meshb(offsets=1 << 20)
    yield "medit-huge-count.meshb", meshb_huge_count()


def main():
    for name, data in list(ascii_cases()) + list(binary_cases()):
        with open(os.path.join(HERE, name), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
