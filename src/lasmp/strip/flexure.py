r"""The exact flexure solution of the released strip: the two equations, their sums, closed forms.

Derivation (plane strain, incompressible neo-Hookean networks)
--------------------------------------------------------------
A block of thickness H (material coordinate X ∈ [0, H], X = 0 the irradiated face, Y along
its length, Z across its held width) is programmed by a uniform stretch λ̄ along Y (thickness
H/λ̄), irradiated there, and released.  Each network j is incompressible neo-Hookean with
modulus μ_j(X), stress-free in a configuration where the length stretch is λ_j: the original
network μ1 in the reference (λ_j = 1), the light-made one μ2 α(X) in the stretched block
(λ_j = λ̄).  A later stage adds networks of the same kind (a sum over j), so nothing below
depends on how many there are.

1. *Kinematics.*  The temporary shape is a Rivlin flexure: planes X = const become arcs,
   planes Y = const radial lines,

       r(X)² = r0² − 2X/κ,   θ = κ Y,   z = Z,

   with κ [rad/m] the angle per original length, signed: κ > 0 puts X = 0 on the outside.
   (This is r² = r_a² + 2X/κ' of the flexure with κ' = −κ.)  Its gradient has
   dr/dX = −1/(κ r) and r dθ/dY = κ r: det = 1 for every (r0, κ), so it is incompressible.
   The principal stretches are λ = |κ| r along the length, 1/λ through the thickness, 1
   across, and λ² is *linear* in X:

       s(X) := λ(X)² = s0 − 2κX,   s0 = (κ r0)².                                   (F1)

   From the stretched block the same map is a flexure with κ/λ̄ (X = λ̄ X̄, Y = Ȳ/λ̄), so
   network j sees the in-plane stretches λ/λ_j and λ_j/λ.

2. *Stresses.*  W_j = μ_j/2 (λ²/λ_j² + λ_j²/λ² − 2), so (Cauchy, r and θ principal)

       σθθ − σrr = λ ∂W/∂λ = Σ_j μ_j (λ²/λ_j² − λ_j²/λ²) =: f(λ, X).             (F2)

   With σ depending on r only, radial equilibrium is dσrr/dr = f/r.

3. *Faces and ends.*  Traction-free faces, σrr(r(0)) = σrr(r(H)) = 0, give ∫ f dr/r = 0.
   The ends θ = const carry no force — ∫ σθθ dr = ∫ d(r σrr)/dr dr = 0 by the faces — and no
   moment: ∫ σθθ r dr = ½[r² σrr] + ½ ∫ f r dr = ½ ∫ f r dr = 0.  With r dr = −dX/κ and
   dr/r = −κ dX/λ², for κ ≠ 0 these are ∫₀ᴴ f/λ² dX = 0 and ∫₀ᴴ f dX = 0; the second
   minus s0 times the first is −2κ ∫ X f/λ² dX.  The two equations for (s0, κ) are

       E_a = ∫₀ᴴ f/s dX = 0,    E_κ = ∫₀ᴴ X f/s dX = 0,    s = s0 − 2κX.          (F3)

   Both are regular at κ = 0 (there they say: no axial force, no moment on a flat strip at a
   uniform stretch), and hold for either sign of κ: the flat limit needs no special case.

4. *Energy.*  (F3) is the gradient of the strip's energy over the flexures,
   Π(s0, κ) = ∫₀ᴴ Σ_j W_j dX: ∂W_j/∂s = f_j/(2s), ∂s/∂s0 = 1, ∂s/∂κ = −2X, so
   ∂Π/∂s0 = E_a/2 and ∂Π/∂κ = −E_κ.  W_j = μ_j/2 (s/s_j + s_j/s − 2) is convex in s and s is
   linear in (s0, κ), so Π is strictly convex where s > 0: the temporary shape is unique, and
   Newton's method on (F3) with the exact Hessian (∂²W/∂s² = Σ_j μ_j s_j/s³) converges from
   the flat start (:mod:`lasmp.strip.newton`).

Sign of the curvature: the light-made network is stress-free at λ̄ > 1 and strongest where
α is largest, at the irradiated face (Beer–Lambert); the original network pulls back to 1.
Released, the irradiated face stays the longer one, so it is on the convex side: κ > 0.
A compressed programme (λ̄ < 1) curls the other way.  An α symmetric about X = H/2 maps to
itself under X → H − X, κ → −κ, so the unique solution has κ = 0.

Flat strip: where α (all μ_j, λ_j) is uniform, κ = 0 solves E_κ and E_a says
Σ_j μ_j (λ²/λ_j² − λ_j²/λ²) = 0, i.e. λ⁴ = Σ μ_j λ_j² / Σ μ_j λ_j^{-2}: for two networks
μ1(λ² − λ⁻²) + μ2 α((λ/λ̄)² − (λ̄/λ)²) = 0 (:func:`flat_extension`).  A free width (uniaxial
stress, stretches λ, λ^{-1/2}, λ^{-1/2}) gives Σ μ_j (λ/λ_j² − λ_j/λ²) = 0, i.e.
λ³ = Σ μ_j λ_j / Σ μ_j λ_j^{-2} (:func:`uniaxial_stretch`); there a graded α has no exact
solution (the free width would bend anticlastically), so the solver refuses it.

Numerical form
--------------
ξ = X/H ∈ [0, 1], k = κH, e = s0 − 1, moduli b_j = μ_j/μ1 and rest offsets r_j = s_j − 1
(s_j = λ_j², kept as well for the factors 1/s_j: 1 + r_j would lose it where λ_j ≪ 1), so that
s − 1 = e − 2kξ and s − s_j = (s − 1) − r_j are exact where a network
is near its rest (the original one where λ ≈ 1, a light-made one where λ ≈ λ̄); written as
differences of 1/s_j and s_j/s², the networks' shares would lose digits to rounding there,
and where a strong network nearly balances the original one.  Per unit μ1 H:

    τ = (s − 1)(s + 1)/s² + Σ_j b_j (s − s_j)(s + s_j)/(s_j s²)  (= f/(μ1 s), F2),
    c = (1 + Σ_j b_j s_j)/s³  (= ∂²W/∂s²/μ1),
    g1 = ∫ τ dξ,  g2 = ∫ ξ τ dξ  (F3: g1 = E_a/(μ1 H), g2 = E_κ/(μ1 H²)),
    Hessian of Π/(μ1 H) in (e, k): [[h0, −2h1], [−2h1, 4h2]],  h_n = ∫ ξⁿ c dξ.

Units: (F3) and Π are homogeneous of degree one in the moduli, so they may be divided by any
one modulus M per point without changing (e, k) or Newton's steps: M = μ1 (b_1 = 1, the forms
above) but where μ2 > 100 μ1, there M = μ2 and the original network's modulus is b_1 = μ1/μ2
(:attr:`Networks.original`; :meth:`lasmp.strip.problem.Problem.weights`): in units of μ1 the
Hessian of a network μ2 = 1e200 μ1 was ~1e200 and its determinant overflowed.

Where a light-made network is far stiffer than the original one (μ2/μ1 > 100, :attr:`Networks.stiff`)
its strain s − s_j is formed as (e − r_j) − 2kξ, not (s − 1) − r_j: s − 1 is rounded to ε/2 of
itself, and b_j ~ 1e7 would make that error 1e7 times the network's share, whose balance with
the original network (a share of O(1)) is what the curvature rests on.

Rounding: the sums' errors are bounded node by node (:func:`rounding`) and carried through H⁻¹
to a bound on (δe, δk) — so that Newton, whose steps stall at that floor, stops there and the
floor enters the error estimate; cheaper forms of the same bound (:func:`rounding_simple`,
:func:`rounding_bound`) serve where they apply.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

EPS = np.finfo(float).eps

#: points per pass of the sums: their (points × nodes) temporaries then stay in the CPU cache
#: (2.7× faster than one pass over 10⁴ points)
CHUNK = 384


def _blocks(n: int):
    return [slice(start, start + CHUNK) for start in range(0, n, CHUNK)] or [slice(0, 0)]


@dataclass
class Sums:
    """The integrals of one evaluation at (e, k), per point (arrays (N,))."""

    g1: np.ndarray  #: ∫ τ dξ
    g2: np.ndarray  #: ∫ ξ τ dξ
    h0: np.ndarray  #: ∫ c dξ
    h1: np.ndarray  #: ∫ ξ c dξ
    h2: np.ndarray  #: ∫ ξ² c dξ
    noise_e: np.ndarray  #: bound on what rounding in g1, g2 moves the Newton step in e by (:func:`rounding`)
    noise_k: np.ndarray  #: the same in k
    expect1: np.ndarray = None  #: rounding expected in g1: 4ε (Σ (w t)²)^½ (the terms' as independent errors)
    expect2: np.ndarray = None  #: the same in g2 (with w ξ)
    light1: np.ndarray = None  #: ∫ |τ_light| dξ: the size of the light-made networks' share of (F3)
    light2: np.ndarray = None  #: ∫ ξ |τ_light| dξ

    def newton_step(self):
        """(δe, δk): Newton's step on (F3) with the exact Hessian (Cramer's rule, 2 × 2)."""
        det = self.h0 * self.h2 - self.h1**2  # > 0 (Cauchy–Schwarz), a quarter of the Hessian's
        with np.errstate(all="ignore"):
            de = (self.h1 * self.g2 - self.h2 * self.g1) / (2.0 * det)
            dk = (self.h0 * self.g2 - self.h1 * self.g1) / (4.0 * det)
        return de, dk

    def propagate(self, d1, d2):
        """Bounds on (δe, δk) caused by errors up to ``d1`` in g1 and ``d2`` in g2 (|H⁻¹| |d|)."""
        det = self.h0 * self.h2 - self.h1**2
        with np.errstate(all="ignore"):
            return ((np.abs(self.h1) * d2 + self.h2 * d1) / (2.0 * det),
                    (self.h0 * d2 + np.abs(self.h1) * d1) / (4.0 * det))

    def decrement(self, de, dk):
        """Newton decrement δᵀ H δ of the step (the energy Π/(μ1 H) falls by about half of it)."""
        return self.h0 * de**2 - 4.0 * self.h1 * de * dk + 4.0 * self.h2 * dk**2


@dataclass
class Networks:
    """The light-made networks at a rule's nodes (the original one, b = 1 at rest s = 1, is implied).

    Attributes
    ----------
    moduli : list of ndarray, shape (N, M)
        b_j = μ_j/μ1 at the nodes (μ2 α_j for a network made by light).
    rests : list of ndarray, shape (N, 1) or (N, M)
        r_j = λ_j² − 1: where network j is stress-free (its programming stretch λ_j).
    squares : list of ndarray, shaped as ``rests``
        s_j = λ_j² itself, for the factors 1/s_j: 1 + r_j keeps only the absolute ε of r_j, all
        of s_j's digits where λ_j ≪ 1 (λ̄ = 1e-6: s_j = 1e-12 would be 2e-4 off, and the strip's
        curvature 1e-1).  Where λ_j ≥ 1/2 it is 1 + r_j (then accurate to 5 ε relative: the
        same numbers as before there), below it λ_j² (:func:`rest_squares`).
    stiff : ndarray of bool, shape (N, 1)
        Points whose light-made networks are far stiffer than the original one (μ2/μ1 above
        :data:`lasmp.strip.quadrature.STIFF_COVERED`): their strains s − s_j are formed from e
        (:meth:`strains`).
    original : float or ndarray, shape (N, 1)
        b_1 = μ1/M, the original network's modulus in the unit M of each point
        (:meth:`lasmp.strip.problem.Problem.weights`): 1 (M = μ1) but at the stiff points, where
        M = μ2 and b_1 = μ1/μ2 < 1e-2.  Every sum below is then per unit M H instead of μ1 H.
    """

    moduli: list
    rests: list
    squares: list
    stiff: np.ndarray
    original: np.ndarray | float = 1.0

    def __getitem__(self, rows) -> Networks:
        original = self.original[rows] if np.ndim(self.original) else self.original
        return Networks([b[rows] for b in self.moduli], [r[rows] for r in self.rests],
                        [q[rows] for q in self.squares], self.stiff[rows], original)

    def stiffness(self):
        """b_1 + Σ b_j s_j: the numerator of ∂²W/∂s² = (b_1 + Σ b_j s_j)/s³ (per M)."""
        out = self.original
        for b, q in zip(self.moduli, self.squares):
            out = out + b * q
        return out

    def strains(self, e, p, d):
        """s − s_j of every network at s = 1 + d, d = e − p (``p`` = 2kξ): d − r_j, or (e − r_j) − p at the stiff points.

        (e − r_j) − p is exact to ε/2 of itself and of e − r_j; d − r_j carries d's rounding,
        ε/2 |d|, which a network far stiffer than the original one (μ2/μ1 = 1e7) turns into errors
        of its share ~1e7 times larger than the share: the steps in (e, k) stalled at ~1e-16
        absolute, a curvature k ~ 1e-8 to 1e-8 relative.  Elsewhere d − r_j, as it always was (the
        same numbers; the rounding bound, :func:`rounding`, covers either).
        """
        if not self.stiff.any():
            return [d - r for r in self.rests]
        if self.stiff.all():
            return [(e[:, None] - r) - p for r in self.rests]
        return [np.where(self.stiff, (e[:, None] - r) - p, d - r) for r in self.rests]

    def shares(self, d, inv2, strains):
        """Σ_j b_j (s − s_j)(s + s_j)/(s_j s²) (F2) and the sum of the terms' sizes, at s = 1 + d."""
        total, size = 0.0, 0.0
        for b, r, q, a in zip(self.moduli, self.rests, self.squares, strains):
            term = b * a * (d + 2.0 + r) * inv2 / q
            total, size = total + term, size + np.abs(term)
        return total, size

    def energy(self, d, s):
        """Σ_j W_j/μ1 = Σ_j b_j (s − s_j)²/(2 s s_j) at s = 1 + d."""
        out = 0.0
        for b, r, q in zip(self.moduli, self.rests, self.squares):
            out = out + b * (d - r) ** 2 / (2.0 * s * q)
        return out


