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


def _log_stretches(k: int, ak, c, W, rik):
    """ln λo and ln λi − ln λo of a network stress-free at a (see :func:`network_pressure`).

    log1p keeps ri → a accurate; where the network is compressed to ri^k < a^k/2 (c < −a^k/2)
    1 + c/(a^k + W) cancels, so there the logs are taken of ratios of ``rik`` = ri^k itself (given
    by the caller without cancellation): from a^k/ri^k ~ 1e6 on, 1 + c/a^k kept under 1e-10 of its
    digits and the root of a body irradiated at R̄i/Ri = 1e14 came out at Ri with status 0.
    """
    lo = c / (ak + W)
    di = c * W / (ak * (rik + W))  # λi^k/λo^k − 1
    log_lo, dlog = np.log1p(np.maximum(lo, -0.5)), np.log1p(np.maximum(di, -0.5))
    if np.any(lo <= -0.5) or np.any(di <= -0.5):  # (rare: the ratios' logs only where a point needs them)
        with np.errstate(divide="ignore", invalid="ignore"):
            outer = np.log((rik + W) / (ak + W))
            log_lo = np.where(lo > -0.5, log_lo, outer)
            dlog = np.where(di > -0.5, dlog, np.log(rik / ak) - outer)
    return log_lo / k, dlog / k


def network_pressure(k: int, mu, ak, c, W, rik=None):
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
    rik : array_like, optional
        ri^k [m^k] (default a^k + c), for a network compressed far below a (:func:`_log_stretches`).
    """
    ak = np.asarray(ak, dtype=float)
    c = np.asarray(c, dtype=float)
    log_lo, dlog = _log_stretches(k, ak, c, W, ak + c if rik is None else rik)  # ln λo, ln λi − ln λo
    total = 0.0
    for m in (2 - 2 * k, 2 - k):
        if m == 0:
            total = total + dlog
        else:
            total = total + np.exp(m * log_lo) * np.expm1(m * dlog) / m
    return (k - 1) * np.asarray(mu, dtype=float) * total


def network_pressure_slope(k: int, mu, ak, c, W, rik=None):
    """d/dc of :func:`network_pressure` [Pa/m^k], closed form.

    With λi^k = (a^k + c)/a^k = ri^k/a^k and λo^k = ro^k/(a^k + W), dλ/dc = λ/(k r^k), so

        dΔP/dc = (k − 1) μ/k [G(λi)/ri^k − G(λo)/ro^k],   G(λ) = λ F'(λ) = λ^{2−2k} + λ^{2−k}.

    Same arguments as :func:`network_pressure`.  (Only Newton's step and the error
    estimate use it.)  Where the network is compressed (c < −a^k/2) and the wall is thin against
    ri^k the two terms cancel: there each power is taken as one difference,
    λi^m/ri^k − λo^m/ro^k = λo^m/ro^k · expm1(m (ln λi − ln λo) + ln(ro^k/ri^k)) (a slope off
    by 1e-4 stopped Newton 2e-9 from the root of a ball at R̄i/Ri = 1e6 with status 0).
    """
    ak = np.asarray(ak, dtype=float)
    c = np.asarray(c, dtype=float)
    rik = ak + c if rik is None else rik
    rok = rik + W
    log_lo, dlog = _log_stretches(k, ak, c, W, rik)
    terms = []
    for log_l, rk in ((log_lo + dlog, rik), (log_lo, rok)):
        terms.append((np.exp((2 - 2 * k) * log_l) + np.exp((2 - k) * log_l)) / rk)
    slope = terms[0] - terms[1]
    compressed = c < -0.5 * ak
    if np.any(compressed):  # (rare: the cancellation-free form only where a point needs it)
        with np.errstate(divide="ignore", invalid="ignore"):
            shift = np.log1p(W / rik)  # ln(ro^k/ri^k)
            apart = sum(np.exp(m * log_lo) * np.expm1(m * dlog + shift) for m in (2 - 2 * k, 2 - k)) / rok
        slope = np.where(compressed, apart, slope)
    return (k - 1) / k * np.asarray(mu, dtype=float) * slope


def root_k(k: int, t):
    """t^(1/k) by the dedicated routine where there is one (sqrt, cbrt: cheaper than a power)."""
    return np.sqrt(t) if k == 2 else np.cbrt(t) if k == 3 else np.asarray(t) ** (1.0 / k)


def kernel_exponent(k: int) -> float:
    """p = 3 − 2/k, the power of r^k in the kernel's denominator."""
    return 3.0 - 2.0 / k


def _kernel_power(k: int, t):
    """t^p = t² (t^{1/k})^{k−2}, p = 3 − 2/k (k = 2: t², k = 3: t² ∛t), without a general power."""
    out = t * t
    if k > 2:
        r = root_k(k, t)
        for _ in range(k - 2):
            out *= r
    return out


def second_network_kernel(k: int, z, a, b):
    """(2y − c) / (y − c)^{3−2/k}, the part of the ΔP2 integrand that depends on ri.

    With y = R̄^k and c = R̄i^k − ri^k, written through z = R̄^k − R̄i^k ≥ 0,
    a = R̄i^k and b = ri^k so that nothing cancels: y − c = z + b = r^k and
    2y − c = z + (z + b) + a.  The full integrand is α(R̄) R̄^{k−3} times this
    kernel (module docstring).
    """
    t = z + b
    num = t + z
    num += a
    num /= _kernel_power(k, t)
    return num


