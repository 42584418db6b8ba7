#!/usr/bin/python3
"""Statistics and figures of the active-MCL experiments over a `simloc sweep` folder (scripts/experiments/active_*.sh).

Reads OUT/*/results.csv and OUT/*/runs/<id>_s<seed>/metrics.json (OUT/passive and OUT/active, one sweep each) of every run (no seed is left out; a run whose
expectations failed is still a result), writes OUT/<figure>_summary.md, OUT/<figure>_summary.json and PNG
figures (gnuplot) beside the sweep's own report. Tilts: positive tilts the beam plane down (the project's
convention). Configurations: passive_up<T>, passive_0, passive_down<T>, active (fig3); passive, active (fig4,
kidnap).
  fig3 OUT    error against tilt (passive_tilt_T) with 95 % CI, the active mean as a line, chosen-tilt histogram
  fig4 OUT    R per resampling step (mean and band), Welch t-tests on steps to R >= 0.9 and on the area under R
  kidnap OUT  time from the teleport to `tracking` and to within 1 m again, to stay (metrics.json events), Welch
"""
import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys

from scipy import stats


def sweep_rows(out):
    """The rows of the results.csv of every `simloc sweep` folder under OUT (OUT/passive, OUT/active), one per
    complete run whatever its outcome, each with the folder it came from."""
    rows = []
    for folder in sorted(os.listdir(out)):
        f = os.path.join(out, folder, "results.csv")
        if os.path.exists(f):
            with open(f) as h:
                for row in csv.DictReader(h):
                    row["folder"] = os.path.join(out, folder)
                    rows.append(row)
        else:
            rows += unfinished_sweep_rows(os.path.join(out, folder))
    return rows


def unfinished_sweep_rows(folder):
    """The finished runs of a sweep folder that was stopped before it wrote results.csv, from its
    manifest.json. Configuration ids map to the sweep file's `configurations:` in order (one scenario, no grid:
    what the active sweeps are)."""
    m, y = os.path.join(folder, "manifest.json"), os.path.join(folder, "sweep.yaml")
    if not (os.path.exists(m) and os.path.exists(y)):
        return []
    import yaml
    with open(y) as h:
        sweep = yaml.safe_load(h)
    if len(sweep.get("scenarios", [])) != 1 or "grid" in sweep:
        return []
    names = [c["name"] for c in sweep["configurations"]]
    with open(m) as h:
        manifest = json.load(h)
    return [{"name": names[int(r["configuration"][1:])], "configuration": r["configuration"], "seed": str(r["seed"]),
             "exit_code": str(r["exit_code"]), "outcome": r["outcome"], "folder": folder} for r in manifest["runs"]]


def runs(out, config):
    """(seed, metrics, exit code) of every run of configuration `config` (its name) in sweep folder `out`, by seed.
    A run without metrics.json (a crash) is kept with empty metrics, so no seed is dropped."""
    res = []
    for row in sweep_rows(out):
        if row["name"] != config:
            continue
        f = os.path.join(row["folder"], "runs", f"{row['configuration']}_s{row['seed']}", "metrics.json")
        m = {}
        if os.path.exists(f):
            with open(f) as h:
                m = json.load(h)
        res.append((int(row["seed"]), m, row["exit_code"] + ("" if row["outcome"] in ("success", "failed") else f" ({row['outcome']})")))
    return sorted(res, key=lambda r: r[0])


def xy_z_errors(run_dir):
    """(mean horizontal, mean vertical) error [m] of a run from its estimate.tum against groundtruth.tum (the
    truth sample at or after each estimate's stamp); (nan, nan) when the files are missing. metrics.json's
    position error is the 3-D norm, so on a map whose ground is poorly seen the height can dominate it."""
    try:
        g = [list(map(float, l.split())) for l in open(os.path.join(run_dir, "groundtruth.tum")) if l.strip() and l[0] != "#"]
        e = [list(map(float, l.split())) for l in open(os.path.join(run_dir, "estimate.tum")) if l.strip() and l[0] != "#"]
    except OSError:
        return float("nan"), float("nan")
    if not g or not e:
        return float("nan"), float("nan")
    import bisect
    ts = [r[0] for r in g]
    sxy = sz = 0.0
    for r in e:
        t = g[min(bisect.bisect_left(ts, r[0]), len(g) - 1)]
        sxy += math.hypot(r[1] - t[1], r[2] - t[2])
        sz += abs(r[3] - t[3])
    return sxy / len(e), sz / len(e)


