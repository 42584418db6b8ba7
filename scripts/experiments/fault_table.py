#!/usr/bin/env python3
"""The docs/reliability.md fault table from run folders of scenarios/faults/*_fast.yaml.

Usage: fault_table.py RUNS_DIR   (RUNS_DIR/NAME holds `simloc run scenarios/faults/NAME_fast.yaml --out RUNS_DIR/NAME`)
Per fault: mean position error of the estimate and of the odometry during the fault window and after it."""
import bisect, json, math, sys, yaml
from pathlib import Path

def tum(path):
    rows = []
    for line in open(path):
        if line.startswith('#') or not line.strip():
            continue
        v = [float(x) for x in line.split()]
        rows.append((v[0], v[1], v[2]))
    return rows

def at(truth, t):
    i = bisect.bisect_left([r[0] for r in truth], t)
    i = min(max(i, 0), len(truth) - 1)
    return truth[i]

def mean_err(track, truth, lo, hi):
    e = [math.hypot(x - at(truth, t)[1], y - at(truth, t)[2]) for t, x, y in track if lo <= t < hi]
    return sum(e) / len(e) if e else float('nan')

root = Path(sys.argv[1])
print('| fault (scenario) | window [s] | estimate during / after [m] | odometry during / after [m] | recovered_within_s |')
print('|---|---|---|---|---|')
for name in ['laser_dead', 'laser_silent', 'laser_spurious', 'camera_faults', 'imu_bias', 'wheel_slip', 'odometry_jump']:
    d = root / name
    sc = yaml.safe_load(open(Path(__file__).resolve().parents[2] / 'scenarios' / 'faults' / f'{name}_fast.yaml'))
    ev = sc['events']
    lo = ev[0]['at_s']
    hi = max(e['at_s'] + e.get('duration_s', 0) for e in ev)
    end = sc['duration_s']
    truth, est, odo = tum(d / 'groundtruth.tum'), tum(d / 'estimate.tum'), tum(d / 'odometry.tum')
    if hi == lo:  # an instant event: "during" is the 5 s after it
        hi = lo + 5
    rec = next((e['message'].split()[1] for e in json.load(open(d / 'run.json'))['expectations']
                if e['name'].startswith('recovered_within_s')), '-')
    print(f'| {name} | {lo:g}-{hi:g} | {mean_err(est, truth, lo, hi):.3f} / {mean_err(est, truth, hi, end):.3f} '
          f'| {mean_err(odo, truth, lo, hi):.3f} / {mean_err(odo, truth, hi, end):.3f} | {rec} |')
