"""High-precision reference for the inflation problem, with mpmath (≥ 30 digits).

Written independently of the fast path in :mod:`lasmp.inflation`: it integrates
the thesis's original r-form integrands (2.20, 2.26 for the cylinder, 2.44, 2.50
for the ball; one formula with k) with ``mpmath.quad`` and finds the root of
ΔP(ri) = 0 (2.28, 2.52) by a bracketed secant iteration at high precision
(hand-written: mpmath.findroot's bracketing solvers stall once the bracket's
far end stops moving, so it is not used).  It shares no code with the
fast path (no closed form, no change of variables, its own light and α), so the
two can disagree.

Range and precision: at working precision ``dps`` ≥ 30 the root is right to about dps − 5
digits (measured: ~1e-30 at dps 30, ~1e-40 at dps 40) for radii anywhere in LENGTH_RANGE =
[1e-9, 1e9] m, ratios R̄i/Ri and Ro/Ri up to 1e18 — checked against the simple model's closed
form and against itself at twice the digits (tests/inflation/test_reference.py).  Two things
made that hold:

* the integration variable r is carried as r = ri + s, the shift s exact at every node, and
  the integrands' powers are formed from s without cancellation (derivation in :class:`_Wall`).
  Before, r^k − ri^k at nodes near ri cancelled: from R̄i/Ri ≈ 1e16 at dps 30 the simple
  cylinder came out 1e-14 to 2e-3 off, and the ball's R^k came out negative, R complex (mpc);
* each panel is integrated relative to its own size (:func:`quad_relative`): ``mpmath.quad``'s
  convergence test is absolute (ε/8), and the dimensionless integrals are as small as u or α,
  so where u ~ 1e-19 (ri ~ 1e8 m) they had 13 digits at dps 30.

The interval is split at the images of the boundary-layer points R̄ = R̄i + x/σ0 (x around the
depth where A T I ≈ 1) and graded geometrically towards the inner surface, down to where R
leaves Ri.  The unknown is the displacement ratio u = ri/Ri − 1, so tiny displacements keep
their digits.  Every ΔP and root is checked to be a finite real number and every loop is
bounded: what the reference cannot answer is a ValueError, never an mpc, a NaN or an endless
search.

Only the closed-form (2.5) and saturated (α = 1) photochemistry of the thesis,
with the central source and Beer–Lambert attenuation, are covered.  Slow
(a fraction of a second to a few seconds per point at dps 30–40, the thick walls of Ro/Ri ~ 1e18
slowest): tests use a few hard points.
"""

from __future__ import annotations

import mpmath as mp

DEFAULT_DPS = 34

#: the fewest digits the reference works with (its range, ratios of radii up to 1e18, is checked from here)
MIN_DPS = 30

#: offsets (units of 1/σ0 about the layer's centre x0 = ln(A T I(R̄i))) where the integrals are split
LAYER_OFFSETS = (-20, -5, -1, 0, 1, 3, 8, 16, 28, 45, 70)

#: halvings of a panel whose quadrature does not converge, before :func:`quad_relative` raises, and the times a
#: panel's scale is raised to its integral
MAX_HALVINGS = 6
MAX_RESCALES = 2

#: relative width of the bracket from which :func:`solve_displacement` turns from bisection to the secant method
#: (kept inside the bracket): from 0.5 rather than 1e-3, 12–16 evaluations of ΔP instead of 20–22 without a guess
BRACKET_WIDTH = "0.5"

#: bounds of the root search (:func:`solve_displacement`): it raises rather than run on
MAX_BISECTIONS = 400
MAX_SECANT_STEPS = 200

#: the highest Gauss–Legendre degree (3·2^(m−1) nodes) of :func:`quad_relative`'s first pass over the panels
FIRST_DEGREE = 3

#: ratio of the geometric grading of the panels towards the inner surface, below the last six (ratio 2)
GRADING = 8


def check_dps(dps) -> None:
    """Refuse a working precision below the one the reference's range is checked from (:data:`MIN_DPS`)."""
    if not (isinstance(dps, int) and dps >= MIN_DPS):
        raise ValueError(f"parameter 'dps' = {dps!r} is not allowed: must be an integer >= {MIN_DPS}")


