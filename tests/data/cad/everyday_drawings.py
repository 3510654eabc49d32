"""Test drawings in the styles people really draw in (docs/cad-import.md, "Drawing styles"),
written by make_drawings.py with ezdxf. tests/core/cad/test_cad_everyday.cpp derives what it
expects from the coordinates here.

workshop.dxf (mm, $INSUNITS 4): everything on layer "0", like a plan drawn without layers.

    y=10.4 +-------+-------+-------+-------+-------+
           | Paint | Wood  | Metal | Elec- | Meet- |      top rooms x 0..4, 4..8, ... 16..20
           | shop  | shop  | shop  | tronic| ing   |      y 6.4..10.4
    y=6.4  +--/----+---/---+--/----+--//---+----/--+      doors in the wall y = 6.4
           |  Corridor (2.4 m)                     )  <- entrance, wall x = 20
    y=4    +--/--+--/--+--/--+--/--+--/--+---/-----+      doors in the wall y = 4
           |Store|Tool |Kit- |WC   |Office|Plant   |      bottom rooms x 0..4, 4..7, 7..10,
           |     |room |chen |     |      |room    |      10..13, 13..16, 16..20; y 0..4
    y=0    +-----+-----+-----+-----+------+--------+

- walls: every wall piece is a closed outline of four LINEs, 0.2 m thick, centred on the lines
  above; a door opening is the gap between two pieces (it ends in the pieces' caps);
- doors: no blocks. A leaf LINE from the hinge (a corner of a wall piece at the opening) and an
  ARC centred on the hinge from the leaf's end to the other side of the opening. Each door is
  (wall, opening start along the wall, width = radius, hinge end, side it opens to, angle);
  DOORS lists them. Angles 15, 30 and 90 degrees, opening to either side, hinged at either end;
  the Electronics room has a double door (two 0.7 m leaves in a 1.4 m opening);
- labels: the room name as TEXT at the room's middle, its area as MTEXT 0.5 m below ("16 m2",
  "12,5 m²"), some rooms also a room number ("104") and a dimension text ("4000").

refit.dxf (m, $INSUNITS 6): a room being refitted, German layer names.

    y=8  +-------------------+----------------+
         | Büro              | Besprechung    |      x = 0..12, y = 0..8
         |                   |                |
    y=4  +---/---+-----/-----+----/-----------+
         | Flur  | Küche     | Lager   | WC   |
         |       |           |         |      |
    y=0  +--/----+-----------+---------+------+
         x=0    x=3         x=7       x=10   x=12

- outer walls on "Base" (double LINEs 0.3 m apart, x 0..12 between the faces' outer lines),
  with two windows on "Doors/Windows" (three parallel lines across a gap in the y = 8 wall);
- the wall y = 4 on "Wand (neu)" (outline LINEs, 0.15 m); x = 7 on "Stahltraeger"; x = 3 and
  x = 10 on "0" (outline LINEs, 0.1 m);
- doors on "Doors/Windows": the entrance (leaf and 90 degree swing) in the y = 0 wall at
  x 1.0..1.9, swings in the y = 4 wall at x 1.0..1.9 (Flur), 4.5..5.4 (Küche) and 8.0..8.9
  (Lager / Besprechung), and a block "Tuer-80" (no DOOR in its name) at x 10.5..11.3 in the
  y = 4 wall (WC);
- the room names on "Beschriftung" (German for labelling).

hjem.dxf (m, R2000 with $DWGCODEPAGE ANSI_1252, so not UTF-8): a Danish flat, layers "Vægge"
(walls: LWPOLYLINEs 0.15 m wide), "Døre" (doors: leaf and swing) and "Tekst" (labels).

    y=5  +-----------+-----------+
         | Køkken    | Fællesrum |      x 0..10, y 0..5, wall x = 5 open at y 2.0..2.9
    y=0  +--/--------+-----------+      entrance y = 0 wall at x 1.0..1.9

  "Køkken" is TEXT (written in code page 1252); "Fællesrum" is MTEXT written with the escape
  \\U+00E6; the area "12,5 m²" is MTEXT too.
"""

import math

