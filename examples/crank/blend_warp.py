"""Puts the analysis mesh, made without the left wheel's blend, on the design
model that has it: the chamfer takes `inset` = blend_h tan(blend_angle) off
the wheel's radius at its outer face z = 0, tapering to nothing at
z = blend_h. Nodes of the wheel with z in [0, blend_h) move towards the axis
by inset (1 - z / blend_h), scaled from 0 at radius r0 to 1 at the rim R, so
the rim lands on the chamfer's edge and everything inside r0 (the board's
footprint, the tips) stays. Only the wheel's z = 0 layer lies in that range
(layers are h = 0.5 apart, blend_h 0.3), so its nodes stay on the plane z = 0
and no element turns over (the move is under 2% of a layer's width)."""

import math


def warp(x, y, z, R, r0, blend_h, blend_angle):
    rho = math.hypot(x, y)
    if not (0.0 <= z < blend_h) or rho <= r0:
        return x, y, z
    inset = blend_h * math.tan(math.radians(blend_angle))
    move = inset * (1.0 - z / blend_h) * (rho - r0) / (R - r0)
    s = (rho - move) / rho
    return x * s, y * s, z
