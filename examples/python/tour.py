"""examples/python/tour.py -- the README's 5-minute tour in Python.

Each step is the README command done through the Python binding
(doc/python.md), with a matplotlib figure written to OUTDIR (default
out/python).  Run from the build tree after make:

    PYTHONPATH=python /usr/bin/python3 examples/python/tour.py [OUTDIR]

(after make install, plain python3).  The system and mount files are read
from the source tree (ISOCONT_SRCDIR, default: two folders up from here).
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import isocont

SRC = os.environ.get("ISOCONT_SRCDIR",
                     os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                  "..", ".."))
OUT = sys.argv[1] if len(sys.argv) > 1 else os.path.join("out", "python")
os.makedirs(OUT, exist_ok=True)


def example(path):
    return os.path.join(SRC, path)


def plot_branch(ax, r, label=None, logy=True):
    """Stable parts solid, unstable dashed, folds and the peak marked."""
    st = r.stable.astype(float)
    stable = np.where(st != 0, r.A1, np.nan)
    unstable = np.where(st == 0, r.A1, np.nan)
    ax.plot(r.Omega, stable, "-", color="C0", label=label or "stable")
    ax.plot(r.Omega, unstable, "--", color="C3", label="unstable")
    for f in r.folds:
        ax.plot(f["Omega"], f["A1"], "kv", ms=6)
    if r.peak:
        ax.plot(r.peak["Omega"], r.peak["A1"], "r*", ms=10,
                label="peak %.4g" % r.peak["A1"])
    if logy:
        ax.set_yscale("log")
    ax.set_xlabel(r"$\Omega = \omega / \omega_0$")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()


def save(fig, name):
    path = os.path.join(OUT, name)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print("  wrote", path)


# 1. an FRF with unstable branch, folds and exact peak (QZS, Table 3-1)
r = isocont.frf("qzs", preset="table3-1", Zhat=0.045, range=(0.01, 3))
print("qzs:", r)
fig, ax = plt.subplots(figsize=(7, 4.5))
plot_branch(ax, r)
ax.axvline(np.sqrt(2), color="gray", lw=0.8)
ax.set_ylabel("$T_a$")
ax.set_title("QZS isolator, Table 3-1, $\\hat Z$ = 0.045")
save(fig, "qzs.png")

# 2. optimise the slip force of friction isolator 2 (Table 3-6)
o = isocont.optimise("friction2", preset="table3-6", Zhat=0.045,
                     vars="Fs:1:40", objective="peak", harmonics=1)
print("optimum: Fs = %.4f N, peak T_a = %.4f (%d evaluations)"
      % (o.design["Fs"], o.objective, o.evaluations))
fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
a1.plot(o.history["x"][:, 0], o.history["objective"], "o", ms=4)
a1.set_xlabel("$F_s$ (N)")
a1.set_ylabel("peak $T_a$")
a1.set_title("evaluations")
a2.plot(o.Omega, o.A1)
a2.set_yscale("log")
a2.set_xlabel(r"$\Omega$")
a2.set_ylabel("$T_a$")
a2.set_title("FRF at the optimum $F_s$ = %.3f N" % o.design["Fs"])
save(fig, "opt.png")

# 3. Table 3-2: validity of the cubic Taylor model
zh, xi = [0.030, 0.034, 0.036, 0.040], [0.015, 0.017, 0.02, 0.022]
m = isocont.taylor_map(orders=[3], Zhat=zh, xi=xi, harmonics=1)
E = m.E[:, 0].reshape(len(xi), len(zh))   # the cells run Zhat fastest
print("Taylor map, E_3 (%) rows xi, columns Zhat:")
for x, row in zip(xi, E):
    print("  xi = %.3f:" % x, " ".join("%8.3f" % v for v in row))
fig, ax = plt.subplots(figsize=(6.5, 4.5))
logE = np.log10(np.maximum(E, 1e-4))
im = ax.imshow(logE, origin="lower", cmap="viridis", aspect="auto")
fig.colorbar(im, label=r"$\log_{10} E_3$ (%)")
for (a, b), v in np.ndenumerate(E):
    ax.text(b, a, "unbounded" if np.isnan(v) else "%.3g %%" % v,
            ha="center", va="center", color="w" if v < 1 else "k",
            fontsize=8)
ax.set_xticks(range(len(zh)), ["%.3f" % z for z in zh])
ax.set_yticks(range(len(xi)), ["%.3f" % x for x in xi])
ax.set_xlabel(r"$\hat Z$")
ax.set_ylabel(r"$\xi$")
ax.set_title("Taylor validity map (Table 3-2): error of the cubic model")
save(fig, "map.png")

# 4. fold curves (jump region) of the Duffing oscillator in F, with the cusp
fo = isocont.folds("duffing", param="F", range=(0.01, 0.2), harmonics=1,
                   zeta=0.05)
fig, ax = plt.subplots(figsize=(6, 4.5))
for c in fo.curves:
    ax.plot(c["Omega"], c["param"], "-")
ax.plot(fo.cusps["Omega"], fo.cusps["param"], "k*", ms=10, label="cusp")
ax.set_xlabel(r"$\Omega$")
ax.set_ylabel("F")
ax.set_title("Duffing, $\\zeta$ = 0.05: fold curves")
ax.legend()
save(fig, "folds.png")

# 5. six-DOF mount: natural frequencies of Table 2-4, transmissibility
mount = example("examples/mount/thesis_table2.json")
md = isocont.mount("modal", mount)
print("mount natural frequencies (Hz):",
      " ".join("%.3f" % f for f in md.frequencies_hz))
h = isocont.mount("harmonic", mount, axis="Z", range=(5, 60))
fig, ax = plt.subplots(figsize=(7, 4.5))
for loc, e in h.points.items():
    ax.loglog(e["freq_hz"], e["z"]["mag"], label=loc)
ax.set_xlabel("f (Hz)")
ax.set_ylabel("$T_z$")
ax.grid(True, which="both", alpha=0.3)
ax.legend()
save(fig, "tz.png")

# 6. your own n-DOF system from a file: two masses with a cubic spring
s = isocont.System.from_json(example("examples/systems/two_mass_cubic.json"))
print("system:", s, "\n  M =", s.M.tolist(), "\n  K =", s.K.tolist())
rs = s.frf(harmonics=5)
fig, ax = plt.subplots(figsize=(7, 4.5))
plot_branch(ax, rs)
ax.set_ylabel(rs.summary["output"])
save(fig, "chain.png")

# 7. the thesis mount with QZS isolators: nonlinear six-DOF FRF with folds
nl = isocont.System.from_json(example("examples/mount/thesis_nonlinear.json"))
rn = nl.frf(harmonics=5, range=(40, 70))
print("nonlinear mount:", rn)
fig, ax = plt.subplots(figsize=(7, 4.5))
plot_branch(ax, rn)
ax.set_xlabel(r"$\omega$ (rad/s)")
ax.set_ylabel(rn.summary["output"])
save(fig, "mount_nl.png")

# 8. a custom force from Python: a softening-hardening spring
r8 = isocont.frf(lambda x, v: -0.3 * x * x * x + 0.05 * x ** 5, zeta=0.02,
                 F=0.05, harmonics=5, range=(0.3, 2.0))
fig, ax = plt.subplots(figsize=(7, 4.5))
plot_branch(ax, r8, logy=False)
ax.set_ylabel("$|x_1|$")
ax.set_title("custom force $f = -0.3 x^3 + 0.05 x^5$")
save(fig, "custom.png")
