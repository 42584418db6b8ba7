#!/usr/bin/env python3
"""The COAG paper's Fig. 14 and Fig. 16 as pictures (docs/coag.md), drawn with gnuplot from run folders.

  coag_plots.py fig14 --out FILE.png DIR...
      DIR: coag_fig14.sh output folders (METHOD/MAP/nCOUNT/seedS/metrics.json). A (method, map, count, seed) found
      in several folders is taken from the first. Left: per count the paper's success (R = 1.0 by resampling step
      15) and the softer "final error <= 2.5 m", with Wilson 95 % intervals; right: the mean R per update at the
      largest count (Fig. 14a).
  coag_plots.py fig16 --out FILE.png RUN...
      RUN: simloc run folders of the Fig. 16 scenarios (the method and map are read from run.json's scenario
      name). Position error against the distance driven, one thin line per seed, the 5 m "lost" line.
Every run found is drawn; a missing metrics.json is reported on stderr, never silently skipped."""
from scipy.stats import binomtest
import argparse
import glob
import json
import math
import os
import subprocess
import sys
import tempfile


def wilson(k, n):
    """Wilson 95 % interval of k successes in n runs (SciPy's, not hand-written)."""
    if n == 0:
        return (0.0, 0.0)
    ci = binomtest(k, n).proportion_ci(confidence_level=0.95, method="wilson")
    return (ci.low, ci.high)


def gnuplot(script):
    subprocess.run(["gnuplot"], input=script.encode(), check=True)


def fig14(args):
    runs = {}  # (method, map, count, seed) -> metrics
    for root in args.dirs:
        for path in glob.glob(f"{root}/*/*/n*/seed*"):
            parts = path.rstrip("/").split("/")
            method, mp, n, s = parts[-4], parts[-3], int(parts[-2][1:]), int(parts[-1][4:])
            key = (method, mp, n, s)
            if key in runs:
                continue
            try:
                runs[key] = json.load(open(f"{path}/metrics.json"))
            except OSError:
                print(f"missing or unfinished: {path}", file=sys.stderr)
    if not runs:
        sys.exit("no runs found")
    tmp = tempfile.mkdtemp(prefix="coag_fig14_")
    series = []
    for method in ("coag", "unclassified"):
        for mp in ("aerial", "mls"):
            counts = sorted({k[2] for k in runs if k[0] == method and k[1] == mp})
            if not counts:
                continue
            f = f"{tmp}/{method}_{mp}.dat"
            with open(f, "w") as out:
                out.write("# count runs success lo hi within2.5 lo hi\n")
                for n in counts:
                    ms = [m for k, m in runs.items() if k[:3] == (method, mp, n)]
                    ok = sum(1 for m in ms if m["global_success"] and m["success_update"] is not None
                             and 0 <= m["success_update"] < 15)
                    near = sum(1 for m in ms if m["position_error_m"]["final"] <= 2.5)
                    a, b = wilson(ok, len(ms))
                    c, d = wilson(near, len(ms))
                    out.write(f"{n} {len(ms)} {ok / len(ms)} {a} {b} {near / len(ms)} {c} {d}\n")
                    print(f"{method} {mp} {n}: {len(ms)} runs, success {ok}, within 2.5 m {near}")
            series.append((method, mp, f))
    # Fig. 14a: mean R per update at the largest count of each (method, map).
    curves = []
    for method, mp, _ in series:
        n = max(k[2] for k in runs if k[0] == method and k[1] == mp)
        ms = [m for k, m in runs.items() if k[:3] == (method, mp, n)]
        steps = max(len(m["per_update"]) for m in ms)
        f = f"{tmp}/r_{method}_{mp}.dat"
        with open(f, "w") as out:
            for u in range(steps):
                vals = [m["per_update"][u]["convergence_rate"] for m in ms if u < len(m["per_update"])]
                out.write(f"{u} {sum(vals) / len(vals)}\n")
        curves.append((method, mp, n, len(ms), f))
    colour = {("coag", "aerial"): "#1b9e77", ("unclassified", "aerial"): "#d95f02",
              ("coag", "mls"): "#7570b3", ("unclassified", "mls"): "#e7298a"}
    left = []
    for method, mp, f in series:
        c = colour[(method, mp)]
        left.append(f"'{f}' u 1:3:4:5 w yerrorlines lc rgb '{c}' lw 2 pt 7 t '{method} {mp}: R = 1.0 by step 15'")
        left.append(f"'{f}' u 1:6:7:8 w yerrorlines lc rgb '{c}' lw 1 dt 2 pt 6 t '{method} {mp}: final error <= 2.5 m'")
    right = [f"'{f}' u 1:2 w linespoints lc rgb '{colour[(m, p)]}' lw 2 pt 7 ps 0.6 t '{m} {p}, {n} samples ({k} runs)'"
             for m, p, n, k, f in curves]
    gnuplot(f"""set terminal pngcairo size 1400,560 font ',10'
set output '{args.out}'
set multiplot layout 1,2
set title 'Fig. 14b: global localization success against samples (Wilson 95 %)'
set logscale x
set xrange [600:170000]
set xlabel 'samples'
set ylabel 'share of runs'
set yrange [-0.02:1.05]
set key top left Left reverse font ',8'
set grid
plot {', '.join(left)}
unset logscale x
set xrange [0:30]
set title 'Fig. 14a: mean R (share of particles within 1 m) per update, the largest count'
set xlabel 'update (resampling step)'
set ylabel 'mean R over the runs'
set yrange [-0.02:1.05]
plot {', '.join(right)}
unset multiplot
""")
    print(f"wrote {args.out}")