def run_dir(out, config, seed):
    for row in sweep_rows(out):
        if row["name"] == config and int(row["seed"]) == seed:
            return os.path.join(row["folder"], "runs", f"{row['configuration']}_s{row['seed']}")
    return ""


def tilt_of(name):
    """passive_up15 -> -15, passive_0 -> 0, passive_down3 -> 3 (positive: down)."""
    m = re.fullmatch(r"passive_(up|down)?(\d+(?:\.\d+)?)", name)
    if not m:
        return None
    return -float(m.group(2)) if m.group(1) == "up" else float(m.group(2))


def mean_sd_ci(xs):
    n = len(xs)
    if n == 0:
        return float("nan"), float("nan"), float("nan")
    m = sum(xs) / n
    if n < 2:
        return m, float("nan"), float("nan")
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1))
    return m, sd, stats.t.ppf(0.975, n - 1) * sd / math.sqrt(n)


def welch(a, b):
    if len(a) < 2 or len(b) < 2:
        return float("nan"), float("nan")
    t, p = stats.ttest_ind(a, b, equal_var=False)
    return float(t), float(p)


def gnuplot(script):
    try:
        subprocess.run(["gnuplot"], input=script.encode(), check=True, capture_output=True)
    except (OSError, subprocess.CalledProcessError) as e:
        print(f"warning: gnuplot failed: {e}", file=sys.stderr)


def histogram(rs):
    tilts, counts = None, None
    for _, m, _ in rs:
        a = m.get("active")
        if not a:
            continue
        if tilts is None:
            tilts, counts = a["tilts_deg"], [0] * len(a["tilts_deg"])
        for i, c in enumerate(a["chosen_counts"]):
            counts[i] += c
    return tilts or [], counts or []


def hist_md(tilts, counts):
    total = sum(counts) or 1
    lines = ["| tilt [deg] (+ = down) | chosen | share |", "|---|---|---|"]
    for t, c in zip(tilts, counts):
        lines.append(f"| {t:g} | {c} | {100.0 * c / total:.1f} % |")
    return "\n".join(lines)


def plot_hist(path, title, tilts, counts):
    data = path + ".dat"
    with open(data, "w") as f:
        for t, c in zip(tilts, counts):
            f.write(f"{t} {c}\n")
    gnuplot(f"""set terminal pngcairo size 700,400
set output '{path}'
set title '{title}'
set xlabel 'tilt [deg] (positive: beam plane down)'
set ylabel 'decisions'
set yrange [0:*]
set style fill solid 0.6
set boxwidth 2
plot '{data}' using 1:2 with boxes notitle
""")


