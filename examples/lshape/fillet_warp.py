"""Moves the nodes of the simplified L (sharp inner corner at (t, t + r)) onto
the design geometry with its fillet: along each vertical line x = const of the
horizontal leg, y is scaled so that the leg's top y = t + r lands on the
design's top boundary, which is the fillet arc for t < x < t + r and the top
face y = t beyond. x and z do not change and the scale is positive and
continuous in x, so no element turns over."""

import math


def top(x, t, r):
    if x >= t + r:
        return t
    dx = x - (t + r)
    return t + r - math.sqrt(max(r * r - dx * dx, 0.0))


def warp(x, y, z, t, r):
    if x <= t or y > t + r:
        return x, y, z
    return x, y * top(x, t, r) / (t + r), z