# The workshop's doors: (wall, start, width, hinge, side, angle). wall: ("h", y, x_from, x_to)
# or ("v", x, y_from, y_to); the opening is start .. start + width along the wall; hinge
# "lo"/"hi": which end of the opening; side +1/-1: the door opens to +y (+x) or -y (-x).
WORKSHOP_TOP = [  # wall y = 6.4; top rooms at x 0..4 ... 16..20
    ("Paint shop", 0, 4, 1.0, 0.9, "lo", +1, 90),
    ("Wood shop", 4, 8, 5.0, 0.9, "hi", -1, 30),
    ("Metal shop", 8, 12, 9.0, 0.8, "lo", -1, 15),
    ("Electronics", 12, 16, 13.0, 1.4, "double", +1, 90),
    ("Meeting room", 16, 20, 17.5, 0.9, "hi", +1, 15),
]
WORKSHOP_BOTTOM = [  # wall y = 4; bottom rooms
    ("Store", 0, 4, 1.0, 0.9, "hi", -1, 30),
    ("Tool room", 4, 7, 5.0, 0.8, "lo", +1, 30),
    ("Kitchen", 7, 10, 8.0, 0.8, "hi", +1, 90),
    ("WC", 10, 13, 11.0, 0.7, "lo", -1, 15),
    ("Office", 13, 16, 14.0, 0.9, "hi", -1, 90),
    ("Plant room", 16, 20, 17.0, 1.0, "lo", +1, 30),
]
WORKSHOP_ENTRANCE = (20.0, 4.7, 0.9, "lo", -1, 30)  # wall x = 20, opening y 4.7..5.6, opens inward
WORKSHOP_AREAS = {"Paint shop": "16 m2", "Store": "16 m²", "WC": "4,5 m²", "Kitchen": "12,5 m2",
                  "Corridor": "48 m2"}


def _wall_piece(msp, a, b, t, layer):
    """A wall piece from a to b (axis-aligned centre line), thickness t, as 4 LINEs."""
    (x0, y0), (x1, y1) = a, b
    if y0 == y1:
        xs, ys = (min(x0, x1), max(x0, x1)), (y0 - t / 2, y0 + t / 2)
    else:
        xs, ys = (x0 - t / 2, x0 + t / 2), (min(y0, y1), max(y0, y1))
    c = [(xs[0], ys[0]), (xs[1], ys[0]), (xs[1], ys[1]), (xs[0], ys[1])]
    for i in range(4):
        msp.add_line(c[i], c[(i + 1) % 4], dxfattribs={"layer": layer})


def _swing(msp, hinge, closed_dir, side_dir, r, angle, layer, scale=1.0):
    """A leaf LINE from the hinge and an ARC from the leaf's end to the closed position."""
    hx, hy = hinge
    th = math.radians(angle)
    leaf = (hx + r * (math.cos(th) * closed_dir[0] + math.sin(th) * side_dir[0]),
            hy + r * (math.cos(th) * closed_dir[1] + math.sin(th) * side_dir[1]))
    a_closed = math.degrees(math.atan2(closed_dir[1], closed_dir[0]))
    a_open = math.degrees(math.atan2(leaf[1] - hy, leaf[0] - hx))
    # ezdxf arcs run counter-clockwise from start to end: pick the short way round.
    ccw = (a_open - a_closed) % 360.0
    start, end = (a_closed, a_open) if ccw <= 180.0 else (a_open, a_closed)
    s = scale
    msp.add_line((hx * s, hy * s), (leaf[0] * s, leaf[1] * s), dxfattribs={"layer": layer})
    msp.add_arc((hx * s, hy * s), r * s, start, end, dxfattribs={"layer": layer})


def _horizontal_wall(msp, y, x_from, x_to, openings, t, layer, scale):
    """Wall pieces along y between the openings [(x0, x1), ...]."""
    x = x_from
    for (o0, o1) in sorted(openings) + [(x_to, x_to)]:
        if o0 > x:
            _scaled_piece(msp, (x, y), (o0, y), t, layer, scale)
        x = o1


def _vertical_wall(msp, x, y_from, y_to, openings, t, layer, scale):
    y = y_from
    for (o0, o1) in sorted(openings) + [(y_to, y_to)]:
        if o0 > y:
            _scaled_piece(msp, (x, y), (x, o0), t, layer, scale)
        y = o1


def _scaled_piece(msp, a, b, t, layer, scale):
    s = scale
    _wall_piece(msp, (a[0] * s, a[1] * s), (b[0] * s, b[1] * s), t * s, layer)


