"""34-digit references of the shape-memory cycle: multi-stage programs and recovery in the temporary light.

Written independently of :mod:`lasmp.inflation` (like :mod:`lasmp.reference`): the thesis's
r-form integrands (2.20, 2.26, 2.44, 2.50) with ``mpmath.quad``, one term per network, and its
own light and chemistry:

* the networks of a program from the *free fraction* recursion of the kinetics (1.22, Φ_UB = 1):
  df/dt = −A I_j f² in stage j gives f_j = f_{j−1} / (1 + A I_j T_j f_{j−1}) and α_j = f_{j−1} − f_j,
  evaluated as f_{j−1} g/(1 + g), g = A I_j T_j f_{j−1}, which does not cancel where g ≪ 1 (the
  difference kept 4 of 39 digits at g ~ 1e-35, deep in a thin layer, and the quadrature of the noisy
  integrand did not converge); the fast path derives α_j = f0² d/(1 + f0 d) from the same recursion;
* recovery in the temporary light (Φ_UB = 0, Φ_B = 1): dα_j/dt = −B I α_j at the intensity of
  the temporary configuration, α_j ← α_j exp(−B I T_rec), I of the material point Z at
  r_T = (ri_T^k + Z)^(1/k);
* the light of each stage in its own configuration: I = P/(|S| ρ^{k−1}) exp(−σ (ρ − a)),
  ρ = (a^k + Z)^(1/k), a the configuration's inner radius (2.22, 2.46).

The unknown is the displacement ratio u (the root search of :func:`lasmp.reference.solve_displacement`).
The integrands are those of :mod:`lasmp.reference`, in its shifted radius r = ri + s without
cancellation (:class:`lasmp.reference._Wall`) and integrated panel by panel relative to their
size (:func:`lasmp.reference.quad_relative`), so its range and precision hold here too; every ΔP
and root is checked to be a finite real number (else a ValueError).
Slow: 0.1–12 s a point with the fast solver's displacement as ``guess`` (4–5 evaluations of ΔP),
1–25 s without one (12–16), over random programmes of 2–4 stages; the tests use a few points.
"""

from __future__ import annotations

import mpmath as mp

from lasmp.reference import (DEFAULT_DPS, _depth, _ek, _omega, _real, _show, _Wall, check_dps,
                             quad_relative, solve_displacement)

#: boundary-layer offsets (units of 1/σ about the layer's centre) where the integral is split
_LAYER = (-20, -5, -2, -1, 0, 1, 2, 4, 8, 16, 28, 45, 70)

#: where the cleaving light's exposure E exceeds its least value in the wall, E_min (at the outer surface), by
#: these amounts the integral is split too: the factor e^{−E} left of every network falls by e^{−c} from there
_CLEAVED = (0.25, 1, 2, 4, 8, 16, 28, 45, 70)


def _exposure_level(k, inner, sigma, exposure, level):
    """ρ where E(ρ) = exposure (inner/ρ)^{k−1} e^{−σ (ρ − inner)} equals ``level`` (< exposure = E(inner)).

    With a = σ/(k − 1), E = level is a ρ e^{a ρ} = a inner e^{a inner} (exposure/level)^{1/(k−1)}: ρ = W(that)/a
    (Lambert's W, principal branch); transparent (σ = 0), ρ = inner (exposure/level)^{1/(k−1)}.
    """
    ratio = (exposure / level) ** (mp.mpf(1) / (k - 1))
    if sigma == 0:
        return inner * ratio
    a = sigma / (k - 1)
    return mp.re(mp.lambertw(a * inner * mp.exp(a * inner) * ratio)) / a


def _k(geometry):
    return {"cylinder": 2, "ball": 3}[geometry]


def _intensity(k, power, sigma, inner, Z):
    """Intensity at the material point Z of the configuration with inner radius ``inner`` (2.22, 2.46)."""
    rho, depth = _depth(inner, inner**k, Z, k)  # ρ and ρ − inner, without cancellation
    return power / (_omega(k) * rho ** (k - 1)) * mp.exp(-sigma * depth)


