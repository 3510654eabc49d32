#!/usr/bin/env python3
"""Writes plan.png and roomseg.png of this fixture (8-bit grey PNGs, standard library only).

plan.png, 40 x 30 px: free (255) inside, walls (0) on the border and in column 20, with a door
gap in column 20 at rows 12..17.
roomseg.png: value 1 (rooms[0]) at columns 1..19, rows 1..28, plus a stray 2 x 2 piece at
columns 22..23, rows 26..27; value 2 (rooms[1]) at columns 21..38, rows 1..28 except that piece
and the patch of value 7 (no such room) at columns 35..38, rows 25..28. Value 3 (rooms[2]) is
absent.
"""
import struct
import zlib


def write_png(path, rows):
    h, w = len(rows), len(rows[0])
    raw = b"".join(b"\x00" + bytes(r) for r in rows)

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


W, H = 40, 30
plan = [[255] * W for _ in range(H)]
for y in range(H):
    for x in range(W):
        if x in (0, W - 1) or y in (0, H - 1) or (x == 20 and not 12 <= y <= 17):
            plan[y][x] = 0
seg = [[0] * W for _ in range(H)]
for y in range(1, 29):
    for x in range(1, 20):
        seg[y][x] = 1
    for x in range(21, 39):
        seg[y][x] = 2
for y in range(26, 28):
    for x in range(22, 24):
        seg[y][x] = 1
for y in range(25, 29):
    for x in range(35, 39):
        seg[y][x] = 7
write_png("plan.png", plan)
write_png("roomseg.png", seg)
