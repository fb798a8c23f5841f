"""The solver of (F3): damped Newton on the strip's convex energy, elementwise over a batch of points.

Stages, each taking over the points the one before left (every point keeps its own status):

1. *Uniform networks* (α the same at every node: no light, σ0 = 0, T = 0, μ2 = 0, a law that
   does not read the light): the flat strip in closed form, κ = 0 exactly
   (:func:`lasmp.strip.flexure.flat_extension`).  α the same double at every node may also be a
   graded α rounded (saturated at A I0 T ≳ 1e17, or σ0 H/λ̄ ≲ 1e-16), whose curvature is not 0
   but below what rounding of α can move κ by: the bound on that
   (:func:`lasmp.strip.flexure.rounding` at the flat strip) is κ's error estimate here.
2. *Newton on the layer panels*: the rule of the boundary layers alone
   (:func:`lasmp.strip.quadrature.layer_breakpoints`), from the flat strip of the mean
   networks (κ = 0): :func:`newton`.
3. *Newton on the pole panels*: where the solution puts the pole of 1/s within two
   thicknesses of a face, the panels graded towards it are added and Newton continues from
   there (a few steps); again if the pole moved closer than the grading assumed.  A point
   stage 2 gave up on with the pole that close (curled so hard that the layer panels do not
   resolve the pole: their discrete minimum lies at s ≤ 0, and the step limit chases it until
   s at the face is within rounding of 0 — λ̄ = 5, λ_H ≈ λ_0/13 at rtol 1e-4, the pole 0.006 H
   away) is first solved again from the flat start on panels graded as close to the face as
   they go (:data:`lasmp.strip.quadrature.MIN_POLE_DISTANCE`), then graded at its solution
   like the others.
4. *Error estimate*: one pass of the rule with two more nodes per panel; its Newton step from
   the solution is taken (it costs nothing more), and its size, the last Newton step, the
   bound on α past a layer's cut-off and the bound on what rounding moves the step by
   (:func:`lasmp.strip.flexure.rounding_simple`, or :func:`lasmp.strip.flexure.rounding` in
   full where it decides the status) are the error reported (the coarser rule's, so
   conservative).  Where that exceeds the tolerance — the
   curvature is a small difference of the networks' large shares, e.g. α nearly saturated —
   every panel is halved and stages 2 and 4 repeated (at most ``MAX_REFINEMENTS`` times); a
   point still above it is status −5 — also where rounding alone keeps a curvature that is not
   zero within its estimate from the tolerance (α nearly uniform and saturated: the curvature
   rests on α's last digits, ~1e-16 A I0 T λ̄/(σ0 H) of it), not where a flat or symmetric
   strip's zero curvature is known to rounding only — and where a face is compressed so hard
   that e = s0 − 1 keeps its λ² to less than the tolerance (λ̄ = 1e-6: s0 ≈ 1e-7, known to
   ~1e-9; the curvature and the mid-surface stretch keep their digits).  The reported curvature
   and stretch are held to the same contract (:func:`lasmp.strip.result.flag_inaccurate`).

:func:`newton` is hand-written: the Hessian is exact and 2 × 2 per point, so each step is
Cramer's rule on sums the rule gives at once; ``scipy.optimize.root`` and ``fsolve`` solve
one system at a time (a Python loop over 10⁴ points) and ``scipy.optimize.elementwise`` has
only scalar root finders.  Convexity of the energy makes it safe: a step that would leave the
domain s > 0 or not lower the energy enough is halved (backtracking, Armijo).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lasmp.status import kept
from lasmp.strip import flexure, quadrature
from lasmp.strip.result import StripShapeResult, flag_inaccurate

#: Newton iterations per stage before a point is given up (status −2); 3–10 suffice over the issue's box
NEWTON_MAXITER = 40

#: Newton iterations after which a point's rounding bound is computed at its own iterate (3–10 suffice
#: for most points; the start's bound is far from the iterate's near a pole)
NOISE_AFTER = 8

#: halvings of a step by the line search
MAX_HALVINGS = 30

#: a step keeps s at each face above this fraction of its present value (the domain s > 0)
TO_BOUNDARY = 0.1

#: regradings of the pole panels (stage 3) before the rule is taken as it is
MAX_REGRADINGS = 3

#: halvings of every panel where the error estimate exceeds the tolerance (stage 4)
MAX_REFINEMENTS = 3

#: nodes per panel added for the rule that estimates the quadrature error
ERROR_EXTRA_NODES = 2


@dataclass
class Rule:
    """Panel ends, nodes, weights and the networks there (:class:`lasmp.strip.flexure.Networks`), for the points ``idx``."""

    idx: np.ndarray
    breaks: np.ndarray
    xi: np.ndarray
    w: np.ndarray
    nets: flexure.Networks

    @classmethod
    def build(cls, prob, idx, breaks, n) -> Rule:
        # the networks from 1 − ξ to a few ε of itself where a light enters the back face (quadrature.rule)
        xi, w, eta = quadrature.rule(breaks, n, complement=True)
        return cls(idx, breaks, xi, w, prob.fields(xi, idx[:, None], eta))

    def sums(self, e, k, rows=slice(None), noise=False) -> flexure.Sums:
        return flexure.sums(e, k, self.xi[rows], self.w[rows], self.nets[rows], noise=noise)

    def energy(self, e, k, rows=slice(None)):
        return flexure.energy(e, k, self.xi[rows], self.w[rows], self.nets[rows])

    def take(self, rows) -> Rule:
        """The rule of the points at ``rows`` only."""
        return Rule(self.idx[rows], self.breaks[rows], self.xi[rows], self.w[rows], self.nets[rows])

    def uniform(self) -> np.ndarray:
        """Points whose networks are the same at every node of weight > 0 (then κ = 0 exactly)."""
        used = self.w > 0
        out = np.ones(self.idx.size, dtype=bool)
        for field in self.nets.moduli + self.nets.rests:
            field = np.broadcast_to(field, used.shape)
            out &= np.all((field == field[:, :1]) | ~used, axis=1)
        return out

    def flat(self, rows=slice(None), mean=False) -> np.ndarray:
        """e of the flat strip with each point's networks at its first node (``mean``: their means)."""
        w = self.w[rows]
        moduli = [(w * b[rows]).sum(axis=1) if mean else b[rows, 0] for b in self.nets.moduli]  # the weights sum to 1
        original = self.nets.original
        original = original[rows, 0] if np.ndim(original) else original
        return flexure.flat_extension(moduli, [r[rows, 0] for r in self.nets.rests],
                                      [q[rows, 0] for q in self.nets.squares], original)

    @property
    def neval(self) -> np.ndarray:
        """Nodes of weight > 0 per point."""
        return np.count_nonzero(self.w > 0, axis=1)


