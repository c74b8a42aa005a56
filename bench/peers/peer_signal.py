"""What the peers' measure.py scripts share (cylinder_re100/, naca0012/): a run's meta.txt, the
least-squares harmonic fit of a periodic force signal and the shedding frequency found with it."""
import os

import numpy as np


def read_meta(run):
    """KEY=VALUE lines of RUN/meta.txt (written by the peer's run.sh) as a dict of strings."""
    meta = {}
    with open(os.path.join(run, "meta.txt")) as f:
        for line in f:
            if "=" in line:
                k, v = line.strip().split("=", 1)
                meta[k] = v
    return meta


def harmonic_fit(t, y, f, nh=3):
    """Least-squares fit y ~ c0 + sum_k a_k cos(2 pi k f t) + b_k sin(2 pi k f t); (coefficients, residual)."""
    cols = [np.ones_like(t)]
    for k in range(1, nh + 1):
        cols += [np.cos(2 * np.pi * k * f * t), np.sin(2 * np.pi * k * f * t)]
    A = np.stack(cols, axis=1)
    c, res, _, _ = np.linalg.lstsq(A, y, rcond=None)
    r = float(res[0]) if len(res) else float(np.sum((A @ c - y) ** 2))
    return c, r


def shedding_frequency(t, y):
    """(f, f_fft) of a zero-mean periodic signal y(t) on possibly non-uniform steps: f_fft the peak of a
    Hann-windowed, 16x zero-padded FFT of y resampled to 8192 points; f the frequency, searched within
    3 % of it and then between the best one's neighbours, whose 3-harmonic fit (harmonic_fit) leaves the
    least residual (insensitive to step-to-step jitter of the forces and to the window ends)."""
    nu_ = 8192
    tu = np.linspace(t[0], t[-1], nu_)
    spec = np.abs(np.fft.rfft(np.interp(tu, t, y) * np.hanning(nu_), 16 * nu_))
    freq = np.fft.rfftfreq(16 * nu_, tu[1] - tu[0])
    f_fft = freq[np.argmax(spec[1:]) + 1]
    tt = t - t[0]
    fs = np.linspace(0.97 * f_fft, 1.03 * f_fft, 301)
    res = [harmonic_fit(tt, y, f)[1] for f in fs]
    k = int(np.argmin(res))
    fs = np.linspace(fs[max(k - 1, 0)], fs[min(k + 1, len(fs) - 1)], 201)
    res = [harmonic_fit(tt, y, f)[1] for f in fs]
    return float(fs[int(np.argmin(res))]), f_fft