def _check_params(geometry, model, dps, p):
    """Refuse what the reference cannot answer, naming the parameter, its value and what is allowed."""
    if geometry not in ("cylinder", "ball"):
        raise ValueError(f"parameter 'geometry' = {geometry!r} is not allowed: must be 'cylinder' or 'ball'")
    if model not in ("general", "simple"):
        raise ValueError(f"parameter 'model' = {model!r} is not allowed: must be 'general' or 'simple'")
    check_dps(dps)
    for name, value in p.items():
        if not mp.isfinite(value):
            raise ValueError(f"parameter {name!r} = {value} is not allowed: must be finite")
    Ri, Ro, Rbar_i = p["Ri"], p["Ro"], p["Rbar_i"]
    if not Ri > 0:
        raise ValueError(f"parameter 'Ri' = {_show(Ri)} m is not allowed: must be > 0")
    if not Ro > Ri:
        raise ValueError(f"parameter 'Ro' = {_show(Ro)} m is not allowed: must be > Ri ({_show(Ri)} m)")
    if not Rbar_i >= Ri:
        raise ValueError(f"parameter 'Rbar_i' = {_show(Rbar_i)} m is not allowed: "
                         f"must be >= Ri ({_show(Ri)} m)")
    for name in ("mu2", "sigma0", "A", "power", "T"):
        if p[name] < 0:
            raise ValueError(f"parameter {name!r} = {_show(p[name])} is not allowed: must be >= 0")
    if not p["mu1"] > 0:
        raise ValueError(f"parameter 'mu1' = {_show(p['mu1'])} Pa is not allowed: must be > 0")


def _show(value):
    """A number for a message: as the float it was given as, where it is one, else to 17 digits."""
    try:
        if mp.mpf(float(value)) == value:
            return repr(float(value))
    except (TypeError, ValueError, OverflowError):
        pass
    return mp.nstr(value, 17)


def _real(value, what, geometry, p):
    """``value`` if it is a finite real mpf; else a ValueError naming the point (never a returned mpc or NaN)."""
    if isinstance(value, mp.mpf) and mp.isfinite(value):
        return value
    point = ", ".join(f"{n}={_show(v)}" for n, v in p.items())
    raise ValueError(f"lasmp.reference: {what} of the {geometry} came out {value!r}, not a finite real number, "
                     f"at {point}; the reference answers for radii with ratios up to 1e18 "
                     f"(LENGTH_RANGE = [1e-9, 1e9] m) at dps >= {MIN_DPS}")