def rest_squares(lam, rest):
    """s_j = λ_j² beside r_j = λ_j² − 1 (``rest``): 1 + r_j where λ_j ≥ 1/2, λ_j·λ_j below (:class:`Networks`)."""
    lam = np.asarray(lam, dtype=float)
    return np.where(lam >= 0.5, 1.0 + rest, lam * lam)


def sums(e, k, xi, w, nets: Networks, noise=False) -> Sums:
    """The integrals of (F3) and of the Hessian (:func:`_sums`), CHUNK points at a time.

    ``noise``: False, True (the rounding bounds: :func:`rounding_bound`, or :func:`rounding` where
    that one does not apply), ``"exact"`` (:func:`rounding_simple` instead of
    :func:`rounding_bound`) or ``"full"`` (:func:`rounding` everywhere).
    """
    parts = [_sums(e[b], k[b], xi[b], w[b], nets[b], noise) for b in _blocks(e.size)]
    return Sums(*(None if getattr(parts[0], f) is None else np.concatenate([getattr(p, f) for p in parts])
                  for f in Sums.__dataclass_fields__))


def _sums(e, k, xi, w, nets: Networks, noise=False) -> Sums:
    """The integrals of (F3) and of the Hessian at (e, k), by the rule (xi, w) with the networks ``nets``.

    Parameters
    ----------
    e, k : ndarray, shape (N,)
        s0 − 1 and κH of each point.
    xi, w : ndarray, shape (N, M)
        Nodes in ξ = X/H and weights of each point's rule (padding: weight 0).
    nets : Networks
        The light-made networks at the nodes.
    noise : bool, "exact" or "full"
        Also the bounds on what rounding moves the Newton step by (else ``noise_e``, ``noise_k``
        are None): :func:`rounding_bound` from the sums' moments, the node-by-node
        :func:`rounding` where that does not apply (stiff networks, rests s_j < 1/4);
        ``"exact"``: :func:`rounding_simple` instead of :func:`rounding_bound` (φ node by node);
        ``"full"``: :func:`rounding` everywhere (the tightest, twice the cost of the sums).
    """
    p = 2.0 * k[:, None] * xi
    d = e[:, None] - p  # s − 1, exact near the original strip (F1)
    s = 1.0 + d
    inv2 = 1.0 / (s * s)
    original = nets.original * (d * (s + 1.0) * inv2)  # b_1 (s² − 1)/s²: the original network's f/(M s) (F2)
    strains = nets.strains(e, p, d)
    light, size = nets.shares(d, inv2, strains)
    tau = original + light
    wx = w * xi
    curv = nets.stiffness() * inv2 / s  # c = ∂²W/∂s²/μ1
    wc = w * curv

    def dot(a, b):  # row-wise Σ a b, without a temporary
        return np.einsum("ij,ij->i", a, b)

    wcx = wc * xi
    out = Sums(g1=dot(w, tau), g2=dot(wx, tau), h0=wc.sum(axis=1), h1=wcx.sum(axis=1), h2=dot(wcx, xi),
               noise_e=None, noise_k=None)
    if noise is True:  # Newton's: the expected floor of the sums (each term to an ulp or two, independently)
        terms = w * (np.abs(original) + size)
        out.expect1, out.expect2 = 4 * EPS * np.sqrt(dot(terms, terms)), 4 * EPS * np.sqrt(dot(terms * xi, terms * xi))
    elif noise:  # the error estimate's: the light-made networks' share
        a = w * np.abs(light)
        out.light1, out.light2 = a.sum(axis=1), (a * xi).sum(axis=1)
    if noise:  # the bounds on what rounding moves the step by
        args = dict(S=out, e=e, k=k, xi=xi, w=w, wx=wx, nets=nets, p=p, d=d, s=s, inv2=inv2, original=original, tau=tau,
                    strains=strains, curv=curv, size=size)
        simple = bounded(nets) if noise != "full" else np.zeros(e.size, dtype=bool)
        out.noise_e, out.noise_k = np.empty(e.size), np.empty(e.size)
        for rows, rule in ((simple, rounding_bound if noise is True else rounding_simple), (~simple, rounding)):
            if rows.all():
                out.noise_e[:], out.noise_k[:] = rule(**args)
            elif rows.any():
                out.noise_e[rows], out.noise_k[rows] = rule(**_rows(args, rows))
    return out


