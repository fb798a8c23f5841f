"""High-precision reference for the strip, with mpmath (≥ 30 digits): energy stationarity.

Written independently of the fast path (:mod:`lasmp.strip.flexure`, :mod:`lasmp.strip.newton`,
:mod:`lasmp.strip.program`, :mod:`lasmp.strip.recovery`): it does not use the stress equations
(F3), the variables (e, k), any quadrature rule of lasmp or its light and photochemistry.  It
takes the flexure as geometry — r(X)² = r0² − 2X/κ, length stretch λ = |κ| r, r0 = λ0/|κ| —
writes the strip's energy per unit original length and width,

    Π(λ0, κ) = ∫₀ᴴ [μ1/2 (λ² + λ⁻² − 2) + Σ_j μ2 α_j(X)/2 ((λ/λ_j)² + (λ_j/λ)² − 2)] dX,

one term per light-made network j, stress-free in the flat block at λ_j, and finds where its
gradient vanishes, ∂Π/∂λ0 = ∫ W'(λ) λ0/λ dX and ∂Π/∂κ = −∫ W'(λ) X/λ dX (∂λ/∂p of the
geometry, W' = ∂W/∂λ), with ``mpmath.findroot`` (Newton, the Hessian of Π as its Jacobian) from
a given start.  The integrals are ``mpmath.quad`` (Gauss–Legendre, or tanh–sinh where its error
estimate is not small) split at the boundary layers and graded towards the face nearer to the
singularity of 1/λ.

The networks' α, with its own light (Beer–Lambert through the depth below the lit face, a face
source of intensity I0):

* one stage (:func:`temporary_shape`): α of (2.5), α = d/(1 + d), d = A I0 T e^{−σ0 X/λ̄};
* a programme (:func:`programmed_shape`): stage j lit through the front (depth X/λ_j) or the
  back ((H − X)/λ_j) forms α_j = f0² d_j/(1 + f0 d_j) from the free fraction f0 = 1 − Σ_{m<j} α_m
  (the solution of dα_j/dt = A I_j f², df/dt = −A I_j f², integrated here by hand), which it
  leaves as f0/(1 + f0 d_j) (not 1 − Σ α, which at 30 digits is 0 after a dose of 1e40);
* recovery (:func:`recovered_shape`): every α_j times e^{−B I_rec T_rec}, the light
  I_rec = I0_rec e^{−σ_rec D} at the depth D of the plane X below the lit face of the *temporary*
  flexure, measured along the radius: D = |r(0) − r(X)| (front) or |r(X) − r(H)| (back), the
  radii of the geometry (not the fast path's 2X/(λ(0) + λ(X))).

Covers the closed-form photochemistry, Beer–Lambert, the face source and plane strain.  Slow
(seconds per point): tests use few.  A start is checked to be a strip (λ0 > 0, κ ≠ 0, the pole of
1/λ outside [0, H]); a Newton trial point that is not one is halved away without evaluating Π; the
search is bounded (``MAX_NEWTON_STEPS``, ``MAX_EVALUATIONS``) and raises a ValueError when it does
not converge (tests/strip/test_strip_reference.py) — before, a start or trial point with the pole
inside ran away (a list of split points growing to 20 GB).
"""

from __future__ import annotations

import mpmath as mp

DEFAULT_DPS = 34

#: offsets (in units of the attenuation length) about a light layer's centre where the integrals are split
LAYER_OFFSETS = (-20, -5, -1, 0, 1, 3, 8, 16, 28, 45, 70)

#: Newton steps (``mpmath.findroot``'s ``maxsteps``) and evaluations of the gradient and Hessian of Π at
#: admissible points (each costs five quadratures) before the search gives up with a ValueError: from a
#: guess near the solution (the fast solver's) Newton takes 4–6 steps and ≲ 10 evaluations
MAX_NEWTON_STEPS = 30
MAX_EVALUATIONS = 100


def _alpha(X, *, stretch, I0, sigma0, A, T):
    dose = A * T * I0 * mp.exp(-sigma0 * X / stretch)  # (1.15) at depth X/λ̄, then (2.5)
    return dose / (1 + dose)


