#!/usr/bin/env python3
"""Where and when a tracking run is lost (docs/coag.md, Fig. 16): per run folder, the first estimate more than 5 m
from the truth (time, route distance, place), the mean yaw and mean/max position error before it, and over the
whole run; the share of estimates within 5 m of the truth and the final error (a run may come back). Reads estimate.tum and groundtruth.tum (or their .tmp.* files of an unfinished run).
Usage: scripts/experiments/coag_lost.py RUN_DIR..."""
import sys,glob,math,bisect
def load(d,name):
    fs=glob.glob(f"{d}/{name}")+glob.glob(f"{d}/{name}.tmp.*")
    rows=[]
    for l in open(fs[0]):
        if l.startswith('#') or not l.strip(): continue
        v=list(map(float,l.split())); rows.append(v)
    return rows
for d in sys.argv[1:]:
    gt=load(d,'groundtruth.tum'); es=load(d,'estimate.tum')
    gts=[r[0] for r in gt]
    dist=[0.0]
    for i in range(1,len(gt)): dist.append(dist[-1]+math.hypot(gt[i][1]-gt[i-1][1],gt[i][2]-gt[i-1][2]))
    def yaw(r): return math.atan2(2*(r[7]*r[6]+r[4]*r[5]),1-2*(r[5]**2+r[6]**2))
    errs=[];first=None;yerr=[]
    for e in es:
        i=min(bisect.bisect_left(gts,e[0]),len(gt)-1)
        err=math.hypot(e[1]-gt[i][1],e[2]-gt[i][2]); errs.append(err)
        dy=abs((yaw(e)-yaw(gt[i])+math.pi)%(2*math.pi)-math.pi); yerr.append(math.degrees(dy)) if first is None else None
        if first is None and err>5: first=(e[0],dist[i],gt[i][1],gt[i][2])
    before=[x for x,e in zip(errs,es) if first is None or e[0]<first[0]]
    print(d, f"t_end {es[-1][0]:.0f}s route {dist[-1]:.0f}m", "first>5m:", "none" if first is None else f"t {first[0]:.0f}s at {first[1]:.0f} m ({first[2]:.1f},{first[3]:.1f})",
          f"yaw before {sum(yerr)/max(1,len(yerr)):.1f} deg mean before {sum(before)/max(1,len(before)):.2f} max before {max(before) if before else 0:.2f} mean all {sum(errs)/len(errs):.2f} max {max(errs):.2f}",
          f"within 5 m {sum(x<5 for x in errs)/len(errs):.2f} final {errs[-1]:.2f}")