def _rows(args: dict, rows) -> dict:
    """The arguments of the rounding bounds at some of the points."""
    out = {}
    for name, v in args.items():
        if isinstance(v, Sums):
            v = Sums(*(None if getattr(v, f) is None else getattr(v, f)[rows] for f in Sums.__dataclass_fields__))
        elif isinstance(v, list):
            v = [a[rows] for a in v]
        else:
            v = v[rows]
        out[name] = v
    return out


def bounded(nets: Networks) -> np.ndarray:
    """Points :func:`rounding_bound` applies to: no stiff network, every rest s_j ≥ 1/4 and one per point."""
    ok = ~nets.stiff[:, 0]
    for q in nets.squares:
        ok &= (np.shape(q)[1] == 1) & (np.min(q, axis=1) >= 0.25)
    return ok


def rounding_simple(S: Sums, e, k, xi, w, wx, nets: Networks, inv2, original, curv, size, **_):
    """:func:`rounding` where :func:`rounding_bound` applies, in a third of its operations.

    Part 1 is 2c δd ≤ c (max |d| + 4|k| ξ) ε (no stiff network; d is linear in ξ), the factors'
    and s_j's terms are folded into (``ALPHA_ULPS`` + 10 + (J − 1)/2) |τ_j| as in
    :func:`rounding_bound` (at most 2 times :func:`rounding`'s, which keeps (s + 1)/(2 B_j) node
    by node), |τ| ≤ |τ_1| + Σ_j |τ_j|, and s_j's δs_j/s_j at its bound 5ε instead of summed with
    its sign; φ is kept node by node, the rests' r_j summed with their signs.
    """
    h0, h1, h2 = S.h0[:, None], S.h1[:, None], S.h2[:, None]
    det = 2.0 * (h0 * h2 - h1 * h1)
    n = 0.5 * np.sqrt(np.count_nonzero(w > 0, axis=1))[:, None]
    dmax = np.maximum(np.abs(e), np.abs(e - 2.0 * k))[:, None]
    per_node = ((5.0 + n) * np.abs(original) + (ALPHA_ULPS + 13.5 + 0.5 * (len(nets.moduli) - 1) + n) * size
                + curv * (dmax + 4.0 * np.abs(k)[:, None] * xi))
    wr = w * per_node
    data_e = data_k = 0.0
    for b, r, q in zip(nets.moduli, nets.rests, nets.squares):  # the rests' r_j, the same at every node
        scale = 3.0 * np.abs(r) * (1.0 + r) / q
        f = b * inv2
        m0, m1 = scale * np.einsum("ij,ij->i", w, f)[:, None], scale * np.einsum("ij,ij->i", wx, f)[:, None]
        data_e, data_k = data_e + np.abs(h1 * m1 - h2 * m0), data_k + np.abs(h0 * m1 - h1 * m0)
    with np.errstate(all="ignore"):
        noise_e = (np.einsum("ij,ij->i", wr, np.abs(h1 * xi - h2)) + data_e[:, 0]) / det[:, 0]
        noise_k = (np.einsum("ij,ij->i", wr, np.abs(h0 * xi - h1)) + data_k[:, 0]) / (2.0 * det[:, 0])
    return EPS * noise_e, EPS * noise_k


