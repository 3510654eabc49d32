#!/usr/bin/env python3
"""Generates the demo-office example map (no dependencies beyond Python 3's standard library).

Writes, next to this script:
  demo-office.png            the floor plan: free 254, wall 0, outside 205 (map_saver's values)
  demo-office.yaml           its map_server parameters
  demo-office.floorcue.json  the semantic map, without signs (then run `floorcue signs place
                             demo-office.floorcue.json --in-place` and `floorcue fmt` on it)

One floor: a corridor with four congruent 4 x 5 m rooms on each side (six offices, a kitchen
and a meeting room). The walls are point-symmetric: turning the floor plan by 180 degrees about
its centre gives the same picture, so LiDAR alone cannot tell any pose from its twin on the
other side. Only the objects tell the rooms apart; README.md lists what tells which room.
"""

import json
import os
import struct
import zlib

RES = 0.05  # metres per pixel
WALL = 3  # px = 0.15 m
ROOM_W = 80  # px = 4.0 m, along the corridor
ROOM_D = 100  # px = 5.0 m, away from the corridor
CORRIDOR = 40  # px = 2.0 m
DOOR_OFFSET = 10  # px = 0.5 m from the room's left wall, seen from the corridor
DOOR_W = 18  # px = 0.9 m
ROOMS_PER_SIDE = 4
MARGIN = 10  # px of unknown space around the building = 0.5 m

FREE, WALL_SHADE, UNKNOWN = 254, 0, 205

# Building frame in pixels: X right, Y up, (0, 0) = outer south-west corner of the building,
# which is world (0, 0): the map origin is the corner of the margin, (-0.5, -0.5).
B_W = WALL + ROOMS_PER_SIDE * (ROOM_W + WALL)
SOUTH_Y0 = WALL
CORR_Y0 = SOUTH_Y0 + ROOM_D + WALL
NORTH_Y0 = CORR_Y0 + CORRIDOR + WALL
B_H = NORTH_Y0 + ROOM_D + WALL
IMG_W = B_W + 2 * MARGIN
IMG_H = B_H + 2 * MARGIN

# The paper's classes (Table I) with floorcue's default colours (core/map/semantic_map.cpp,
# default_classes()): name, colour, dynamic (stability score below 0.6).
CLASSES = [
    ("sink", "#1f77b4", False), ("door", "#d62728", False), ("oven", "#ff7f0e", False),
    ("whiteboard", "#2ca02c", False), ("table", "#9467bd", False), ("cardboard", "#8c564b", True),
    ("plant", "#17becf", False), ("drawers", "#bcbd22", False), ("sofa", "#e377c2", False),
    ("storage", "#7f7f7f", False), ("chair", "#ffbb78", True), ("extinguisher", "#ff007f", False),
    ("person", "#98df8a", True), ("desk", "#005aa0", False),
]
CATEGORIES = ["office", "corridor", "kitchen", "meeting"]

