"""High-precision reference for the strip, with mpmath (≥ 30 digits): energy stationarity.

Written independently of the fast path (:mod:`lasmp.strip.flexure`, :mod:`lasmp.strip.newton`):
it does not use the stress equations (F3), the variables (e, k) or any quadrature rule of
lasmp.  It takes the flexure as geometry — r(X)² = r0² − 2X/κ, length stretch λ = |κ| r,
r0 = λ0/|κ| — writes the strip's energy per unit original length and width,

    Π(λ0, κ) = ∫₀ᴴ [μ1/2 (λ² + λ⁻² − 2) + μ2 α(X)/2 ((λ/λ̄)² + (λ̄/λ)² − 2)] dX,

with its own light and photochemistry (Beer–Lambert through the current depth X/λ̄ of a
face source, α of (2.5)), and finds where its gradient vanishes,
∂Π/∂λ0 = ∫ W'(λ) λ0/λ dX and ∂Π/∂κ = −∫ W'(λ) X/λ dX (∂λ/∂p of the geometry, W' = ∂W/∂λ),
with ``mpmath.findroot`` (Newton, the Hessian of Π as its Jacobian) from a given start.  The
integrals are ``mpmath.quad`` (Gauss–Legendre, or tanh–sinh where its error estimate is not
small) split at the boundary layer and graded towards the face nearer to the singularity of 1/λ.

Covers the scene of the thesis's general solution on the strip (closed form (2.5),
Beer–Lambert, the face source) and plane strain.  Slow (seconds per point): tests use few.
"""

from __future__ import annotations

import mpmath as mp

DEFAULT_DPS = 34


def _alpha(X, *, stretch, I0, sigma0, A, T):
    dose = A * T * I0 * mp.exp(-sigma0 * X / stretch)  # (1.15) at depth X/λ̄, then (2.5)
    return dose / (1 + dose)


def _splits(lam0, kappa, *, H, stretch, I0, sigma0, A, T):
    """Points in X where to split the integrals: the boundary layer and a grading towards the pole."""
    pts = {mp.mpf(0), H}
    dose0 = A * T * I0
    if sigma0 > 0 and dose0 > 0:
        x0 = max(mp.mpf(0), mp.log(dose0))
        for dx in (-20, -5, -1, 0, 1, 3, 8, 16, 28, 45, 70):
            X = (x0 + dx) * stretch / sigma0
            if 0 < X < H:
                pts.add(X)
    if kappa != 0:  # λ² = λ0² − 2κX vanishes at X* = λ0²/(2κ), outside [0, H]
        star = lam0**2 / (2 * kappa)
        end, gap = (H, star - H) if kappa > 0 else (mp.mpf(0), -star)
        step = gap
        while step < H:
            pts.add(end - step if kappa > 0 else end + step)
            step *= 2
    return sorted(pts)


def _derivatives(lam0, kappa, p):
    """Gradient and Hessian of Π over (λ0, κ) [per unit original width and length].

    ∂Π/∂p = ∫ W' ∂λ/∂p dX and ∂²Π/∂p∂q = ∫ (W'' ∂λ/∂p ∂λ/∂q + W' ∂²λ/∂p∂q) dX, with the
    flexure's λ(X) and its derivatives (λ² = κ² r(X)² = λ0² − 2κX): ∂λ/∂λ0 = λ0/λ,
    ∂λ/∂κ = −X/λ, ∂²λ/∂λ0² = 1/λ − λ0²/λ³, ∂²λ/∂λ0∂κ = λ0 X/λ³, ∂²λ/∂κ² = −X²/λ³.
    """
    H, stretch, mu1, mu2 = p["H"], p["stretch"], p["mu1"], p["mu2"]
    r0 = lam0 / abs(kappa)
    pts = _splits(lam0, kappa, **{n: p[n] for n in ("H", "stretch", "I0", "sigma0", "A", "T")})

    def parts(X):
        L = abs(kappa) * mp.sqrt(r0**2 - 2 * X / kappa)  # the flexure's length stretch, |κ| r(X)
        a = _alpha(X, stretch=stretch, I0=p["I0"], sigma0=p["sigma0"], A=p["A"], T=p["T"])
        W1 = mu1 * (L - L**-3) + mu2 * a * (L / stretch**2 - stretch**2 / L**3)  # ∂W/∂λ
        W2 = mu1 * (1 + 3 * L**-4) + mu2 * a * (1 / stretch**2 + 3 * stretch**2 / L**4)  # ∂²W/∂λ²
        return L, W1, W2

    def integral(term):  # Gauss–Legendre on the analytic pieces (3× faster than tanh–sinh), tanh–sinh if unsure
        f = lambda X: term(X, *parts(X))  # noqa: E731
        value, error = mp.quad(f, pts, method="gauss-legendre", error=True)
        return value if error <= mp.mpf(10) ** (8 - mp.mp.dps) * (abs(value) + H * p["mu1"]) else mp.quad(f, pts)

    grad = [integral(lambda X, L, W1, W2: W1 * lam0 / L), integral(lambda X, L, W1, W2: -W1 * X / L)]
    haa = integral(lambda X, L, W1, W2: W2 * (lam0 / L) ** 2 + W1 * (1 / L - lam0**2 / L**3))
    hak = integral(lambda X, L, W1, W2: -W2 * lam0 * X / L**2 + W1 * lam0 * X / L**3)
    hkk = integral(lambda X, L, W1, W2: W2 * (X / L) ** 2 - W1 * X**2 / L**3)
    return grad, [[haa, hak], [hak, hkk]]


def temporary_shape(*, guess, dps=DEFAULT_DPS, **params):
    """(curvature [1/m], stretch_mid [-], λ0, κ) as mpf: the stationary point of Π near ``guess``.

    Parameters (floats or strings, SI): ``stretch, H, I0, sigma0, A, T, mu1, mu2``; no
    defaults.  ``guess`` = (λ0, κ) to start from, e.g. the fast solver's (stretch_front,
    angle_per_length); κ must not be 0 (the flat strip is a closed form: test it as such).
    Newton's method (``mpmath.findroot``, solver ``mdnewton``, with the Hessian above as its
    Jacobian) in (λ0, κH) to a step below 10^(5 − dps); Π is strictly convex, so the
    stationary point it finds is the only one.
    """
    with mp.workdps(dps):
        p = {n: mp.mpf(v) for n, v in params.items()}
        H = p["H"]
        scale = p["mu1"] * H
        cache = {}

        def derivatives(lam0, kh):  # unknowns λ0 and κH (dimensionless, of order 1)
            key = (lam0, kh)
            if key not in cache:
                cache.clear()
                cache[key] = _derivatives(lam0, kh / H, p)
            return cache[key]

        def F(lam0, kh):
            (g1, g2), _ = derivatives(lam0, kh)
            return [g1 / scale, g2 / (scale * H)]

        def J(lam0, kh):
            _, ((a, b), (_b, c)) = derivatives(lam0, kh)
            return [[a / scale, b / (scale * H)], [b / (scale * H), c / (scale * H**2)]]

        lam0, kh = mp.findroot(F, (mp.mpf(guess[0]), mp.mpf(guess[1]) * H), solver="mdnewton", J=J,
                               tol=mp.mpf(10) ** (5 - dps))
        kappa = kh / H
        lam_mid = mp.sqrt(lam0**2 - kappa * H)
        return kappa / lam_mid, lam_mid, lam0, kappa
