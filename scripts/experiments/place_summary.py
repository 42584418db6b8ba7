#!/usr/bin/env python3
"""Summarises the three-method global-localization runs of place_global.sh (and the kidnap runs of
place_kidnap.sh): per method and seed, from each run folder's errors.dat (t, position error) and metrics.json
(per-update stamps and injections):
  - iterations (filter updates) until the estimate stays within 0.5 m to the end of the run (censored: none),
  - the mean and standard deviation of the position error after that,
  - success: it converged and stayed (so the mean after is defined);
and over the seeds: the success rate with its Wilson 95 % interval, the median iterations, a two-sided
permutation test (10,000 seeded permutations) of the mean iterations (censored runs count as the run's update
count) between each method and the plain PF, and a time grid of the mean and standard deviation of the error
(series.dat, for the gnuplot figure). With --event T (kidnap): the time from T until the error stays < 0.5 m.
Standard library and SciPy (the Wilson interval). Usage: place_summary.py OUT_DIR [--event T] [--methods pf,mixture,c2f]"""
from scipy.stats import binomtest
import json, math, os, random, sys

def load(run):
    errs = []
    with open(os.path.join(run, "errors.dat")) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            t, e, _ = line.split()
            errs.append((float(t), float(e)))
    with open(os.path.join(run, "metrics.json")) as f:
        m = json.load(f)
    ups = m.get("per_update", [])
    return errs, ups

def stay_index(errs, ups, t0=0.0, tol=0.5):
    """First update (index into ups, stamp >= t0) after which every error stays < tol; None if never."""
    last_bad_t = None
    for t, e in errs:
        if t >= t0 and e >= tol:
            last_bad_t = t
    for k, u in enumerate(ups):
        if u["stamp_s"] < t0:
            continue
        if last_bad_t is None or u["stamp_s"] > last_bad_t:
            return k, u["stamp_s"]
    return None

def wilson(k, n):
    """Wilson 95 % interval of k successes in n runs (SciPy's, not hand-written)."""
    if n == 0:
        return (0.0, 0.0)
    ci = binomtest(k, n).proportion_ci(confidence_level=0.95, method="wilson")
    return (ci.low, ci.high)


def perm_test(a, b, n=10000, seed=1):
    rng = random.Random(seed)
    obs = abs(sum(a) / len(a) - sum(b) / len(b))
    pool = a + b
    hits = 0
    for _ in range(n):
        rng.shuffle(pool)
        x, y = pool[:len(a)], pool[len(a):]
        if abs(sum(x) / len(x) - sum(y) / len(y)) >= obs - 1e-12:
            hits += 1
    return (hits + 1) / (n + 1)