def rounding_bound(S: Sums, e, k, xi, w, wx, nets: Networks, size, **_):
    r"""A bound on :func:`rounding`'s, from the sums' moments: a few operations per node instead of ~40.

    For a point without stiff networks (d − r_j, so part 1 is 2c δd) whose rests are s_j ≥ 1/4 per
    point, every per-node term of :func:`rounding` is at most one of

    * 2c δd ≤ 2c (max |d| /2 + 2|k| ξ)·ε, max |d| = max(|e|, |e − 2k|) (d is linear in ξ): its sums
      are (max|d| h0 + 4|k| h1) ε and (max|d| h1 + 4|k| h2) ε;
    * the factors' and the data's terms, each a multiple of |τ_j|: P_j |A_j|/2 = |τ_j|/2,
      Q_j (|d + 2| + B_j)/2 = |τ_j| (s + 1 + B_j)/(2 B_j) ≤ 2.5 |τ_j| (B_j = s + s_j,
      s_j ≥ 1/4), s_j's δs_j/s_j ≤ 5ε (|r_j|/s_j ≤ 3); with the others and |τ| ≤ |τ_1| + Σ_j |τ_j|,
      (``ALPHA_ULPS`` + 13.5 + (J − 1)/2 + √M/2) ε Σ_j |τ_j|, summed over the nodes with w and w ξ;
    * the original network's, (5 + √M/2) ε |τ_1|, |τ_1| = |1 − 1/s²| at most its value at a face
      (it is monotone in s), and |τ| ≤ |τ_1| + Σ_j |τ_j|;
    * the rests' r_j, 3|r_j| (1 + r_j) b_j/(s_j s²) ε, s² at least its smaller face value;

    and then, instead of node by node, through |H⁻¹| (:meth:`Sums.propagate`): a bound on the
    node-by-node form (|φ| ≤ |H⁻¹|'s rows), up to ~4 times larger.
    """
    n = np.sqrt(np.count_nonzero(w > 0, axis=1))
    s0, sH = 1.0 + e, 1.0 + e - 2.0 * k
    dmax, ak = np.maximum(np.abs(e), np.abs(sH - 1.0)), np.abs(k)
    inv2 = 1.0 / np.minimum(s0, sH) ** 2
    t1 = np.maximum(np.abs(1.0 - 1.0 / s0**2), np.abs(1.0 - 1.0 / sH**2))  # |τ_1| at most (per unit b_1)
    t1 = t1 * np.reshape(nets.original, (-1,)) if np.ndim(nets.original) else t1 * nets.original
    shares = ALPHA_ULPS + 13.5 + 0.5 * (len(nets.moduli) - 1) + 0.5 * n
    x1 = (dmax * S.h0 + 4.0 * ak * S.h1) + shares * np.einsum("ij,ij->i", w, size) + (5.0 + 0.5 * n) * t1
    x2 = (dmax * S.h1 + 4.0 * ak * S.h2) + shares * np.einsum("ij,ij->i", wx, size) + (5.0 + 0.5 * n) * t1 * 0.5
    for b, r, q in zip(nets.moduli, nets.rests, nets.squares):
        scale = 3.0 * np.abs(r[:, 0]) * (1.0 + r[:, 0]) / q[:, 0] * inv2
        x1 = x1 + scale * np.einsum("ij,ij->i", w, np.abs(b))
        x2 = x2 + scale * np.einsum("ij,ij->i", wx, np.abs(b))
    noise_e, noise_k = S.propagate(x1, x2)
    return EPS * noise_e, EPS * noise_k