class _Wall:
    """The wall of a hollow body at the inner radius ri = Ri (1 + u), in the shifted radius s = r − ri.

    Why the shift: on [ri, ro] the quadrature nodes r near ri carry r − ri only to ri·10^−dps, and
    the r-form integrands need R^k = r^k − ri^k + Ri^k and R̄^k = r^k − ri^k + R̄i^k (2.18, 2.24,
    2.42, 2.48).  Where ri^k ≫ Ri^k (R̄i/Ri ≳ 1e16 at dps 30: ri is pulled far out), r^k − ri^k
    is lost to rounding below ri^k·10^−dps, R^k comes out wrong (the simple cylinder of Ri = 1e-9,
    Ro = R̄i = 1e9 m 1.6e-3 off at dps 30, 1.8e-13 at dps 40) or negative, and its k-th root
    complex (mpc: the ball of Ri = 1e-9, Ro = 2e-9, R̄i = 1e9 m at dps 30).  With r = ri + s, s
    exact at every node,

        Z(s) = r^k − ri^k = s (2 ri + s)  (k = 2),   s (3 ri² + 3 ri s + s²)  (k = 3),
        R^k = Ri^k + Z,   R̄^k = R̄i^k + Z,

    sums of positive terms, no cancellation.  The numerators of (2.20, 2.26, 2.44, 2.50) factor,
    since R^k − r^k = Ri^k − ri^k and R̄^k − r^k = R̄i^k − ri^k do not depend on r:

        R^{2k} − r^{2k} = (Ri^k − ri^k)(R^k + r^k),   R̄^{2k} − r^{2k} = (R̄i^k − ri^k)(R̄^k + r^k),

    with Ri^k − ri^k = −Ri^k · expm1(k·log1p u), to full relative precision however small u is
    (the former cancellation ~ u of the integrands, which took extra digits from the guess, is
    gone too), and R̄i^k − ri^k = Ri^k [expm1(k·log1p ū) − expm1(k·log1p u)], ū = (R̄i − Ri)/Ri,
    as precise as u and ū are.  The wall is s ∈ [0, ro − ri], ro^k = ri^k + W, W = Ro^k − Ri^k =
    Ri^k · expm1(k·log1p((Ro − Ri)/Ri)), and s = ri · expm1(log1p(Z/ri^k)/k) inverts Z(s).
    """

    def __init__(self, k, u, Ri, Ro):
        self.k, self.Ri = k, Ri
        self.ri = Ri * (1 + u)
        self.rik, self.Rik = self.ri**k, Ri**k
        self.eku = _ek(k, u)
        self.gap1 = -self.Rik * self.eku  # Ri^k − ri^k
        self.width = self.s_of(self.Rik * _ek(k, (Ro - Ri) / Ri))  # ro − ri, from W = Ro^k − Ri^k

    def gap(self, Rbar_i):
        """R̄i^k − ri^k of a network stress-free at inner radius R̄i ≥ Ri."""
        return self.Rik * (_ek(self.k, (Rbar_i - self.Ri) / self.Ri) - self.eku)

    def Z(self, s):
        """r^k − ri^k at r = ri + s ≥ ri, a sum of positive terms."""
        ri = self.ri
        return s * (2 * ri + s) if self.k == 2 else s * (3 * ri * ri + s * (3 * ri + s))

    def s_of(self, Z):
        """The inverse: s = r − ri where r^k − ri^k = Z (Z ≥ 0)."""
        return self.ri * mp.expm1(mp.log1p(Z / self.rik) / self.k)

    def kernel(self, s, Z, ak, gap):
        """(A^{2k} − r^{2k}) / (r^{2k−1} A²) at r = ri + s, A^k = a^k + Z, factored: gap (A^k + r^k)/(r^{2k−1} A²).

        ``ak`` = a^k, the k-th power of the network's stress-free inner radius, and ``gap`` =
        a^k − ri^k (``gap1`` or :meth:`gap`): the integrand of (2.20, 2.44) with a = Ri, of
        (2.26, 2.50) with a = R̄i, without α.
        """
        Ak = ak + Z
        A2 = Ak if self.k == 2 else mp.cbrt(Ak) ** 2
        return gap * (Ak + self.rik + Z) / ((self.ri + s) ** (2 * self.k - 1) * A2)

    def layer(self, inner, sigma, exposure):
        """Points s of a light's layer e^{−σ (ρ − inner)} in the configuration of inner radius ``inner``.

        Centred where ``exposure`` × e^{−x} = 1, x = σ (ρ − inner) ≥ 0 (``LAYER_OFFSETS`` about it);
        the material point of the depth x is Z = ρ^k − inner^k = inner^k · expm1(k · log1p(x/(σ inner))).
        """
        pts = []
        if sigma > 0 and exposure > 0:
            x0 = max(mp.mpf(0), mp.log(exposure))
            for dx in LAYER_OFFSETS:
                x = x0 + dx
                if x > 0:
                    s = self.s_of(inner**self.k * _ek(self.k, x / (sigma * inner)))
                    if 0 < s < self.width:
                        pts.append(s)
        return pts

    def grading(self):
        """Points in s graded geometrically towards the inner surface.

        The integrands change where Z passes Ri^k (R leaves Ri; below, a panel sees R^k ≈ Ri^k) and
        have their poles at Z = −Ri^k, −R̄i^k and r = 0, all at s ≤ 0: panels [a, q a] graded
        geometrically from s = min(Z⁻¹(Ri^k), width)/64 to the width, ratio 2 over the last six
        (as before the shift) and ``GRADING`` below, keep every panel within a few widths of its
        distance to the poles.  Where R̄i/Ri ~ 1e18 pulls ri out to ~1e12 Ri, that reaches down to
        s ~ 1e-46 m: some twenty panels more than a wall of Ri ~ ri ~ Ro has.
        """
        S = self.width
        pts = [mp.mpf(0), S]
        s_lo = min(self.s_of(self.Rik), S) / 2**6
        h = S
        for _ in range(6):  # S/2, …, S/64: ratio 2 ...
            h /= 2
            pts.append(h)
        while h > s_lo:  # ... and GRADING down to where R leaves Ri
            h /= GRADING
            pts.append(h)
        return pts


