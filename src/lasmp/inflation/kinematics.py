"""Kinematics of the inflated hollow cylinder (k = 2) and ball (k = 3).

Incompressibility fixes the deformation by the inner radius alone
(2.18, 2.24, 2.42, 2.48): a shell of radius r now was at R in the stress-free
configuration and at R̄ during irradiation, with

    r^k − ri^k = R^k − Ri^k = R̄^k − R̄i^k.

So every configuration has the same "wall measure" W = Ro^k − Ri^k.  Radii
close to each other are handled through the displacement ratio
u = ri/Ri − 1 and ``log1p``/``expm1`` so that tiny displacements keep their
relative accuracy.
"""

from __future__ import annotations

import numpy as np


def power_difference(k: int, a, b):
    """b^k − a^k for 0 < a ≤ b without cancellation: a^k expm1(k log1p((b − a)/a))."""
    a = np.asarray(a, dtype=float)
    return a**k * np.expm1(k * np.log1p((np.asarray(b, dtype=float) - a) / a))


def wall_measure(k: int, Ri, Ro):
    """W = Ro^k − Ri^k [m^k], the same in every configuration."""
    return power_difference(k, Ri, Ro)


def outer_radius(k: int, inner, W):
    """Outer radius (inner^k + W)^(1/k) of a configuration with inner radius ``inner`` [m] (2.18, 2.42)."""
    return (np.asarray(inner, dtype=float) ** k + W) ** (1.0 / k)


def wall_thickness(k: int, inner, outer, W):
    """outer − inner = W / Σ_j outer^(k−1−j) inner^j, without cancelling the radii [m]."""
    inner = np.asarray(inner, dtype=float)
    outer = np.asarray(outer, dtype=float)
    return W / sum(outer ** (k - 1 - j) * inner**j for j in range(k))


def displacement_ratio(R, r):
    """u = r/R − 1 = (r − R)/R of a radius r against a reference radius R."""
    R = np.asarray(R, dtype=float)
    return (np.asarray(r, dtype=float) - R) / R


def stretch_ratio(k: int, u):
    """E = (1 + u)^k − 1 = (ri^k − Ri^k)/Ri^k for ri = Ri (1 + u), accurate for tiny u."""
    return np.expm1(k * np.log1p(u))


def stretch_measure(k: int, Ri, u):
    """ri^k − Ri^k = Ri^k E(u) for ri = Ri (1 + u), accurate for tiny u."""
    return np.asarray(Ri, dtype=float) ** k * stretch_ratio(k, u)


def inner_power(k: int, Ri, u):
    """ri^k for ri = Ri (1 + u) [m^k]: Ri^k (1 + E(u)), and (Ri (1 + u))^k where the body is compressed to ri < Ri/2.

    Below Ri/2, 1 + E(u) cancels (E → −1): the ball's ri^3 at ri = 1e-6 Ri rounded to 0 and ΔP came out −inf,
    the cylinder's ΔP 10 % off at 1e-8 Ri; there 1 + u is exact (Sterbenz: u ∈ [−1, −1/2]), so the power keeps
    the relative accuracy u itself has, about ε/(1 + u).
    """
    Ri = np.asarray(Ri, dtype=float)
    u = np.asarray(u, dtype=float)
    return np.where(u < -0.5, (Ri * (1.0 + u)) ** k, Ri**k * (1.0 + stretch_ratio(k, u)))


def inner_power_slope(k: int, Ri, u):
    """d(ri^k)/du = k Ri^k (1 + u)^(k−1) [m^k]."""
    return k * np.asarray(Ri, dtype=float) ** k * (1.0 + u) ** (k - 1)


def irradiation_gap(k: int, Ri, Ebar, u):
    """c̄ = R̄i^k − ri^k = Ri^k (Ē − E(u)) ≥ 0 for ri ≤ R̄i, without cancelling Ri^k.

    ``Ebar`` = Ē = E(ū) = (R̄i^k − Ri^k)/Ri^k, the irradiation configuration's stretch ratio
    (:func:`stretch_ratio` of ū = R̄i/Ri − 1).
    """
    return np.asarray(Ri, dtype=float) ** k * (Ebar - stretch_ratio(k, u))


def depth_measure(k: int, s, Rbar_i, Rbar=None):
    """z = R̄^k − R̄i^k at depth s = R̄ − R̄i ≥ 0, without cancellation: s Σ_j R̄^{k−1−j} R̄i^j [m^k].

    ``Rbar`` = R̄i + s may be given where the caller has it.  The sum is taken by Horner's
    scheme in R̄ (k ≥ 2), in place on one temporary (this runs at every quadrature node).
    """
    Rbar = Rbar_i + s if Rbar is None else Rbar
    horner = Rbar + Rbar_i
    for j in range(2, k):
        horner *= Rbar
        horner += Rbar_i**j
    horner *= s
    return horner


def singularity_distance(k: int, Ri, Rbar_i):
    """Distance from R̄i to the nearest branch point of the second network's integrand in R̄.

    Written in R̄ the integrand of ΔP2 contains (R̄^k − c)^(−3+2/k) with
    c = R̄i^k − ri^k ≤ R̄i^k − Ri^k, so its real branch point lies at least
    δ = R̄i − (R̄i^k − Ri^k)^(1/k) before the inner surface; panels are graded from δ.
    """
    Ri, Rbar_i = np.asarray(Ri, dtype=float), np.asarray(Rbar_i, dtype=float)
    q = (Ri / Rbar_i) ** k
    # δ = −R̄i expm1(ln(1 − q)/k).  ln(1 − q) from q (log1p) where q ≤ 1/2; nearer R̄i = Ri, from the difference
    # Ri − R̄i (exact there): 1 − q = −expm1(k log1p((Ri − R̄i)/R̄i)).  From q alone, R̄i = Ri(1 + 1e-12) left
    # 1 − q = k 1e-12 with q's rounding, δ 1e-4 of itself off.
    with np.errstate(divide="ignore", invalid="ignore"):
        near = -np.expm1(k * np.log1p((Ri - Rbar_i) / Rbar_i))
        log_free = np.where(q > 0.5, np.log(near), np.log1p(-q))
    return -Rbar_i * np.expm1(log_free / k)