#: relative error of b_j = μ_j/μ1 at a node, in ε, where it matters: μ2/μ1 and α's law (a few operations),
#: whose attenuation e^{−x} is off by ε x/2 (x = σ0 depth, to ε/2 of itself) — damped by 1/(1 + A I T)
#: where α saturates, and weighted by α itself where x is large (α ≈ A I0 T e^{−x})
ALPHA_ULPS = 4.0


def rounding(S: Sums, e, k, xi, w, wx, nets: Networks, p, d, s, inv2, original, tau, strains, **_):
    r"""Bounds on what rounding moves the Newton step (δe, δk) of the sums ``S`` by.

    Derivation (first order in ε = 2⁻⁵², each operation's result to ε/2 of itself).  An error δτ_i
    of τ at node i moves the step by w_i δτ_i (φe_i, φk_i), with the rows of H⁻¹
    (:meth:`Sums.newton_step`): φe = (h1 ξ − h2)/(2 det), φk = (h0 ξ − h1)/(4 det),
    det = h0 h2 − h1²; so |δe| ≤ Σ w |δτ| |φe| for errors of no known sign, node by node (not
    |H⁻¹| applied to bounds of g1, g2: φk changes sign at ξ = h1/h0, and |H⁻¹|'s entries add what
    cancels).  Per node, with p = fl(2kξ), d = fl(e − p), the strains A_j = fl(fl(e − r_j) − p)
    at the stiff points (:attr:`Networks.stiff`), else A_j = fl(d − r_j) (:meth:`Networks.strains`),
    B_j = fl(fl(d + 2) + r_j) = s + s_j and τ_j = b_j A_j B_j/(s_j s²), τ_1 = d (s + 1)/s²:

    1. *d.*  Off by δd ≤ ε (|d|/2 + |p|) (p to ε/2 of itself, the node ξ as much again).  It
       enters τ_1 (∂/∂d = 2/s³) and, through s and B_j, every share (∂τ_j/∂d at fixed A_j =
       −b_j A_j (s + 2 s_j)/(s_j s³)), coherently; where A_j = d − r_j through A_j as well
       (b_j B_j/(s_j s²)), the sum then ∂τ/∂s = 2c.  At a stiff point A_j does not carry it: a
       network 1e7 times stiffer than the original one, balancing it, would turn δd into errors
       1e7 times its share (∂τ_j/∂A_j ~ 2 b_j/s_j), and the steps in (e, k) would stall at ~1e-16
       absolute — a curvature k ~ 1e-8 to 1e-8 relative (that is the bound's d part there).
    2. *The factors.*  A_j to ε/2 |A_j| (and, formed from e, ε/2 |e − r_j| + ε|p| more), B_j to
       ε/2 (|d + 2| + |B_j|), times their coefficients P_j = |b_j B_j/(s_j s²)|, Q_j = |b_j A_j/(s_j s²)|; the four
       products and quotients of τ_j (2ε |τ_j|), of τ_1 with s + 1 (1.5ε |τ_1|); 1/s², common to
       every share at the node (s to ε/2, squared, inverted: 2ε |τ|); the sum over the J
       networks (ε/2 (|τ| + (J − 1) Σ_j |τ_j|)); b_j (``ALPHA_ULPS`` ε |τ_j|); the weights' w and
       w ξ products (ε |τ|); and the sum over the M nodes — recursive summation errs by ε/2 of
       each partial sum, ~ε/2 √M Σ |w τ| for terms of one sign and rounding errors of either
       (the one estimate here, not a bound: the worst case, (M − 1) ε/2 Σ |w τ|, never occurs).
    3. *The rests' data*, the same at every node, so summed with their signs: r_j =
       fl((λ_j − 1)(λ_j + 1)) off by 3ε/2 |r_j| (∂τ_j/∂r_j = −2 b_j (1 + r_j)/(s_j s²) through
       A_j and B_j), s_j off by ε s_j/2 (λ_j² rounded) or, where it is 1 + r_j (s_j ≥ 1/4),
       ε (s_j/2 + 3|r_j|/2) (∂τ_j/∂s_j = −τ_j/s_j): ε 3|r_j|/2 |Σ w φ 2 b_j (1 + r_j)/(s_j s²)|
       + (δs_j/s_j) |Σ w φ τ_j|.

    The step's error is then at most these (noise_e, noise_k); once Newton's steps are at that
    floor, the iterate is within the last step plus them of the root of the exact sums (the
    rule's).  Through H⁻¹ part 1 is at least δd in e: it also covers e's own quantisation (a
    floating e is off by ε/2 |e| from the root: a uniform shift of d), which bounds s0 = 1 + e
    to ε/2 |e| absolute — where s0 ≪ 1 (a face near the pole of 1/s) the tolerance of s0 may be
    beyond it.
    """
    h0, h1, h2 = S.h0[:, None], S.h1[:, None], S.h2[:, None]
    det = 2.0 * (h0 * h2 - h1 * h1)  # the step is (φe, φk) = ((h1 ξ − h2), (h0 ξ − h1)/2)/det per unit w δτ
    stiff = nets.stiff.any()
    shift = nets.original * (2.0 * inv2 / s)  # ∂τ/∂d at fixed strains
    per_node = (3.5 + 0.5 * np.sqrt(np.count_nonzero(w > 0, axis=1)))[:, None] * np.abs(tau) + 1.5 * np.abs(original)
    data_e, data_k = np.zeros_like(h0), np.zeros_like(h0)
    for b, r, q, a in zip(nets.moduli, nets.rests, nets.squares, strains):
        bq = b * inv2 / q
        B = d + 2.0 + r
        bqa, bqB = bq * a, bq * B
        # d enters the share through s and B, and where A = d − r_j (not stiff) through A too
        shift -= bqa * (1.0 + 2.0 * q / s)
        size_a = 0.5 * np.abs(a)
        if stiff:
            shift += np.where(nets.stiff, 0.0, bqB)
            size_a += np.where(nets.stiff, 0.5 * np.abs(e[:, None] - r) + np.abs(p), 0.0)
        else:
            shift += bqB
        per_node += np.abs(bqB) * size_a + np.abs(bqa) * (0.5 * (np.abs(d + 2.0) + np.abs(B))
                                                          + (2.0 + ALPHA_ULPS + 0.5 * (len(strains) - 1)) * np.abs(B))
        # the rests' data: ∂τ_j/∂r_j δr_j = 2 b_j (1 + r_j)/(s_j s²) 3|r_j|/2 and ∂τ_j/∂s_j δs_j =
        # τ_j δs_j/s_j
        for field, scale in ((bq, 3.0 * np.abs(r) * (1.0 + r)),
                             (bqa * B, np.where(q >= 0.25, 0.5 + 1.5 * np.abs(r) / q, 0.5))):
            f = field * scale if np.ndim(scale) and np.shape(scale)[-1] > 1 else field
            m0, m1 = np.einsum("ij,ij->i", w, f)[:, None], np.einsum("ij,ij->i", wx, f)[:, None]
            if f is field:
                m0, m1 = m0 * scale, m1 * scale
            with np.errstate(all="ignore"):  # (det = 0, a singular Hessian: inf, which the solver flags −3)
                data_e = data_e + np.abs(h1 * m1 - h2 * m0) / det
                data_k = data_k + np.abs(h0 * m1 - h1 * m0) / (2.0 * det)
    per_node += np.abs(shift) * (0.5 * np.abs(d) + np.abs(p))  # part 1
    wr = w * per_node
    with np.errstate(all="ignore"):
        noise_e = (np.einsum("ij,ij->i", wr, np.abs(h1 * xi - h2)) / det[:, 0] + data_e[:, 0]) * EPS
        noise_k = (np.einsum("ij,ij->i", wr, np.abs(h0 * xi - h1)) / (2.0 * det[:, 0]) + data_k[:, 0]) * EPS
    return noise_e, noise_k