@dataclass
class Iterates:
    """Per-point state of the iteration (arrays over the points of a rule)."""

    e: np.ndarray
    k: np.ndarray
    status: np.ndarray
    nit: np.ndarray
    step_e: np.ndarray  #: |last step| (with the bound on rounding: the root's error once converged)
    step_k: np.ndarray


def newton(rule: Rule, e, k, rtol: float, maxiter: int) -> Iterates:
    """Damped Newton on (F3) from (e, k) for every point of ``rule``.

    Converged when the step just taken is below rtol/10 relative in s0 = 1 + e and in k — in k
    or below the floor rounding is expected to set (``Sums.expect1/2`` at the start, through
    |H⁻¹|: a flat or symmetric strip has k = 0, known to that floor only) — or has stalled: no
    smaller than half the step before and below the bound on rounding
    (:func:`lasmp.strip.flexure.rounding_bound` through the Hessian).  Where the networks'
    shares cancel beyond what the expected floor knows of, or s0 ≪ 1 (the front face near the
    pole of 1/s: e = s0 − 1 keeps s0 to ε/2 absolute), the steps stall there.  The bound is
    computed at the start and, for a point still iterating after ``NOISE_AFTER`` steps, at its
    iterate (the start's is far from it near a pole).  A step still shrinking is taken even
    below the bound: the bound may be far above the actual rounding, and the root is then found
    as closely as rounding allows.  Status −3 where a step is not finite, −2 at ``maxiter`` or
    where s at a face falls within rounding of 0 (the step limit chasing a minimum at s ≤ 0) — also
    where the true λ² of a face is below the rounding of 1 + e − 2k, ε s0 (a very stiff, very thin
    layer at a large stretch holds s0 ≈ λ̄² while the rest curls hard, e.g. μ2/μ1 = 1.3e22 in
    6.5e-5 of the thickness from λ̄ ≈ 5e4 on: no double e, k represents it — an estimate, README).
    """
    m = rule.idx.size
    it = Iterates(np.array(e, dtype=float), np.array(k, dtype=float), np.full(m, -2), np.zeros(m, dtype=int),
                  np.zeros(m), np.zeros(m))
    start = rule.sums(it.e, it.k, noise=True)
    noise_e, noise_k = start.noise_e.copy(), start.noise_k.copy()
    _, floor_k = start.propagate(start.expect1, start.expect2)  # the expected floor of k at the start
    energy = np.full(m, np.nan)  # computed where the line search needs it
    act = np.arange(m)
    S = start
    for n in range(maxiter):
        if not act.size:
            break
        ea, ka = it.e[act], it.k[act]
        de, dk = S.newton_step()
        if n >= NOISE_AFTER:  # the bound at the iterate itself
            noise_e[act], noise_k[act] = S.noise_e, S.noise_k
        it.nit[act] += 1
        bad = ~(np.isfinite(de) & np.isfinite(dk))
        de, dk = np.where(bad, 0.0, de), np.where(bad, 0.0, dk)
        tau = _step_length(rule, act, ea, ka, de, dk, S, energy)
        de, dk = tau * de, tau * dk
        it.e[act], it.k[act] = ea + de, ka + dk
        # at the floor rounding sets (the bound), a step no smaller than half the one before: a stall
        stall_e = (np.abs(de) <= noise_e[act]) & (np.abs(de) >= 0.5 * it.step_e[act])
        stall_k = (np.abs(dk) <= noise_k[act]) & (np.abs(dk) >= 0.5 * it.step_k[act])
        first = it.nit[act] == 1
        stall_e[first], stall_k[first] = False, False
        it.step_e[act], it.step_k[act] = np.abs(de), np.abs(dk)
        done = (tau == 1.0) & ((np.abs(de) <= 0.1 * rtol * (1.0 + ea)) | stall_e) & (
            (np.abs(dk) <= 0.1 * rtol * np.abs(ka) + floor_k[act]) | stall_k)
        it.status[act[done]] = 0
        it.status[act[bad]] = -3
        # s at a face within rounding of 0: the rule's discrete minimum lies at s ≤ 0 (given up, −2)
        s0, sH = 1.0 + it.e[act], 1.0 + it.e[act] - 2.0 * it.k[act]
        lost = np.minimum(s0, sH) <= flexure.EPS * np.maximum(s0, sH)
        act = act[~(done | bad | lost)]
        if act.size:
            S = rule.sums(it.e[act], it.k[act], act, noise=n + 1 >= NOISE_AFTER)
    return it


