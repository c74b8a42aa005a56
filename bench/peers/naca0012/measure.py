#!/usr/bin/python3
"""Reduce the force output of the NACA 0012, Re = 500 runs (run.sh) to coefficients.

usage:
  measure.py RUN_DIR [T0 T1]              print the metrics of one run (pimple: window [T0, T1])
  measure.py --csv OUT.csv RUN_DIR...     write results.csv rows for the given runs
  measure.py --richardson OUT.csv         grid-convergence table (Richardson, GCI) from results.csv

Scales: rho = 1, U0 = 1, c = 1, span 1: C = F / (0.5 rho U0^2 c).
Cd along U0 = +x, Cl along +y (alpha < 0: Cl < 0). Cm about the quarter chord of the rotated
section, positive nose up (forceCoeffs, pitchAxis (0 0 -1)); Cm_LE about the leading edge, same sign.
Steady runs (simpleFoam): values of the last iteration, and their drift over the last 10 % of the
iterations (max - min), which is the iteration error bound quoted. Transient runs (pimpleFoam):
time-weighted means over the window [t0, t1] of meta.txt, Cl/Cd half ranges per shedding cycle and
St = f c / U0 from a least-squares fit of a 3-harmonic periodic signal (the cylinder peers' method,
../../../../shared/peers/cylinder_re100/measure.py).
"""
import gzip
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from peer_signal import harmonic_fit, read_meta, shedding_frequency  # noqa: E402 (shared by the peers' scripts)

COLS = ["domain", "level", "alpha_deg", "solver", "cells", "iterations", "wall_s", "cpu_s", "peak_rss_mb",
        "cd", "cd_pressure", "cd_viscous", "cl", "cm_c4", "cm_le", "cd_drift", "cl_drift",
        "cl_amp", "cd_amp", "st", "window", "converged"]


def opener(path):
    return gzip.open(path, "rt") if path.endswith(".gz") else open(path)


