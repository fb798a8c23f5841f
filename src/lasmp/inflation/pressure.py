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


def second_network_kernel(k: int, z, a, b):
    """(2y − c) / (y − c)^{3−2/k}, the part of the ΔP2 integrand that depends on ri.

    With y = R̄^k and c = R̄i^k − ri^k, written through z = R̄^k − R̄i^k ≥ 0,
    a = R̄i^k and b = ri^k so that nothing cancels: y − c = z + b = r^k and
    2y − c = z + (z + b) + a.  The full integrand is α(R̄) R̄^{k−3} times this
    kernel (module docstring).  For k = 2 the power is t², for k = 3 it is t² ∛t
    (roots and products are cheaper than a general power).
    """
    t = z + b
    num = t + z
    num += a
    den = t * t
    if k == 3:
        den *= np.cbrt(t)
    elif k != 2:
        den *= t ** (1.0 - 2.0 / k)
    num /= den
    return num


def second_network_sum(k: int, z, wa, a, b, rows, chunk: int = 256):
    """Σ_j wa_ij K(z_ij; a_i, b_i) for the rows ``rows``: the quadrature sum of ΔP2 on fixed nodes.

    Parameters
    ----------
    z : ndarray, shape (N, n)
        R̄^k − R̄i^k at the nodes [m^k].
    wa : ndarray, shape (N, n)
        Weight × α × R̄^{k−3} at the nodes.
    a, b : ndarray, shape (m,)
        R̄i^k and ri^k [m^k] of the selected rows.
    rows : ndarray of int, shape (m,)
        Rows of ``z`` and ``wa`` to sum (the points still active in the root search).

    Rows are processed in chunks that fit in the CPU cache (about 2× faster
    than one pass over the whole array, which is memory-bound).
    """
    out = np.empty(len(rows))
    for start in range(0, len(rows), chunk):
        part = slice(start, start + chunk)
        sel = rows[part]
        K = second_network_kernel(k, z[sel], a[part, None], b[part, None])
        out[part] = np.einsum("ij,ij->i", wa[sel], K)
    return out
