"""Shared helpers of the thmc Python tests (independent references, no thmc physics)."""
import numpy as np


def assert_quoted(actual, quoted, decimals):
    """actual rounds to the value quoted with `decimals` decimals (|actual - quoted| <= half a unit)."""
    actual = np.asarray(actual, dtype=float)
    quoted = np.asarray(quoted, dtype=float)
    half_unit = 0.5 * 10.0 ** (-decimals) * (1 + 1e-9)
    bad = np.abs(actual - quoted) > half_unit
    assert not bad.any(), f"{actual} does not round to {quoted} at {decimals} decimals"


def gauss_legendre(f, a, b, n=40):
    """Integral of f over [a, b] by an n-node Gauss-Legendre rule (numpy)."""
    x, w = np.polynomial.legendre.leggauss(n)
    t = 0.5 * (b - a) * x + 0.5 * (b + a)
    return 0.5 * (b - a) * np.sum(w * f(t))


def geometric_gauss_legendre(f, a, b, first, n=30):
    """Integral of f over [a, b] on panels [a, a+first], then doubling widths: resolves a peak at a."""
    total, lo, width = 0.0, a, first
    while lo < b:
        hi = min(lo + width, b)
        total += gauss_legendre(f, lo, hi, n)
        lo, width = hi, 2 * width
    return total


def bisect(f, lo, hi, iterations=200):
    """Root of f in [lo, hi] with f(lo) < 0 < f(hi), by plain bisection."""
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        if f(mid) < 0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)
