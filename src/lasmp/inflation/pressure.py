"""Pressure difference ΔP = Pi − Po against the inner radius (2.19–2.27, 2.43–2.51).

One neo-Hookean network with modulus μ, stress-free when the inner radius is
``a`` (Ri for the original network, R̄i for the second one), needs

    ΔP = −(k − 1) μ ∫_{ri}^{ro} α (a-config R^{2k} − r^{2k}) / (r^{2k−1} R²) dr    (2.20, 2.26, 2.44, 2.50)

to hold the current inner radius ri.  With λ = r/R and dr/r = dλ/(λ(1 − λ^k))
the integrand becomes (λ^{1−2k} + λ^{1−k}) dλ, so for uniform α

    ΔP = (k − 1) μ α [F(λi) − F(λo)],   F'(λ) = λ^{1−2k} + λ^{1−k},

i.e. F = λ^{2−2k}/(2−2k) + ln λ (k = 2) or + λ^{2−k}/(2−k) (k ≥ 3).  Each power
difference is written as b^m expm1(m (ln a − ln b))/m with the log-stretches from
``log1p`` so that ri → a keeps full relative accuracy.

For α varying through the wall the second network is integrated over the
irradiation radius R̄ ∈ [R̄i, R̄o], where α(R̄) does not depend on ri:
with c = R̄i^k − ri^k, r^k = R̄^k − c and dr = (R̄/r)^{k−1} dR̄,

    ΔP2 = −(k − 1) μ2 c ∫ α(R̄) (2R̄^k − c) R̄^{k−3} / r^{3k−2} dR̄.
"""

from __future__ import annotations

import numpy as np


def network_pressure(k: int, mu, ak, c, W):
    """Pressure difference [Pa] of one uniform network, closed form.

    Parameters
    ----------
    k : int
        2 (cylinder) or 3 (ball).
    mu : array_like
        Shear modulus [Pa] (times a uniform α).
    ak : array_like
        a^k, the stress-free inner radius of the network to the k [m^k].
    c : array_like
        ri^k − a^k [m^k] (negative when the body is smaller than stress-free).
    W : array_like
        Wall measure Ro^k − Ri^k [m^k].
    """
    ak = np.asarray(ak, dtype=float)
    c = np.asarray(c, dtype=float)
    log_lo = np.log1p(c / (ak + W)) / k  # ln λo
    dlog = np.log1p(c * W / (ak * (ak + c + W))) / k  # ln λi − ln λo
    total = 0.0
    for m in (2 - 2 * k, 2 - k):
        if m == 0:
            total = total + dlog
        else:
            total = total + np.exp(m * log_lo) * np.expm1(m * dlog) / m
    return (k - 1) * np.asarray(mu, dtype=float) * total


def second_network_kernel(k: int, y, c):
    """(2y − c) / (y − c)^{3−2/k} with y = R̄^k: the part of the ΔP2 integrand that depends on ri.

    The full integrand is α(R̄) R̄^{k−3} times this kernel (module docstring).
    Written with r = (y − c)^{1/k} (a square or cube root, cheaper than a power).
    """
    t = y - c
    r = np.sqrt(t) if k == 2 else np.cbrt(t) if k == 3 else t ** (1.0 / k)
    return (2.0 * y - c) * r * r / (t * t * t)
