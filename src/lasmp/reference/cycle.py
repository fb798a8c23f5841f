"""34-digit references of the shape-memory cycle: multi-stage programs and recovery in the temporary light.

Written independently of :mod:`lasmp.inflation` (like :mod:`lasmp.reference`): the thesis's
r-form integrands (2.20, 2.26, 2.44, 2.50) with ``mpmath.quad``, one term per network, and its
own light and chemistry:

* the networks of a program from the *free fraction* recursion of the kinetics (1.22, Φ_UB = 1):
  df/dt = −A I_j f² in stage j gives f_j = f_{j−1} / (1 + A I_j T_j f_{j−1}) and α_j = f_{j−1} − f_j
  (the fast path uses the equivalent α_j = f0² d/(1 + f0 d));
* recovery in the temporary light (Φ_UB = 0, Φ_B = 1): dα_j/dt = −B I α_j at the intensity of
  the temporary configuration, α_j ← α_j exp(−B I T_rec), I of the material point Z at
  r_T = (ri_T^k + Z)^(1/k);
* the light of each stage in its own configuration: I = P/(|S| ρ^{k−1}) exp(−σ (ρ − a)),
  ρ = (a^k + Z)^(1/k), a the configuration's inner radius (2.22, 2.46).

The unknown is the displacement ratio u (the root search of :func:`lasmp.reference.solve_displacement`).
Slow (seconds per point): the tests use a few points.
"""

from __future__ import annotations

import mpmath as mp

from lasmp.reference import DEFAULT_DPS, solve_displacement

#: boundary-layer offsets (units of 1/σ about the layer's centre) where the integral is split
_LAYER = (-20, -5, -2, -1, 0, 1, 2, 4, 8, 16, 28, 45, 70)


def _k(geometry):
    return {"cylinder": 2, "ball": 3}[geometry]


def _intensity(k, power, sigma, inner, Z):
    """Intensity at the material point Z of the configuration with inner radius ``inner``."""
    rho = (inner**k + Z) ** (mp.mpf(1) / k)
    omega = 2 * mp.pi if k == 2 else 4 * mp.pi
    return power / (omega * rho ** (k - 1)) * mp.exp(-sigma * (rho - inner))


class _Body:
    """The networks of a program, as functions of the material coordinate Z, and where to split."""

    def __init__(self, k, stages, p, model, recovery=None):
        self.k, self.stages, self.p, self.model, self.recovery = k, stages, p, model, recovery

    def alphas(self, Z):
        k, p = self.k, self.p
        if self.model == "simple":  # saturated: stage 1 bonds every group
            out = [mp.mpf(1)] + [mp.mpf(0)] * (len(self.stages) - 1)
        else:
            out, f = [], mp.mpf(1)
            for Rbar_i, T in self.stages:
                dose = p["A"] * T * _intensity(k, p["power"], p["sigma0"], Rbar_i, Z)
                f_next = f / (1 + dose * f)
                out.append(f - f_next)
                f = f_next
        if self.recovery is not None:  # cleaved in the temporary light
            riT, q = self.recovery
            left = mp.exp(-q["B"] * q["T_recovery"] * _intensity(k, q["power_recovery"], q["sigma0_recovery"], riT, Z))
            out = [a * left for a in out]
        return out

    def splits(self):
        """Material coordinates Z where the integrand changes fast (each layer's offsets)."""
        k, p = self.k, self.p
        layers = [(Rbar_i, p["sigma0"], p["A"] * T * _intensity(k, p["power"], 0, Rbar_i, 0))
                  for Rbar_i, T in self.stages] if self.model != "simple" else []
        if self.recovery is not None:
            riT, q = self.recovery
            layers.append((riT, q["sigma0_recovery"],
                           q["B"] * q["T_recovery"] * _intensity(k, q["power_recovery"], 0, riT, 0)))
        out = set()
        for inner, sigma, exposure in layers:
            if sigma <= 0 or exposure <= 0:
                continue
            x0 = max(mp.mpf(0), mp.log(exposure))
            for dx in _LAYER:
                if x0 + dx > 0:
                    out.add((inner + (x0 + dx) / sigma) ** k - inner**k)
        return out

    def pressure(self, ri):
        """ΔP1 + Σ_j ΔP_j at inner radius ri (2.20, 2.26, 2.44, 2.50)."""
        k, p = self.k, self.p
        W = p["Ro"] ** k - p["Ri"] ** k
        ro = (ri**k + W) ** (mp.mpf(1) / k)
        pts = {ri, ro} | {(ri**k + Z) ** (mp.mpf(1) / k) for Z in self.splits() if 0 < Z < W}
        h = (ro - ri) / 2**6  # geometric grading from the inner surface
        while ri + h < ro:
            pts.add(ri + h)
            h *= 2
        pts = sorted(pts)

        def f1(r):  # (2.20, 2.44)
            R = (r**k - ri**k + p["Ri"] ** k) ** (mp.mpf(1) / k)
            return (R ** (2 * k) - r ** (2 * k)) / (r ** (2 * k - 1) * R**2)

        def f2(r):  # (2.26, 2.50), one term per network
            Z = r**k - ri**k
            total = mp.mpf(0)
            for (Rbar_i, _), a in zip(self.stages, self.alphas(Z)):
                Rb = (Z + Rbar_i**k) ** (mp.mpf(1) / k)
                total += a * (Rb ** (2 * k) - r ** (2 * k)) / (r ** (2 * k - 1) * Rb**2)
            return total

        return -(k - 1) * (p["mu1"] * mp.quad(f1, pts) + p["mu2"] * mp.quad(f2, pts))

    def radius(self, guess, digits):
        """(ri, ri − Ri): the root of ΔP = 0 in [Ri, max_j R̄i_j]."""
        Ri = self.p["Ri"]
        ubar = max(Rbar_i for Rbar_i, _ in self.stages) / Ri - 1
        if ubar == 0:
            return +Ri, mp.mpf(0)
        u = solve_displacement(lambda u: self.pressure(Ri * (1 + u)) / self.p["mu1"], ubar,
                               None if guess is None else mp.mpf(guess) / Ri, digits)
        return Ri * (1 + u), Ri * u