def _program_alphas(X, stages, p):
    """α_j of every stage at X (closed form of each stage's kinetics from the free fraction)."""
    H, out, free = p["H"], [], mp.mpf(1)
    for st in stages:
        depth = (X if st["face"] == "front" else H - X) / st["stretch"]
        dose = p["A"] * st["T"] * st["I0"] * mp.exp(-p["sigma0"] * depth)
        out.append(free**2 * dose / (1 + free * dose))
        free = free / (1 + free * dose)  # (the kinetics' f, not free − α: no digits lost after a saturating stage)
    return out


def _layer_splits(H, centre, rate, to_X):
    """Split points X = to_X(depth) about a layer e^{−rate·depth} centred at rate·depth = centre."""
    pts = []
    if rate > 0:
        for dx in LAYER_OFFSETS:
            x = max(mp.mpf(0), centre) + dx
            if x > 0:
                X = to_X(x / rate)
                if X is not None and 0 < X < H:
                    pts.append(X)
    return pts


def _pole_splits(lam0, kappa, H):
    """Grading towards the face nearer to λ² = λ0² − 2κX = 0 (at X* = λ0²/(2κ), outside [0, H]).

    Points at distances gap·2^j from that face, gap its distance to the pole, while below H: at
    most log2(H/gap) + 1 of them.  The pole must lie outside [0, H] (:func:`_admissible`); with it
    inside, gap ≤ 0 never doubled past H and the list grew without bound (a bad guess ran to 20 GB).
    """
    pts = []
    if kappa != 0:
        star = lam0**2 / (2 * kappa)
        end, gap = (H, star - H) if kappa > 0 else (mp.mpf(0), -star)
        if not gap > 0:
            raise ValueError(f"the pole of 1/λ, X* = λ0²/(2κ) = {mp.nstr(star, 8)} m, is inside the strip "
                             f"[0, {mp.nstr(H, 8)}] m")
        step = gap
        while step < H:
            pts.append(end - step if kappa > 0 else end + step)
            step *= 2
    return pts


def _admissible(lam0, kappa, H):
    """Whether the flexure (λ0, κ) is a strip: λ0 > 0 finite, κ ≠ 0 finite, λ² = λ0² − 2κX > 0 on [0, H]."""
    return (all(isinstance(v, mp.mpf) and mp.isfinite(v) for v in (lam0, kappa)) and lam0 > 0 and kappa != 0
            and lam0**2 - 2 * kappa * H > 0)


def _check_flexure(name, value, H):
    """``value`` = (λ0, κ) as mpf, or a ValueError naming ``name``, its value and what is allowed."""
    try:
        lam0, kappa = (mp.mpf(v) for v in value)
    except (TypeError, ValueError):
        raise ValueError(f"parameter {name!r} = {value!r} is not allowed: must be a pair (λ0, κ) of real numbers") \
            from None
    if not _admissible(lam0, kappa, H):
        raise ValueError(
            f"parameter {name!r} = {tuple(value)!r} is not allowed: must be (λ0, κ) "
            f"[-, 1/m] with λ0 > 0, κ ≠ 0, both finite, and λ0² − 2κH > 0 (H = {mp.nstr(H, 17)} m: the stretch "
            f"λ² = λ0² − 2κX of the flexure positive through the strip), e.g. the fast solver's "
            f"(stretch_front, angle_per_length)")
    return lam0, kappa