def energy(e, k, xi, w, nets: Networks) -> np.ndarray:
    """Π/(M H) = ∫ [b_1 (s − 1)²/(2s) + Σ_j b_j (s − s_j)²/(2 s s_j)] dξ, per point (for the line search)."""
    def part(b):
        d = e[b, None] - 2.0 * k[b, None] * xi[b]
        s = 1.0 + d
        return np.einsum("ij,ij->i", w[b], nets[b].original * (0.5 * d * d / s) + nets[b].energy(d, s))

    return np.concatenate([part(b) for b in _blocks(e.size)])


# --------------------------------------------------------------------------- closed forms


def flat_extension(moduli, rests, squares=None, original=1.0) -> np.ndarray:
    """e = λ² − 1 of the flat strip with uniform networks (κ = 0): λ⁴ = (b_1 + Σ b_j s_j)/(b_1 + Σ b_j/s_j).

    ``moduli``, ``rests``: sequences over the light-made networks of b_j and r_j = s_j − 1
    (arrays of one shape); ``squares``: their s_j (:class:`Networks`; default 1 + r_j);
    ``original``: the original network's b_1 (:attr:`Networks.original`; 1 in units of μ1).  Written
    as e = q/(√(1 + q) + 1) with q = λ⁴ − 1 = Σ b_j r_j (s_j + 1)/s_j / (b_1 + Σ b_j/s_j), without
    cancellation where the light-made networks are weak or near the original's rest (e ≈ q/2 → 0);
    where λ⁴ < 1e-3, 1 + q would keep only q's absolute ε (λ̄ = 1e-6 makes λ⁴ ~ 1e-13), so λ⁴ is
    taken from its own quotient there.
    """
    num, den, top = 0.0, original, original
    squares = [None] * len(rests) if squares is None else squares
    for b, r, sq in zip(moduli, rests, squares):
        b, r = np.asarray(b, dtype=float), np.asarray(r, dtype=float)
        sq = 1.0 + r if sq is None else np.asarray(sq, dtype=float)
        num, den, top = num + b * r * (r + 2.0) / sq, den + b / sq, top + b * sq
    q = np.asarray(num / den, dtype=float)
    quartic = np.where(q < -0.999, top / den, 1.0 + q)  # λ⁴
    return q / (np.sqrt(quartic) + 1.0)