class _Body:
    """The networks of a program, as functions of the material coordinate Z, and where to split."""

    def __init__(self, geometry, stages, p, model, recovery=None):
        self.geometry, self.k = geometry, _k(geometry)
        self.stages, self.p, self.model, self.recovery = stages, p, model, recovery

    def alphas(self, Z):
        k, p = self.k, self.p
        if self.model == "simple":  # saturated: stage 1 bonds every group
            out = [mp.mpf(1)] + [mp.mpf(0)] * (len(self.stages) - 1)
        else:
            out, f = [], mp.mpf(1)
            for Rbar_i, T in self.stages:
                dose = p["A"] * T * _intensity(k, p["power"], p["sigma0"], Rbar_i, Z)
                bonded = dose * f  # f − f_next = f · (d f)/(1 + d f): the difference itself cancels where d f ≪ 1
                out.append(f * bonded / (1 + bonded))
                f = f / (1 + bonded)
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
                if x0 + dx > 0:  # (inner + x/σ)^k − inner^k without cancellation
                    out.add(inner**k * _ek(k, (x0 + dx) / (sigma * inner)))
        if self.recovery is not None:
            out |= self._cleaved_through(*layers[-1])  # (the recovery's layer, appended last)
        return out

    def _cleaved_through(self, inner, sigma, exposure):
        """Material points Z of the cleaving light's layer at the outer surface: where E = E_min + c (c in _CLEAVED).

        Where the cleaving dose E is large through the whole wall (the front E = 1 of :meth:`splits`' offsets lies
        beyond it, or the light is nearly transparent and only the spreading of the source, ρ^{1−k}, lowers E),
        e^{−E} is tiny but falls by a factor e^{−(E − E_min)} from the outer surface inwards: a layer of width
        about 1/(dE/dρ) there, which the offsets in units of 1/σ do not place (none at all for σ = 0)."""
        k, p = self.k, self.p
        if exposure <= 0:
            return set()
        wall = p["Ri"] ** k * _ek(k, (p["Ro"] - p["Ri"]) / p["Ri"])  # W = Ro^k − Ri^k, as _Wall forms it
        rho_o, depth_o = _depth(inner, inner**k, wall, k)  # the outer surface in the light's configuration
        least = exposure * (inner / rho_o) ** (k - 1) * mp.exp(-sigma * depth_o)
        out = set()
        for c in _CLEAVED:
            if least + c < exposure:
                rho = _exposure_level(k, inner, sigma, exposure, least + c)
                if inner < rho < rho_o:
                    out.add(rho**k - inner**k)
        return out

    def pressure(self, u):
        """ΔP1 + Σ_j ΔP_j [Pa] at ri = Ri (1 + u) (2.20, 2.26, 2.44, 2.50), in the shifted radius s = r − ri."""
        k, p = self.k, self.p
        wall = _Wall(k, u, p["Ri"], p["Ro"])
        pts = set(wall.grading()) | {s for s in map(wall.s_of, self.splits()) if 0 < s < wall.width}
        pts = sorted(pts)
        nets = [(Rbar_i**k, wall.gap(Rbar_i)) for Rbar_i, _ in self.stages]  # (R̄i_j^k, R̄i_j^k − ri^k)

        def f1(s):  # (2.20, 2.44)
            return wall.kernel(s, wall.Z(s), wall.Rik, wall.gap1)

        def f2(s):  # (2.26, 2.50), one term per network
            Z = wall.Z(s)
            return sum((a * wall.kernel(s, Z, ak, gap) for (ak, gap), a in zip(nets, self.alphas(Z))), mp.mpf(0))

        return -(k - 1) * (p["mu1"] * quad_relative(f1, pts) + p["mu2"] * quad_relative(f2, pts))

    def radius(self, guess, digits):
        """(ri, ri − Ri): the root of ΔP = 0 in [Ri, max_j R̄i_j]."""
        Ri = self.p["Ri"]
        ubar = max(Rbar_i for Rbar_i, _ in self.stages) / Ri - 1
        if ubar == 0:
            return +Ri, mp.mpf(0)
        where = f" for the {self.geometry} at " + ", ".join(f"{n}={_show(v)}" for n, v in self.p.items())

        def f(u):
            return _real(self.pressure(u) / self.p["mu1"], "ΔP/μ1", self.geometry, self.p)

        u = solve_displacement(f, ubar, None if guess is None else mp.mpf(guess) / Ri, digits, where=where)
        return _real(Ri * (1 + u), "ri", self.geometry, self.p), _real(Ri * u, "ri − Ri", self.geometry, self.p)