def _door_in_horizontal_wall(msp, y, t, x0, width, hinge, side, angle, layer, scale):
    face = y + side * t / 2  # the hinge is the corner of a wall piece on the side it opens to
    if hinge == "double":
        r = width / 2
        _swing(msp, (x0, face), (1, 0), (0, side), r, angle, layer, scale)
        _swing(msp, (x0 + width, face), (-1, 0), (0, side), r, angle, layer, scale)
    elif hinge == "lo":
        _swing(msp, (x0, face), (1, 0), (0, side), width, angle, layer, scale)
    else:
        _swing(msp, (x0 + width, face), (-1, 0), (0, side), width, angle, layer, scale)


def workshop(path, ezdxf):
    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = 4
    msp = doc.modelspace()
    s, t, layer = 1000.0, 0.2, "0"
    _horizontal_wall(msp, 0, 0, 20, [], t, layer, s)
    _horizontal_wall(msp, 10.4, 0, 20, [], t, layer, s)
    _vertical_wall(msp, 0, 0, 10.4, [], t, layer, s)
    ex, ey, ew, eh, eside, eangle = WORKSHOP_ENTRANCE
    _vertical_wall(msp, ex, 0, 10.4, [(ey, ey + ew)], t, layer, s)
    for y, rooms in ((6.4, WORKSHOP_TOP), (4.0, WORKSHOP_BOTTOM)):
        _horizontal_wall(msp, y, 0, 20, [(d[3], d[3] + d[4]) for d in rooms], t, layer, s)
        for (_name, _x0, _x1, start, width, hinge, side, angle) in rooms:
            _door_in_horizontal_wall(msp, y, t, start, width, hinge, side, angle, layer, s)
    for x in (4, 8, 12, 16):
        _vertical_wall(msp, x, 6.4, 10.4, [], t, layer, s)
    for x in (4, 7, 10, 13, 16):
        _vertical_wall(msp, x, 0, 4, [], t, layer, s)
    # Entrance: hinge at the lower end of the opening, on the inner face (x = 19.9), opening -x.
    _swing(msp, (ex - t / 2, ey), (0, 1), (-1, 0), ew, eangle, layer, s)

    def label(name, x, y, number=None, dimension=None):
        msp.add_text(name, height=0.25 * s, dxfattribs={"layer": layer}).set_placement((x * s, y * s))
        if name in WORKSHOP_AREAS:
            msp.add_mtext(WORKSHOP_AREAS[name], dxfattribs={"layer": layer, "insert": (x * s, (y - 0.5) * s),
                                                             "char_height": 0.2 * s})
        if number:
            msp.add_text(number, height=0.2 * s, dxfattribs={"layer": layer}).set_placement((x * s, (y + 0.5) * s))
        if dimension:
            msp.add_text(dimension, height=0.2 * s, dxfattribs={"layer": layer}).set_placement(
                (x * s, (y - 1.0) * s))

    for (name, x0, x1, *_rest) in WORKSHOP_TOP:
        label(name, (x0 + x1) / 2 - 1.0, 8.4, number="10" + str(x0 // 4 + 1) if x0 < 8 else None)
    for (name, x0, x1, *_rest) in WORKSHOP_BOTTOM:
        label(name, (x0 + x1) / 2 - 1.0, 2.0, dimension="4000" if name == "Store" else None)
    label("Corridor", 9.0, 5.2)
    doc.saveas(path)


def refit(path, ezdxf):
    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = 6
    msp = doc.modelspace()
    # ezdxf refuses "/" in a layer name (AutoCAD does too, other CAD programs do not): the layer
    # is written as DOORS_WINDOWS_LAYER and renamed in the file afterwards.
    dw = "Doors_Windows_Layer"
    for name in ["Wand (neu)", "Base", "Stahltraeger", dw, "Beschriftung"]:
        doc.layers.add(name)
    # Outer walls on Base: 0.3 m thick, centre lines x 0..12, y 0..8; entrance x 1.0..1.9 in
    # y = 0; windows x 2..4 and 8..10 in y = 8 (their gaps closed by the window symbol).
    _horizontal_wall(msp, 0, 0, 12, [(1.0, 1.9)], 0.3, "Base", 1.0)
    _horizontal_wall(msp, 8, 0, 12, [(2.0, 4.0), (8.0, 10.0)], 0.3, "Base", 1.0)
    _vertical_wall(msp, 0, 0, 8, [], 0.3, "Base", 1.0)
    _vertical_wall(msp, 12, 0, 8, [], 0.3, "Base", 1.0)
    for x0, x1 in ((2.0, 4.0), (8.0, 10.0)):
        for dy in (-0.15, 0.0, 0.15):
            msp.add_line((x0, 8 + dy), (x1, 8 + dy), dxfattribs={"layer": dw})
    _door_in_horizontal_wall(msp, 0, 0.3, 1.0, 0.9, "lo", +1, 90, dw, 1.0)
    # The wall y = 4 on "Wand (neu)" with four openings; three swings, one block.
    _horizontal_wall(msp, 4, 0, 12, [(1.0, 1.9), (4.5, 5.4), (8.0, 8.9), (10.5, 11.3)], 0.15,
                     "Wand (neu)", 1.0)
    _door_in_horizontal_wall(msp, 4, 0.15, 1.0, 0.9, "lo", -1, 30, dw, 1.0)
    _door_in_horizontal_wall(msp, 4, 0.15, 4.5, 0.9, "hi", -1, 15, dw, 1.0)
    _door_in_horizontal_wall(msp, 4, 0.15, 8.0, 0.9, "lo", +1, 90, dw, 1.0)
    door = doc.blocks.new("Tuer-80")
    door.add_line((0, 0), (0, 0.8))
    door.add_arc((0, 0), 0.8, 0, 90)
    msp.add_blockref("Tuer-80", (10.5, 4 - 0.075), dxfattribs={"layer": dw, "rotation": 0, "xscale": 1,
                                                                 "yscale": -1})
    _vertical_wall(msp, 7, 0, 4, [], 0.2, "Stahltraeger", 1.0)
    _vertical_wall(msp, 3, 0, 4, [], 0.1, "0", 1.0)
    _vertical_wall(msp, 10, 0, 4, [], 0.1, "0", 1.0)
    _vertical_wall(msp, 7, 4, 8, [], 0.1, "0", 1.0)
    for name, (x, y) in {"Büro": (2.0, 6.0), "Besprechung": (9.0, 6.0), "Flur": (1.0, 2.0),
                         "Küche": (4.5, 2.0), "Lager": (8.0, 2.0), "WC": (10.8, 2.0)}.items():
        msp.add_text(name, height=0.2, dxfattribs={"layer": "Beschriftung"}).set_placement((x, y))
    doc.saveas(path)
    with open(path, encoding="utf-8") as f:
        text = f.read()
    with open(path, "w", encoding="utf-8") as f:
        f.write(text.replace(dw, "Doors/Windows"))


def hjem(path, ezdxf):
    doc = ezdxf.new("R2000")
    doc.header["$INSUNITS"] = 6
    doc.header["$DWGCODEPAGE"] = "ANSI_1252"
    msp = doc.modelspace()
    for name in ["Vægge", "Døre", "Tekst"]:
        doc.layers.add(name)
    w = {"layer": "Vægge", "const_width": 0.15}
    msp.add_lwpolyline([(1.0, 0), (0, 0), (0, 5), (10, 5), (10, 0), (1.9, 0)], dxfattribs=w)
    msp.add_lwpolyline([(5, 0), (5, 2.0)], dxfattribs=w)
    msp.add_lwpolyline([(5, 2.9), (5, 5)], dxfattribs=w)
    # Hinges at the wall ends (the polylines' centre-line ends).
    _swing(msp, (1.0, 0), (1, 0), (0, 1), 0.9, 90, "Døre")
    _swing(msp, (5, 2.9), (0, -1), (-1, 0), 0.9, 30, "Døre")
    t = {"layer": "Tekst"}
    msp.add_text("Køkken", height=0.2, dxfattribs=t).set_placement((2.0, 3.0))
    msp.add_mtext("F\\U+00E6llesrum", dxfattribs={**t, "insert": (7.0, 3.0), "char_height": 0.2})
    msp.add_mtext("12,5 m²", dxfattribs={**t, "insert": (2.0, 2.5), "char_height": 0.2})
    doc.saveas(path)