def _ek(k, v):
    """(1 + v)^k − 1 without cancellation: expm1(k · log1p v)."""
    return mp.expm1(k * mp.log1p(v))


def _depth(inner, ak, Z, k):
    """(ρ, ρ − inner) with ρ^k = inner^k + Z (``ak`` = inner^k), the depth without cancellation.

    ρ − inner = (ρ^k − inner^k) / Σ_{j<k} ρ^{k−1−j} inner^j = Z / (ρ + inner) (k = 2),
    Z / (ρ² + ρ inner + inner²) (k = 3): positive terms only.
    """
    if k == 2:
        rho = mp.sqrt(ak + Z)
        return rho, Z / (rho + inner)
    rho = mp.cbrt(ak + Z)
    return rho, Z / (rho * (rho + inner) + inner * inner)


def _omega(k):
    """|S|: 2π (the cylinder, per unit length) or 4π (the ball)."""
    return 2 * mp.pi if k == 2 else 4 * mp.pi


def _splits(wall, model, p):
    """Points in s where to split: the light's boundary layer (2.22, 2.46) and the wall's grading."""
    pts = set(wall.grading())
    if model == "general":
        exposure = p["A"] * p["T"] * p["power"] / (_omega(wall.k) * p["Rbar_i"] ** (wall.k - 1))
        pts.update(wall.layer(p["Rbar_i"], p["sigma0"], exposure))
    return sorted(pts)


def pressure_difference(geometry, ri, *, network="total", model="general", dps=DEFAULT_DPS,
                        Ri, Ro, Rbar_i, mu1, mu2, sigma0=0, A=0, power=0, T=0):
    """ΔP [Pa] at inner radius ``ri`` [m] (mpf or str), by mpmath quadrature of the r-form integrands.

    Parameters in SI units (floats, strings or mpf): ``Ri, Ro, Rbar_i`` [m], ``mu1, mu2`` [Pa],
    ``sigma0`` [1/m], ``A`` [m²/(W s)], ``power`` [W/m or W], ``T`` [s].  ``network``:
    ``"total"``, ``"original"`` or ``"second"``.  Raises ValueError for a parameter out of its
    domain or a result that is not a finite real number.
    """
    if network not in ("total", "original", "second"):
        raise ValueError(f"parameter 'network' = {network!r} is not allowed: must be 'total', 'original' or 'second'")
    with mp.workdps(dps):
        p = _mpf_params(Ri=Ri, Ro=Ro, Rbar_i=Rbar_i, mu1=mu1, mu2=mu2, sigma0=sigma0, A=A, power=power, T=T)
        _check_params(geometry, model, dps, p)
        ri = mp.mpf(ri)
        if not ri > 0:
            raise ValueError(f"parameter 'ri' = {_show(ri)} m is not allowed: must be > 0")
        return _real(_pressure(geometry, (ri - p["Ri"]) / p["Ri"], network, model, p), "ΔP", geometry, p)


def _mpf_params(**p):
    return {n: mp.mpf(v) for n, v in p.items()}


def _pressure(geometry, u, network, model, p):
    """ΔP [Pa] at ri = Ri (1 + u): (2.20) + (2.26), or (2.44) + (2.50), one or both networks."""
    k = {"cylinder": 2, "ball": 3}[geometry]
    wall = _Wall(k, u, p["Ri"], p["Ro"])
    pts = _splits(wall, model, p)
    Rbik, gap2 = p["Rbar_i"] ** k, wall.gap(p["Rbar_i"])

    def f1(s):  # (2.20, 2.44)
        return wall.kernel(s, wall.Z(s), wall.Rik, wall.gap1)

    def alpha(Z):
        if model == "simple":
            return mp.mpf(1)
        Rb, depth = _depth(p["Rbar_i"], Rbik, Z, k)  # R̄ and R̄ − R̄i
        I = p["power"] / (_omega(k) * Rb ** (k - 1)) * mp.exp(-p["sigma0"] * depth)  # (2.22, 2.46)
        return p["A"] * p["T"] * I / (1 + p["A"] * p["T"] * I)  # (2.23, 2.47)

    def f2(s):  # (2.26, 2.50)
        Z = wall.Z(s)
        return alpha(Z) * wall.kernel(s, Z, Rbik, gap2)

    total = mp.mpf(0)
    if network in ("total", "original"):
        total += -(k - 1) * p["mu1"] * quad_relative(f1, pts)
    if network in ("total", "second") and p["mu2"] != 0:
        total += -(k - 1) * p["mu2"] * quad_relative(f2, pts)
    return total