def second_network_sums(k: int, z, y, wa, b, rows, slope: bool = False, width=None, chunk: int = 256):
    """Quadrature sums of ΔP2 on fixed nodes for the rows ``rows``, and their ri-derivative.

    S_i = Σ_j wa_ij K_ij with K = (r^k + R̄^k)/(r^k)^p, r^k = z + b, p = 3 − 2/k
    (:func:`second_network_kernel`), and, if ``slope``,
    S'_i = Σ_j wa_ij ∂K_ij/∂b = Σ_j wa_ij (1/(r^k)^p − p K_ij/r^k) — the derivative
    at the same nodes (they do not depend on ri), so it costs a few products more.

    Parameters
    ----------
    z, y : ndarray, shape (N, n)
        R̄^k − R̄i^k and R̄^k at the nodes [m^k].
    wa : ndarray, shape (N, n)
        Weight × α × R̄^{k−3} at the nodes.
    b : ndarray, shape (m,)
        ri^k [m^k] of the selected rows.
    rows : ndarray of int, shape (m,)
        Rows of ``z``, ``y`` and ``wa`` to sum (the points still active in the root search).
    width : ndarray of int, shape (m,), optional
        Nodes of weight > 0 in each row, all first in their row; a pass over a chunk of rows
        then reads only the columns its widest row needs (rows sorted by width waste least).

    Returns
    -------
    S : ndarray, shape (m,)
    S' : ndarray, shape (m,) (only if ``slope``) [1/m^k]

    Rows are processed in chunks that fit in the CPU cache (about 2× faster
    than one pass over the whole array, which is memory-bound); a chunk of
    consecutive rows is read through views (about 20 % faster than gathering).
    """
    p = kernel_exponent(k)
    S = np.empty(len(rows))
    dS = np.empty(len(rows)) if slope else None
    for start in range(0, len(rows), chunk):
        part = slice(start, start + chunk)
        sel = rows[part]
        if sel.size and sel[-1] - sel[0] == sel.size - 1 and np.all(np.diff(sel) == 1):
            sel = slice(int(sel[0]), int(sel[-1]) + 1)  # contiguous rows: views, not copies
        cols = slice(None) if width is None else slice(0, int(width[part].max()))
        w = wa[sel, cols]
        t = z[sel, cols] + b[part, None]  # r^k
        inv = _kernel_power(k, t)
        np.reciprocal(inv, out=inv)  # 1/(r^k)^p
        K = t + y[sel, cols]
        K *= inv
        S[part] = np.einsum("ij,ij->i", w, K)
        if slope:
            K /= t
            dS[part] = np.einsum("ij,ij->i", w, inv) - p * np.einsum("ij,ij->i", w, K)
    return (S, dS) if slope else S


def column_sums(a, b):
    """Σ_i a_ij b_ij for every column j of C-contiguous (m, c) arrays, summed in the order of i.

    ``einsum`` runs this as one fused pass with the columns innermost, so each column's sum is
    accumulated row by row from the first: trailing rows of zero weight leave it unchanged and
    the other columns never enter it.  (For c = 1 einsum would reduce the one column as a vector
    instead, in another order: that column is summed beside a copy of itself.)
    """
    if a.shape[1] == 1:
        return np.einsum("ij,ij->j", np.repeat(a, 2, axis=1), np.repeat(b, 2, axis=1))[:1]
    return np.einsum("ij,ij->j", a, b)


def node_major_sums(k: int, z, wa, wy, b, slope: bool = False):
    """Quadrature sums of ΔP2 on fixed nodes stored node-major, and their ri-derivative.

    With t = r^k = z + b and p = 3 − 2/k (:func:`second_network_kernel`: K = (t + y)/t^p)

        S  = Σ_i wa_i K_i = Σ_i wa_i t_i^{1−p} + Σ_i (wa y)_i t_i^{−p},
        S' = ∂S/∂b = (1 − p) Σ_i wa_i t_i^{−p} − p Σ_i (wa y)_i t_i^{−p−1}

    (every term of each sum has one sign: no cancellation).  Every power is one of 1/t times
    t^{1−p} = (1/t)^{1 + (k−2)/k}: the cylinder's (p = 2) are 1/t, (1/t)², (1/t)³, the ball's
    (p = 7/3) ∛(1/t) times those, so one division (and one cube root) per node and a product per
    further power: 8 passes over the nodes with the slope, 5 without (for the ball one more each;
    before, 10 and 7: t^p, its reciprocal, then t^{1−p} and t^{−p−1} from it by · t and / t²).

    Parameters
    ----------
    z : ndarray, shape (m, c)
        z = R̄^k − R̄i^k (or Z) at node i of column (point) j [m^k], C-contiguous.
    wa, wy : ndarray, shape (m, c)
        Weight × α × R̄^{k−3} at the nodes, and that times y = R̄^k; 0 on padding nodes.
    b : ndarray, shape (c,)
        ri^k [m^k] of each column.

    Returns
    -------
    S : ndarray, shape (c,)
    S' : ndarray, shape (c,) (only if ``slope``) [1/m^k]

    Each column is summed in node order (:func:`column_sums`), so a point's sums depend on its
    own nodes alone, not on the other columns or the padding rows of the array it sits in.
    """
    inv = z + b
    np.reciprocal(inv, out=inv)  # 1/t
    if k == 2:
        r = inv  # t^{1−p} = 1/t (not written to: the next power is a new array)
    elif k == 3:
        r = np.cbrt(inv)
        r *= inv  # t^{1−p} = (1/t) ∛(1/t)
    else:
        r = inv ** (2.0 - 2.0 / k)
    S = column_sums(wa, r)  # Σ wa t^{1−p}
    r = r * inv  # t^{−p}
    S += column_sums(wy, r)  # + Σ wa y t^{−p}
    if not slope:
        return S
    p = kernel_exponent(k)
    dS = (1.0 - p) * column_sums(wa, r)
    r *= inv  # t^{−p−1}
    dS -= p * column_sums(wy, r)
    return S, dS
