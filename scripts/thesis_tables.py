#!/usr/bin/python3
"""Regenerates the thesis's Tables 4.3 and 4.4 (frequencies of Cl, of the trailing-edge displacement,
and the mode-1 natural frequency) from runs of config/scenes/thesis/, with the thesis's values beside
ours, plus the figures of each case: Cl/Cd histories (like Fig. 4.2-4.3, 4.6-4.7), the trailing-edge
displacement, and vorticity at minimum, mean and maximum down-force (like Fig. 4.4, 4.8).

usage: scripts/thesis_tables.py RUNS_DIR [--out DIR] [--window T0 T1]
  RUNS_DIR holds one folder per case (ibmfem_run --out), named airfoil_m{5,10}_{rigid,5p5e6,2e2,1e2}.
Signal reduction (docs/validation.md): over the window, frequency of the peak of a Hann-windowed FFT of
the signal minus its mean, refined by parabolic interpolation of the log-magnitude.
"""
import argparse
import csv
import os
import shutil
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# Thesis Tables 4.3 (-5 deg) and 4.4 (-10 deg): Cl frequency, trailing-edge frequency, mode-1 [Hz].
THESIS = {
    ("m5", "rigid"): (1.136, None, None), ("m5", "5p5e6"): (1.124, 1.124, 3.483),
    ("m5", "2e2"): (1.099, 1.16, 0.0021), ("m5", "1e2"): (0.926, 0.926, 0.0015),
    ("m10", "rigid"): (1.053, None, None), ("m10", "5p5e6"): (1.042, 1.052, 3.483),
    ("m10", "2e2"): (0.862, 1.0, 0.0021), ("m10", "1e2"): (0.769, 0.64, 0.0015),
}
LABEL = {"rigid": "rigid", "5p5e6": "5.5e6", "2e2": "2.0e2", "1e2": "1.0e2"}
CASE_NO = {"rigid": "I", "5p5e6": "II", "2e2": "III", "1e2": "IV"}


def dominant_frequency(t, y):
    """Peak of the Hann-windowed spectrum of y - mean(y) on a uniform resampling, parabolic refinement."""
    if len(t) < 16:
        return float("nan")
    tu = np.linspace(t[0], t[-1], len(t))
    yu = np.interp(tu, t, y)
    yu = yu - yu.mean()
    if np.allclose(yu, 0.0):
        return float("nan")
    w = np.hanning(len(yu))
    spec = np.abs(np.fft.rfft(yu * w))
    freqs = np.fft.rfftfreq(len(yu), tu[1] - tu[0])
    k = int(np.argmax(spec[1:]) + 1)
    if 1 <= k < len(spec) - 1:
        a, b, c = np.log(spec[k - 1] + 1e-300), np.log(spec[k] + 1e-300), np.log(spec[k + 1] + 1e-300)
        den = a - 2 * b + c
        shift = 0.5 * (a - c) / den if den != 0 else 0.0
        return float((k + shift) * (freqs[1] - freqs[0]))
    return float(freqs[k])


def oscillating(y):
    """True when the signal moves by more than 1e-3 of its size over the window (else it is steady)."""
    return len(y) > 2 and float(np.ptp(y)) > 1e-3 * max(float(np.max(np.abs(y))), 1e-12) + 1e-9


def read_series(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    cols = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]} if rows else {}
    return cols


def read_summary(path):
    out = {}
    if not os.path.exists(path):
        return out
    for line in open(path):
        line = line.strip().lstrip("- ")
        if ":" in line:
            k, v = line.split(":", 1)
            out.setdefault(k.strip(), v.strip().strip('"'))
    return out


def fmt(v, digits=3):
    if v is None:
        return "-nil-"
    if isinstance(v, str):
        return v
    if isinstance(v, float) and not np.isfinite(v):
        return "n/a"
    return f"{v:.{digits}g}" if abs(v) < 0.01 else f"{v:.{digits}f}"