def quad_relative(f, pts):
    """∫ f over the panels between ``pts`` to the working precision *relative to the integral's size*.

    ``mpmath.quad`` stops when its error estimate is below ε/8 in absolute terms, so an integral
    much smaller than 1 came out with few digits: the ΔP integrals are dimensionless and as
    small as the displacement ratio u (ΔP1) or α times the layer's share of the wall (ΔP2), and
    at ri ~ 1e8 m, u ~ 1e-19, one had 13 digits at dps 30 (tanh–sinh's estimate, which said so,
    was not looked at).  Here each panel [a, b] is integrated as f/c, so that ε/8 is relative to
    the panel: c = (b − a)·max |f| at a, (a + b)/2 and b, and where the integral of f/c comes out
    above 4 (a peak between the samples: c too small) c is raised to the integral found and the
    panel done again (at most ``MAX_RESCALES`` times).  By Gauss–Legendre (3× faster than
    tanh–sinh on these analytic pieces), by tanh–sinh where its error estimate is not below 2^10 ε
    (a layer's exponential tail on a wide panel, which only the double-exponential clustering
    resolves).  A panel is accepted when its error estimate is below 2^10 ε times the whole
    integral's size (a panel of negligible share need not have its own digits: the rounding of α
    where α ≪ 1 is not), and halved (at most ``MAX_HALVINGS`` times) where it is not.  The first
    pass over the panels is Gauss–Legendre to degree ``FIRST_DEGREE`` alone: the size is known only
    after it, and only the panels whose estimate then misses the acceptance are done again in full,
    tanh–sinh tried only where Gauss–Legendre still misses it (a layer's far tail, 1e-20 of the
    integral and less, took tanh–sinh's 1400 nodes a panel that its estimate could not settle: 5 of
    the 6.4 s of a 4-stage programme's ΔP, now 1.1 s).

    Raises
    ------
    ValueError
        If a panel halved ``MAX_HALVINGS`` times still has no small error estimate, or f or its
        integral is not a finite real number: a value to no known accuracy is never returned.
    """
    small = mp.eps * 2**10
    pieces = [_piece(f, a, b) for a, b in zip(pts[:-1], pts[1:]) if b > a]
    size = abs(sum(v for _, _, v, _ in pieces))
    if size == 0:
        size = sum(abs(v) for _, _, v, _ in pieces)
    goal = small * size
    pieces = [piece if piece[3] <= goal else _piece(f, piece[0], piece[1], goal) for piece in pieces]
    total = mp.mpf(0)
    todo = [(0, piece) for piece in pieces]
    while todo:
        depth, (a, b, v, e) = todo.pop()
        if e <= goal:
            total += v
        elif depth >= MAX_HALVINGS:
            raise ValueError(f"lasmp.reference: the quadrature did not converge on the panel [{_show(a)}, "
                             f"{_show(b)}] m (error estimate {mp.nstr(e / size, 3)} of the integral) after "
                             f"{MAX_HALVINGS} halvings")
        else:
            m = (a + b) / 2
            todo += [(depth + 1, _piece(f, a, m, goal)), (depth + 1, _piece(f, m, b, goal))]
    return total