def _step_length(rule, act, e, k, de, dk, S, energy):
    """Step fractions τ ∈ (0, 1]: s > 0 kept at both faces, then Armijo backtracking on the energy.

    ``energy`` (over the rule's points) holds Π where known (NaN elsewhere); it is updated at the
    points the line search checks.
    """
    s0, sH = 1.0 + e, 1.0 + e - 2.0 * k
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # (a step of 1e-300 limits nothing: inf)
        # largest τ with s_face + τ δs_face ≥ TO_BOUNDARY s_face at both faces
        lim0 = np.where(de < 0, (1.0 - TO_BOUNDARY) * s0 / -de, np.inf)
        limH = np.where(de - 2 * dk < 0, (1.0 - TO_BOUNDARY) * sH / -(de - 2 * dk), np.inf)
    tau = np.minimum(1.0, np.minimum(lim0, limH))
    decrement = S.decrement(de, dk)
    # near the solution the energy changes by less than its rounding: the step is taken as it is (the 1 of units of
    # μ1 is the original network's modulus b_1, μ1/μ2 in units of a stiff network's: Networks.original)
    original = rule.nets.original
    original = original[act, 0] if np.ndim(original) else original
    small = 1e-10 * (original + np.abs(S.g1))
    check = np.flatnonzero(decrement > small)
    if check.size:
        rows = act[check]
        stale = np.isnan(energy[rows])
        energy[rows[stale]] = rule.energy(e[check[stale]], k[check[stale]], rows[stale])
    for _ in range(MAX_HALVINGS):
        if not check.size:
            break
        t, rows = tau[check], act[check]
        trial = rule.energy(e[check] + t * de[check], k[check] + t * dk[check], rows)
        ok = trial <= energy[rows] - 0.25 * t * decrement[check]  # Armijo: g·δ = −δᵀHδ
        energy[rows[ok]] = trial[ok]
        tau[check[~ok]] *= 0.5
        check = check[~ok]
    energy[act[decrement <= small]] = np.nan  # moved without a check: stale
    return tau


