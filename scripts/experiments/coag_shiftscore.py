#!/usr/bin/env python3
"""Along-track likelihood profile of one standing sweep (docs/coag.md, "Why every run is lost near 297 m"):
the CO+PCO beams of a `simloc coag table --dump-beams F.csv --dump-at X Y YAW` dump, their measured ranges
scored against ranges ray-cast in an elevation map from the true pose shifted along the heading by -4..+4 m
(negative = behind). A Python stand-in for the map's cast (2.5-D columns; a ray that starts below its cell's
top passes under contiguously until it reaches free space; 0.02 m steps), scored by the beam model's COAG
preset (0.05 N(z*, 1 m) + 0.001 / 30 + 0.005 at max range). The laser height follows the terrain of
TERRAIN.slmap (the exact survey: `simloc map build campus --kind elevation --source aerial --exact`).
Usage: coag_shiftscore.py MAP.slmap TERRAIN.slmap DUMP.csv HEADING_DEG [CLASSES, default CO,PCO]"""
import array, csv, math, struct, sys


def load(path):  # elevation map file (docs/formats.md, "Map files"): header, then cols * rows f32 heights
    b = open(path, 'rb').read()
    cell, ox, oy = struct.unpack_from('<3d', b, 16)
    cols, rows = struct.unpack_from('<2i', b, 40)
    h = array.array('f')
    h.frombytes(b[96:96 + 4 * cols * rows])
    return cell, ox, oy, cols, rows, h


def at(m, x, y):
    cell, ox, oy, cols, rows, h = m
    i, j = int((x - ox) // cell), int((y - oy) // cell)
    return h[j * cols + i] if 0 <= i < cols and 0 <= j < rows else float('nan')


def cast(m, o, d, max_m=30.0):
    under = o[2] < at(m, o[0], o[1])
    t = 0.0
    while t < max_m:
        t += 0.02
        x, y, z = o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]
        h = at(m, x, y)
        if math.isnan(h):
            continue
        if under:
            under = z < h
            continue
        if z < h:
            return t
    return max_m


def logp(z, zs):
    p = 0.05 / math.sqrt(2 * math.pi) * math.exp(-0.5 * (z - zs) ** 2) + 0.001 / 30 + (0.005 if z >= 30 else 0)
    return math.log(p)


def main():
    m, terrain = load(sys.argv[1]), load(sys.argv[2])
    rows = list(csv.DictReader(open(sys.argv[3])))
    heading = math.radians(float(sys.argv[4]))
    classes = (sys.argv[5] if len(sys.argv) > 5 else 'CO,PCO').split(',')
    beams = [r for r in rows if r['class'] in classes]
    print(f'{len(beams)} beams {classes}; shift along the heading (negative = behind the truth)')
    for k in range(-8, 9):
        s = 0.5 * k
        dx, dy = s * math.cos(heading), s * math.sin(heading)
        total, near = 0.0, 0
        for b in beams:
            x0, y0 = float(b['ox']), float(b['oy'])
            o = [x0 + dx, y0 + dy, float(b['oz']) + at(terrain, x0 + dx, y0 + dy) - at(terrain, x0, y0)]
            d = [float(b['dx']), float(b['dy']), float(b['dz'])]
            z = float(b['measured_m'])
            zs = cast(m, o, d)
            total += logp(z, zs)
            near += abs(z - zs) < 1.0
        print(f'shift {s:+5.1f} m: sum log p {total:8.1f}  beams within 1 m {near}')


if __name__ == '__main__':
    main()
