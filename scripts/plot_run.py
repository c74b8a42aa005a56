#!/usr/bin/python3
"""Plots a run folder of ibmfem_run: force coefficients of every body against time and, for elastic
bodies, the tracked displacements. Writes RUN/plots/coefficients.png (and displacements.png).

usage: scripts/plot_run.py RUN_DIR
"""
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    run = sys.argv[1]
    with open(os.path.join(run, "timeseries.csv")) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{run}: empty time series")
    cols = {k: [float(r[k]) for r in rows] for k in rows[0]}
    t = cols["time [s]"]
    out = os.path.join(run, "plots")
    os.makedirs(out, exist_ok=True)
    bodies = sorted({k[: -len("_cd [-]")] for k in cols if k.endswith("_cd [-]")})
    written = []
    if bodies:
        fig, ax = plt.subplots(len(bodies), 1, figsize=(9, 3.2 * len(bodies)), squeeze=False)
        for a, b in zip(ax[:, 0], bodies):
            a.plot(t, cols[b + "_cl [-]"], lw=0.8, label="Cl")
            a.plot(t, cols[b + "_cd [-]"], lw=0.8, label="Cd")
            a.set_title(f"{b}: force coefficients"); a.set_xlabel("t [s]"); a.grid(alpha=0.3); a.legend()
        fig.tight_layout()
        path = os.path.join(out, "coefficients.png")
        fig.savefig(path, dpi=110); plt.close(fig); written.append(path)
    disp = [k for k in cols if k.endswith("_dy [m]") or k.endswith("_dx [m]")]
    if disp:
        fig, a = plt.subplots(figsize=(9, 3.2))
        for k in disp:
            a.plot(t, cols[k], lw=0.8, label=k)
        a.set_xlabel("t [s]"); a.set_ylabel("displacement [m]"); a.grid(alpha=0.3); a.legend(fontsize=7)
        fig.tight_layout()
        path = os.path.join(out, "displacements.png")
        fig.savefig(path, dpi=110); plt.close(fig); written.append(path)
    for p in written:
        print(f"plot: {p}")


if __name__ == "__main__":
    main()
