#!/usr/bin/python3
"""Check that design models built from one .geo with different parameters have
the same entities: the same tags in every dimension and the same boundary of
each entity. vtcopy's id-first correspondence relies on this (gmsh keeps tags
when the construction is the same); a parameter that changes the construction
shows up here, not three tools later.

Usage: check_tags.py REFERENCE.msh OTHER.msh [OTHER.msh ...]; exit 1 on a
difference, naming it."""

import sys

import msh41


def signature(msh):
    return {dim: {tag: sorted(abs(b) for b in e.bounding) for tag, e in ents.items()}
            for dim, ents in msh.entities.items()}


def main():
    if len(sys.argv) < 3:
        print("usage: check_tags.py REFERENCE.msh OTHER.msh [OTHER.msh ...]", file=sys.stderr)
        sys.exit(2)
    try:
        ref_path = sys.argv[1]
        ref = signature(msh41.read(ref_path))
        failed = False
        for path in sys.argv[2:]:
            other = signature(msh41.read(path))
            for dim in range(4):
                a, b = ref[dim], other[dim]
                if sorted(a) != sorted(b):
                    only_ref = sorted(set(a) - set(b))
                    only_other = sorted(set(b) - set(a))
                    print(f"check_tags: '{path}': dimension {dim} tags differ from '{ref_path}': "
                          f"only in reference {only_ref}, only here {only_other}", file=sys.stderr)
                    failed = True
                    continue
                for tag in sorted(a):
                    if a[tag] != b[tag]:
                        print(f"check_tags: '{path}': entity {tag} of dimension {dim} is bounded by "
                              f"{b[tag]}, in '{ref_path}' by {a[tag]}", file=sys.stderr)
                        failed = True
        sys.exit(1 if failed else 0)
    except (msh41.MshError, OSError) as e:
        msh41.die("check_tags", str(e))


if __name__ == "__main__":
    main()