def figures(case, s, window, run_dir, out_dir):
    t = s["time [s]"]
    cl, cd = s["airfoil_cl [-]"], s["airfoil_cd [-]"]
    fig, ax = plt.subplots(2, 1, figsize=(8, 6))
    ax[0].plot(t, cl, label="Cl", lw=0.8)
    ax[0].plot(t, cd, label="Cd", lw=0.8)
    ax[0].set_xlabel("t [s]"); ax[0].set_ylabel("coefficient [-]"); ax[0].legend(); ax[0].grid(alpha=0.3)
    ax[0].set_title(f"{case}: lift and drag coefficients (whole run)")
    m = (t >= window[1] - 5.0) & (t <= window[1])
    ax[1].plot(t[m], cl[m], label="Cl", lw=1.0)
    ax[1].plot(t[m], cd[m], label="Cd", lw=1.0)
    ax[1].set_xlabel("t [s]"); ax[1].set_ylabel("coefficient [-]"); ax[1].legend(); ax[1].grid(alpha=0.3)
    ax[1].set_title("last 5 s")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, f"{case}_cl_cd.png"), dpi=110)
    plt.close(fig)
    if "airfoil_te_dy [m]" in s:
        fig, ax = plt.subplots(figsize=(8, 3))
        ax.plot(t, s["airfoil_te_dx [m]"], label="dx", lw=0.8)
        ax.plot(t, s["airfoil_te_dy [m]"], label="dy", lw=0.8)
        ax.set_xlabel("t [s]"); ax.set_ylabel("trailing-edge displacement [m]"); ax.legend(); ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(out_dir, f"{case}_te.png"), dpi=110)
        plt.close(fig)
    # Vorticity at minimum, mean and maximum down-force (down-force = -Cl) over the last snapshots.
    index = os.path.join(run_dir, "snapshots.csv")
    if not os.path.exists(index):
        return
    snaps = [r for r in csv.reader(l for l in open(index) if not l.startswith("#"))][1:]
    snaps = [(float(r[0]), r[2]) for r in snaps if len(r) > 2]
    snaps = [x for x in snaps if window[1] - 5.0 <= x[0] <= window[1] + 1e-6]
    if len(snaps) < 3:
        return
    ts = np.array([x[0] for x in snaps])
    down = -np.interp(ts, t, cl)
    picks = [int(np.argmin(down)), int(np.argmin(np.abs(down - down.mean()))), int(np.argmax(down))]
    fig, ax = plt.subplots(1, 3, figsize=(15, 4))
    for a, k, title in zip(ax, picks, ["minimum", "mean", "maximum"]):
        img = plt.imread(os.path.join(run_dir, snaps[k][1]))
        # Zoom on the airfoil (x in [-1, 4] L, y in [-1.25, 1.25] L of the 10 L x 7.5 L domain); the
        # snapshot PNG has a 16-pixel title band on top and the domain after it.
        h = img.shape[0] - 16
        w = h * 10.0 / 7.5
        y0, y1 = int(16 + h * (0.5 - 1.25 / 7.5)), int(16 + h * (0.5 + 1.25 / 7.5))
        x0, x1 = int(w * 1.5 / 10.0), int(w * 6.5 / 10.0)
        a.imshow(img[y0:y1, x0:x1])
        a.set_title(f"{title} down-force, t = {ts[k]:.2f} s")
        a.axis("off")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, f"{case}_vorticity.png"), dpi=100)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs")
    ap.add_argument("--out", default="docs/thesis_cases")
    ap.add_argument("--window", nargs=2, type=float, default=None, help="analysis window [s] (default: second half)")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for angle in ("m5", "m10"):
        for variant in ("rigid", "5p5e6", "2e2", "1e2", "2e2_nonlinear", "1e2_nonlinear"):
            e = variant.replace("_nonlinear", "")
            case = f"airfoil_{angle}_{variant}"
            run = os.path.join(args.runs, case)
            ts = os.path.join(run, "timeseries.csv")
            if not os.path.exists(ts):
                print(f"{case}: no run found in {run}", file=sys.stderr)
                continue
            s = read_series(ts)
            summ = read_summary(os.path.join(run, "summary.yaml"))
            t = s["time [s]"]
            window = args.window or (0.5 * t[-1], t[-1])
            m = (t >= window[0]) & (t <= window[1])
            cl_w = s["airfoil_cl [-]"][m]
            short = window[1] - window[0] < 10.0  # too short a record for a frequency
            f_cl = "run too short" if short else (dominant_frequency(t[m], cl_w) if oscillating(cl_w) else "steady")
            f_te = None
            if "airfoil_te_dy [m]" in s:
                te_w = s["airfoil_te_dy [m]"][m]
                f_te = "run too short" if short else (dominant_frequency(t[m], te_w) if oscillating(te_w) else "steady")
            mode1 = float(summ["mode1_hz"]) if "mode1_hz" in summ else None
            thesis = THESIS[(angle, e)]
            rows.append(dict(angle=angle, e=e, case=CASE_NO[e], f_cl=f_cl, f_te=f_te, mode1=mode1, thesis=thesis,
                             cl_mean=float(np.mean(s["airfoil_cl [-]"][m])), cd_mean=float(np.mean(s["airfoil_cd [-]"][m])),
                             t_end=float(t[-1]), status=summ.get("status", "?"), wall=float(summ.get("wall_seconds", "nan")),
                             window=window, te_amp=(0.5 * float(np.ptp(s["airfoil_te_dy [m]"][m])) if f_te is not None else None),
                             nonlinear=variant.endswith("_nonlinear")))
            figures(case, s, window, run, args.out)
    with open(os.path.join(args.out, "tables.md"), "w") as md:
        for angle, table in (("m5", "4.3"), ("m10", "4.4")):
            deg = angle[1:]
            md.write(f"### Table {table}: frequencies of Cl and of the airfoil at -{deg} deg (thesis | ours)\n\n")
            md.write("| case | E [Pa] | Cl freq. thesis [Hz] | Cl freq. ours [Hz] | TE freq. thesis [Hz] | TE freq. ours [Hz] "
                     "| mode 1 thesis [Hz] | mode 1 ours [Hz] | mean Cl | mean Cd | TE amplitude [m] | run | wall [s] |\n")
            md.write("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n")
            for r in rows:
                if r["angle"] != angle:
                    continue
                th = r["thesis"]
                model = " (nonlinear solid)" if r["nonlinear"] else ""
                md.write(f"| {r['case']}{model} | {LABEL[r['e']]} | {fmt(th[0])} | {fmt(r['f_cl'])} | {fmt(th[1])} | {fmt(r['f_te'])} "
                         f"| {fmt(th[2], 4)} | {fmt(r['mode1'], 4)} | {r['cl_mean']:.3f} | {r['cd_mean']:.3f} "
                         f"| {fmt(r['te_amp'])} | {r['status']} to t = {r['t_end']:.1f} s, window "
                         f"[{r['window'][0]:.0f}, {r['window'][1]:.0f}] s | {r['wall']:.0f} |\n")
            md.write("\n")
    print(open(os.path.join(args.out, "tables.md")).read())
    with open(os.path.join(args.out, "tables.csv"), "w") as f:
        f.write("angle_deg,E,case,f_cl_thesis,f_cl,f_te_thesis,f_te,mode1_thesis,mode1,cl_mean,cd_mean,te_amp,status,t_end,wall_s\n")
        for r in rows:
            th = r["thesis"]
            f.write(",".join(str(x) for x in [-int(r["angle"][1:]), LABEL[r["e"]], r["case"], th[0], r["f_cl"], th[1], r["f_te"],
                                              th[2], r["mode1"], r["cl_mean"], r["cd_mean"], r["te_amp"], r["status"],
                                              r["t_end"], r["wall"]]) + "\n")


if __name__ == "__main__":
    main()