def fig3(a):
    out = a.out
    names = {row["name"] for row in sweep_rows(out)}
    configs = sorted((n for n in names if tilt_of(n) is not None), key=tilt_of)
    rows, summary = [], {"map": a.map, "tilt_sign": "positive tilts the beam plane down", "passive": [], "active": None}
    for c in configs:
        rs = runs(out, c)
        errs = [m["position_error_m"]["mean"] for _, m, _ in rs if m]
        mu, sd, ci = mean_sd_ci(errs)
        tilt = tilt_of(c)
        summary["passive"].append({"tilt_deg": tilt, "seeds": [s for s, _, _ in rs], "errors_m": errs,
                                   "exit_codes": [rc for _, _, rc in rs], "mean_m": mu, "sd_m": sd, "ci95_m": ci})
        rows.append((tilt, mu, sd, ci, len(errs), errs, [rc for _, _, rc in rs]))
    ars = runs(out, "active")
    aerrs = [m["position_error_m"]["mean"] for _, m, _ in ars if m]
    amu, asd, aci = mean_sd_ci(aerrs)
    tilts, counts = histogram(ars)
    summary["active"] = {"seeds": [s for s, _, _ in ars], "errors_m": aerrs, "exit_codes": [rc for _, _, rc in ars],
                         "mean_m": amu, "sd_m": asd, "ci95_m": aci, "tilts_deg": tilts, "chosen_counts": counts}
    best = min(rows, key=lambda r: r[1]) if rows else None
    md = [f"# Fig. 3 (tracking): mean position error against tilt, map: {a.map}", "",
          "Tilt sign: positive tilts the beam plane down.", "",
          "| config | seeds | mean [m] | sd [m] | 95 % CI +- [m] | per seed [m] | exit codes |", "|---|---|---|---|---|---|---|"]
    for tilt, mu, sd, ci, n, errs, rcs in rows:
        md.append(f"| passive {tilt:g} deg | {n} | {mu:.3f} | {sd:.3f} | {ci:.3f} | {' '.join(f'{e:.3f}' for e in errs)} | {' '.join(rcs)} |")
    md.append(f"| active | {len(aerrs)} | {amu:.3f} | {asd:.3f} | {aci:.3f} | {' '.join(f'{e:.3f}' for e in aerrs)} | "
              f"{' '.join(rc for _, _, rc in ars)} |")
    # Horizontal and vertical parts of the error (from the trajectories), by configuration.
    md += ["", "The error split (from estimate.tum and groundtruth.tum; metrics.json's error is the 3-D norm):", "",
           "| config | mean horizontal (x, y) error [m] | sd | mean vertical (z) error [m] |", "|---|---|---|---|"]
    summary["xy_z"] = {}
    for c in configs + ["active"]:
        xz = [xy_z_errors(run_dir(out, c, sd)) for sd, m, _ in runs(out, c) if m]
        xs = [x for x, _ in xz if not math.isnan(x)]
        zs = [z for _, z in xz if not math.isnan(z)]
        mx, sx, _ = mean_sd_ci(xs)
        mz, _, _ = mean_sd_ci(zs)
        label = "active" if c == "active" else f"passive {tilt_of(c):g}"
        md.append(f"| {label} | {mx:.3f} | {sx:.3f} | {mz:.3f} |")
        summary["xy_z"][label] = {"xy_m": xs, "z_m": zs}
    # Every seed, by configuration (a blank: that run has not finished or has no metrics).
    all_seeds = sorted({sd for c in configs + ["active"] for sd, _, _ in runs(out, c)})
    md += ["", "Every run, mean position error [m] by seed (exit code when not 0):", "",
           "| config | " + " | ".join(f"s{sd}" for sd in all_seeds) + " |", "|---|" + "---|" * len(all_seeds)]
    for c in configs + ["active"]:
        by_seed = {sd: (m, rc) for sd, m, rc in runs(out, c)}
        cells = []
        for sd in all_seeds:
            m, rc = by_seed.get(sd, (None, ""))
            cell = f"{m['position_error_m']['mean']:.3f}" if m else ("crash" if sd in by_seed else "")
            cells.append(cell + ("" if rc in ("", "0") else f" ({rc})"))
        label = "active" if c == "active" else f"passive {tilt_of(c):g}"
        md.append(f"| {label} | " + " | ".join(cells) + " |")
    if best:
        t, p = welch(aerrs, best[5])
        md += ["", f"Best passive: {best[0]:g} deg ({best[1]:.3f} m). Welch t-test active vs best passive: t = {t:.2f}, p = {p:.3g}."]
        summary["active_vs_best_passive"] = {"best_tilt_deg": best[0], "t": t, "p": p}
    # Welch t-tests: active against every passive tilt, and level against every other tilt.
    level = next((r for r in rows if r[0] == 0), None)
    md += ["", "| passive tilt [deg] | active - passive [m] | Welch t, p (active vs it) | it - level [m] | Welch t, p (it vs level) |",
           "|---|---|---|---|---|"]
    summary["welch"] = []
    for tilt, mu, _, _, _, errs, _ in rows:
        t_a, p_a = welch(aerrs, errs)
        t_l, p_l = welch(errs, level[5]) if level and tilt != 0 else (float("nan"), float("nan"))
        dl = mu - level[1] if level else float("nan")
        md.append(f"| {tilt:g} | {amu - mu:+.4f} | {t_a:.2f}, {p_a:.3g} | {dl:+.4f} | {t_l:.2f}, {p_l:.3g} |")
        summary["welch"].append({"tilt_deg": tilt, "active_vs_t": t_a, "active_vs_p": p_a,
                                 "vs_level_t": t_l, "vs_level_p": p_l})
    total = sum(counts) or 1
    up = sum(c for t, c in zip(tilts, counts) if t < 0)
    md += ["", "Chosen tilts (active, all decisions of all seeds): %.1f %% upward (< 0), %.1f %% downward (> 0)."
           % (100.0 * up / total, 100.0 * sum(c for t, c in zip(tilts, counts) if t > 0) / total), "", hist_md(tilts, counts)]
    with open(os.path.join(out, a.figure + "_summary.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    with open(os.path.join(out, a.figure + "_summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    data = os.path.join(out, "fig3.dat")
    with open(data, "w") as f:
        for tilt, mu, sd, ci, *_ in rows:
            f.write(f"{tilt} {mu} {0 if math.isnan(ci) else ci}\n")
    gnuplot(f"""set terminal pngcairo size 700,450
set output '{os.path.join(out, "fig3.png")}'
set title 'Tracking error against tilt, {len(aerrs)} active seeds ({a.map})'
set xlabel 'tilt [deg] (positive: beam plane down)'
set ylabel 'mean position error [m]'
set key top left
plot '{data}' using 1:2:3 with yerrorlines lw 2 title 'passive, fixed tilt (mean, 95 % CI)', \
     {amu} with lines lw 2 lc rgb 'red' title 'active (mean)', \
     {amu - (0 if math.isnan(aci) else aci)} with lines dt 2 lc rgb 'red' title 'active 95 % CI', \
     {amu + (0 if math.isnan(aci) else aci)} with lines dt 2 lc rgb 'red' notitle
""")
    # The same figure for the horizontal error alone.
    data_xy = os.path.join(out, "fig3_xy.dat")
    with open(data_xy, "w") as f:
        for c in configs:
            mu, _, ci = mean_sd_ci(summary["xy_z"][f"passive {tilt_of(c):g}"]["xy_m"])
            f.write(f"{tilt_of(c)} {mu} {0 if math.isnan(ci) else ci}\n")
    axy, _, axyci = mean_sd_ci(summary["xy_z"]["active"]["xy_m"])
    axyci = 0 if math.isnan(axyci) else axyci
    if not math.isnan(axy):
        gnuplot(f"""set terminal pngcairo size 700,450
set output '{os.path.join(out, "fig3_xy.png")}'
set title 'Horizontal (x, y) tracking error against tilt, {len(aerrs)} active seeds ({a.map})'
set xlabel 'tilt [deg] (positive: beam plane down)'
set ylabel 'mean horizontal position error [m]'
set key top left
plot '{data_xy}' using 1:2:3 with yerrorlines lw 2 title 'passive, fixed tilt (mean, 95 % CI)', \\
     {axy} with lines lw 2 lc rgb 'red' title 'active (mean)', \\
     {axy - axyci} with lines dt 2 lc rgb 'red' title 'active 95 % CI', \\
     {axy + axyci} with lines dt 2 lc rgb 'red' notitle
""")
    plot_hist(os.path.join(out, "fig3_hist.png"), f"Tilts chosen by the active policy (tracking, {a.map})", tilts, counts)
    print("\n".join(md))


def steps_to(rates, level):
    for i, r in enumerate(rates):
        if r >= level:
            return i
    return len(rates)  # never: counted as the run's length (said in the summary)


def fig4(a):
    out = a.out
    summary = {"map": a.map, "tilt_sign": "positive tilts the beam plane down"}
    curves, md = {}, [f"# Fig. 4 (global localization): R = share of particles within 1 m, map: {a.map}", ""]
    steps, areas = {}, {}
    for c in ("passive", "active"):
        rs = runs(out, c)
        rates = [[u.get("convergence_rate", 0.0) for u in m["per_update"] if u.get("resampled", True)] for _, m, _ in rs if m]
        curves[c] = rates
        steps[c] = [steps_to(r, 0.9) for r in rates]
        n_min = min((len(r) for r in rates), default=0)
        areas[c] = [sum(r[:n_min]) / max(1, n_min) for r in rates]
        summary[c] = {"seeds": [s for s, _, _ in rs], "exit_codes": [rc for _, _, rc in rs],
                      "steps_to_R_0.9": steps[c], "mean_R_over_first_steps": areas[c], "first_steps": n_min,
                      "global_success": [m.get("global_success") for _, m, _ in rs]}
        if c == "active":
            summary[c]["tilts_deg"], summary[c]["chosen_counts"] = histogram(rs)
    n_common = min([len(r) for c in curves for r in curves[c]] or [0])
    for c in ("passive", "active"):  # areas over the steps every run of both has
        areas[c] = [sum(r[:n_common]) / max(1, n_common) for r in curves[c]]
        summary[c]["mean_R_over_first_steps"] = areas[c]
        summary[c]["first_steps"] = n_common
    t1, p1 = welch(steps["active"], steps["passive"])
    t2, p2 = welch(areas["active"], areas["passive"])
    summary["welch_steps"] = {"t": t1, "p": p1}
    summary["welch_area"] = {"t": t2, "p": p2}
    # Paired by seed (the same seed starts both policies from the same pose and particle draw): the paired
    # t-test and the Wilcoxon signed-rank test on the steps to R >= 0.9, over the seeds both have.
    pa = {sd: st for (sd, m, _), st in zip([r for r in runs(out, "passive") if r[1]], steps["passive"])}
    ac = {sd: st for (sd, m, _), st in zip([r for r in runs(out, "active") if r[1]], steps["active"])}
    both = sorted(set(pa) & set(ac))
    d = [ac[sd] - pa[sd] for sd in both]
    if len(both) >= 2 and any(d):
        tp, pp = stats.ttest_rel([ac[sd] for sd in both], [pa[sd] for sd in both])
        wp = stats.wilcoxon(d).pvalue
    else:
        tp = pp = wp = float("nan")
    summary["paired_steps"] = {"seeds": both, "active_minus_passive": d, "t": float(tp), "p": float(pp),
                               "wilcoxon_p": float(wp)}
    md += ["Resampling steps: the updates that resampled. A run that never reached R >= 0.9 counts its number of steps.", "",
           "| policy | seeds | steps to R >= 0.9 (per seed) | mean | sd | mean R over the first %d steps (per seed) | mean | global_success | exit codes |" % n_common,
           "|---|---|---|---|---|---|---|---|---|"]
    for c in ("passive", "active"):
        ms, ss, _ = mean_sd_ci(steps[c])
        ma, _, _ = mean_sd_ci(areas[c])
        md.append(f"| {c} | {len(steps[c])} | {' '.join(map(str, steps[c]))} | {ms:.2f} | {ss:.2f} | "
                  f"{' '.join(f'{x:.3f}' for x in areas[c])} | {ma:.3f} | {' '.join(str(x).lower() for x in summary[c]['global_success'])} | {' '.join(summary[c]['exit_codes'])} |")
    md += ["", f"Welch t-test, steps to R >= 0.9, active vs passive: t = {t1:.2f}, p = {p1:.3g}.",
           f"Welch t-test, mean R over the first {n_common} steps (area under R), active vs passive: t = {t2:.2f}, p = {p2:.3g}.",
           f"Paired by seed ({len(both)} seeds), steps to R >= 0.9, active - passive: fewer in {sum(x < 0 for x in d)}, "
           f"equal in {sum(x == 0 for x in d)}, more in {sum(x > 0 for x in d)}; paired t = {tp:.2f}, p = {pp:.3g}; "
           f"Wilcoxon signed-rank p = {wp:.3g}.",
           "", "Chosen tilts (active, all decisions of all seeds):", "",
           hist_md(summary["active"]["tilts_deg"], summary["active"]["chosen_counts"])]
    # The global phase alone: the decisions of the updates before each active run first reached R >= 0.9 (the
    # histogram above also holds the tracking that follows), from per_update[].tilt_chosen_deg.
    tilts = summary["active"]["tilts_deg"]
    phase = [0] * len(tilts)
    for _, m, _ in runs(out, "active"):
        for u in m.get("per_update", []):
            if u.get("convergence_rate", 0.0) >= 0.9:
                break
            t = u.get("tilt_chosen_deg")
            if t is not None and t in tilts:
                phase[tilts.index(t)] += 1
    summary["active"]["chosen_counts_before_R_0.9"] = phase
    md += ["", "Chosen tilts (active) during global localization only: the updates before each run first reached R >= 0.9:", "",
           hist_md(tilts, phase)]
    # Cost per run (run.json, timing.json): the wall time of the run, the slowest update (the first ones, at the
    # full particle count) and the slowest active decision, and the particle count of the first updates.
    md += ["", "| policy | seed | run wall [s] | slowest update wall / CPU [ms] | slowest decision [ms] | particles, updates 0-5 | exit code |",
           "|---|---|---|---|---|---|---|"]
    for c in ("passive", "active"):
        for sd, m, rc in runs(out, c):
            d = run_dir(out, c, sd)
            r, t = {}, {}
            try:
                r = json.load(open(os.path.join(d, "run.json")))
                t = json.load(open(os.path.join(d, "timing.json")))
            except (OSError, ValueError):
                pass
            parts = " ".join(str(u.get("particles")) for u in m.get("per_update", [])[:6])
            dec = t.get("active_decision_ms_max")
            md.append(f"| {c} | {sd} | {r.get('wall_time_s', float('nan')):.0f} | {t.get('update_wall_time_max_ms', float('nan')):.0f} / "
                      f"{t.get('update_cpu_time_max_ms', float('nan')):.0f} | {'-' if dec is None else f'{dec:.0f}'} | {parts} | {rc} |")
    with open(os.path.join(out, a.figure + "_summary.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    with open(os.path.join(out, a.figure + "_summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    plots = []
    colours = {"passive": "#1f77b4", "active": "#d62728"}
    for c in ("passive", "active"):
        data = os.path.join(out, f"fig4_{c}.dat")
        n = max((len(r) for r in curves[c]), default=0)
        with open(data, "w") as f:
            for i in range(n):
                xs = [r[i] if i < len(r) else r[-1] for r in curves[c] if r]
                mu = sum(xs) / len(xs)
                f.write(f"{i} {mu} {min(xs)} {max(xs)}\n")
        plots.append(f"'{data}' using 1:3:4 with filledcurves fs transparent solid 0.2 lc rgb '{colours[c]}' notitle, "
                     f"'{data}' using 1:2 with lines lw 2 lc rgb '{colours[c]}' title '{c}, {len(curves[c])} seeds (mean; band: min-max)'")
    x_max = max([s for c in steps for s in steps[c]] or [10]) + 5
    gnuplot(f"""set terminal pngcairo size 800,450
set output '{os.path.join(out, "fig4.png")}'
set title 'Global localization ({a.map}): particles within 1 m of the truth'
set xlabel 'resampling step'
set ylabel 'R'
set yrange [0:1]
set xrange [0:{x_max}]
set key bottom right
plot {', '.join(plots)}
""")
    plot_hist(os.path.join(out, "fig4_hist.png"), f"Tilts chosen by the active policy (whole run, {a.map})",
              summary["active"]["tilts_deg"], summary["active"]["chosen_counts"])
    plot_hist(os.path.join(out, "fig4_hist_global.png"), f"Tilts chosen before R >= 0.9 (global phase, {a.map})",
              tilts, phase)
    print("\n".join(md))


def kidnap(a):
    """Per seed: the event metrics the run itself computed (metrics.json `events`, docs/formats.md): `lost` after
    the teleport, back within 1 m of the truth to stay (recovered_after_s) and `tracking` to stay
    (tracking_after_s); -1 or missing = never. Welch t-tests over the seeds where both happened."""
    out = a.out
    summary, md = {"event_s": a.event_s}, ["# Kidnapped robot: time from the teleport to `tracking` again, to stay", ""]
    md += ["From metrics.json `events` (docs/formats.md): lost after the teleport; back within 1 m of the truth "
           "to stay; status `tracking` to stay. Never = the run ended first.", "",
           "| policy | seed | lost after [s] | within 1 m to stay after [s] | `tracking` to stay after [s] | exit code |",
           "|---|---|---|---|---|---|"]
    times, recov = {}, {}
    for c in ("passive", "active"):
        rs = runs(out, c)
        times[c], recov[c], summary[c] = [], [], []
        for seed, m, rc in rs:
            ev = (m.get("events") or [{}])[0]
            val = lambda k: ev.get(k) if ev.get(k) is not None and ev.get(k) >= 0 else None
            t_lost, t_rec, t_back = val("lost_after_s"), val("recovered_after_s"), val("tracking_after_s")
            summary[c].append({"seed": seed, "lost_after_s": t_lost, "recovered_after_s": t_rec,
                               "tracking_after_s": t_back, "exit_code": rc})
            if t_back is not None:
                times[c].append(t_back)
            if t_rec is not None:
                recov[c].append(t_rec)
            fmt = lambda v: "never" if v is None else f"{v:.1f}"
            md.append(f"| {c} | {seed} | {fmt(t_lost)} | {fmt(t_rec)} | {fmt(t_back)} | {rc} |")
    t, p = welch(times["active"], times["passive"])
    t2, p2 = welch(recov["active"], recov["passive"])
    summary["welch_tracking_after_s"] = {"t": t, "p": p}
    summary["welch_recovered_after_s"] = {"t": t2, "p": p2}
    for name, d in (("`tracking` to stay", times), ("within 1 m to stay", recov)):
        ma, sa, _ = mean_sd_ci(d["active"])
        mp, sp, _ = mean_sd_ci(d["passive"])
        md += ["", f"{name}: passive {len(d['passive'])} of {len(summary['passive'])} seeds, mean {mp:.2f} s (sd {sp:.2f}); "
                   f"active {len(d['active'])} of {len(summary['active'])}, mean {ma:.2f} s (sd {sa:.2f})."]
    md += [f"Welch t-test active vs passive, `tracking` to stay: t = {t:.2f}, p = {p:.3g}; within 1 m to stay: "
           f"t = {t2:.2f}, p = {p2:.3g}."]
    with open(os.path.join(out, a.figure + "_summary.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    with open(os.path.join(out, a.figure + "_summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    print("\n".join(md))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("figure", choices=["fig3", "fig4", "kidnap"])
    p.add_argument("out")
    p.add_argument("--map", default="exact geometry MLS")
    p.add_argument("--event-s", type=float, default=0.0)
    a = p.parse_args()
    {"fig3": fig3, "fig4": fig4, "kidnap": kidnap}[a.figure](a)


if __name__ == "__main__":
    main()
