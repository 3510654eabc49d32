#!/usr/bin/env python3
"""Writes the CAD test drawings of tests/core/cad/ with ezdxf (Debian python3-ezdxf).

Usage: make_drawings.py OUTPUT_DIR

The tests run this at test time (test_cad_import.cpp) and compare what floorcue makes of the
drawings with cells, rooms and objects computed by hand from the coordinates below; every
number the tests expect is derived in a comment here or there.

office_mm.dxf / office_m.dxf: the same 10 m x 6 m office, drawn in millimetres ($INSUNITS 4) and
in metres ($INSUNITS 6), so that both must give the same map.

    y=6 +--------------------+-----------------------------+
        | Reception          |  Office 1 (MTEXT "Office\\P1")|
        |   (TEXT)           |        dimension (A-WALL) --|  y = 5.5
        |                    |                             |
        |              door1 ===  wall y=3, width 0.2, door2 at x 6.0..6.9
        |                    |---------====----------------|
        |                    |  Kitchen (TEXT)   arc wall  |
        |                    |  column (hatch)  sink block |
    y=0 +---====-------------+-----------------------------+
       x=0  entrance x 1.0..1.9     x=4.05 hairline wall      x=10

- exterior walls: one open LWPOLYLINE, constant width 0.2 m, from (1.0, 0) round the building to
  (1.9, 0), leaving the entrance opening x 1.0..1.9;
- interior wall x = 4.05: two hairline LINEs, y 0..2.0 and 2.9..6.0 (opening y 2.0..2.9);
- interior wall y = 3.0: LWPOLYLINE width 0.2 from x 4.0 to 6.0 and 6.9 to 10 (opening 6.0..6.9);
- doors: block DOOR-900 (leaf and 90-degree swing of radius 0.9, opening along local +x):
  entrance at (1.0, 0) rotation 0 on layer A-WALL (a door by its name), door1 at (4.05, 2.0)
  rotation 90 on A-DOOR, door2 at (6.0, 3.0) rotation 0 on A-DOOR;
- an ARC wall (hairline): centre (8.0, 1.5), radius 0.55, 0..180 degrees;
- a curved LWPOLYLINE wall with a bulge: (2.0, 5.0) -> (3.0, 5.0), bulge 1 (half circle through
  (2.5, 4.5)), width 0.1;
- a hatched column on A-WALL-PATT: x 5.0..5.4, y 1.0..1.4;
- a hatch on A-FLOR-PATT over the kitchen floor (not a wall);
- a linear dimension ON LAYER A-WALL at y 5.5, x 5..9 (an annotation: not a wall);
- a title block rectangle on A-ANNO-TTLB at x 20..30 (ignored: no wall, no extent);
- fixtures: SINK-1 (0.6 x 0.4 m) at (6.0, 0.2), WB-2400 (2.4 x 0.05 m) at (5.0, 5.8), CHAIR
  (unmapped) at (2.0, 2.0);
- a note "Do not scale" on layer NOTES inside the reception (not a label).

office_m_v2.dxf: office_m.dxf changed: the whiteboard moved to y 3.3, the sink gone (same handles
for everything else).

no_units.dxf: a square room with $INSUNITS 0.  no_walls.dxf: only text, on layer TEXT.

workshop.dxf, refit.dxf, hjem.dxf: drawings as people really draw them (no CAD standard, door
swings without blocks, layer names in German and Danish): see everyday_drawings.py.
"""

import math
import os
import sys

import ezdxf

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import everyday_drawings  # noqa: E402


