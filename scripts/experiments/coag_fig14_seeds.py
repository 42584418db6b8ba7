#!/usr/bin/env python3
"""Per-seed table of a coag_fig14.sh output folder (docs/coag.md, Fig. 14): for every method, count and seed the
first update with R = 1.0 (every particle within 1 m), the final R and the final position error.
Usage: scripts/experiments/coag_fig14_seeds.py OUT [MAP]"""
from scipy.stats import binomtest
import glob
import json
import os
import sys

out = sys.argv[1]
mp = sys.argv[2] if len(sys.argv) > 2 else "aerial"
print("| method | samples | seed | success (R = 1.0 by update 15) | first update with R = 1.0 | max R, updates 1-15 | final R | final error |")
print("|---|---:|---:|---|---:|---:|---:|---:|")
for method in ("coag", "unclassified"):
    dirs = glob.glob(f"{out}/{method}/{mp}/n*")
    for d in sorted(dirs, key=lambda p: int(os.path.basename(p)[1:])):
        n = os.path.basename(d)[1:]
        for sd in sorted(glob.glob(f"{d}/seed*"), key=lambda p: int(os.path.basename(p)[4:])):
            s = os.path.basename(sd)[4:]
            try:
                m = json.load(open(f"{sd}/metrics.json"))
            except OSError:
                print(f"| {method} | {n} | {s} | run missing or unfinished | | | | |")
                continue
            first = next((u["update"] for u in m["per_update"] if u["convergence_rate"] >= 1.0), None)
            rmax = max((u["convergence_rate"] for u in m["per_update"] if 1 <= u["update"] <= 15), default=0.0)
            ok = m["global_success"] and m["success_update"] is not None and 0 <= m["success_update"] < 15
            print(f"| {method} | {n} | {s} | {'yes' if ok else 'no'} | {'-' if first is None else first} | {rmax:.2f} | "
                  f"{m['convergence_rate_final']:.2f} | {m['position_error_m']['final']:.2f} m |")

# Summary per method and count: the paper's success (R = 1.0 by update 15) and, as a softer second criterion,
# a final estimate within 2.5 m of the truth, each with its Wilson 95 % interval.
import math


def wilson(k, n):
    """Wilson 95 % interval of k successes in n runs (SciPy's, not hand-written)."""
    if n == 0:
        return (0.0, 0.0)
    ci = binomtest(k, n).proportion_ci(confidence_level=0.95, method="wilson")
    return (ci.low, ci.high)


print("\n| method | samples | runs | success R = 1.0 by update 15 (Wilson 95 %) | final error <= 2.5 m (Wilson 95 %) | median final error | mean of max R, updates 1-15 |")
print("|---|---:|---:|---|---|---:|---:|")
for method in ("coag", "unclassified"):
    for d in sorted(glob.glob(f"{out}/{method}/{mp}/n*"), key=lambda p: int(os.path.basename(p)[1:])):
        runs = []
        for sd in glob.glob(f"{d}/seed*"):
            try:
                runs.append(json.load(open(f"{sd}/metrics.json")))
            except OSError:
                pass
        if not runs:
            continue
        k = len(runs)
        ok = sum(1 for m in runs if m["global_success"] and m["success_update"] is not None and 0 <= m["success_update"] < 15)
        near = sum(1 for m in runs if m["position_error_m"]["final"] <= 2.5)
        final = sorted(m["position_error_m"]["final"] for m in runs)
        rmax = [max((u["convergence_rate"] for u in m["per_update"] if 1 <= u["update"] <= 15), default=0.0) for m in runs]
        a, b = wilson(ok, k)
        c, e = wilson(near, k)
        print(f"| {method} | {os.path.basename(d)[1:]} | {k} | {ok}/{k} [{a:.2f}, {b:.2f}] | {near}/{k} [{c:.2f}, {e:.2f}] | "
              f"{final[len(final) // 2]:.2f} m | {sum(rmax) / k:.3f} |")
