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
    noise1: np.ndarray  #: rounding estimate of g1 (its terms' rounding and α's, as independent errors)
    noise2: np.ndarray  #: rounding estimate of g2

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
    """

    moduli: list
    rests: list
    squares: list

    def __getitem__(self, rows) -> Networks:
        return Networks([b[rows] for b in self.moduli], [r[rows] for r in self.rests],
                        [q[rows] for q in self.squares])

    def stiffness(self):
        """1 + Σ b_j s_j: the numerator of ∂²W/∂s² = (1 + Σ b_j s_j)/s³ (per μ1)."""
        out = 1.0
        for b, q in zip(self.moduli, self.squares):
            out = out + b * q
        return out

    def shares(self, d, inv2):
        """Σ_j b_j (s − s_j)(s + s_j)/(s_j s²) (F2) and the sum of the terms' sizes, at s = 1 + d."""
        total, size = 0.0, 0.0
        for b, r, q in zip(self.moduli, self.rests, self.squares):
            term = b * (d - r) * (d + 2.0 + r) * inv2 / q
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


def sums(e, k, xi, w, nets: Networks, noise: bool = False) -> Sums:
    """The integrals of (F3) and of the Hessian (:func:`_sums`), CHUNK points at a time."""
    parts = [_sums(e[b], k[b], xi[b], w[b], nets[b], noise) for b in _blocks(e.size)]
    return Sums(*(None if getattr(parts[0], f) is None else np.concatenate([getattr(p, f) for p in parts])
                  for f in Sums.__dataclass_fields__))


def _sums(e, k, xi, w, nets: Networks, noise: bool = False) -> Sums:
    """The integrals of (F3) and of the Hessian at (e, k), by the rule (xi, w) with the networks ``nets``.

    Parameters
    ----------
    e, k : ndarray, shape (N,)
        s0 − 1 and κH of each point.
    xi, w : ndarray, shape (N, M)
        Nodes in ξ = X/H and weights of each point's rule (padding: weight 0).
    nets : Networks
        The light-made networks at the nodes.
    noise : bool
        Also the rounding estimates (else ``noise1``, ``noise2`` are None): each term of the sums
        (and α in it) carries a relative error of an ulp or two, independent from node to node, so
        the sums' errors are about ε (Σ (w t)²)^½; 4 ε (Σ (w t)²)^½ is taken (it bounded the error
        against the mpmath reference wherever rounding decided it, tests/strip/test_strip_accuracy.py).
    """
    d = e[:, None] - 2.0 * k[:, None] * xi  # s − 1, exact near the original strip (F1)
    s = 1.0 + d
    inv2 = 1.0 / (s * s)
    original = d * (s + 1.0) * inv2  # (s² − 1)/s²: the original network's f/(μ1 s) (F2)
    light, size = nets.shares(d, inv2)
    tau = original + light
    wx = w * xi
    wc = w * (nets.stiffness() * inv2 / s)

    def dot(a, b):  # row-wise Σ a b, without a temporary
        return np.einsum("ij,ij->i", a, b)

    n1 = n2 = None
    if noise:  # each term to an ulp or two, independently: the sums to about ε (Σ (w t)²)^½
        size = w * (np.abs(original) + size)
        n1, n2 = 4 * EPS * np.sqrt(dot(size, size)), 4 * EPS * np.sqrt(dot(size * xi, size * xi))
    wcx = wc * xi
    return Sums(g1=dot(w, tau), g2=dot(wx, tau), h0=wc.sum(axis=1), h1=wcx.sum(axis=1), h2=dot(wcx, xi),
                noise1=n1, noise2=n2)


def light_stress(e, k, xi, w, nets: Networks):
    """∫ |τ_light| dξ and ∫ ξ |τ_light| dξ: the size of the light-made networks' share of (F3)."""
    d = e[:, None] - 2.0 * k[:, None] * xi
    light, _size = nets.shares(d, 1.0 / (1.0 + d) ** 2)
    a = w * np.abs(light)
    return a.sum(axis=1), (a * xi).sum(axis=1)


