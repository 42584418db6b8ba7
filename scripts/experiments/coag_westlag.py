#!/usr/bin/env python3
"""How a tracking run drifts before it is lost (docs/coag.md, "Why every run is lost near 297 m"): per run
folder, the estimate minus the truth (x, y in m, yaw in deg) at fixed times. Reads estimate.tum and
groundtruth.tum (or their .tmp.* files of an unfinished run).
Usage: coag_westlag.py [--times T1,T2,...] RUN_DIR...   (default times 405, 415, ..., 495 s)"""
import bisect, glob, math, sys

args = sys.argv[1:]
times = list(range(405, 500, 10))
if args and args[0] == '--times':
    times = [float(t) for t in args[1].split(',')]
    args = args[2:]


def load(d, name):
    path = (glob.glob(f'{d}/{name}') + glob.glob(f'{d}/{name}.tmp.*'))[0]
    return [list(map(float, l.split())) for l in open(path) if l.strip() and not l.startswith('#')]


def yaw(r):
    return math.degrees(math.atan2(2 * (r[7] * r[6] + r[4] * r[5]), 1 - 2 * (r[5] ** 2 + r[6] ** 2)))


print('run'.ljust(40), ' '.join(f'{t:>15g}' for t in times))
for d in args:
    gt, es = load(d, 'groundtruth.tum'), load(d, 'estimate.tum')
    gts, ests = [r[0] for r in gt], [r[0] for r in es]
    cells = []
    for t in times:
        g = gt[min(bisect.bisect_left(gts, t), len(gt) - 1)]
        e = es[min(bisect.bisect_left(ests, t), len(es) - 1)]
        dyaw = (yaw(e) - yaw(g) + 180) % 360 - 180
        cells.append(f'{e[1] - g[1]:+5.1f},{e[2] - g[2]:+4.1f},{dyaw:+4.0f}')
    print(d[-40:].ljust(40), ' '.join(f'{c:>15s}' for c in cells))
