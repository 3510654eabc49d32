#!/usr/bin/env python3
"""Writes small-office/small-office.pgm + .yaml: the floor plan the room tests segment.

12 x 8 m at 0.05 m/px (240 x 160 px), walls 0.15 m: a 2.2 m corridor (rows 60-103) with
three rooms north of it and two south of it, each behind a 0.9 m door, and a 0.4 x 0.4 m
pillar in the south-west room. Expected automatic rooms: 6 (the corridor and five rooms).
Run from this folder: python3 make_small_office.py
"""
W, H = 240, 160
FREE, WALL = 254, 0  # map_saver's shades

img = [[WALL] * W for _ in range(H)]


def fill(c0, r0, c1, r1, v):
    """Cells [c0, c1] x [r0, r1], inclusive."""
    for r in range(r0, r1 + 1):
        for c in range(c0, c1 + 1):
            img[r][c] = v


fill(3, 60, 236, 103, FREE)  # corridor
for c0, c1, door in [(3, 82, 20), (86, 162, 100), (166, 236, 200)]:  # north rooms
    fill(c0, 3, c1, 56, FREE)
    fill(door, 57, door + 17, 59, FREE)
for c0, c1, door in [(3, 118, 60), (122, 236, 180)]:  # south rooms
    fill(c0, 107, c1, 156, FREE)
    fill(door, 104, door + 17, 106, FREE)
fill(40, 125, 47, 132, WALL)  # pillar

with open("small-office/small-office.pgm", "wb") as f:
    f.write(b"P5\n%d %d\n255\n" % (W, H))
    f.write(bytes(v for row in img for v in row))
with open("small-office/small-office.yaml", "w") as f:
    f.write("image: small-office.pgm\nmode: trinary\nresolution: 0.05\norigin: [-1.0, 2.0, 0.0]\n"
            "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