def uniaxial_stretch(mu_over_mu1, rest, original=1.0) -> np.ndarray:
    """Length stretch λ of a free-width strip with uniform networks: λ³ = Σ μ_j λ_j / Σ μ_j λ_j⁻².

    ``mu_over_mu1``, ``rest``: sequences over the light-made networks of μ_j/M and λ_j (the
    original network, ``original`` = μ1/M and 1, is added here; M = μ1 by default).  For one
    network of α μ2 at λ̄: λ³ = (μ1 + μ2 α λ̄)/(μ1 + μ2 α/λ̄²).
    """
    num = original + sum(np.asarray(m, dtype=float) * lam for m, lam in zip(mu_over_mu1, rest))
    den = original + sum(np.asarray(m, dtype=float) / lam**2 for m, lam in zip(mu_over_mu1, rest))
    return np.cbrt(num / den)


# --------------------------------------------------------------------------- the shape from (e, k)


@dataclass
class Shape:
    """The temporary shape of each point from (e, k) and H (arrays (N,), SI units)."""

    curvature: np.ndarray  #: 1/r at X = H/2 [1/m], signed as κ
    angle_per_length: np.ndarray  #: κ [rad/m]
    stretch_mid: np.ndarray  #: λ(H/2)
    stretch_front: np.ndarray  #: λ(0)
    stretch_back: np.ndarray  #: λ(H)
    thickness: np.ndarray  #: ∫₀ᴴ dX/λ [m]