# Furniture per room in room-local metres (a, b, a2, b2): a along the corridor wall from the
# room's left corner as seen from the corridor, b from the corridor wall into the room (the
# room is a in [0, 4], b in [0, 5]; the door is a in [0.5, 1.4] at b = 0). South rooms are the
# north rooms turned by 180 degrees, so the same local layout reads the same from the door.
OFFICE_101 = [
    ("desk", 0.2, 4.1, 1.8, 4.9), ("desk", 2.2, 4.1, 3.8, 4.9), ("drawers", 1.85, 4.3, 2.15, 4.9),
    ("drawers", 3.55, 2.0, 3.95, 2.6), ("plant", 3.45, 0.15, 3.85, 0.55),
]
OFFICE_102 = [
    ("desk", 0.2, 2.2, 1.0, 3.8), ("desk", 3.0, 2.2, 3.8, 3.8), ("whiteboard", 1.1, 4.9, 2.9, 5.0),
    ("storage", 2.6, 0.0, 3.8, 0.45),
]
KITCHEN = [
    ("oven", 0.0, 2.4, 0.6, 3.0), ("sink", 0.0, 3.2, 0.6, 4.0), ("storage", 0.0, 4.2, 0.6, 5.0),
    ("table", 2.0, 2.2, 3.2, 3.0),
]
OFFICE_103 = [
    ("desk", 2.2, 4.1, 3.8, 4.9), ("drawers", 3.35, 3.3, 3.8, 3.9), ("sofa", 0.0, 2.0, 0.9, 4.0),
    ("plant", 0.1, 4.4, 0.5, 4.8),
]
OFFICE_104 = [
    ("desk", 0.1, 4.1, 1.3, 4.9), ("desk", 1.4, 4.1, 2.6, 4.9), ("desk", 2.7, 4.1, 3.9, 4.9),
    ("storage", 3.55, 1.2, 4.0, 2.4),
]
MEETING = [
    ("table", 0.8, 2.1, 3.2, 3.3), ("whiteboard", 0.9, 4.9, 3.1, 5.0), ("plant", 0.1, 4.5, 0.5, 4.9),
    ("plant", 3.5, 4.5, 3.9, 4.9),
]
OFFICE_105 = [
    ("desk", 0.2, 4.1, 1.8, 4.9), ("desk", 3.2, 1.6, 4.0, 3.2), ("whiteboard", 0.0, 1.5, 0.1, 3.3),
    ("plant", 3.5, 4.5, 3.9, 4.9), ("plant", 3.5, 0.1, 3.9, 0.5),
]
OFFICE_106 = [
    ("desk", 1.2, 4.1, 2.8, 4.9), ("storage", 3.55, 1.0, 4.0, 2.0), ("storage", 3.55, 2.2, 4.0, 3.2),
    ("drawers", 2.85, 4.3, 3.25, 4.9),
]

# (name, category, side, index along the corridor from the west, furniture)
ROOMS = [
    ("Office 101", "office", "north", 0, OFFICE_101),
    ("Office 102", "office", "north", 1, OFFICE_102),
    ("Kitchen", "kitchen", "north", 2, KITCHEN),
    ("Office 103", "office", "north", 3, OFFICE_103),
    ("Office 104", "office", "south", 0, OFFICE_104),
    ("Meeting room", "meeting", "south", 1, MEETING),
    ("Office 105", "office", "south", 2, OFFICE_105),
    ("Office 106", "office", "south", 3, OFFICE_106),
]

# Corridor objects in world metres: extinguishers on its walls, a plant at its east end.
CORRIDOR_OBJECTS = [
    ("extinguisher", 0.4, 7.15, 0.6, 7.3),
    ("extinguisher", 8.3, 5.3, 8.5, 5.45),
    ("plant", 16.1, 6.1, 16.5, 6.5),
]


def m(px):
    """Building pixels -> metres, rounded to keep binary noise out of the JSON."""
    return round(px * RES, 6)


def room_box_px(side, k):
    """Inner free rectangle of a room in building pixels: (x0, y0, x1, y1), half-open."""
    x0 = WALL + k * (ROOM_W + WALL)
    y0 = NORTH_Y0 if side == "north" else SOUTH_Y0
    return x0, y0, x0 + ROOM_W, y0 + ROOM_D


def door_box_px(side, k):
    """The wall gap between a room and the corridor, in building pixels."""
    x0, _, x1, _ = room_box_px(side, k)
    if side == "north":
        return x0 + DOOR_OFFSET, CORR_Y0 + CORRIDOR, x0 + DOOR_OFFSET + DOOR_W, NORTH_Y0
    return x1 - DOOR_OFFSET - DOOR_W, CORR_Y0 - WALL, x1 - DOOR_OFFSET, CORR_Y0


def local_to_world(side, k, a0, b0, a1, b1):
    """Room-local metres -> a world rectangle [x_min, y_min, x_max, y_max]."""
    x0, y0, x1, y1 = room_box_px(side, k)
    if side == "north":  # seen from the corridor: a runs east, b runs north
        xs, ys = (m(x0) + a0, m(x0) + a1), (m(y0) + b0, m(y0) + b1)
    else:  # turned by 180 degrees: a runs west, b runs south
        xs, ys = (m(x1) - a0, m(x1) - a1), (m(y1) - b0, m(y1) - b1)
    return [round(min(xs), 6), round(min(ys), 6), round(max(xs), 6), round(max(ys), 6)]