def _derivatives(lam0, kappa, p, networks, splits):
    """Gradient and Hessian of Π over (λ0, κ) [per unit original width and length].

    ``networks(X)`` → [(α_j, λ_j)]; ``splits``: points in X where the light's layers are.
    ∂Π/∂p = ∫ W' ∂λ/∂p dX and ∂²Π/∂p∂q = ∫ (W'' ∂λ/∂p ∂λ/∂q + W' ∂²λ/∂p∂q) dX, with the
    flexure's λ(X) and its derivatives (λ² = κ² r(X)² = λ0² − 2κX): ∂λ/∂λ0 = λ0/λ,
    ∂λ/∂κ = −X/λ, ∂²λ/∂λ0² = 1/λ − λ0²/λ³, ∂²λ/∂λ0∂κ = λ0 X/λ³, ∂²λ/∂κ² = −X²/λ³.
    """
    H, mu1, mu2 = p["H"], p["mu1"], p["mu2"]
    unit_modulus = _unit(p) / H
    r0 = lam0 / abs(kappa)
    pts = sorted({mp.mpf(0), H, *splits, *_pole_splits(lam0, kappa, H)})

    def parts(X):
        L = abs(kappa) * mp.sqrt(r0**2 - 2 * X / kappa)  # the flexure's length stretch, |κ| r(X)
        W1, W2 = mu1 * (L - L**-3), mu1 * (1 + 3 * L**-4)  # ∂W/∂λ, ∂²W/∂λ²
        for a, lam in networks(X):
            W1 += mu2 * a * (L / lam**2 - lam**2 / L**3)
            W2 += mu2 * a * (1 / lam**2 + 3 * lam**2 / L**4)
        return L, W1, W2

    unit = [X / H for X in pts]  # the splits in ξ = X/H

    def integral(term, n):  # Gauss–Legendre on the analytic pieces (3× faster than tanh–sinh), tanh–sinh if unsure
        # ∫ term dX = μ H^(n+1) ∫ term/(μ H^n) dξ, ξ = X/H, μ = μ1 + μ2 (:func:`_unit`), n the power of X in the term:
        # mpmath's quadrature stops at an *absolute* error of 10^-dps, so in SI units an integrand of 1e-100
        # (μ1 = 1e-139 Pa) was integrated to 1e-8 of itself (tanh–sinh: 5e-11) and the curvature came out 1.5e-7 off,
        # while one of 1e200 (μ1 = 1e200 Pa) was refined far past its own digits
        scale = unit_modulus * H**n
        f = lambda xi: term(H * xi, *parts(H * xi)) / scale  # noqa: E731
        value, error = mp.quad(f, unit, method="gauss-legendre", error=True)
        return H * scale * (value if error <= mp.mpf(10) ** (8 - mp.mp.dps) * (abs(value) + 1) else mp.quad(f, unit))

    grad = [integral(lambda X, L, W1, W2: W1 * lam0 / L, 0), integral(lambda X, L, W1, W2: -W1 * X / L, 1)]
    haa = integral(lambda X, L, W1, W2: W2 * (lam0 / L) ** 2 + W1 * (1 / L - lam0**2 / L**3), 0)
    hak = integral(lambda X, L, W1, W2: -W2 * lam0 * X / L**2 + W1 * lam0 * X / L**3, 1)
    hkk = integral(lambda X, L, W1, W2: W2 * (X / L) ** 2 - W1 * X**2 / L**3, 2)
    return grad, [[haa, hak], [hak, hkk]]


def _unit(p):
    """(μ1 + μ2) H: the unit of Π's gradient (per unit κ H) and of its integrals, the strip's largest stiffness.

    In units of μ1 H a network μ2 = 1e20 μ1 gave a Hessian of 1e20 and a gradient whose terms
    cancel from 1e20 to 0: the test 10^(5 − dps) on it asked for 20 digits more than the quadrature
    kept, and Newton from the fast solver's guess did not converge (dps 54, after 22 s).  In units
    of (μ1 + μ2) H the Hessian is of order 1 (where the networks are comparable or the light-made one
    is the stiffer; μ2 ≪ μ1 leaves it μ1 H), so the test bounds the error of (λ0, κH) by about
    10^(5 − dps) absolute, whatever μ1 and μ2: a curvature with κH ≪ 1 needs dps ≳ 30 − log10 |κH|
    for 25 digits of its own (and a network near its rest, λ/λ_j − 1 ~ 1/β, about log10 β more).
    """
    return (p["mu1"] + p["mu2"]) * p["H"]


