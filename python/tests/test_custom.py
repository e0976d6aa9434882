"""A Python callable as the nonlinear force: with f(x, xdot) = beta x^3 it is
the built-in Duffing oscillator (doc/models.md), to 1e-12."""
import numpy as np
import pytest

import isocont


# beta x^3 and its derivatives written as the C element evaluates them
# (beta q q q, 3 beta q q with beta = 1), so the sums are the same bits
def cubic(x, xdot):
    return x * x * x


def cubic_jac(x, xdot):
    return 3.0 * x * x, np.zeros_like(xdot)


def test_custom_force_with_jacobian_is_duffing():
    ref = isocont.frf("duffing", zeta=0.05, F=0.1, harmonics=3)
    r = isocont.frf(cubic, force_jac=cubic_jac, zeta=0.05, F=0.1,
                    harmonics=3, harmonic_set="odd")
    assert r.model == "custom"
    assert len(r) == len(ref)
    for k in ("Omega", "A1", "phase_deg", "xmax"):
        assert np.allclose(getattr(r, k), getattr(ref, k), rtol=0,
                           atol=1e-12), k
    assert np.array_equal(r.stable, ref.stable)
    for a, b in zip(r.folds, ref.folds):
        assert abs(a["Omega"] - b["Omega"]) < 1e-12
        assert abs(a["A1"] - b["A1"]) < 1e-12
    assert abs(r.peak["A1"] - ref.peak["A1"]) < 1e-12


def test_custom_force_finite_differences_is_duffing():
    # no jac: libcont's finite-difference Jacobian; the converged points
    # are the same solutions, the located peak and folds agree closely
    ref = isocont.frf("duffing", zeta=0.05, F=0.1, harmonics=3)
    r = isocont.frf(cubic, zeta=0.05, F=0.1, harmonics=3, harmonic_set="odd")
    assert abs(r.peak["A1"] - ref.peak["A1"]) < 1e-8
    assert abs(r.peak["Omega"] - ref.peak["Omega"]) < 1e-6
    assert len(r.folds) == len(ref.folds) == 2
    for a, b in zip(r.folds, ref.folds):
        assert abs(a["Omega"] - b["Omega"]) < 1e-6


def test_custom_force_vectorised_call():
    seen = []

    def f(x, xdot):
        seen.append((x.shape, xdot.shape, x.dtype))
        return x ** 3

    r = isocont.frf(f, harmonics=2, range=(0.5, 0.6))
    # one call per residual with all AFT samples (the trace's, and those
    # of the harmonic-convergence check at H_ref = 2 H + 1)
    assert (r.samples,) in {sx for sx, _, _ in seen}
    for sx, sv, dt in seen:
        assert sx == sv and len(sx) == 1 and sx[0] >= 5 and dt == np.float64


def test_custom_force_errors():
    with pytest.raises(isocont.Error, match="values"):
        isocont.frf(lambda x, v: x[:2], harmonics=1)
    with pytest.raises(isocont.Error, match="non-finite"):
        isocont.frf(lambda x, v: x * np.nan, harmonics=1)
    with pytest.raises(ZeroDivisionError):
        isocont.frf(lambda x, v: 1 / 0, harmonics=1)
    with pytest.raises(isocont.Error, match="no parameter 'beta'"):
        isocont.frf(cubic, beta=1.0)
    with pytest.raises(TypeError):
        isocont.frf("duffing", force=3)