def _extra_digits(guess, Ri):
    """Digits the r-form integrands' cancellation (~ u = ri/Ri − 1 relative) costs."""
    return max(0, int(-mp.log10(mp.mpf(guess) / mp.mpf(Ri))) + 2) if guess is not None and guess > 0 else 0


def program_temporary_radius(geometry, *, stages, model="general", dps=DEFAULT_DPS, guess=None, **params):
    """(ri, ri − Ri) as mpf after a multi-stage program, to about ``dps − 5`` digits.

    ``stages``: ``[(Rbar_i, T), ...]``; ``params``: ``Ri, Ro, mu1, mu2, sigma0, A, power`` (SI, no
    defaults).  ``guess`` (a displacement) only speeds the search up, as in
    :func:`lasmp.reference.temporary_radius`.
    """
    with mp.workdps(dps + _extra_digits(guess, params["Ri"])):
        p = {n: mp.mpf(v) for n, v in params.items()}
        body = _Body(_k(geometry), [(mp.mpf(R), mp.mpf(T)) for R, T in stages], p, model)
        return body.radius(guess, dps - 5)


def recovered_radius(geometry, *, T_recovery, B, sigma0_recovery, power_recovery, stages=None, model="general",
                     dps=DEFAULT_DPS, guess_temporary=None, guess=None, **params):
    """(ri_T, ri_rec, ri_rec − Ri) as mpf: programming, then recovery in the temporary light.

    ``stages`` default to one, ``[(Rbar_i, T)]`` of ``params`` (``Ri, Ro, Rbar_i, mu1, mu2, sigma0,
    A, power, T``; SI, no defaults).  ``guess_temporary``, ``guess``: displacements of the two
    roots that only speed the searches up.
    """
    params = dict(params)
    if stages is None:
        stages = [(params.pop("Rbar_i"), params.pop("T"))]
    else:
        params.pop("Rbar_i", None), params.pop("T", None)
    riT, _ = program_temporary_radius(geometry, stages=stages, model=model, dps=dps + 5, guess=guess_temporary,
                                      **params)
    with mp.workdps(dps + _extra_digits(guess, params["Ri"])):
        p = {n: mp.mpf(v) for n, v in params.items()}
        q = {"B": mp.mpf(B), "T_recovery": mp.mpf(T_recovery), "sigma0_recovery": mp.mpf(sigma0_recovery),
             "power_recovery": mp.mpf(power_recovery)}
        body = _Body(_k(geometry), [(mp.mpf(R), mp.mpf(T)) for R, T in stages], p, model, recovery=(+riT, q))
        ri, disp = body.radius(guess, dps - 5)
        return +riT, ri, disp