def _stationary(p, networks, splits, guess, dps):
    """(curvature, stretch_mid, λ0, κ) where ∇Π = 0, Newton in (λ0, κH) from ``guess`` = (λ0, κ).

    Bounded: ``mpmath.findroot`` (``mdnewton``) takes at most ``MAX_NEWTON_STEPS`` steps, and each
    step's damping halves it until ∇Π falls; a trial point that is not a strip (the pole of 1/λ
    in [0, H], λ0 ≤ 0: Π is not defined there) gets ∇Π = ∞ without any quadrature, so it is
    halved away.  At most ``MAX_EVALUATIONS`` evaluations at admissible points.  A guess that is
    not a strip, a search that does not converge and a result that is not a finite real strip
    raise ValueError.
    """
    H = p["H"]
    lam0_g, kappa_g = _check_flexure("guess", guess, H)
    scale = _unit(p)
    cache = {}
    count = [0]

    def derivatives(lam0, kh):  # unknowns λ0 and κH (dimensionless, of order 1)
        key = (lam0, kh)
        if key not in cache:
            cache.clear()
            if not _admissible(lam0, kh / H, H):
                cache[key] = None
            else:
                count[0] += 1
                if count[0] > MAX_EVALUATIONS:
                    raise _NoConvergence(f"{MAX_EVALUATIONS} evaluations of ∇Π")
                cache[key] = _derivatives(lam0, kh / H, p, networks, splits)
        return cache[key]

    def F(lam0, kh):
        d = derivatives(lam0, kh)
        if d is None:
            return [mp.inf, mp.inf]
        (g1, g2), _ = d
        return [g1 / scale, g2 / (scale * H)]

    def J(lam0, kh):
        _, ((a, b), (_b, c)) = derivatives(lam0, kh)
        return [[a / scale, b / (scale * H)], [b / (scale * H), c / (scale * H**2)]]

    start = f"guess (λ0, κ) = ({guess[0]}, {guess[1]} 1/m)"
    try:
        lam0, kh = mp.findroot(F, (lam0_g, kappa_g * H), solver="mdnewton", J=J, tol=mp.mpf(10) ** (5 - dps),
                               maxsteps=MAX_NEWTON_STEPS)
    except (_NoConvergence, ValueError, ZeroDivisionError) as exc:  # findroot's "could not find root", a singular J
        raise ValueError(f"lasmp.strip.reference: Newton's method from the {start} did not converge "
                         f"({str(exc).splitlines()[0]}); give a guess near the solution, e.g. the fast solver's "
                         f"(stretch_front, angle_per_length)") from None
    kappa = kh / H
    residual = mp.norm(mp.matrix(F(lam0, kh)), mp.inf)  # findroot's own test, not its looser |F|² ≤ tol after maxsteps
    if not residual <= mp.mpf(10) ** (5 - dps) * max(1, mp.norm(mp.matrix([lam0, kh]), mp.inf)):
        raise ValueError(f"lasmp.strip.reference: Newton's method from the {start} did not converge in "
                         f"{MAX_NEWTON_STEPS} steps (scaled |∇Π| = {mp.nstr(residual, 3)} > 1e{5 - dps}); give a guess "
                         f"near the solution, e.g. the fast solver's (stretch_front, angle_per_length)")
    if not _admissible(lam0, kappa, H):
        raise ValueError(f"lasmp.strip.reference: Newton's method from the {start} ended at (λ0, κ) = "
                         f"({lam0!r}, {kappa!r}), not a strip")
    lam_mid = mp.sqrt(lam0**2 - kappa * H)
    return kappa / lam_mid, lam_mid, lam0, kappa


class _NoConvergence(Exception):
    """Raised inside the Newton search when its evaluations run out (turned into a ValueError)."""


def temporary_shape(*, guess, dps=DEFAULT_DPS, **params):
    """(curvature [1/m], stretch_mid [-], λ0, κ) as mpf: the stationary point of Π near ``guess``.

    Parameters (floats or strings, SI): ``stretch, H, I0, sigma0, A, T, mu1, mu2``; no
    defaults.  ``guess`` = (λ0, κ) to start from, e.g. the fast solver's (stretch_front,
    angle_per_length); κ must not be 0 (the flat strip is a closed form: test it as such).
    Newton's method (``mpmath.findroot``, solver ``mdnewton``, with the Hessian above as its
    Jacobian) in (λ0, κH) until the scaled gradient is below 10^(5 − dps); Π is strictly convex,
    so the stationary point it finds is the only one.  Bounded (``MAX_NEWTON_STEPS``,
    ``MAX_EVALUATIONS``).

    Raises
    ------
    ValueError
        If ``guess`` is not a strip (λ0 ≤ 0, κ = 0, not finite, or λ0² − 2κH ≤ 0: the pole of
        1/λ inside it), if Newton does not converge from it, or if the result is not a finite
        real strip.
    """
    stage = {"stretch": params["stretch"], "T": params["T"], "I0": params["I0"], "face": "front"}
    return programmed_shape(stages=[stage], guess=guess, dps=dps,
                            **{n: v for n, v in params.items() if n not in ("stretch", "T", "I0")})


def _mp_stages(stages):
    return [{"face": st["face"], **{k: mp.mpf(st[k]) for k in ("stretch", "T", "I0")}} for st in stages]


def _program_splits(stages, p):
    out = []
    for st in stages:
        front = st["face"] == "front"
        to_X = (lambda d, lam=st["stretch"]: d * lam) if front else (lambda d, lam=st["stretch"]: p["H"] - d * lam)
        dose0 = p["A"] * st["T"] * st["I0"]
        if dose0 > 0:
            out += _layer_splits(p["H"], mp.log(dose0), p["sigma0"], to_X)
    return out


