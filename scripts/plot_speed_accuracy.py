#!/usr/bin/python3
"""Speed/accuracy chart of the Re = 100 cylinder: ibmfem runs against the peer OpenFOAM/Gerris runs.

  plot_speed_accuracy.py --out FIG.png --peers PEERS/results.csv [--window T0 T1] RUN[:LABEL[:T0:T1]] ...

Each RUN is an ibmfem_run output folder with wall.txt (seconds, written by scripts/run_validation.sh);
its mean Cd, Cl amplitude and St come from scripts/forces.py over the window (default [100, 150]).
Three panels against wall time (log): Cd, Cl amplitude, St, with the reference bands shaded.
"""
import argparse
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import forces  # noqa: E402

BANDS = {"cd_mean": (1.31, 1.38), "cl_amp": (0.31, 0.36), "st": (0.160, 0.170)}
LABELS = {"cd_mean": "mean Cd", "cl_amp": "Cl amplitude", "st": "St"}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--out", required=True)
    ap.add_argument("--peers", required=True)
    ap.add_argument("--window", nargs=2, type=float, default=[100.0, 150.0])
    a = ap.parse_args()
    series = {}
    with open(a.peers) as f:
        for r in csv.DictReader(f):
            if "transient" in r["resolution_label"]:
                continue
            s = series.setdefault(r["solver"], [])
            s.append((float(r["wall_s"]), {k: float(r[k]) for k in BANDS}, r["resolution_label"].split("(")[0]))
    ours = series.setdefault("ibmfem (IBM, 1 thread)", [])
    for spec in a.runs:
        parts = spec.split(":")
        run, label = parts[0], parts[1] if len(parts) > 1 else ""
        window = [float(parts[2]), float(parts[3])] if len(parts) > 3 else a.window
        st = forces.stats(forces.read_timeseries(run), "cylinder", window, 1.0, 1.0)
        wall = float(open(os.path.join(run, "wall.txt")).read())
        ours.append((wall, {"cd_mean": st["cd_mean"], "cl_amp": st["cl_amp"], "st": st["st"]},
                     label or os.path.basename(os.path.normpath(run))))
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8))
    for ax, key in zip(axes, BANDS):
        ax.axhspan(*BANDS[key], color="0.85", label="literature band")
        for k, (name, pts) in enumerate(series.items()):
            pts = sorted(pts)
            ax.plot([p[0] for p in pts], [p[1][key] for p in pts], "o-", color="C%d" % k, label=name)
            for p in pts:
                ax.annotate(p[2], (p[0], p[1][key]), fontsize=6, xytext=(3, 3), textcoords="offset points")
        ax.set_xscale("log")
        ax.set_xlabel("wall time [s]")
        ax.set_ylabel(LABELS[key])
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle("Cylinder Re 100, x in [-10, 20] D, y in [-10, 10] D, free slip (2-core machine)", fontsize=10)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    print("wrote", a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
