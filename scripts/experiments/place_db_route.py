#!/usr/bin/env python3
"""Prints the waypoints of scenarios/office_image_db.yaml: the office_tour loop (anticlockwise) with a detour
up and down the x = 8.5 aisle, and at every station (about every 1.7 m) a full circle of radius R centred on it, so the camera sees each place in every heading. Usage: place_db_route.py > points."""
import math

R = 0.6           # circle radius [m]
PER_CIRCLE = 16   # points per circle
STEP = 1.7        # station spacing [m]

# The corners: office_tour anticlockwise, with the aisle detour at (8.5, 2.0).
legs = [((2.5, 2.0), (8.5, 2.0)), ((8.5, 2.0), (8.5, 6.0)), ((8.5, 6.0), (8.5, 2.0)), ((8.5, 2.0), (12.5, 2.0)),
        ((12.5, 2.0), (12.5, 7.5)), ((12.5, 7.5), (2.5, 7.5)), ((2.5, 7.5), (2.5, 2.4))]

pts = []
for (x0, y0), (x1, y1) in legs:
    length = math.hypot(x1 - x0, y1 - y0)
    dx, dy = (x1 - x0) / length, (y1 - y0) / length
    n = max(1, round(length / STEP))
    for k in range(n):
        sx, sy = x0 + dx * length * k / n, y0 + dy * length * k / n
        if abs(sx - 10.0) < 1.0:  # no circle in the partition doorway
            pts.append((sx, sy))
            continue
        # A circle centred on the station (so the robot stays within R of the route), entered and left at the
        # point R behind the station on the route, turning left.
        cx, cy = sx, sy
        a0 = math.atan2(-dy, -dx)
        for i in range(PER_CIRCLE + 1):
            a = a0 + 2 * math.pi * i / PER_CIRCLE
            pts.append((cx + R * math.cos(a), cy + R * math.sin(a)))
pts.append((2.5, 2.4))
print("[" + ", ".join(f"[{x:.2f}, {y:.2f}]" for x, y in pts) + "]")
