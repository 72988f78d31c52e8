#!/usr/bin/env python3
"""Writes office.pgm: a 10 m x 5 m office (200 x 100 cells of 0.05 m) as ROS map_server saves maps
(binary P5, 254 = free, 0 = occupied, 205 = unknown). Run from this directory to regenerate it."""

RES = 0.05
W, H = 200, 100
FREE, OCCUPIED, UNKNOWN = 254, 0, 205

img = [[FREE] * W for _ in range(H)]  # img[row from the top][col]


def fill(x0, y0, x1, y1, value=OCCUPIED):
    """Fills the world rectangle [x0, x1] x [y0, y1] (metres, y up)."""
    for row in range(H):
        y = (H - 1 - row + 0.5) * RES
        for col in range(W):
            x = (col + 0.5) * RES
            if x0 <= x <= x1 and y0 <= y <= y1:
                img[row][col] = value


T = 0.1  # wall thickness
# Outer walls.
fill(0, 0, 10, T); fill(0, 5 - T, 10, 5); fill(0, 0, T, 5); fill(10 - T, 0, 10, 5)
# A corridor y in [2, 3] between two rows of rooms, with 1 m doors.
for y in (2.0 - T, 3.0):
    fill(0, y, 10, y + T)
for x0, x1 in ((1.2, 2.2), (5.0, 6.0), (8.0, 9.0)):   # doors into the lower rooms
    fill(x0, 2.0 - T, x1, 2.0, FREE)
for x0, x1 in ((2.0, 3.0), (4.5, 5.5), (8.3, 9.3)):   # doors into the upper rooms
    fill(x0, 3.0, x1, 3.0 + T, FREE)
# Walls between rooms.
for x in (3.5, 7.0):
    fill(x, 0, x + T, 2.0)
    fill(x, 3.0, x + T, 5.0)
# Desks and a cabinet.
fill(0.6, 0.4, 1.8, 1.0); fill(4.2, 0.5, 5.4, 1.1); fill(8.2, 0.3, 9.4, 0.8)
fill(1.0, 3.9, 2.2, 4.5); fill(5.0, 3.8, 6.2, 4.4); fill(7.6, 4.2, 8.4, 4.6)
# A patch the mapping robot never saw: unknown cells, which are not obstacles.
fill(3.6, 4.2, 4.4, 4.9, UNKNOWN)

with open("office.pgm", "wb") as f:
    f.write(b"P5\n# CREATOR: make_office.py 0.050 m/pix\n%d %d\n255\n" % (W, H))
    f.write(bytes(v for row in img for v in row))