def office(path, unit, insunits, board_y=5.8, with_sink=True):
    s = 1.0 / unit  # drawing units per metre
    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = insunits
    msp = doc.modelspace()
    for name in ["A-WALL", "A-WALL-PATT", "A-DOOR", "A-AREA-IDEN", "A-FLOR-IDEN", "ROOM-NAMES",
                 "A-FLOR-PATT", "A-ANNO-TTLB", "A-FURN", "NOTES"]:
        doc.layers.add(name)

    def p(x, y):
        return (x * s, y * s)

    wall = {"layer": "A-WALL"}
    exterior = [p(1.0, 0), p(0, 0), p(0, 6), p(10, 6), p(10, 0), p(1.9, 0)]
    msp.add_lwpolyline(exterior, dxfattribs={**wall, "const_width": 0.2 * s})
    msp.add_line(p(4.05, 0), p(4.05, 2.0), dxfattribs=wall)
    msp.add_line(p(4.05, 2.9), p(4.05, 6), dxfattribs=wall)
    msp.add_lwpolyline([p(4.0, 3.0), p(6.0, 3.0)], dxfattribs={**wall, "const_width": 0.2 * s})
    msp.add_lwpolyline([p(6.9, 3.0), p(10, 3.0)], dxfattribs={**wall, "const_width": 0.2 * s})
    msp.add_arc(p(8.0, 1.5), 0.55 * s, 0, 180, dxfattribs=wall)
    bulge = msp.add_lwpolyline([(2.0 * s, 5.0 * s, 0, 0, 1.0), (3.0 * s, 5.0 * s, 0, 0, 0)],
                               format="xyseb", dxfattribs=wall)
    bulge.dxf.const_width = 0.1 * s
    column = msp.add_hatch(dxfattribs={"layer": "A-WALL-PATT"})
    column.paths.add_polyline_path([p(5.0, 1.0), p(5.4, 1.0), p(5.4, 1.4), p(5.0, 1.4)])
    floor = msp.add_hatch(dxfattribs={"layer": "A-FLOR-PATT"})
    floor.paths.add_polyline_path([p(4.2, 0.2), p(9.8, 0.2), p(9.8, 2.8), p(4.2, 2.8)])
    dim = msp.add_linear_dim(base=p(5, 5.5), p1=p(5, 5.5), p2=p(9, 5.5), dxfattribs=wall)
    dim.render()
    msp.add_lwpolyline([p(20, 0), p(30, 0), p(30, 6), p(20, 6)], close=True,
                       dxfattribs={"layer": "A-ANNO-TTLB"})

    door = doc.blocks.new("DOOR-900")
    door.add_line((0, 0), (0, 0.9 * s))
    door.add_arc((0, 0), 0.9 * s, 0, 90)
    msp.add_blockref("DOOR-900", p(1.0, 0), dxfattribs={"layer": "A-WALL"})
    msp.add_blockref("DOOR-900", p(4.05, 2.0), dxfattribs={"layer": "A-DOOR", "rotation": 90})
    msp.add_blockref("DOOR-900", p(6.0, 3.0), dxfattribs={"layer": "A-DOOR"})

    sink = doc.blocks.new("SINK-1")
    sink.add_lwpolyline([(0, 0), (0.6 * s, 0), (0.6 * s, 0.4 * s), (0, 0.4 * s)], close=True)
    board = doc.blocks.new("WB-2400")
    board.add_lwpolyline([(0, 0), (2.4 * s, 0), (2.4 * s, 0.05 * s), (0, 0.05 * s)], close=True)
    chair = doc.blocks.new("CHAIR")
    chair.add_circle((0, 0), 0.25 * s)
    msp.add_blockref("WB-2400", p(5.0, board_y), dxfattribs={"layer": "A-FURN"})
    msp.add_blockref("CHAIR", p(2.0, 2.0), dxfattribs={"layer": "A-FURN"})

    msp.add_text("Reception", height=0.2 * s, dxfattribs={"layer": "A-AREA-IDEN"}).set_placement(p(1.0, 4.0))
    msp.add_mtext("Office\\P1", dxfattribs={"layer": "ROOM-NAMES", "insert": p(7.0, 4.5),
                                             "char_height": 0.2 * s})
    msp.add_text("Kitchen", height=0.2 * s, dxfattribs={"layer": "A-FLOR-IDEN"}).set_placement(p(5.0, 2.2))
    msp.add_text("Do not scale", height=0.2 * s, dxfattribs={"layer": "NOTES"}).set_placement(p(0.5, 1.0))
    if with_sink:  # last, so that leaving it out keeps every other entity's handle
        msp.add_blockref("SINK-1", p(6.0, 0.2), dxfattribs={"layer": "A-FURN"})
    doc.saveas(path)


def square(path, insunits, layer):
    doc = ezdxf.new("R2010")
    doc.header["$INSUNITS"] = insunits
    msp = doc.modelspace()
    doc.layers.add(layer)
    if layer == "A-WALL":
        msp.add_lwpolyline([(0, 0), (4, 0), (4, 3), (0, 3)], close=True, dxfattribs={"layer": layer})
    else:
        msp.add_text("just text", dxfattribs={"layer": layer}).set_placement((1, 1))
    doc.saveas(path)


def main():
    out = sys.argv[1]
    office(f"{out}/office_mm.dxf", 0.001, 4)
    office(f"{out}/office_m.dxf", 1.0, 6)
    office(f"{out}/office_m_v2.dxf", 1.0, 6, board_y=3.3, with_sink=False)
    square(f"{out}/no_units.dxf", 0, "A-WALL")
    square(f"{out}/no_walls.dxf", 6, "TEXT")
    everyday_drawings.workshop(f"{out}/workshop.dxf", ezdxf)
    everyday_drawings.refit(f"{out}/refit.dxf", ezdxf)
    everyday_drawings.hjem(f"{out}/hjem.dxf", ezdxf)


if __name__ == "__main__":
    main()
