"""examples/python/friction2_contour.py -- a study only a script makes easy.

The peak absolute transmissibility T_a of dry-friction isolator 2 (Table
3-6 of the thesis, doc/models.md) over a grid of the slip force Fs and the
base amplitude Zhat, drawn as a contour plot with the optimal Fs for each
Zhat (the lowest peak of its column) marked.  One FRF per grid point (H = 1
by default, as the optimisation of the tour).  Run from the build tree:

    PYTHONPATH=python /usr/bin/python3 examples/python/friction2_contour.py \
        [OUT.png] [NFS] [NZ]

(defaults out/python/friction2_contour.png, 12 x 8 points; the harmonic-
convergence check and the stability of each FRF are skipped: only the peak
is needed).
"""
import os
import sys
import time

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import isocont

out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
    "out", "python", "friction2_contour.png")
nfs = int(sys.argv[2]) if len(sys.argv) > 2 else 12
nz = int(sys.argv[3]) if len(sys.argv) > 3 else 8
os.makedirs(os.path.dirname(out) or ".", exist_ok=True)

Fs = np.linspace(2.0, 40.0, nfs)          # slip force (N)
Zhat = np.linspace(0.02, 0.08, nz)        # base amplitude Z / a
peak = np.full((nz, nfs), np.nan)
t0 = time.monotonic()
for i, z in enumerate(Zhat):
    for j, fs in enumerate(Fs):
        try:
            r = isocont.frf("friction2", preset="table3-6", Zhat=z, Fs=fs,
                            harmonics=1, stability="none",
                            check_harmonics=False)
        except isocont.Error as e:
            print("Zhat = %.3f, Fs = %.2f: %s" % (z, fs, e))
            continue
        if r.peak is not None and not r.peak["at_range_end"]:
            peak[i, j] = r.peak["A1"]
print("%d FRFs in %.1f s" % (nz * nfs, time.monotonic() - t0))

fig, ax = plt.subplots(figsize=(7.5, 5))
levels = np.geomspace(np.nanmin(peak), np.nanmax(peak), 15)
cs = ax.contourf(Fs, Zhat, peak, levels=levels, cmap="viridis",
                 locator=matplotlib.ticker.LogLocator())
ax.contour(Fs, Zhat, peak, levels=levels, colors="k", linewidths=0.4)
fig.colorbar(cs, label="peak $T_a$", format="%.3g")
best = [Fs[np.nanargmin(row)] if np.isfinite(row).any() else np.nan
        for row in peak]
ax.plot(best, Zhat, "r-o", ms=4, label="lowest peak for each $\\hat Z$")
ax.set_xlabel("slip force $F_s$ (N)")
ax.set_ylabel(r"$\hat Z = Z / a$")
ax.set_title("friction isolator 2 (Table 3-6): peak $T_a$")
ax.legend(loc="upper left")
fig.tight_layout()
fig.savefig(out, dpi=110)
print("wrote", out)
for z, b in zip(Zhat, best):
    print("  Zhat = %.4f: lowest peak at Fs = %.2f N" % (z, b))
