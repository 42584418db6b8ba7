#!/usr/bin/env python3
"""The docs/reliability.md fault table: one row per event of every scenarios/faults/*_fast.yaml run.

Usage:
  fault_table.py RUNS_DIR                      table from RUNS_DIR/NAME (made by `simloc run scenarios/faults/NAME.yaml --out RUNS_DIR/NAME`)
  fault_table.py RUNS_DIR --run SIMLOC [--seed N] [--only GLOB]
                                               first runs every scenarios/faults/*_fast.yaml (nice -n 10, --force), then the table

Generic over the folder: every *_fast.yaml there is a row group (people_*, kidnap_*, new fault kinds alike);
the soak is not a _fast file. Per event it reads metrics.json "events" (docs/reliability.md, "Per-event
metrics"): the mean position error of the estimate and of the odometry alone during the event (an instant
event: the 5 s after it) and after it (to the next event or the end), when the localizer first said `lost`
after it, and when the estimate was back within 1 m to stay and the status back to `tracking` to stay."""
import argparse, fnmatch, json, os, subprocess, sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
FAULTS = ROOT / 'scenarios' / 'faults'


def fmt(v, nd=3):
    if v is None:
        return '-'
    if isinstance(v, (int, float)) and v < 0:
        return 'never'
    return f'{v:.{nd}f}'


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('runs_dir')
    ap.add_argument('--run', metavar='SIMLOC', help='run the scenarios first with this simloc binary')
    ap.add_argument('--seed', type=int, help='--seed for every run (default: each file\'s own)')
    ap.add_argument('--only', default='*', help='glob over scenario names (default all)')
    a = ap.parse_args()
    runs = Path(a.runs_dir)
    names = sorted(p.name[:-len('.yaml')] for p in FAULTS.glob('*_fast.yaml')
                   if fnmatch.fnmatch(p.name[:-len('.yaml')], a.only))
    if a.run:
        for n in names:
            cmd = ['nice', '-n', '10', a.run, 'run', str(FAULTS / f'{n}.yaml'), '--out', str(runs / n), '--force', '--quiet']
            if a.seed is not None:
                cmd += ['--seed', str(a.seed)]
            rc = subprocess.call(cmd)
            print(f'{n}: exit {rc}', file=sys.stderr)
    print('| scenario | event | window [s] | estimate during / after [m] | odometry during / after [m] '
          '| lost after [s] | within 1 m after [s] | tracking after [s] | expectations |')
    print('|---|---|---|---|---|---|---|---|---|')
    for n in names:
        f = runs / n / 'metrics.json'
        if not f.exists():
            print(f'| {n} | (no run) | | | | | | | |')
            continue
        m = json.load(open(f))
        ok = all(e['ok'] for e in m.get('expectations', []))
        for e in m.get('events', []):
            w = e['during_s']
            print(f"| {n[:-5]} | {e['kind']} | {w[0]:g}-{w[1]:g} "
                  f"| {fmt(e['position_error_during_mean_m'])} / {fmt(e['position_error_after_mean_m'])} "
                  f"| {fmt(e['odometry_error_during_mean_m'])} / {fmt(e['odometry_error_after_mean_m'])} "
                  f"| {fmt(e['lost_after_s'], 2)} | {fmt(e['recovered_after_s'], 2)} | {fmt(e['tracking_after_s'], 2)} "
                  f"| {'pass' if ok else 'FAIL'} |")


if __name__ == '__main__':
    main()