def _piece(f, a, b, goal=None):
    """(a, b, ∫_a^b f, its error estimate) with the panel's integrand scaled to order one (see quad_relative).

    ``goal``: the error estimate that suffices [units of the integral] (:func:`_panel`); None: the
    first pass (Gauss–Legendre alone, to degree :data:`FIRST_DEGREE`)."""
    samples = [f(a), f((a + b) / 2), f(b)]
    bad = [v for v in samples if not (isinstance(v, mp.mpf) and mp.isfinite(v))]
    if bad:
        raise ValueError(f"lasmp.reference: the integrand came out {bad[0]!r} on the panel [{_show(a)}, "
                         f"{_show(b)}] m, not a finite real number")
    c = (b - a) * max(abs(v) for v in samples)
    if c == 0:
        return a, b, mp.mpf(0), mp.mpf(0)  # f vanishes (α = 0 to the last bit)
    for _ in range(MAX_RESCALES + 1):
        v, e = _panel(f, a, b, c, None if goal is None else max(mp.eps * 2**10, goal / c))
        if not (isinstance(v, mp.mpf) and mp.isfinite(v)):
            raise ValueError(f"lasmp.reference: the integral came out {v!r} on the panel [{_show(a)}, "
                             f"{_show(b)}] m, not a finite real number")
        if abs(v) <= 4:
            break
        c *= abs(v)
    return a, b, c * v, c * e


def _panel(f, a, b, c, need=None):
    """(∫ f/c, its error estimate) on [a, b]: Gauss–Legendre, else tanh–sinh if its estimate is above ``need``
    and tanh–sinh's is lower.

    ``need``: the estimate that suffices (relative to c); None: Gauss–Legendre alone, to degree
    :data:`FIRST_DEGREE` (:func:`quad_relative`'s first pass)."""
    g = lambda x: f(x) / c  # noqa: E731
    if need is None:
        return mp.quad(g, [a, b], method="gauss-legendre", error=True, maxdegree=FIRST_DEGREE)
    v, e = mp.quad(g, [a, b], method="gauss-legendre", error=True)
    if not e <= need:
        v2, e2 = mp.quad(g, [a, b], error=True)
        if e2 <= e:
            v, e = v2, e2
    return v, e


def temporary_radius(geometry, *, model="general", dps=DEFAULT_DPS, guess=None, **params):
    """(ri, ri − Ri) [m] as mpf: the root of ΔP(ri) = 0 in [Ri, R̄i], to about ``dps − 5`` digits.

    Parameters are floats (or strings) in SI units: ``Ri, Ro, Rbar_i`` [m], ``mu1, mu2`` [Pa],
    ``sigma0`` [1/m], ``A`` [m²/(W s)], ``power`` [W/m or W], ``T`` [s]; no defaults (the
    tests pass them explicitly).  Right to those digits for radii anywhere in LENGTH_RANGE =
    [1e-9, 1e9] m (ratios up to 1e18; checked against the simple model's closed form and
    against itself at twice the digits, tests/inflation/test_reference.py) at ``dps`` ≥ 30.

    ``guess`` (a displacement ri − Ri [m], e.g. from the fast solver) only speeds the search
    up: it is used if this module's own ΔP changes sign on guess·(1 ± 1e-8); otherwise the full
    bracket [Ri, R̄i] is searched.  The answer therefore never depends on the guess's
    correctness.

    Raises
    ------
    ValueError
        A parameter out of its domain (named, with its value and what is allowed), or a ΔP or
        root that is not a finite real number or does not converge (never returned).
    """
    digits = dps - 5  # wanted in the root
    missing = {"Ri", "Ro", "Rbar_i", "mu1", "mu2", "sigma0", "A", "power", "T"} - set(params)
    if missing:
        raise TypeError(f"temporary_radius() missing keyword arguments: {', '.join(sorted(missing))}")
    with mp.workdps(dps):
        p = _mpf_params(**params)
        _check_params(geometry, model, dps, p)
        Ri, Rbar_i = p["Ri"], p["Rbar_i"]
        if Rbar_i == Ri:
            return +Ri, mp.mpf(0)

        def f(u):
            return _real(_pressure(geometry, u, "total", model, p) / p["mu1"], "ΔP/μ1", geometry, p)

        u = solve_displacement(f, (Rbar_i - Ri) / Ri, None if guess is None else mp.mpf(guess) / Ri, digits,
                               where=f" for the {geometry} at " + ", ".join(f"{n}={_show(v)}" for n, v in p.items()))
        return _real(Ri * (1 + u), "ri", geometry, p), _real(Ri * u, "ri − Ri", geometry, p)