def read_table(path):
    """Rows of numbers; OpenFOAM's '(x y z)' groups are flattened."""
    rows = []
    with opener(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            rows.append([float(v) for v in line.replace("(", " ").replace(")", " ").split()])
    a = np.array(rows)
    keep = np.concatenate(([True], np.diff(a[:, 0]) > 0))   # drop repeated time levels
    return a[keep]


def coefficient_columns(path):
    with opener(path) as f:
        for line in f:
            if line.startswith("# Time"):
                return line[1:].split()
    raise RuntimeError("%s: no '# Time' header" % path)


def read_run(run):
    meta = read_meta(run)
    path = os.path.join(run, meta["forcefile"])
    if not os.path.exists(path):
        path = path[:-3]
    names = coefficient_columns(path)
    a = read_table(path)
    t = a[:, 0]
    col = {n: a[:, names.index(n)] for n in ("Cd", "Cl", "CmPitch")}
    fpath = os.path.join(run, meta["forcesfile"])
    mpath = os.path.join(run, meta["momentfile"])
    f = read_table(fpath if os.path.exists(fpath) else fpath[:-3])
    m = read_table(mpath if os.path.exists(mpath) else mpath[:-3])
    # force.dat: t, total xyz, pressure xyz, viscous xyz; moment.dat: same about the LE (CofR 0 0 0)
    forces = dict(t=f[:, 0], cd_p=2 * f[:, 4], cd_v=2 * f[:, 7], t_m=m[:, 0], cm_le=-2 * m[:, 3])
    return meta, t, col, forces


def read_time(run):
    wall = rss = float("nan")
    cpu = 0.0
    with open(os.path.join(run, "time.txt")) as f:
        for line in f:
            if "User time (seconds)" in line or "System time (seconds)" in line:
                cpu += float(line.rsplit(" ", 1)[1])
            if "Elapsed (wall clock)" in line:
                v = line.rsplit(" ", 1)[1].strip().split(":")
                wall = sum(float(x) * 60 ** k for k, x in enumerate(reversed(v)))
            elif "Maximum resident set size" in line:
                rss = int(line.rsplit(" ", 1)[1]) / 1024.0
    return wall, cpu, rss


def periodic_metrics(t, cd, cl, t0, t1):
    """Mean Cd, Cl; Cl, Cd half range (per cycle, 3-harmonic fit); St from a fitted period."""
    m = (t >= t0) & (t <= t1)
    t, cd, cl = t[m], cd[m], cl[m]
    span = t[-1] - t[0]
    cd_mean = np.trapz(cd, t) / span
    cl_mean = np.trapz(cl, t) / span
    clm = cl - cl_mean
    if np.ptp(cl) < 1e-4:                       # steady: no frequency
        return dict(cd=cd_mean, cl=cl_mean, cl_amp=np.ptp(cl) / 2, cd_amp=np.ptp(cd) / 2,
                    st=float("nan"), n_cycles=0)
    st, _ = shedding_frequency(t, clm)
    # upward zero crossings of Cl - mean (hysteresis 10 % of the half range) delimit the cycles
    h = 0.1 * np.ptp(clm) / 2
    tc, armed = [], False
    for i in range(1, len(t)):
        if clm[i] < -h:
            armed = True
        elif armed and clm[i] > h:
            j = i
            while clm[j - 1] > 0:
                j -= 1
            tc.append(t[j - 1] - clm[j - 1] * (t[j] - t[j - 1]) / (clm[j] - clm[j - 1]))
            armed = False
    amps_l, amps_d = [], []
    for a, b in zip(tc[:-1], tc[1:]):
        s_ = (t >= a) & (t <= b)
        f_ = 1.0 / (b - a)
        ph = np.linspace(0, b - a, 2000)
        for y, out in ((clm, amps_l), (cd, amps_d)):
            c_, _ = harmonic_fit(t[s_] - a, y[s_], f_)
            yc = sum(c_[2 * j - 1] * np.cos(2 * np.pi * j * f_ * ph) + c_[2 * j] * np.sin(2 * np.pi * j * f_ * ph)
                     for j in range(1, 4))
            out.append((yc.max() - yc.min()) / 2)
    if len(tc) < 2:                             # no complete cycle: a decaying transient, no frequency
        st = float("nan")
    return dict(cd=cd_mean, cl=cl_mean, cl_amp=float(np.mean(amps_l)) if amps_l else np.ptp(cl) / 2,
                cd_amp=float(np.mean(amps_d)) if amps_d else np.ptp(cd) / 2, st=st,
                st_zerocross=(len(tc) - 1) / (tc[-1] - tc[0]) if len(tc) >= 3 else float("nan"),
                n_cycles=len(tc) - 1,
                cl_amp_cycle_spread=(max(amps_l) - min(amps_l)) / 2 if amps_l else 0.0)


def metrics(run, window=None):
    meta, t, col, fo = read_run(run)
    if window:
        meta["t0"], meta["t1"] = window
    wall, cpu, rss = read_time(run)
    r = dict(domain=meta["domain"], level=meta["level"], alpha_deg=float(meta["alpha"]),
             solver=meta["solver"], cells=int(meta["cells"]), iterations=int(meta["iterations"]),
             wall_s=wall, cpu_s=cpu, peak_rss_mb=rss)
    if "simple" in meta["solver"]:
        n = len(t)
        tail = slice(int(0.9 * n), n)
        r.update(cd=col["Cd"][-1], cl=col["Cl"][-1], cm_c4=col["CmPitch"][-1],
                 cd_pressure=fo["cd_p"][-1], cd_viscous=fo["cd_v"][-1], cm_le=fo["cm_le"][-1],
                 cd_drift=np.ptp(col["Cd"][tail]), cl_drift=np.ptp(col["Cl"][tail]),
                 cl_amp=0.0, cd_amp=0.0, st=float("nan"), window="last iteration",
                 converged="yes" if meta.get("residual_converged") == "1" else "NO (stopped at the cap)")
    else:
        t0, t1 = float(meta["t0"]), min(float(meta["t1"]), t[-1])
        p = periodic_metrics(t, col["Cd"], col["Cl"], t0, t1)
        mf = (fo["t"] >= t0) & (fo["t"] <= t1)
        mm = (fo["t_m"] >= t0) & (fo["t_m"] <= t1)
        cmm = col["CmPitch"][(t >= t0) & (t <= t1)]
        r.update(cd=p["cd"], cl=p["cl"], cl_amp=p["cl_amp"], cd_amp=p["cd_amp"], st=p["st"],
                 cm_c4=float(np.mean(cmm)), cd_pressure=float(np.mean(fo["cd_p"][mf])),
                 cd_viscous=float(np.mean(fo["cd_v"][mf])), cm_le=float(np.mean(fo["cm_le"][mm])),
                 cd_drift=float("nan"), cl_drift=float("nan"), window="%g-%g" % (t0, t1),
                 n_cycles=p["n_cycles"], st_zerocross=p.get("st_zerocross", float("nan")),
                 converged="periodic, %d cycles" % p["n_cycles"] if p["n_cycles"] else "steady (no cycle)")
    return r


def fmt(v):
    if isinstance(v, float):
        return "nan" if math.isnan(v) else ("%.6g" % v)
    return str(v)


# ---------------------------------------------------------------------------------------------
# Richardson extrapolation and the grid convergence index (Roache 1998; Celik et al. 2008,
# J. Fluids Eng. 130, 078001, "Procedure for estimation and reporting of uncertainty due to
# discretization in CFD applications"), three grids with a constant refinement ratio r.
# ---------------------------------------------------------------------------------------------
def richardson(f1, f2, f3, r):
    """f1 fine, f2 medium, f3 coarse. Returns p, f_ext, GCI_fine (relative), note."""
    e21, e32 = f2 - f1, f3 - f2
    if e21 == 0.0 or e32 == 0.0:
        return float("nan"), f1, 0.0, "identical values"
    s = e32 / e21
    if s < 0:                                   # oscillatory convergence: no order; Fs = 3, p = 2
        p = 2.0
        gci = 3.0 * abs(e21 / f1) / (r ** p - 1)
        return float("nan"), f1, gci, "oscillatory (GCI with Fs=3, p=2)"
    p = math.log(s) / math.log(r)
    note = "monotone"
    fs = 1.25
    p_use = p
    if not (0.5 <= p <= 4.0):                   # order far from the formal 2: cautious estimate
        p_use = min(max(p, 1.0), 2.0)
        fs = 3.0
        note = "monotone, p outside [0.5,4]: GCI with Fs=3, p=%g" % p_use
    f_ext = f1 + (f1 - f2) / (r ** p - 1)
    gci = fs * abs(e21 / f1) / (r ** p_use - 1)
    return p, f_ext, gci, note


def richardson_table(csv):
    rows = []
    with open(csv) as f:
        head = f.readline().strip().split(",")
        for line in f:
            rows.append(dict(zip(head, line.strip().split(","))))
    out = []
    keys = sorted({(r["domain"], r["alpha_deg"], r["solver"]) for r in rows})
    for dom, a, solver in keys:
        by = {r["level"]: r for r in rows if (r["domain"], r["alpha_deg"], r["solver"]) == (dom, a, solver)}
        if not all(k in by for k in ("coarse", "medium", "fine")):
            continue
        for q in ("cd", "cl", "cm_c4", "cd_pressure", "cd_viscous", "st", "cl_amp"):
            try:
                f3, f2, f1 = (float(by[k][q]) for k in ("coarse", "medium", "fine"))
            except (KeyError, ValueError):
                continue
            if any(math.isnan(v) for v in (f1, f2, f3)) or abs(f1) < 1e-6:   # e.g. Cl at 0 deg
                continue
            p, fe, gci, note = richardson(f1, f2, f3, 1.5)
            out.append((dom, a, solver, q, f3, f2, f1, p, fe, gci, abs(gci * f1), note))
    print("domain,alpha_deg,solver,quantity,coarse,medium,fine,observed_order,extrapolated,"
          "gci_fine_rel,gci_fine_abs,note")
    for o in out:
        print(",".join(fmt(v) if not isinstance(v, str) else v for v in o))


def main():
    args = sys.argv[1:]
    if args and args[0] == "--csv":
        out, runs = args[1], args[2:]
        with open(out, "w") as f:
            f.write(",".join(COLS) + "\n")
            for run in runs:
                r = metrics(run)
                f.write(",".join(fmt(r[k]) for k in COLS) + "\n")
        print(open(out).read(), end="")
        return 0
    if args and args[0] == "--richardson":
        richardson_table(args[1])
        return 0
    r = metrics(args[0], args[1:3] if len(args) >= 3 else None)
    for k, v in r.items():
        print("  %-16s %s" % (k, fmt(v)))
    meta, t, col, _ = read_run(args[0])
    if "pimple" in meta["solver"]:          # growth of the oscillation: Cl half range per 5 time units
        edges = np.arange(0, t[-1] + 5, 5)
        env = ["%g:%.4f" % (a, np.ptp(col["Cl"][(t >= a) & (t < b)]) / 2)
               for a, b in zip(edges[:-1], edges[1:]) if ((t >= a) & (t < b)).any()]
        print("  Cl half range per 5 t: " + " ".join(env))
    return 0


if __name__ == "__main__":
    sys.exit(main())