def route_distance(run):
    """(t, distance driven) from groundtruth.tum."""
    out, last, dist = [], None, 0.0
    for line in open(f"{run}/groundtruth.tum"):
        if line.startswith("#") or not line.strip():
            continue
        v = [float(x) for x in line.split()[:3]]
        if last is not None:
            dist += math.hypot(v[1] - last[1], v[2] - last[2])
        last = v
        out.append((v[0], dist))
    return out


def fig16(args):
    tmp = tempfile.mkdtemp(prefix="coag_fig16_")
    groups = {}  # (method, map) -> [(seed, datfile)]
    for run in args.dirs:
        try:
            r = json.load(open(f"{run}/run.json"))
        except OSError:
            print(f"missing or unfinished: {run}", file=sys.stderr)
            continue
        name = r["scenario"]["name"]
        method = "coag" if "coag" in name else "unclassified"
        mp = "mls" if name.endswith("_mls") or "_mls_" in name else "aerial"
        td = route_distance(run)
        f = f"{tmp}/{method}_{mp}_{r['seed']}.dat"
        j = 0
        with open(f, "w") as out:
            for line in open(f"{run}/errors.dat"):
                if line.startswith("#") or not line.strip():
                    continue
                t, e = (float(x) for x in line.split()[:2])
                while j + 1 < len(td) and td[j + 1][0] <= t:
                    j += 1
                out.write(f"{td[j][1]} {e}\n")
        groups.setdefault((method, mp), []).append((r["seed"], f))
    if not groups:
        sys.exit("no runs found")
    colour = {("coag", "aerial"): "#1b9e77", ("unclassified", "aerial"): "#d95f02",
              ("coag", "mls"): "#7570b3", ("unclassified", "mls"): "#e7298a"}
    plots = []
    for (method, mp), lst in sorted(groups.items()):
        seeds = sorted(s for s, _ in lst)
        print(f"{method} {mp}: seeds {seeds}")
        for i, (s, f) in enumerate(sorted(lst)):
            title = f"'{method} {mp}, seeds {seeds[0]}-{seeds[-1]} ({len(seeds)} runs)'" if i == 0 else "''"
            plots.append(f"'{f}' u 1:2 w lines lc rgb '{colour[(method, mp)]}' lw 1 t {title}")
    gnuplot(f"""set terminal pngcairo size 1200,600 font ',10'
set output '{args.out}'
set title 'Fig. 16: position error along the 610 m route'
set xlabel 'distance driven [m]'
set ylabel 'position error [m]'
set logscale y
set yrange [0.003:300]
set grid
set key top left font ',9'
set arrow from graph 0, first 5 to graph 1, first 5 nohead dt 2 lc rgb 'black'
set label 'lost: error > 5 m' at graph 0.82, first 6.5
plot {', '.join(plots)}
""")
    print(f"wrote {args.out}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("figure", choices=["fig14", "fig16"])
    ap.add_argument("--out", required=True)
    ap.add_argument("dirs", nargs="+")
    args = ap.parse_args()
    (fig14 if args.figure == "fig14" else fig16)(args)


if __name__ == "__main__":
    main()