def solve_displacement(f, ubar, guess, digits, where=""):
    """The root u ∈ [0, ū] of an increasing f with f(0) ≤ 0 < f(ū), to ``digits`` digits (mpf).

    ``guess`` (a u, or None) is used only if f changes sign on guess·(1 ± 1e-8); then f(0) and
    f(ū) are not needed.  Bounded: at most ``MAX_BISECTIONS`` bisections and
    ``MAX_SECANT_STEPS`` secant steps.

    Raises
    ------
    ValueError
        If f(0) ≤ 0 < f(ū) does not hold (no root in the bracket: the point is outside what the
        reference answers) or the search does not converge within its steps; ``where`` (the
        point, in words) is appended to the message.
    """
    lo = hi = None
    if guess is not None and guess > 0:
        a, b = guess * (1 - mp.mpf("1e-8")), min(guess * (1 + mp.mpf("1e-8")), ubar)
        fa, fb = f(a), f(b)
        if a > 0 and fa < 0 < fb:
            lo, hi, flo, fhi = a, b, fa, fb
    if lo is None:
        f0 = f(mp.mpf(0))
        if f0 == 0:
            return mp.mpf(0)
        lo, hi, flo, fhi = mp.mpf(0), ubar, f0, f(ubar)
        if not flo < 0 < fhi:
            raise ValueError(f"lasmp.reference: ΔP(ri) does not change sign on [Ri, R̄i] (ΔP/μ1 = "
                             f"{mp.nstr(flo, 5)} at ri = Ri, {mp.nstr(fhi, 5)} at ri = R̄i, u = ri/Ri − 1 ≤ "
                             f"{mp.nstr(ubar, 5)}): no root to find{where}")
    # Bisection in log u down to a bracket of relative width BRACKET_WIDTH (while lo = 0, hi shrinks by 1e4,
    # 1e8, 1e16, ... — the factor squared each step, so a root at u ~ 1e-2000 (a recovery that cleaved the
    # network to α ~ e^{−4500}) is bracketed in a dozen steps, where 400 steps of 1e4 reached 1e-1600 and
    # gave up: the formulation of _Wall keeps f right at any u > 0, so no step needs to be linear) ...
    steps, shrink = 0, mp.mpf("1e-4")
    while hi - lo > hi * mp.mpf(BRACKET_WIDTH):
        steps += 1
        if steps > MAX_BISECTIONS:
            raise ValueError(f"lasmp.reference: the root search did not bracket ΔP = 0 to {BRACKET_WIDTH} in {MAX_BISECTIONS} "
                             f"bisections (u = ri/Ri − 1 in [{mp.nstr(lo, 5)}, {mp.nstr(hi, 5)}]){where}")
        mid = mp.sqrt(lo * hi) if lo > 0 else hi * shrink
        fm = f(mid)
        if fm < 0:
            lo, flo = mid, fm
        else:
            hi, fhi = mid, fm
            if lo == 0:
                shrink *= shrink
    # ... then the secant method between the latest two iterates (order 1.6), kept
    # inside the bracket (a step that would leave it is replaced by bisection); it stops
    # when the correction is below the wanted digits.
    tol = mp.mpf(10) ** (-digits)
    x0, f0_, x1, f1 = lo, flo, hi, fhi
    for _ in range(MAX_SECANT_STEPS):
        x = x1 - f1 * (x1 - x0) / (f1 - f0_) if f1 != f0_ else (lo + hi) / 2
        if not lo <= x <= hi:
            x = (lo + hi) / 2
        if abs(x - x1) < tol * abs(x) or hi - lo < tol * hi:
            return x
        fx = f(x)
        if fx == 0:
            return x
        if fx < 0:
            lo, flo = x, fx
        else:
            hi, fhi = x, fx
        x0, f0_, x1, f1 = x1, f1, x, fx
    raise ValueError(f"lasmp.reference: the secant steps did not reach {digits} digits in {MAX_SECANT_STEPS} steps "
                     f"(u = ri/Ri − 1 in [{mp.nstr(lo, 5)}, {mp.nstr(hi, 5)}]){where}")
