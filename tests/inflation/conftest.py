"""Shared fixtures of the inflation tests."""

import pytest

DPS = 60


def _uniform_root(k, Ri, Ro, Rbar_i, mu1, mu2):
    """ri of ΔP1 + ΔP2 = 0 for α = 1, the closed form ΔP = (k − 1) μ [F(λi) − F(λo)] at 60 digits, by bisection."""
    import mpmath as mp

    with mp.workdps(DPS):
        Ri, Ro, Rbar_i = mp.mpf(Ri), mp.mpf(Ro), mp.mpf(Rbar_i)
        W = Ro**k - Ri**k

        def F(lam):
            return lam ** (2 - 2 * k) / (2 - 2 * k) + (mp.log(lam) if k == 2 else lam ** (2 - k) / (2 - k))

        def net(mu, a, ri):
            return (k - 1) * mu * (F(ri / a) - F(mp.root(ri**k + W, k) / mp.root(a**k + W, k)))

        lo, hi = mp.log(Ri), mp.log(Rbar_i)
        for _ in range(200):
            mid = (lo + hi) / 2
            ri = mp.e**mid
            lo, hi = (mid, hi) if net(mu1, Ri, ri) + net(mu2, Rbar_i, ri) < 0 else (lo, mid)
        return float(mp.e**lo)


@pytest.fixture
def uniform_root():
    """ri of a body with α = 1 (the simple model) by 60-digit bisection of the closed form: ``f(k, Ri, Ro, R̄i, μ1, μ2)``."""
    return _uniform_root
