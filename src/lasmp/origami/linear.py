"""Linear solvers for the tangent systems of Newton's method: K δu = b, two right-hand sides.

Every Newton iteration of :mod:`lasmp.origami.mgdcm` solves the tangent K = ∂T/∂u − ε ∂f/∂u
for δu_p = K⁻¹ f and δu_r = K⁻¹ R.  Two solvers, selected by name (:data:`SOLVERS`):

``splu``
    A fresh sparse LU (``scipy.sparse.linalg.splu``, SuperLU with its default COLAMD
    ordering and partial pivoting) of every tangent: the path of lasmp before issue 13,
    bit for bit.
``gmres``
    GMRES (``scipy.sparse.linalg.gmres``) preconditioned by the LU of an *earlier* tangent,
    kept across Newton iterations and increments while it works.  Where the tangent changes
    little from one iteration to the next (a Miura sheet folding), the old factors are an
    excellent preconditioner and GMRES needs a few iterations, each one triangular solve
    and one product with K — much cheaper than a factorisation once models are large;
    where it changes a lot (a Kresling tower snapping layer by layer) the policy below
    falls back to factorising nearly every iteration, at about splu's cost.  A solve
    converges to the accuracy of a backward-stable direct solve (:func:`residual_floor`),
    so the Newton corrections are splu's up to round-off amplified by the condition of K
    (fresh factors are used directly, like splu's; their ordering and pivots differ).
    Refactorisation policy: a solve that does not converge within ``max_krylov``
    iterations (or whose old factors misfit K badly) refactorises the current tangent at
    once and uses the fresh factors directly; after GMRES failed, the next few solves
    factorise too (a back-off that doubles while reuse keeps failing); a solve that
    needed more than ``refactor_after`` iterations marks the factors stale, so the next
    solve refactorises.  SuperLU is asked for the ordering that suits a (nearly)
    symmetric tangent — MMD on Kᵀ+K, pivots kept on the diagonal unless 100× smaller than
    the column's largest entry — which fills less than COLAMD for the 2D sheets (fill 15
    against 27 at 10⁵ DOFs, the factorisation twice as fast); measured, the corrections
    from these factors are splu's to ~1e-11.
``auto``
    ``gmres`` from :data:`AUTO_THRESHOLD` free DOFs on, ``splu`` below: small models keep
    today's exact path.

Why a hand-written policy around library solvers: scipy offers the LU and GMRES but not
the reuse of a factorisation across a sequence of changing matrices (a quasi-Newton
preconditioner); the policy is a few counters.

Is the tangent symmetric?  Without follower loads it is the Hessian of the strain energy,
symmetric to round-off (Kresling, Miura: measured ‖K − Kᵀ‖/‖K‖ ≈ 1e-16).  Follower loads add
−ε ∂f/∂u, which is not (Bird 1e-5, Beelze 2e-4, BeelzeN 4e-3 at ε = 0.5); and past a limit
point K is indefinite.  Hence no Cholesky, conjugate gradients or MINRES (whose preconditioner
must be positive definite; scipy has no sparse LDLᵀ): LU and GMRES work in every case.
Nor SuperLU's incomplete LU (``spilu``) as the preconditioner: measured on a Miura sheet of
3·10⁴ DOFs, it took as long as the complete MMD factorisation (0.6–1.0 s against 0.7 s) and
then 13–78 GMRES iterations.
"""

from __future__ import annotations

import numpy as np
from scipy.sparse.linalg import LinearOperator, gmres, splu

from lasmp.origami.controls import SOLVERS  # noqa: F401  (the names make_solver accepts; declared with the path options)
from lasmp.params.checks import check_choice

#: free DOFs from which ``solver="auto"`` uses ``gmres`` (measured, benchmarks/bench_origami_scale.py)
AUTO_THRESHOLD = 2000

#: SuperLU options of the factorisations that precondition GMRES (see module docstring)
PRECONDITIONER_LU = {"permc_spec": "MMD_AT_PLUS_A", "diag_pivot_thresh": 0.01, "options": {"SymmetricMode": True}}


class SingularTangent(Exception):
    """The tangent could not be factorised (SuperLU: "Factor is exactly singular")."""


def residual_floor(K, x, abs_K=None):
    """‖ |K| |x| ‖₂ · 32 eps (N): the residual a backward-stable direct solve leaves (round-off).

    ``abs_K``: |K| if already at hand.
    """
    abs_K = abs(K) if abs_K is None else abs_K
    return 32.0 * np.finfo(float).eps * float(np.linalg.norm(abs_K @ np.abs(x)))


class DirectSolver:
    """A fresh ``splu`` of every tangent (the path before issue 13, unchanged).

    Attributes
    ----------
    factorizations, solves, krylov_iterations : int
        Counters (krylov_iterations is always 0).
    """

    name = "splu"

    def __init__(self):
        self.factorizations = self.solves = self.krylov_iterations = 0

    def solve(self, K, rhs):
        """K⁻¹ rhs; ``rhs`` of shape (n,) or (n, k).  Raises :class:`SingularTangent`."""
        self.factorizations += 1
        self.solves += 1
        try:
            lu = splu(K)
        except RuntimeError as err:
            raise SingularTangent(str(err)) from None
        return lu.solve(rhs)


