"""Double-precision references for the time-dependent cycle, computed another way than the fast path.

The recovery in the current light (``recovery_light: current``) and the extinction coupled to α
(``attenuation: coupled``, 1.14, 1.24) have no closed form; these references solve them by a
different method than :mod:`lasmp.inflation.current` and :mod:`lasmp.inflation.coupled`:

* one grid of material points Z ∈ [0, W] (the volume coordinate Z = R^k − Ri^k), uniform in the
  depth of the irradiation configuration, no panels placed at any layer; integrals over the wall by Simpson's rule and the optical depth
  τ by the cumulative Simpson rule (``scipy.integrate.simpson``, ``cumulative_simpson``), the
  pressures from the r-form integrands (2.20, 2.26) written in Z;
* the programming with the coupled extinction by the method of lines *in time* (α at the grid,
  ``solve_ivp`` at a tight tolerance) — the fast path instead integrates along depth;
* the recovery in the current light by the classical Runge–Kutta method with *fixed* steps,
  repeated at twice the steps and Richardson-extrapolated, with an independent root solve
  (``scipy.optimize.brentq``) of ΔP = 0 at every stage;
* its own light (2.22, 2.46) and chemistry (2.5, 1.22).

No difference of k-th powers is formed: Z, W, the depths and R̄i^k − ri^k come from
expm1/log1p and factored forms (R̄i^k − (r^k − Z) had left u 5e-12 off at R̄i/Ri − 1 = 1e-5), and
the displacement is returned beside the radius (ri − Ri of a float ri loses the digits of Ri).
One network (a single stage) only.  A point costs seconds (the linear clock's steps grow with
B I T_recovery: :func:`recovered_radius`): the tests use a few.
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
        Ri, Rbi = p["Ri"], p["Rbar_i"]
        # W = Ro^k − Ri^k = Ri^k ((1 + t/Ri)^k − 1), t = Ro − Ri: no difference of k-th powers
        self.W = Ri**k * _power_minus_one(k, (p["Ro"] - Ri) / Ri)
        # uniform in the depth x = R̄ − R̄i of the irradiation configuration (where the light's layer is),
        # taken to Z = R̄i^k ((1 + x/R̄i)^k − 1); the wall R̄o − R̄i = R̄i ((1 + W/R̄i^k)^(1/k) − 1)
        self.depth = np.linspace(0.0, Rbi * _root_minus_one(k, self.W / Rbi**k), points)
        self.Z = Rbi**k * _power_minus_one(k, self.depth / Rbi)
        self.Z[-1] = self.W

    # -- light and extinction
    def depth_in(self, inner):
        """ρ − inner at the grid, ρ^k = inner^k + Z: inner ((1 + Z/inner^k)^(1/k) − 1), without cancellation."""
        return inner * _root_minus_one(self.k, self.Z / inner**self.k)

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
            dose = p["A"] * p["T"] * S * np.exp(-p["sigma0"] * self.depth)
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
        # R̄i^k − ri^k = (R̄i − ri) Σ_{j<k} R̄i^{k−1−j} ri^j: positive terms times a difference of radii.  As
        # R̄i^k − (r^k − Z) it lost the digits of r^k beyond the gap (1e-11 of the displacement at R̄i/Ri − 1 = 1e-5)
        Rbi, ri = p["Rbar_i"], Ri * (1 + u)
        gap2 = ((Rbi - Ri) - Ri * u) * (Rbi + ri if k == 2 else Rbi * Rbi + Rbi * ri + ri * ri)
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
            return B * S * np.exp(-sigma * self.depth_in(ri))
        return B * S * np.exp(-self.optical_depth(alpha0 * np.exp(-D), ri))


def _power_minus_one(k, v):
    """(1 + v)^k − 1 without cancellation: expm1(k · log1p v)."""
    return np.expm1(k * np.log1p(v))


def _root_minus_one(k, v):
    """(1 + v)^(1/k) − 1 without cancellation: expm1(log1p(v) / k)."""
    return np.expm1(np.log1p(v) / k)


#: where a log-time integration starts, as a fraction of T_recovery (:func:`recovered_radius`, ``clock="log"``)
LOG_START = 1e-12


#: fewest linear-clock RK4 steps per fastest cleavage time 1/(B I) at the inner surface (:func:`recovered_radius`):
#: with the homogeneous extinction (the rate reads D only through the radius) and with the coupled one (through σ(α) too)
STEPS_PER_CLEAVAGE_TIME = {"homogeneous": 1, "coupled": 10}


def recovered_radius(geometry, *, T_recovery, B, sigma0_recovery, power_recovery, light="current", steps=100,
                     points=POINTS, clock="linear", **params):
    """(ri_T, ri_rec, ri_rec − Ri) [m] after recovery in the ``current`` or ``temporary`` light.

    The displacement is returned beside the radius: ri_rec − Ri formed from the float ri_rec loses
    the digits of Ri (1e-11 of a displacement of 1e-7 m at Ri = 0.03 m).

    ``params`` as :class:`Wall` (``sigma0`` for the homogeneous extinction, where
    ``sigma0_recovery`` is the recovery light's, else the coupled one's ε for both lights).
    The current light: classical RK4 in time with ``steps`` and 2·``steps`` fixed steps, a brentq
    root at every stage, Richardson-extrapolated (error ∝ h⁴).  ``clock="linear"`` takes at least
    :data:`STEPS_PER_CLEAVAGE_TIME` steps per fastest cleavage time 1/(B I) at the inner surface
    over T_recovery, more than ``steps`` where the light is strong: steps uniform in t must follow
    the front x0 = ln(B I t), which sweeps the layer within the first cleavage times.  Measured on
    the default cylinder (2001 points, against 400 steps and the log clock): at B I T = 106, 100
    steps (a step per cleavage time) were 1.5e-12 of the displacement off; at B I T = 1060, 100 were
    2.3e-7 off and 200 were 4e-9; at 10600, 100 and 200 differed by 1.4e-4.  With the coupled
    extinction, where the rate depends on D itself, ten steps per cleavage time.  The linear clock
    thus costs steps ∝ B I T: for a strong light take ``clock="log"`` (homogeneous extinction
    only), steps uniform in s = ln t, dD/ds = t B I, from t0 = LOG_START · T_recovery with the
    body still at ri_T (D(t0) = B I(ri_T) t0): its front moves by equal steps in ln t (in ln t 100
    steps agree with 200 to 2e-12 m where 400 uniform in t were 10× off), and ``steps`` is taken as
    given (no rule: the tests check it against the linear clock).
    The temporary light:
    the light's geometry is fixed, D = B I T (homogeneous) or the method of lines in time.
    """
    if clock not in ("linear", "log") or clock == "log" and "sigma0" not in params:
        raise ValueError(f"clock={clock!r}: 'linear', or 'log' with a homogeneous extinction (sigma0)")
    wall = Wall(geometry, points, **params)
    Ri = wall.p["Ri"]
    alpha0 = wall.programmed_alpha()
    uT = wall.radius(alpha0)
    riT = Ri + Ri * uT
    sigma = float(sigma0_recovery) if "sigma0" in wall.p else None

    def u_of(D):
        return wall.radius(alpha0 * np.exp(-D))

    def rate(D, ri):
        return wall.cleaving_rate(D, alpha0, ri, float(B), sigma, float(power_recovery))

    def answer(u):
        return riT, Ri + Ri * u, Ri * u

    if light == "temporary":
        if sigma is not None:
            D = rate(0 * alpha0, riT) * float(T_recovery)
        else:
            D = solve_ivp(lambda t, D: rate(D, riT), (0.0, float(T_recovery)), np.zeros_like(alpha0),
                          method="DOP853", rtol=1e-12, atol=1e-14).y[:, -1]
        return answer(u_of(D))

    if clock == "linear":  # h ≤ 1/(n B I) at the inner surface, the fastest cleavage
        per = STEPS_PER_CLEAVAGE_TIME["homogeneous" if sigma is not None else "coupled"]
        steps = max(steps, int(np.ceil(per * float(np.max(rate(0 * alpha0, Ri))) * float(T_recovery))))
        x0, x1, D0 = 0.0, float(T_recovery), np.zeros_like(alpha0)

        def slope(x, D):
            return rate(D, Ri + Ri * u_of(D))
    else:  # in s = ln t: dD/ds = t dD/dt
        t0 = LOG_START * float(T_recovery)
        x0, x1, D0 = np.log(t0), np.log(float(T_recovery)), rate(0 * alpha0, riT) * t0

        def slope(x, D):
            return np.exp(x) * rate(D, Ri + Ri * u_of(D))

    def rk4(n):
        h, x, D = (x1 - x0) / n, x0, D0
        for _ in range(n):
            k1 = slope(x, D)
            k2 = slope(x + h / 2, D + h / 2 * k1)
            k3 = slope(x + h / 2, D + h / 2 * k2)
            k4 = slope(x + h, D + h * k3)
            D, x = D + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4), x + h
        return u_of(D)

    coarse, fine = rk4(steps), rk4(2 * steps)
    return answer(fine + (fine - coarse) / 15)


def temporary_radius(geometry, points=POINTS, **params):
    """(ri, ri − Ri) [m] after programming (coupled extinction: the method of lines in time).

    The displacement beside the radius, as :func:`recovered_radius` gives it."""
    wall = Wall(geometry, points, **params)
    u = wall.radius(wall.programmed_alpha())
    return wall.p["Ri"] + wall.p["Ri"] * u, wall.p["Ri"] * u
