#!/usr/bin/env python3
# Beam against likelihood-field model over seeds 2-11 (docs/benchmarks.md, "Issue 15, helper C (session 10)"):
# per-seed errors from each run's metrics.json and update times from its timing.json, the means, Welch's t-test
# on the mean position and yaw errors, and the per-seed update-time ratios.
# Usage: field_vs_beam.py BEAM_SWEEP_DIR FIELD_SWEEP_DIR (each a simloc sweep --out of one scenario, runs c000_sN).
import json, math, os, sys
def t_sf(t, df):
    # two-sided p of Student's t: Simpson integration of the pdf from 0 to |t|
    t = abs(t); n = 4000; h = t / n
    c = math.exp(math.lgamma((df + 1) / 2) - math.lgamma(df / 2)) / math.sqrt(df * math.pi)
    f = lambda x: c * (1 + x * x / df) ** (-(df + 1) / 2)
    s = f(0) + f(t) + sum((4 if i % 2 else 2) * f(i * h) for i in range(1, n))
    return max(0.0, 1 - 2 * s * h / 3)
def welch(a, b):
    ma, mb = sum(a) / len(a), sum(b) / len(b)
    va = sum((x - ma) ** 2 for x in a) / (len(a) - 1); vb = sum((x - mb) ** 2 for x in b) / (len(b) - 1)
    se = math.sqrt(va / len(a) + vb / len(b)); t = (ma - mb) / se
    df = (va / len(a) + vb / len(b)) ** 2 / ((va / len(a)) ** 2 / (len(a) - 1) + (vb / len(b)) ** 2 / (len(b) - 1))
    return t, df, t_sf(t, df)
dirs = {'beam': sys.argv[1], 'field': sys.argv[2]}
rows = {}
for name in ('beam', 'field'):
    rows[name] = {}
    for seed in range(2, 12):
        d = f'{dirs[name]}/runs/c000_s{seed}'
        try:
            m = json.load(open(d + '/metrics.json')); t = json.load(open(d + '/timing.json'))
        except Exception:
            continue
        rows[name][seed] = (m['position_error_m']['mean'], m['position_error_m']['max'], m['yaw_error_deg']['mean'],
                            m['status']['share']['lost'], t['update_wall_time_mean_ms'], t['update_cpu_time_mean_ms'],
                            t['update_cpu_time_median_ms'], t['updates'], all(e['ok'] for e in m['expectations']))
print('| seed | beam: mean / max pos error [m], yaw mean [deg], lost share, update wall / CPU mean (CPU median) [ms], expectations | likelihood field: same |')
print('|---|---|---|')
for seed in range(2, 12):
    cells = []
    for name in ('beam', 'field'):
        r = rows[name].get(seed)
        cells.append('not run' if r is None else '%.3f / %.3f, %.3f, %.3f, %.1f / %.2f (%.2f), %s' % (r[0], r[1], r[2], r[3], r[4], r[5], r[6], 'all held' if r[8] else 'FAILED'))
    print('| %d | %s | %s |' % (seed, cells[0], cells[1]))
for name in ('beam', 'field'):
    v = list(rows[name].values())
    if not v: continue
    k = len(v)
    print(name, 'n=%d' % k, 'pos mean %.4f, pos max (max over seeds) %.3f, mean of max %.3f, yaw mean %.4f, lost %.4f, wall mean %.2f, cpu mean %.3f, cpu median(mean over seeds) %.3f' % (
        sum(x[0] for x in v) / k, max(x[1] for x in v), sum(x[1] for x in v) / k, sum(x[2] for x in v) / k, sum(x[3] for x in v) / k,
        sum(x[4] for x in v) / k, sum(x[5] for x in v) / k, sum(x[6] for x in v) / k))
common = sorted(set(rows['beam']) & set(rows['field']))
if len(common) >= 2:
    for i, label in ((0, 'position_error_mean_m'), (2, 'yaw_error_mean_deg')):
        a = [rows['beam'][s][i] for s in rows['beam']]; b = [rows['field'][s][i] for s in rows['field']]
        t, df, p = welch(a, b)
        print('Welch %s beam vs field: t %.3f df %.1f p %.2e (n %d / %d)' % (label, t, df, p, len(a), len(b)))
    for i, label in ((4, 'wall'), (5, 'cpu')):
        r = [rows['beam'][s][i] / rows['field'][s][i] for s in common]
        print('per-seed ratio beam/field update %s mean: %s, mean x%.2f' % (label, ' '.join('%.2f' % x for x in r), sum(r) / len(r)))