class ReusedFactorizationSolver:
    """GMRES preconditioned by the LU of an earlier tangent (see module docstring).

    Parameters
    ----------
    rtol : float
        Relative residual ‖b − K x‖ ≤ rtol ‖b‖ each solve reaches, or the round-off floor
        :func:`residual_floor` if that is larger.
    max_krylov : int
        GMRES iterations per right-hand side before the tangent is refactorised at once.
    refactor_after : int
        A solve that needed more iterations (per right-hand side, on average) refactorises
        at the next solve.
    max_misfit : float
        The old factors are not tried (the tangent is refactorised at once) when their
        solution x0 leaves a residual ‖b − K x0‖ above ``max_misfit`` ‖b‖: a tangent that
        changed this much (e.g. the first corrector after a long predictor through a snap)
        needs more GMRES iterations than a factorisation is worth.
    max_skip : int
        Back-off: after GMRES failed on reused factors, the next 1, 2, 4, … (at most
        ``max_skip``) solves factorise without trying them, reset by a reuse that works — so a path
        whose tangent changes a lot every iteration (a tower snapping layer by layer)
        costs about what ``splu`` costs.
    lu_options : dict
        Keywords of ``splu`` for the preconditioner's factorisations.

    Attributes
    ----------
    factorizations, solves, krylov_iterations : int
        Counters since construction.
    """

    name = "gmres"

    def __init__(self, rtol=1e-12, max_krylov=20, refactor_after=8, max_misfit=0.5, max_skip=8, lu_options=None):
        self.rtol, self.max_krylov, self.refactor_after = rtol, max_krylov, refactor_after
        self.max_misfit, self.max_skip = max_misfit, max_skip
        self.skip, self.penalty = 0, 1  # back-off after failed reuse (see solve)
        self.lu_options = dict(PRECONDITIONER_LU if lu_options is None else lu_options)
        self.lu = None
        self.stale = False
        self.factorizations = self.solves = self.krylov_iterations = 0

    def _factorize(self, K):
        self.factorizations += 1
        self.stale = False
        try:
            self.lu = splu(K, **self.lu_options)
        except RuntimeError as err:
            self.lu = None
            raise SingularTangent(str(err)) from None

    def _krylov(self, K, abs_K, b):
        """GMRES from the preconditioned guess; (x, iterations, converged).  ``abs_K``: a
        one-element list holding |K| once computed (only if the old factors fit K at all)."""
        lu = self.lu
        x0 = lu.solve(b)
        b_norm = float(np.linalg.norm(b))
        r0 = float(np.linalg.norm(b - K @ x0))
        if r0 > self.max_misfit * b_norm:  # factors of a tangent too unlike K: not worth trying
            return x0, 0, False
        if not abs_K:
            abs_K.append(abs(K))
        target = max(self.rtol * b_norm, residual_floor(K, x0, abs_K[0]))
        if r0 <= target:
            return x0, 0, True
        M = LinearOperator(K.shape, matvec=lu.solve, dtype=float)
        count = [0]

        def counter(_):
            count[0] += 1
            if count[0] >= self.max_krylov:
                raise _GiveUp

        try:  # restarted after max_krylov // 2 inner iterations, given up after max_krylov
            x, info = gmres(K, b, x0=x0, rtol=0.0, atol=target, restart=max(1, self.max_krylov // 2),
                            maxiter=self.max_krylov, M=M, callback=counter, callback_type="pr_norm")
        except _GiveUp:
            return x0, count[0], False
        return x, count[0], info == 0 and bool(np.all(np.isfinite(x)))

    def _reuse(self, K, columns):
        """GMRES on every column with the factors at hand: the solutions, or None if one failed."""
        abs_K = []
        out = np.empty_like(columns)
        iterations = 0
        for j in range(columns.shape[1]):
            out[:, j], its, ok = self._krylov(K, abs_K, columns[:, j])
            self.krylov_iterations += its
            iterations += its
            if not ok:
                if its > 0:  # GMRES tried and failed (a misfit is found at the cost of one solve)
                    self.skip, self.penalty = self.penalty, min(2 * self.penalty, self.max_skip)
                return None
        if iterations > self.refactor_after * columns.shape[1]:
            self.stale = True  # still worth it now, but refactorise at the next solve
        return out

    def solve(self, K, rhs):
        """K⁻¹ rhs; ``rhs`` of shape (n,) or (n, k).  Raises :class:`SingularTangent`.

        With the factors at hand (unless stale or backing off): GMRES on each column; if a
        column fails, the tangent is refactorised now, and if GMRES had iterated in vain the
        next ``penalty`` solves refactorise too (doubling while that goes on, reset when
        reuse works).  Fresh
        factors of K itself are used directly, as ``splu``'s would be.
        """
        self.solves += 1
        rhs = np.asarray(rhs, dtype=float)
        columns = rhs.reshape(rhs.shape[0], -1)
        if self.lu is not None and not self.stale and self.skip == 0:
            out = self._reuse(K, columns)
            if out is not None:
                self.penalty = 1
                return out.reshape(rhs.shape)
        elif self.skip > 0:
            self.skip -= 1
        self._factorize(K)
        return self.lu.solve(columns).reshape(rhs.shape)


class _GiveUp(Exception):
    """Raised from GMRES's callback to stop it after ``max_krylov`` iterations."""


def make_solver(name, n_free):
    """The tangent solver ``name`` (one of :data:`SOLVERS`) for a model of ``n_free`` free DOFs.

    Raises
    ------
    ValueError
        For another name, naming the parameter ``linear_solver``, the value and the allowed names.
    """
    check_choice("linear_solver", name, SOLVERS)
    if name == "auto":
        name = "gmres" if n_free >= AUTO_THRESHOLD else "splu"
    return ReusedFactorizationSolver() if name == "gmres" else DirectSolver()