class _Graded:
    """The points with graded networks: their rule, iterates and counts through stages 2–4."""

    def __init__(self, prob, rule: Rule, rtol, n, maxiter):
        self.prob, self.idx, self.rtol, self.n, self.maxiter = prob, rule.idx, rtol, n, maxiter
        self.rule, idx = rule, rule.idx
        self.neval = self.rule.neval.copy()
        self.start = self.rule.flat(mean=True)
        self.it = newton(self.rule, self.start, np.zeros(idx.size), rtol, maxiter)
        self.noise_e, self.noise_k = np.zeros(idx.size), np.zeros(idx.size)

    def resolve(self, rows, breaks) -> None:
        """Newton again at ``rows`` on the panels ``breaks``, from where they are."""
        sub = Rule.build(self.prob, self.idx[rows], breaks, self.n)
        again = newton(sub, self.it.e[rows], self.it.k[rows], self.rtol, self.maxiter)
        _replace(self.rule, sub, rows)
        for name in ("e", "k", "status", "step_e", "step_k"):
            getattr(self.it, name)[rows] = getattr(again, name)
        self.it.nit[rows] += again.nit
        self.neval[rows] += sub.neval

    def grade_to_pole(self) -> None:
        """Stage 3: add panels graded towards the pole of 1/s where it is within 2 of a face.

        A point stage 2 gave up on with its pole that close (the layer panels do not resolve it: their
        discrete minimum lies at s ≤ 0, and the step limit chases it) is first solved again from the
        flat start on panels graded as close as they go (``MIN_POLE_DISTANCE``), then graded at its
        solution as every other point.
        """
        d, face = quadrature.pole_distance(self.it.e, self.it.k)
        lost = np.flatnonzero((self.it.status < 0) & (d < 2.0))
        if lost.size:
            self.it.e[lost], self.it.k[lost] = self.start[lost], 0.0
            closest = quadrature.graded_breakpoints(np.full(lost.size, quadrature.MIN_POLE_DISTANCE), face[lost])
            self.resolve(lost, np.concatenate([self.prob.breakpoints(self.idx[lost], self.rtol), closest], axis=1))
        used = np.full(self.idx.size, np.inf)
        for _ in range(MAX_REGRADINGS):
            d, _face = quadrature.pole_distance(self.it.e, self.it.k)
            rows = np.flatnonzero((self.it.status == 0) & (d < 2.0) & (d < used / quadrature.GEOMETRIC_RATIO))
            if not rows.size:
                return
            used[rows] = d[rows]
            layers = self.prob.breakpoints(self.idx[rows], self.rtol)
            self.resolve(rows, np.concatenate([layers, quadrature.pole_breakpoints(self.it.e[rows], self.it.k[rows])],
                                              axis=1))

    def estimate(self, rows) -> None:
        """Stage 4 at ``rows``: the finer rule's step (taken) and the error bounds of (e, k)."""
        it, rtol = self.it, self.rtol
        if not rows.size:
            return
        fine = Rule.build(self.prob, self.idx[rows], self.rule.breaks[rows], self.n + ERROR_EXTRA_NODES)
        F = fine.sums(it.e[rows], it.k[rows], noise="exact")
        de, dk = F.newton_step()
        # where the estimate would exceed the tolerance and rounding is a tenth of it or more: the bound on
        # rounding node by node in full (twice the cost of the sums, for a few points)
        e0, k0 = it.e[rows], it.k[rows]
        near = (it.step_e[rows] + np.abs(de) + F.noise_e > 10 * rtol * (1.0 + e0)) | (
            it.step_k[rows] + np.abs(dk) + F.noise_k > 10 * rtol * np.abs(k0))
        weigh = np.flatnonzero(near & ((F.noise_e > 0.1 * (it.step_e[rows] + np.abs(de)))
                                       | (F.noise_k > 0.1 * (it.step_k[rows] + np.abs(dk)))))
        if weigh.size:
            full = fine.sums(e0[weigh], k0[weigh], weigh, noise="full")
            F.noise_e[weigh], F.noise_k[weigh] = full.noise_e, full.noise_k
        it.e[rows] += de
        it.k[rows] += dk
        # α past a layer's cut-off: at most tail_fraction of the light-made networks' share, integrated roughly
        # (the cut-off moved on for a stiff network, whose share per unit α is larger beyond its layer)
        tail = self.prob.tail_fraction(fine.idx, rtol)
        te, tk = F.propagate(tail * F.light1, tail * F.light2)
        self.noise_e[rows], self.noise_k[rows] = F.noise_e, F.noise_k  # rounding at the solution
        self.error_e[rows] = it.step_e[rows] + np.abs(de) + te + F.noise_e
        self.error_k[rows] = it.step_k[rows] + np.abs(dk) + tk + F.noise_k
        self.neval[rows] += fine.neval

    def loose(self, rows, final: bool = False) -> np.ndarray:
        """Those of ``rows`` whose error estimates exceed 10 rtol: of e, k and of the curvature and stretch they give.

        What rounding leaves of k (2 × its estimate) is excused while halving panels (they do not
        change it) and, at the end, where k is zero within its estimate, |k| ≤ error_k (a flat or
        symmetric strip); a curvature measured as not zero must meet the tolerance, rounding
        included (α nearly uniform and saturated: it rests on α's last digits) — the contract of
        :func:`lasmp.strip.result.flag_inaccurate`, which :func:`solve` applies to the reported
        curvature and stretch as well.
        """
        it, r = self.it, self.rtol
        e, k, error_e, error_k = it.e[rows], it.k[rows], self.error_e[rows], self.error_k[rows]
        excused = 2 * self.noise_k[rows]
        if final:
            excused = np.where(np.abs(k) > error_k, 0.0, excused)
        # and the values reported (per unit H: both are scale-free relative to their values), as flag_inaccurate
        # tests them: the curvature's estimate has e's error in it too (a default strip at T = 21363 s was 1.002e-9
        # of its curvature, at rtol 1e-10, with its k within the tolerance), so the panels are halved for it as well
        shape = flexure.shape(e, k, 1.0)
        curvature_error, stretch_error = flexure.shape_errors(e, k, 1.0, error_e, np.maximum(error_k - excused, 0.0))
        return rows[(error_e > 10 * r * (1.0 + e)) | (error_k > 10 * r * np.abs(k) + excused)
                    | (curvature_error > 10 * r * np.abs(shape.curvature)) | (stretch_error > 10 * r * shape.stretch_mid)]

    def estimate_and_refine(self) -> None:
        """Stage 4, halving every panel of the points whose estimate exceeds the tolerance."""
        self.error_e, self.error_k = np.zeros(self.idx.size), np.zeros(self.idx.size)
        rows = np.flatnonzero(self.it.status == 0)
        self.estimate(rows)
        for _ in range(MAX_REFINEMENTS):
            rows = self.loose(rows)
            if not rows.size:
                break
            ends = np.zeros((rows.size, 1))
            b = np.sort(np.concatenate([ends, self.rule.breaks[rows], ends + 1.0], axis=1), axis=1)
            self.resolve(rows, np.concatenate([b, 0.5 * (b[:, 1:] + b[:, :-1])], axis=1))
            rows = rows[self.it.status[rows] == 0]
            self.estimate(rows)
        self.it.status[self.loose(np.flatnonzero(self.it.status == 0), final=True)] = -5