def programmed_shape(*, stages, guess, dps=DEFAULT_DPS, **params):
    """(curvature, stretch_mid, λ0, κ) as mpf of a strip programmed by ``stages``, released.

    ``stages``: [{"stretch", "T", "I0", "face": "front" | "back"}] (every key given);
    ``params``: ``H, sigma0, A, mu1, mu2``.  As :func:`temporary_shape` otherwise.
    """
    with mp.workdps(dps):
        p = {n: mp.mpf(v) for n, v in params.items()}
        sts = _mp_stages(stages)
        networks = lambda X: list(zip(_program_alphas(X, sts, p), (s["stretch"] for s in sts)))  # noqa: E731
        return _stationary(p, networks, _program_splits(sts, p), guess, dps)


def curled_depth(X, lam0, kappa, H, face):
    """Depth of the plane X below the lit face of the flexure (λ0, κ), along the radius: |r(0) − r(X)| or |r(X) − r(H)|.

    The difference of two radii r ~ λ0/|κ| is a depth ≤ H: it loses log10(r/H) digits, so it is
    formed with that many more (:func:`_radius_digits`).  At the working precision alone a nearly
    flat temporary shape (κH = 1e-80, the flat strip's κ found to 10^(5 − dps)) had every depth 0 —
    the whole strip lit at I0_rec, alike at every precision tried, and a recovered stretch 2e-8 off.
    """
    with mp.extradps(_radius_digits(lam0, kappa, H)):
        r = lambda x: mp.sqrt((lam0 / kappa) ** 2 - 2 * x / kappa)  # noqa: E731
        return +(abs(r(0) - r(X)) if face == "front" else abs(r(X) - r(H)))


def _radius_digits(lam0, kappa, H) -> int:
    """Digits a difference of the flexure's radii (r0 = λ0/|κ|) loses against H, and 5 more: log10(r0/H) + 5 (≥ 5)."""
    return 5 + max(0, int(mp.ceil(mp.log10(abs(lam0 / (kappa * H))))))


def recovered_shape(*, stages, temporary, T_recovery, B, I0_recovery, sigma0_recovery, face, guess,
                    dps=DEFAULT_DPS, **params):
    """(curvature, stretch_mid, λ0, κ) as mpf after recovery of the strip programmed by ``stages``.

    ``temporary`` = (λ0, κ) of the temporary shape (e.g. :func:`programmed_shape`'s, κ ≠ 0);
    the cleaving light enters ``face`` of it and is frozen there; every network keeps
    e^{−B I_rec T_rec}.  ``guess`` = (λ0, κ) of the recovered shape to start from (κ ≠ 0).
    """
    with mp.workdps(dps):
        p = {n: mp.mpf(v) for n, v in params.items()}
        sts = _mp_stages(stages)
        lam0_t, kappa_t = _check_flexure("temporary", temporary, p["H"])
        B, T_rec, I_rec, s_rec = (mp.mpf(v) for v in (B, T_recovery, I0_recovery, sigma0_recovery))

        def networks(X):
            left = mp.exp(-B * T_rec * I_rec * mp.exp(-s_rec * curled_depth(X, lam0_t, kappa_t, p["H"], face)))
            return [(a * left, s["stretch"]) for a, s in zip(_program_alphas(X, sts, p), sts)]

        sign = 1 if kappa_t > 0 else -1  # r decreases with X where κ > 0

        def to_X(D):  # the plane at depth D below the lit face: r = r(0) ∓ D or r(H) ± D, X = κ (r0² − r²)/2
            with mp.extradps(_radius_digits(lam0_t, kappa_t, p["H"])):  # (r0² − r² cancels as curled_depth's does)
                r0, rH = lam0_t / abs(kappa_t), mp.sqrt((lam0_t / kappa_t) ** 2 - 2 * p["H"] / kappa_t)
                r = r0 - sign * D if face == "front" else rH + sign * D
                return +(kappa_t * (r0**2 - r**2) / 2) if r > 0 else None

        splits = _program_splits(sts, p)
        dose = B * T_rec * I_rec
        if dose > 0:
            splits += _layer_splits(p["H"], mp.log(dose), s_rec, to_X)
        return _stationary(p, networks, splits, guess, dps)
