#!/usr/bin/env python3
"""Frequency error of a lumped-mass beam cut into N equal pieces (the mass-point rule of
crates/model/src/validate/mass_points.rs).

Euler-Bernoulli beam, Hermite cubic stiffness (exact for a prismatic piece), masses m*L/N
lumped at the piece ends (translations only, as pipedyn's lumped mass), rotations condensed
out. Prints the relative error of modes 1-4 against the continuous beam (Blevins, Formulas
for Natural Frequency and Mode Shape, 1979, Table 8-1: pinned-pinned lambda_n = n*pi,
clamped-clamped lambda_n = 4.7300, 7.8532, 10.9956, 14.1372).

Run: /tmp/venv/bin/python scripts/lumped_beam_convergence.py   (numpy, scipy)
"""
import numpy as np
import scipy.linalg as sl


def lumped_beam(n_pieces, bc):
    length, ei, m = 1.0, 1.0, 1.0
    h = length / n_pieces
    ndof = 2 * (n_pieces + 1)
    k = np.zeros((ndof, ndof))
    mass = np.zeros(ndof)
    ke = ei / h**3 * np.array([[12, 6 * h, -12, 6 * h], [6 * h, 4 * h * h, -6 * h, 2 * h * h],
                               [-12, -6 * h, 12, -6 * h], [6 * h, 2 * h * h, -6 * h, 4 * h * h]])
    for e in range(n_pieces):
        idx = [2 * e, 2 * e + 1, 2 * e + 2, 2 * e + 3]
        k[np.ix_(idx, idx)] += ke
        mass[2 * e] += m * h / 2
        mass[2 * e + 2] += m * h / 2
    fixed = [0, 2 * n_pieces] if bc == "pinned" else [0, 1, 2 * n_pieces, 2 * n_pieces + 1]
    free = [i for i in range(ndof) if i not in fixed]
    k = k[np.ix_(free, free)]
    mass = mass[free]
    t = [i for i in range(len(free)) if mass[i] > 0]  # translations with mass
    r = [i for i in range(len(free)) if mass[i] == 0]  # rotations: condensed
    kc = k[np.ix_(t, t)] - k[np.ix_(t, r)] @ np.linalg.solve(k[np.ix_(r, r)], k[np.ix_(r, t)])
    return np.sqrt(sl.eigh(kc, np.diag(mass[t]), eigvals_only=True))


EXACT = {
    "pinned": [(j * np.pi) ** 2 for j in range(1, 5)],
    "clamped": [lam**2 for lam in (4.7300, 7.8532, 10.9956, 14.1372)],
}

if __name__ == "__main__":
    for bc, exact in EXACT.items():
        for n in (2, 3, 4, 5, 6, 8):
            w = lumped_beam(n, bc)
            errs = " ".join(f"{w[j] / exact[j] - 1:+.4f}" for j in range(min(4, len(w))))
            print(f"{bc:8s} {n} pieces: {errs}")