def energy(e, k, xi, w, nets: Networks) -> np.ndarray:
    """Π/(μ1 H) = ∫ [(s − 1)²/(2s) + Σ_j b_j (s − s_j)²/(2 s s_j)] dξ, per point (for the line search)."""
    def part(b):
        d = e[b, None] - 2.0 * k[b, None] * xi[b]
        s = 1.0 + d
        return np.einsum("ij,ij->i", w[b], 0.5 * d * d / s + nets[b].energy(d, s))

    return np.concatenate([part(b) for b in _blocks(e.size)])


# --------------------------------------------------------------------------- closed forms


def flat_extension(moduli, rests, squares=None) -> np.ndarray:
    """e = λ² − 1 of the flat strip with uniform networks (κ = 0): λ⁴ = (1 + Σ b_j s_j)/(1 + Σ b_j/s_j).

    ``moduli``, ``rests``: sequences over the light-made networks of b_j and r_j = s_j − 1
    (arrays of one shape); ``squares``: their s_j (:class:`Networks`; default 1 + r_j).  Written
    as e = q/(√(1 + q) + 1) with q = λ⁴ − 1 = Σ b_j r_j (s_j + 1)/s_j / (1 + Σ b_j/s_j), without
    cancellation where the light-made networks are weak or near the original's rest (e ≈ q/2 → 0);
    where λ⁴ < 1e-3, 1 + q would keep only q's absolute ε (λ̄ = 1e-6 makes λ⁴ ~ 1e-13), so λ⁴ is
    taken from its own quotient there.
    """
    num, den, top = 0.0, 1.0, 1.0
    squares = [None] * len(rests) if squares is None else squares
    for b, r, sq in zip(moduli, rests, squares):
        b, r = np.asarray(b, dtype=float), np.asarray(r, dtype=float)
        sq = 1.0 + r if sq is None else np.asarray(sq, dtype=float)
        num, den, top = num + b * r * (r + 2.0) / sq, den + b / sq, top + b * sq
    q = np.asarray(num / den, dtype=float)
    quartic = np.where(q < -0.999, top / den, 1.0 + q)  # λ⁴
    return q / (np.sqrt(quartic) + 1.0)


def uniaxial_stretch(mu_over_mu1, rest) -> np.ndarray:
    """Length stretch λ of a free-width strip with uniform networks: λ³ = Σ μ_j λ_j / Σ μ_j λ_j⁻².

    ``mu_over_mu1``, ``rest``: sequences over the light-made networks of μ_j/μ1 and λ_j (the
    original network, 1 and 1, is added here).  For one network of α μ2 at λ̄:
    λ³ = (μ1 + μ2 α λ̄)/(μ1 + μ2 α/λ̄²).
    """
    num = 1.0 + sum(np.asarray(m, dtype=float) * lam for m, lam in zip(mu_over_mu1, rest))
    den = 1.0 + sum(np.asarray(m, dtype=float) / lam**2 for m, lam in zip(mu_over_mu1, rest))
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


def shape_errors(e, k, H, de, dk):
    """Bounds on the errors of (curvature, stretch_mid) from errors up to (de, dk) in (e, k), and their rounding.

    λ_mid² = fl(fl(1 + e) − k) is off by ε/2 (|1 + e| + λ_mid²), so λ_mid (after the square root,
    ε/2 more) by at most ε (1 + |e| + |k|)/(2 λ_mid) + ε λ_mid: ~2ε λ_mid for an ordinary strip,
    but where the mid-surface is compressed hard (λ_mid ≪ 1) λ_mid² keeps 1 + e's absolute ε only.
    """
    lam_mid = np.sqrt(1.0 + e - k)
    # curvature = k/(H λ_mid), λ_mid² = 1 + e − k
    dcurv = (np.abs(dk) / lam_mid + np.abs(k) * (np.abs(de) + np.abs(dk)) / (2.0 * lam_mid**3)) / H
    squared = EPS * (1.0 + np.abs(e) + np.abs(k))  # rounding of λ_mid²
    curvature_rounding = (4 * EPS + squared / (2.0 * lam_mid**2)) * np.abs(k) / (H * lam_mid)
    return (dcurv + curvature_rounding,
            (np.abs(de) + np.abs(dk) + squared) / (2.0 * lam_mid) + EPS * lam_mid)
