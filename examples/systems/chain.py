#!/usr/bin/env python3
"""examples/systems/chain.py -- n-DOF spring-mass chain with cubic links.

Writes a system file (doc/systems.md) for a fixed-free chain of n unit
masses joined by unit springs, each link also a cubic spring
k3 (x_i - x_{i-1})^3 (the first link to the ground), with modal damping
zeta in every mode and a harmonic force F cos on the free end, which is the
output.  The modes are known in closed form (no numerical libraries):

    omega_j = 2 sin((2 j - 1) pi / (2 (2 n + 1))),
    phi_j(i) = sin((2 j - 1) i pi / (2 n + 1)),  i, j = 1..n,

so the damping matrix is C = sum_j 2 zeta omega_j phi_j phi_j^T / |phi_j|^2
(M = I).  The lowest mode of the 20-DOF chain is 0.0766, the highest 1.997.

usage: chain.py N [--k3 K3] [--zeta ZETA] [--force F] [--range W0 W1]
                  [-o FILE]
"""
import argparse
import json
import math
import sys


def chain(n, k3, zeta, force, w0, w1):
    if n < 1:
        raise ValueError("n must be >= 1, not %d" % n)
    names = ["x%d" % (i + 1) for i in range(n)]
    M = [[1.0 if r == c else 0.0 for c in range(n)] for r in range(n)]
    K = [[0.0] * n for _ in range(n)]
    for i in range(n):
        K[i][i] = 2.0 if i < n - 1 else 1.0
        if i > 0:
            K[i][i - 1] = K[i - 1][i] = -1.0
    C = [[0.0] * n for _ in range(n)]
    for j in range(1, n + 1):
        a = (2 * j - 1) * math.pi / (2 * n + 1)
        w = 2.0 * math.sin(a / 2.0)
        phi = [math.sin(a * (i + 1)) for i in range(n)]
        nrm = sum(v * v for v in phi)
        for r in range(n):
            for c in range(n):
                C[r][c] += 2.0 * zeta * w * phi[r] * phi[c] / nrm
    C = [[float("%.15g" % v) for v in row] for row in C]
    elements = []
    for i in range(n):
        between = ["ground", names[i]] if i == 0 else [names[i - 1], names[i]]
        elements.append({"type": "polynomial_spring", "name": "link%d" % (i + 1),
                         "between": between, "coefficients": {"3": k3}})
    return {
        "description": "%d-DOF fixed-free chain, unit masses and springs, "
                       "cubic links k3 = %g, modal damping %g, force on the "
                       "free end (examples/systems/chain.py)" % (n, k3, zeta),
        "dofs": names, "M": M, "C": C, "K": K, "elements": elements,
        "forcing": [{"dof": names[-1], "amplitude": force, "form": "cos"}],
        "output": names[-1], "harmonics": "odd", "range": [w0, w1],
    }


def dumps(doc):
    """The file with one matrix row or element a line."""
    out = []
    for key, val in doc.items():
        if key in ("M", "C", "K", "elements"):
            rows = ",\n   ".join(json.dumps(r) for r in val)
            out.append('  "%s": [\n   %s]' % (key, rows))
        else:
            out.append('  "%s": %s' % (key, json.dumps(val)))
    return "{\n" + ",\n".join(out) + "\n}\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("n", type=int)
    ap.add_argument("--k3", type=float, default=1.0)
    ap.add_argument("--zeta", type=float, default=0.01)
    ap.add_argument("--force", type=float, default=None,
                    help="default: 0.2 / n")
    ap.add_argument("--range", type=float, nargs=2, default=None)
    ap.add_argument("-o", "--output", default="-")
    a = ap.parse_args()
    if a.n < 1 or a.n > 1000:
        sys.exit("chain.py: n must be in 1..1000, not %d" % a.n)
    w1 = 2.0 * math.sin(math.pi / (2 * (2 * a.n + 1)))
    force = a.force if a.force is not None else 0.2 / a.n
    rng = a.range if a.range is not None else [0.8 * w1, 1.3 * w1]
    doc = chain(a.n, a.k3, a.zeta, force, rng[0], rng[1])
    text = dumps(doc)
    if a.output == "-":
        sys.stdout.write(text)
    else:
        with open(a.output, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