def floor_plan():
    """Rows of grey values, top row first."""
    cells = [[UNKNOWN] * IMG_W for _ in range(IMG_H)]

    def fill(x0, y0, x1, y1, value):  # building pixels, half-open
        for y in range(y0, y1):
            row = IMG_H - 1 - (y + MARGIN)
            for x in range(x0, x1):
                cells[row][x + MARGIN] = value

    fill(0, 0, B_W, B_H, WALL_SHADE)
    fill(WALL, CORR_Y0, B_W - WALL, CORR_Y0 + CORRIDOR, FREE)
    for side in ("north", "south"):
        for k in range(ROOMS_PER_SIDE):
            fill(*room_box_px(side, k), FREE)
            fill(*door_box_px(side, k), FREE)
    return cells


def write_png(path, rows):
    """8-bit greyscale PNG: filter type 0 on every row, zlib level 9 (deterministic bytes)."""
    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    raw = b"".join(b"\x00" + bytes(r) for r in rows)
    header = struct.pack(">IIBBBBB", len(rows[0]), len(rows), 8, 0, 0, 0, 0)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def semantic_map():
    rooms, objects = [], []

    def add_object(cls, rect):
        objects.append({"id": len(objects) + 1, "class": cls, "rect": rect})

    corridor = [WALL, CORR_Y0, B_W - WALL, CORR_Y0 + CORRIDOR]
    rooms.append(("Corridor", "corridor", corridor))
    for name, category, side, k, _ in ROOMS:
        rooms.append((name, category, list(room_box_px(side, k))))
        x0, y0, x1, y1 = door_box_px(side, k)
        add_object("door", [m(x0), m(y0), m(x1), m(y1)])
    for _, _, side, k, furniture in ROOMS:
        for cls, *rect in furniture:
            add_object(cls, local_to_world(side, k, *rect))
    for cls, *rect in CORRIDOR_OBJECTS:
        add_object(cls, rect)
    room_json = [
        {"id": i + 1, "name": name, "category": category,
         "region": [[m(x0), m(y0)], [m(x1), m(y0)], [m(x1), m(y1)], [m(x0), m(y1)]]}
        for i, (name, category, (x0, y0, x1, y1)) in enumerate(rooms)
    ]
    return {
        "format": "floorcue-semantic-map",
        "version": 2,
        "name": "demo-office",
        "metadata": {
            "generator": "maps/demo-office/generate.py",
            "description": "Eight congruent 4 x 5 m rooms along a corridor; only the objects tell them apart.",
        },
        "classes": [{"name": n, "color": c, "confidence_threshold": 0.5, "dynamic": d, "lidar_obstacle": n == "storage"}
                    for n, c, d in CLASSES],
        "categories": CATEGORIES,
        "levels": [{
            "id": "0",
            "name": "Ground floor",
            "floor_plan": {"image": "demo-office.png", "resolution": RES, "origin": [-m(MARGIN), -m(MARGIN), 0.0],
                           "negate": False, "occupied_thresh": 0.65, "free_thresh": 0.196, "mode": "trinary"},
            "rooms": room_json,
            "objects": objects,
        }],
    }


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    write_png(os.path.join(here, "demo-office.png"), floor_plan())
    with open(os.path.join(here, "demo-office.yaml"), "w") as f:
        f.write("image: demo-office.png\nmode: trinary\nresolution: %s\norigin: [%s, %s, 0.0]\n"
                "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" % (RES, -m(MARGIN), -m(MARGIN)))
    with open(os.path.join(here, "demo-office.floorcue.json"), "w") as f:
        json.dump(semantic_map(), f, indent=2)
        f.write("\n")


if __name__ == "__main__":
    main()