def program_temporary_radius(geometry, *, stages, model="general", dps=DEFAULT_DPS, guess=None, **params):
    """(ri, ri − Ri) as mpf after a multi-stage program, to about ``dps − 5`` digits.

    ``stages``: ``[(Rbar_i, T), ...]``; ``params``: ``Ri, Ro, mu1, mu2, sigma0, A, power`` (SI, no
    defaults).  ``guess`` (a displacement) only speeds the search up, as in
    :func:`lasmp.reference.temporary_radius`.
    """
    check_dps(dps)
    with mp.workdps(dps):
        p = {n: mp.mpf(v) for n, v in params.items()}
        body = _Body(geometry, [(mp.mpf(R), mp.mpf(T)) for R, T in stages], p, model)
        return body.radius(guess, dps - 5)


def recovered_radius(geometry, *, T_recovery, B, sigma0_recovery, power_recovery, stages=None, model="general",
                     dps=DEFAULT_DPS, guess_temporary=None, guess=None, **params):
    """(ri_T, ri_rec, ri_rec − Ri) as mpf: programming, then recovery in the temporary light.

    ``stages`` default to one, ``[(Rbar_i, T)]`` of ``params`` (``Ri, Ro, Rbar_i, mu1, mu2, sigma0,
    A, power, T``; SI, no defaults).  ``guess_temporary``, ``guess``: displacements of the two
    roots that only speed the searches up.
    """
    check_dps(dps)
    stages, params = _stages(stages, params)
    riT, _ = program_temporary_radius(geometry, stages=stages, model=model, dps=dps + 5, guess=guess_temporary,
                                      **params)
    with mp.workdps(dps):
        body = _recovered_body(geometry, stages, params, model, +riT, T_recovery, B, sigma0_recovery, power_recovery)
        ri, disp = body.radius(guess, dps - 5)
        return +riT, ri, disp


def _stages(stages, params):
    """(stages, the other parameters): ``stages`` or the one of ``params``' ``Rbar_i`` and ``T``."""
    params = dict(params)
    if stages is None:
        return [(params.pop("Rbar_i"), params.pop("T"))], params
    params.pop("Rbar_i", None), params.pop("T", None)
    return stages, params


def _recovered_body(geometry, stages, params, model, riT, T_recovery, B, sigma0_recovery, power_recovery):
    """The programmed body in the recovery light of the temporary radius ``riT`` (at the working precision)."""
    p = {n: mp.mpf(v) for n, v in params.items()}
    q = {"B": mp.mpf(B), "T_recovery": mp.mpf(T_recovery), "sigma0_recovery": mp.mpf(sigma0_recovery),
         "power_recovery": mp.mpf(power_recovery)}
    return _Body(geometry, [(mp.mpf(R), mp.mpf(T)) for R, T in stages], p, model, recovery=(mp.mpf(riT), q))


def recovered_pressure_difference(geometry, ri, *, temporary_radius, T_recovery, B, sigma0_recovery, power_recovery,
                                  stages=None, model="general", dps=DEFAULT_DPS, **params):
    """ΔP1 + Σ_j ΔP_j [Pa] as mpf at inner radius ``ri`` [m] of a body recovered in the temporary light.

    The light is that of the configuration with inner radius ``temporary_radius`` [m] (given, not
    solved: one evaluation, where :func:`recovered_radius` solves two roots), over the full wall
    (2.20, 2.26, 2.44, 2.50).  ΔP increases with ri, so a sign change over [ri − e, ri + e]
    brackets the recovered radius of that temporary radius.  ``stages``, ``params`` as
    :func:`recovered_radius`.
    """
    check_dps(dps)
    stages, params = _stages(stages, params)
    with mp.workdps(dps):
        body = _recovered_body(geometry, stages, params, model, temporary_radius, T_recovery, B, sigma0_recovery,
                               power_recovery)
        u = (mp.mpf(ri) - body.p["Ri"]) / body.p["Ri"]
        return _real(body.pressure(u), "ΔP", geometry, body.p)