def shape(e, k, H) -> Shape:
    """Curvature, stretches and thickness of the flexure (F1) with s0 = 1 + e, κ = k/H.

    λ_mid = √(s0 − κH), curvature 1/r(H/2) = κ/λ_mid (r = λ/|κ|), thickness
    ∫₀ᴴ dX/√(s0 − 2κX) = 2H/(√s0 + √s_H): all exact at κ = 0 too.
    """
    lam_front, lam_mid, lam_back = np.sqrt(1.0 + e), np.sqrt(1.0 + e - k), np.sqrt(1.0 + e - 2.0 * k)
    kappa = k / H
    return Shape(curvature=kappa / lam_mid, angle_per_length=kappa, stretch_mid=lam_mid, stretch_front=lam_front,
                 stretch_back=lam_back, thickness=2.0 * H / (lam_front + lam_back))


def shape_errors(e, k, H, de, dk, rounding=True):
    """Bounds on the errors of (curvature, stretch_mid) from errors up to (de, dk) in (e, k), and their rounding.

    λ_mid² = fl(fl(1 + e) − k) is off by ε/2 (|1 + e| + λ_mid²), so λ_mid (after the square root,
    ε/2 more) by at most ε (1 + |e| + |k|)/(2 λ_mid) + ε λ_mid: ~2ε λ_mid for an ordinary strip,
    but where the mid-surface is compressed hard (λ_mid ≪ 1) λ_mid² keeps 1 + e's absolute ε only.
    ``rounding=False``: the propagated errors alone (an error added to values whose rounding is counted).
    """
    lam_mid = np.sqrt(1.0 + e - k)
    # curvature = k/(H λ_mid), λ_mid² = 1 + e − k
    dcurv = (np.abs(dk) / lam_mid + np.abs(k) * (np.abs(de) + np.abs(dk)) / (2.0 * lam_mid**3)) / H
    if not rounding:
        return dcurv, (np.abs(de) + np.abs(dk)) / (2.0 * lam_mid)
    squared = EPS * (1.0 + np.abs(e) + np.abs(k))  # rounding of λ_mid²
    curvature_rounding = (4 * EPS + squared / (2.0 * lam_mid**2)) * np.abs(k) / (H * lam_mid)
    return (dcurv + curvature_rounding,
            (np.abs(de) + np.abs(dk) + squared) / (2.0 * lam_mid) + EPS * lam_mid)