def main():
    out = sys.argv[1]
    event = None
    methods = ["pf", "mixture", "c2f"]
    args = sys.argv[2:]
    while args:
        if args[0] == "--event":
            event = float(args[1]); args = args[2:]
        elif args[0] == "--methods":
            methods = args[1].split(","); args = args[2:]
        else:
            sys.exit("unknown option " + args[0])
    res = {}
    for m in methods:
        d = os.path.join(out, m)
        if not os.path.isdir(d):
            continue
        rows = []
        for s in sorted(os.listdir(d), key=lambda x: int(x.split("_")[-1])):
            run = os.path.join(d, s)
            seed = int(s.split("_")[-1])
            code = open(os.path.join(run, "exit_code")).read().strip() if os.path.exists(os.path.join(run, "exit_code")) else "?"
            try:
                errs, ups = load(run)
            except (OSError, ValueError) as e:
                rows.append({"seed": seed, "error": str(e), "exit": code}); continue
            t0 = event if event is not None else 0.0
            si = stay_index(errs, ups, t0)
            injected = sum(u.get("injected", 0) for u in ups)
            injections = sum(1 for u in ups if u.get("injected", 0) > 0)
            requests = 0
            try:  # images the localizer asked for (run.json, stats of the scenario runner)
                requests = int(json.load(open(os.path.join(run, "run.json"))).get("stats", {}).get("requested_images", 0))
            except (OSError, ValueError):
                pass
            r = {"seed": seed, "exit": code, "updates": len(ups), "injected": injected, "injections": injections,
                 "image_requests": requests}
            if si is None:
                r.update(converged=False)
            else:
                k, t = si
                after = [e for (tt, e) in errs if tt >= t]
                mean = sum(after) / len(after)
                sd = math.sqrt(sum((e - mean) ** 2 for e in after) / max(1, len(after) - 1))
                first_k = next((i for i, u in enumerate(ups) if u["stamp_s"] >= t0), 0)
                r.update(converged=True, iterations=k - first_k, t_s=t - t0, mean_after_m=mean, sd_after_m=sd)
            r["series"] = errs
            rows.append(r)
        res[m] = rows
    # Table.
    print("| method | seeds | success | Wilson 95 % | iterations to stay < 0.5 m (median, mean; censored = updates) | time [s] (median) | mean error after [m] (mean of seeds) | sd after [m] (mean of seeds) | p (iterations vs pf) |")
    print("|---|---|---|---|---|---|---|---|---|")
    cens = {}
    for m, rows in res.items():
        ok = [r for r in rows if r.get("converged")]
        n = len(rows)
        lo, hi = wilson(len(ok), n)
        its = [r["iterations"] if r.get("converged") else r.get("updates", 0) for r in rows if "updates" in r]
        cens[m] = its
        med = sorted(its)[len(its) // 2] if its else float("nan")
        tm = sorted(r["t_s"] for r in ok)[len(ok) // 2] if ok else float("nan")
        ma = sum(r["mean_after_m"] for r in ok) / len(ok) if ok else float("nan")
        sa = sum(r["sd_after_m"] for r in ok) / len(ok) if ok else float("nan")
        p = perm_test(its, cens["pf"]) if m != "pf" and "pf" in cens and its and cens["pf"] else float("nan")
        print(f"| {m} | {n} | {len(ok)}/{n} | {lo:.2f}-{hi:.2f} | {med}, {sum(its)/max(1,len(its)):.1f} | {tm:.1f} | {ma:.3f} | {sa:.3f} | {p:.4f} |")
    print()
    print("Per seed (iterations to stay < 0.5 m or '-' when never; img: images requested; inj: injection events / particles):")
    for m, rows in res.items():
        print(f"- {m}: " + ", ".join(
            f"{r['seed']}:{r['iterations'] if r.get('converged') else '-'}"
            + (f"(img {r['image_requests']}, inj {r['injections']}/{r['injected']})" if r.get('image_requests')
               else f"(inj {r['injections']}/{r['injected']})" if r.get('injections') else "")
            + ("" if r.get("exit") in ("0", "1") else f"[exit {r.get('exit')}]") for r in rows))
    # Error-vs-time series on a 1 s grid: mean and sd over seeds.
    with open(os.path.join(out, "series.dat"), "w") as f:
        f.write("# t_s " + " ".join(f"{m}_mean {m}_sd" for m in res) + "\n")
        tmax = max((r["series"][-1][0] for rows in res.values() for r in rows if r.get("series")), default=0)
        t = 0.0
        while t <= tmax:
            cols = []
            for m, rows in res.items():
                vals = []
                for r in rows:
                    s = r.get("series") or []
                    prev = [e for (tt, e) in s if tt <= t]
                    if prev:
                        vals.append(prev[-1])
                if vals:
                    mu = sum(vals) / len(vals)
                    sd = math.sqrt(sum((v - mu) ** 2 for v in vals) / max(1, len(vals) - 1))
                    cols += [f"{mu:.4f}", f"{sd:.4f}"]
                else:
                    cols += ["nan", "nan"]
            f.write(f"{t:.1f} " + " ".join(cols) + "\n")
            t += 1.0
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump({m: [{k: v for k, v in r.items() if k != "series"} for r in rows] for m, rows in res.items()}, f, indent=1)

main()