def solve(prob, rtol: float, maxiter: int | None = None) -> StripShapeResult:
    """The temporary shape of every point of ``prob`` in plane strain: the stages of the module docstring."""
    N = prob.size
    maxiter = NEWTON_MAXITER if maxiter is None else maxiter
    n = quadrature.nodes_for_rtol(rtol)
    every = np.arange(N)
    first = Rule.build(prob, every, prob.breakpoints(every, rtol), n)
    e, k, err_e, err_k = (np.zeros(N) for _ in range(4))
    status, nit, neval = np.zeros(N, dtype=int), np.zeros(N, dtype=int), first.neval
    # stage 1: uniform networks, the flat strip in closed form
    uniform = first.uniform()
    e[uniform] = first.flat(uniform)
    # its rounding: q to ~5ε, e = q/(√λ⁴ + 1) to ~6ε, and b_j's (α's) own few ε, all relative to e; where
    # s0 = 1 + e ≪ 1 (λ̄ ≪ 1) that is more than the tolerance of s0 (e keeps s0 to ε/2 absolute only)
    err_e[uniform] = 12 * flexure.EPS * np.abs(e[uniform])
    status[uniform & (err_e > 10 * rtol * (1.0 + e))] = -5
    # κ = 0 is exact where α is uniform, but α the same double at every node may be a graded α rounded (saturated,
    # A I0 T ≳ 1e17, or σ0 H/λ̄ ≲ 1e-16): its curvature is then below what rounding of α can move κ by, and the bound
    # on that (flexure.rounding at the flat strip) is its error (it was 0, against curvatures of ~1e-16/H and below)
    flat = np.flatnonzero(uniform)
    if flat.size:
        err_k[flat] = first.take(flat).sums(e[flat], np.zeros(flat.size), noise="full").noise_k
    graded = np.flatnonzero(~uniform)
    if graded.size:
        g = _Graded(prob, first.take(graded), rtol, n, maxiter)  # stage 2
        g.grade_to_pole()  # stage 3
        g.estimate_and_refine()  # stage 4
        e[graded], k[graded], status[graded], nit[graded] = g.it.e, g.it.k, g.it.status, g.it.nit
        err_e[graded], err_k[graded], neval[graded] = g.error_e, g.error_k, g.neval
    H = prob.p["H"]
    with np.errstate(invalid="ignore", divide="ignore"):  # (a face past λ = 0 of a failed point: NaN, flagged below)
        shape = flexure.shape(e, k, H)
        curvature_error, stretch_error = flexure.shape_errors(e, k, H, err_e, err_k)
    # −5 on the values reported, as the hollow bodies' (the stages' tests are on e and k)
    flag_inaccurate(status, shape.curvature, curvature_error, shape.stretch_mid, stretch_error, rtol)
    # a value or estimate that is not finite is no result, whatever the stages said (the last guard: within the
    # vocabulary's ranges none is known, beyond STRETCH_RANGE one had been NaN with status 0)
    with np.errstate(invalid="ignore"):
        finite = np.isfinite(shape.curvature + shape.stretch_mid + curvature_error + stretch_error)
    status[kept(status) & ~finite] = -3
    failed = ~kept(status)  # (an unconverged point's last step bounds nothing: its errors are unknown)
    curvature_error[failed], stretch_error[failed] = np.nan, np.nan
    return StripShapeResult.from_flat(prob, shape, status=status, error=curvature_error, stretch_error=stretch_error,
                                      nit=nit, neval=neval)


