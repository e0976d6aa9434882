#!/usr/bin/env python3
"""examples/fe/beam.py -- an FE beam model as Matrix Market files.

Writes a cantilever Euler-Bernoulli beam (length 1, EI = 1, rho A = 1)
meshed with NE Hermite elements -- 2 NE DOFs (deflection w and rotation
of every free node; the clamped node removed), consistent mass matrix --
as DIR/M.mtx and DIR/K.mtx (coordinate real symmetric, as FE codes
export them) and a system file DIR/beam.json (doc/systems.md) that reads
them with {"mtx": ...}: Rayleigh damping of 1 % at the first two modes
(omega_1 = 3.516, omega_2 = 22.03), a force F cos on the tip deflection
(the output) and NC cubic contacts k3 w^3 to the ground on the
deflections of nodes spread along the beam (the tip first).  Odd
harmonics, range [2.5, 5] around the first mode.

usage: beam.py NE [--contacts NC] [--k3 K3] [--force F] [-o DIR]
"""
import argparse
import json
import math
import os


def element(h):
    """Stiffness and consistent mass of one Hermite beam element."""
    k = [[12, 6 * h, -12, 6 * h], [6 * h, 4 * h * h, -6 * h, 2 * h * h],
         [-12, -6 * h, 12, -6 * h], [6 * h, 2 * h * h, -6 * h, 4 * h * h]]
    m = [[156, 22 * h, 54, -13 * h], [22 * h, 4 * h * h, 13 * h, -3 * h * h],
         [54, 13 * h, 156, -22 * h], [-13 * h, -3 * h * h, -22 * h,
                                      4 * h * h]]
    ke = [[v / h ** 3 for v in row] for row in k]
    me = [[v * h / 420.0 for v in row] for row in m]
    return ke, me


def assemble(ne):
    """Lower triangles {(i, j): value} of K and M, 0-based free DOFs."""
    h = 1.0 / ne
    ke, me = element(h)
    K, M = {}, {}
    for e in range(ne):
        # global DOFs of the element: node e (w, theta), node e + 1;
        # node 0 is clamped, free DOF index = 2 (node - 1) + local
        g = [2 * (e - 1), 2 * (e - 1) + 1, 2 * e, 2 * e + 1]
        for a in range(4):
            for b in range(4):
                i, j = g[a], g[b]
                if i < 0 or j < 0 or j > i:
                    continue
                K[(i, j)] = K.get((i, j), 0.0) + ke[a][b]
                M[(i, j)] = M.get((i, j), 0.0) + me[a][b]
    return K, M


def write_mtx(path, n, A, what):
    with open(path, "w") as f:
        f.write("%%MatrixMarket matrix coordinate real symmetric\n")
        f.write("%% %s of a cantilever beam, %d DOFs (examples/fe/beam.py)\n"
                % (what, n))
        f.write("%d %d %d\n" % (n, n, len(A)))
        for (i, j), v in sorted(A.items()):
            f.write("%d %d %.17g\n" % (i + 1, j + 1, v))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    ap.add_argument("ne", type=int, help="number of beam elements (>= 2)")
    ap.add_argument("--contacts", type=int, default=2)
    ap.add_argument("--k3", type=float, default=100.0)
    ap.add_argument("--force", type=float, default=0.01)
    ap.add_argument("-o", dest="out", default=".")
    a = ap.parse_args()
    if a.ne < 2 or not 1 <= a.contacts <= a.ne:
        ap.error("need NE >= 2 and 1 <= contacts <= NE")
    n = 2 * a.ne
    K, M = assemble(a.ne)
    os.makedirs(a.out, exist_ok=True)
    write_mtx(os.path.join(a.out, "K.mtx"), n, K, "stiffness")
    write_mtx(os.path.join(a.out, "M.mtx"), n, M, "mass")
    w1, w2, zeta = 3.5160, 22.0345, 0.01
    alpha = 2 * zeta * w1 * w2 / (w1 + w2)
    beta = 2 * zeta / (w1 + w2)
    tip = "x%d" % (n - 1)  # deflection of the last node
    elems = []
    for c in range(a.contacts):
        node = a.ne - (c * a.ne) // a.contacts  # tip, then inwards
        elems.append({"type": "polynomial_spring", "name": "contact%d" % (c + 1),
                      "between": ["ground", "x%d" % (2 * node - 1)],
                      "coefficients": {"3": a.k3}})
    system = {
        "description": "cantilever beam, %d elements, %d DOFs, %d cubic "
                       "contacts (examples/fe/beam.py)" % (a.ne, n,
                                                           a.contacts),
        "dofs": n,
        "M": {"mtx": "M.mtx"},
        "K": {"mtx": "K.mtx"},
        "C": {"rayleigh": [alpha, beta]},
        "elements": elems,
        "forcing": [{"dof": tip, "amplitude": a.force, "form": "cos"}],
        "output": tip,
        "harmonics": "odd",
        "range": [2.5, 5.0],
    }
    with open(os.path.join(a.out, "beam.json"), "w") as f:
        json.dump(system, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
