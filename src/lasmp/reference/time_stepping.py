"""Double-precision references for the time-dependent cycle, computed another way than the fast path.

The recovery in the current light (``recovery_light: current``) and the extinction coupled to α
(``attenuation: coupled``, 1.14, 1.24) have no closed form; these references solve them by a
different method than :mod:`lasmp.inflation.current` and :mod:`lasmp.inflation.coupled`:

* one *uniform* grid of material points Z ∈ [0, W] (the volume coordinate Z = R^k − Ri^k), no
  panels placed at any layer; integrals over the wall by Simpson's rule and the optical depth
  τ by the cumulative Simpson rule (``scipy.integrate.simpson``, ``cumulative_simpson``), the
  pressures from the r-form integrands (2.20, 2.26) written in Z;
* the programming with the coupled extinction by the method of lines *in time* (α at the grid,
  ``solve_ivp`` at a tight tolerance) — the fast path instead integrates along depth;
* the recovery in the current light by the classical Runge–Kutta method with *fixed* steps,
  repeated at twice the steps and Richardson-extrapolated, with an independent root solve
  (``scipy.optimize.brentq``) of ΔP = 0 at every stage;
* its own light (2.22, 2.46) and chemistry (2.5, 1.22).

One network (a single stage) only.  A point costs seconds: the tests use a few.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import cumulative_simpson, simpson, solve_ivp
from scipy.optimize import brentq

#: grid points through the wall (odd, for Simpson's rule)
POINTS = 8001


class Wall:
    """A hollow body on a uniform grid of material points; SI parameters as floats (no defaults).

    ``params``: ``Ri, Ro, Rbar_i, mu1, mu2, A, power, T`` and ``sigma0`` (homogeneous) or
    ``eps_B, eps_UB, C0, A_matrix`` (coupled, 1.24).
    """

    def __init__(self, geometry, points=POINTS, **params):
        self.k = {"cylinder": 2, "ball": 3}[geometry]
        self.p = {n: float(v) for n, v in params.items()}
        p, k = self.p, self.k
        self.W = p["Ro"] ** k - p["Ri"] ** k
        # uniform in depth of the irradiation configuration (where the light's layer is), taken to Z
        Rbar = np.linspace(p["Rbar_i"], (p["Rbar_i"] ** k + self.W) ** (1 / k), points)
        self.Z = Rbar**k - p["Rbar_i"] ** k
        self.Z[0] = 0.0

    # -- light and extinction
    def spread(self, inner, power):
        """Unattenuated intensity P/(|S| ρ^{k−1}) at the grid in the configuration of inner radius ``inner``."""
        rho = (inner**self.k + self.Z) ** (1 / self.k)
        return power / ((2 if self.k == 2 else 4) * np.pi * rho ** (self.k - 1)), rho

    def sigma(self, alpha):
        """Extinction (1.24) at the grid; ``sigma0`` if the parameters give it (homogeneous)."""
        p = self.p
        if "sigma0" in p:
            return np.full_like(self.Z, p["sigma0"])
        return (p["eps_B"] / 2 - p["eps_UB"]) * p["C0"] * alpha + p["C0"] * p["eps_UB"] + p["A_matrix"]

    def optical_depth(self, alpha, inner):
        """τ = ∫ σ dρ from the inner surface ``inner`` to each grid point (cumulative Simpson in Z)."""
        k = self.k
        rho = (inner**k + self.Z) ** (1 / k)
        return cumulative_simpson(self.sigma(alpha) / (k * rho ** (k - 1)), x=self.Z, initial=0.0)

    # -- programming
    def programmed_alpha(self):
        """α after the irradiation: (2.5) for homogeneous σ0, else the method of lines in time."""
        p = self.p
        S, _ = self.spread(p["Rbar_i"], p["power"])
        if "sigma0" in p:
            dose = p["A"] * p["T"] * S * np.exp(-self.optical_depth(np.zeros_like(self.Z), p["Rbar_i"]))
            return dose / (1 + dose)

        def rhs(t, alpha):  # (1.22) with B = 0, the light of (1.14)
            return p["A"] * S * np.exp(-self.optical_depth(alpha, p["Rbar_i"])) * (1 - alpha) ** 2

        sol = solve_ivp(rhs, (0.0, p["T"]), np.zeros_like(self.Z), method="DOP853", rtol=1e-12, atol=1e-14)
        return sol.y[:, -1]

    # -- equilibrium
    def pressure(self, u, alpha):
        """ΔP1 + ΔP2 [Pa] at ri = Ri (1 + u) (2.20, 2.26, 2.44, 2.50 in Z, Simpson)."""
        k, p, Z = self.k, self.p, self.Z
        Ri = p["Ri"]
        rk = Ri**k * (1 + np.expm1(k * np.log1p(u))) + Z  # r^k
        gap1 = -Ri**k * np.expm1(k * np.log1p(u))  # R^k − r^k = Ri^k − ri^k
        Rk = Ri**k + Z
        f1 = gap1 * (Rk + rk) / (k * rk ** (3 - 2 / k) * Rk ** (2 / k))
        Rbk = p["Rbar_i"] ** k + Z
        gap2 = p["Rbar_i"] ** k - (rk - Z)
        f2 = alpha * gap2 * (Rbk + rk) / (k * rk ** (3 - 2 / k) * Rbk ** (2 / k))
        return -(k - 1) * (p["mu1"] * simpson(f1, x=Z) + p["mu2"] * simpson(f2, x=Z))

    def radius(self, alpha):
        """u of ΔP = 0 (brentq on [0, ū])."""
        ubar = self.p["Rbar_i"] / self.p["Ri"] - 1
        f = lambda u: self.pressure(u, alpha)  # noqa: E731
        if f(0.0) >= 0:
            return 0.0
        return brentq(f, 0.0, ubar, xtol=1e-300, rtol=8.9e-16, maxiter=200)

    # -- recovery
    def cleaving_rate(self, D, alpha0, ri, B, sigma, power):
        """dD/dt = B I at the grid, the light in the configuration of inner radius ri (1.22, Φ_UB = 0)."""
        S, rho = self.spread(ri, power)
        if sigma is not None:  # homogeneous σ_rec
            return B * S * np.exp(-sigma * (rho - ri))
        return B * S * np.exp(-self.optical_depth(alpha0 * np.exp(-D), ri))


#: where a log-time integration starts, as a fraction of T_recovery (:func:`recovered_radius`, ``clock="log"``)
LOG_START = 1e-12


def recovered_radius(geometry, *, T_recovery, B, sigma0_recovery, power_recovery, light="current", steps=100,
                     points=POINTS, clock="linear", **params):
    """(ri_T, ri_rec) [m] after recovery in the ``current`` or ``temporary`` light.

    ``params`` as :class:`Wall` (``sigma0`` for the homogeneous extinction, where
    ``sigma0_recovery`` is the recovery light's, else the coupled one's ε for both lights).
    The current light: classical RK4 in time with ``steps`` and 2·``steps`` fixed steps (with
    the coupled extinction, where the rate depends on D itself, at least so many that a step is
    a tenth of the fastest cleavage time 1/(B I) at the inner surface), a brentq root at every
    stage, Richardson-extrapolated (error ∝ h⁴).  ``clock="log"`` (homogeneous extinction only) takes
    the steps uniform in s = ln t instead, dD/ds = t B I, from t0 = LOG_START · T_recovery with the
    body still at ri_T (D(t0) = B I(ri_T) t0): a strong cleaving light moves its front by equal steps
    in ln t (x0 = ln(B I t)), fast at first and slow later, which steps uniform in t do not follow
    (at 400 of them one such recovery was 10× off; in ln t 100 agree with 200 to 2e-12 m).
    The temporary light:
    the light's geometry is fixed, D = B I T (homogeneous) or the method of lines in time.
    """
    if clock not in ("linear", "log") or clock == "log" and "sigma0" not in params:
        raise ValueError(f"clock={clock!r}: 'linear', or 'log' with a homogeneous extinction (sigma0)")
    wall = Wall(geometry, points, **params)
    Ri = wall.p["Ri"]
    alpha0 = wall.programmed_alpha()
    riT = Ri * (1 + wall.radius(alpha0))
    sigma = float(sigma0_recovery) if "sigma0" in wall.p else None

    def ri_of(D):
        return Ri * (1 + wall.radius(alpha0 * np.exp(-D)))

    def rate(D, ri):
        return wall.cleaving_rate(D, alpha0, ri, float(B), sigma, float(power_recovery))

    if light == "temporary":
        if sigma is not None:
            D = rate(0 * alpha0, riT) * float(T_recovery)
        else:
            D = solve_ivp(lambda t, D: rate(D, riT), (0.0, float(T_recovery)), np.zeros_like(alpha0),
                          method="DOP853", rtol=1e-12, atol=1e-14).y[:, -1]
        return riT, ri_of(D)

    if sigma is None:  # coupled: the cleavage rate depends on D through σ(α), RK4 needs h ≪ 1/(B I)
        steps = max(steps, int(np.ceil(10 * float(np.max(rate(0 * alpha0, Ri))) * float(T_recovery))))

    if clock == "log":  # in s = ln t: dD/ds = t dD/dt
        t0 = LOG_START * float(T_recovery)
        x0, x1, D0 = np.log(t0), np.log(float(T_recovery)), rate(0 * alpha0, riT) * t0

        def slope(x, D):
            return np.exp(x) * rate(D, ri_of(D))
    else:
        x0, x1, D0 = 0.0, float(T_recovery), np.zeros_like(alpha0)

        def slope(x, D):
            return rate(D, ri_of(D))

    def rk4(n):
        h, x, D = (x1 - x0) / n, x0, D0
        for _ in range(n):
            k1 = slope(x, D)
            k2 = slope(x + h / 2, D + h / 2 * k1)
            k3 = slope(x + h / 2, D + h / 2 * k2)
            k4 = slope(x + h, D + h * k3)
            D, x = D + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4), x + h
        return ri_of(D) - Ri

    coarse, fine = rk4(steps), rk4(2 * steps)
    return riT, Ri + fine + (fine - coarse) / 15


def temporary_radius(geometry, points=POINTS, **params):
    """ri [m] after programming (coupled extinction: the method of lines in time)."""
    wall = Wall(geometry, points, **params)
    return wall.p["Ri"] * (1 + wall.radius(wall.programmed_alpha()))