def _replace(rule: Rule, sub: Rule, rows) -> None:
    """Put ``sub``'s panels, nodes and networks into ``rule`` at ``rows`` (widening the arrays with padding)."""

    def put(old, new, pad):
        if old.shape[1] == 1 and new.shape[1] == 1:  # a rest per point
            old = old.copy()
            old[rows] = new
            return old
        grown = np.full((old.shape[0], max(old.shape[1], new.shape[1])), pad)
        grown[:, : old.shape[1]] = old
        grown[rows] = pad
        grown[rows, : new.shape[1]] = new
        return grown

    rule.breaks, rule.xi, rule.w = (put(getattr(rule, n), getattr(sub, n), pad)  # padding: at ξ = 1, weight 0
                                    for n, pad in (("breaks", 1.0), ("xi", 1.0), ("w", 0.0)))
    rule.nets = flexure.Networks([put(a, b, 0.0) for a, b in zip(rule.nets.moduli, sub.nets.moduli)],
                                 [put(a, b, 0.0) for a, b in zip(rule.nets.rests, sub.nets.rests)],
                                 [put(a, b, 1.0) for a, b in zip(rule.nets.squares, sub.nets.squares)],
                                 put(rule.nets.stiff, sub.nets.stiff, False),
                                 put(np.broadcast_to(rule.nets.original, rule.nets.stiff.shape),
                                     np.broadcast_to(sub.nets.original, sub.nets.stiff.shape), 1.0))
