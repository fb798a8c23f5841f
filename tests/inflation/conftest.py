"""Shared fixtures of the inflation tests."""

import pytest

DPS = 60


def _uniform_root(k, Ri, Ro, Rbar_i, mu1, mu2, dps=DPS, as_mpf=False):
    """ri of ΔP1 + ΔP2 = 0 for α = 1, the closed form ΔP = (k − 1) μ [F(λi) − F(λo)] at ``dps`` digits, by bisection.

    A float, or the mpf if ``as_mpf``.  F(λi) − F(λo) cancels as W/ri^k where a thin wall is pulled
    far out: at 60 digits the ball of Ri = 1e-9, Ro = Ri (1 + 1e-9), R̄i = 1e9 m keeps 17 digits of
    ri, so checks of the mpmath reference (tests/inflation/test_reference.py) take 150.
    """
    import mpmath as mp

    with mp.workdps(dps):
        Ri, Ro, Rbar_i = mp.mpf(Ri), mp.mpf(Ro), mp.mpf(Rbar_i)
        W = Ro**k - Ri**k

        def F(lam):
            return lam ** (2 - 2 * k) / (2 - 2 * k) + (mp.log(lam) if k == 2 else lam ** (2 - k) / (2 - k))

        def net(mu, a, ri):
            return (k - 1) * mu * (F(ri / a) - F(mp.root(ri**k + W, k) / mp.root(a**k + W, k)))

        lo, hi = mp.log(Ri), mp.log(Rbar_i)
        for _ in range(max(200, int(3.33 * dps) + 10)):  # halve ln(R̄i/Ri) ≤ 42 below 10^−dps
            mid = (lo + hi) / 2
            ri = mp.e**mid
            lo, hi = (mid, hi) if net(mu1, Ri, ri) + net(mu2, Rbar_i, ri) < 0 else (lo, mid)
        return mp.e**lo if as_mpf else float(mp.e**lo)


@pytest.fixture
def uniform_root():
    """ri of a body with α = 1 (the simple model) by 60-digit bisection of the closed form: ``f(k, Ri, Ro, R̄i, μ1, μ2)``.

    ``f(..., dps=150, as_mpf=True)``: at 150 digits, as an mpf (for the mpmath reference).
    """
    return _uniform_root
