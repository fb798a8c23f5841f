"""Algebraic multigrid for the Miura tangents: is a Newton iteration linear in the DOFs?
Run by hand: ``PYTHONPATH=src python benchmarks/bench_origami_amg.py [--quick]`` with a
Python that has pyamg (``pip install pyamg``; it is not a dependency of lasmp, and without it
the script says so and exits with status 0, so ``make bench`` skips it).

bench_origami_scale.py found the gmres path (GMRES preconditioned by a reused SuperLU
factorisation, :mod:`lasmp.origami.linear`) at n^1.27 per Newton iteration on Miura sheets: it
still factorises once per increment, and a 2D sheet's LU grows like n^1.5 whatever the
ordering, so a linear cost would need a multigrid-like preconditioner.  This benchmark tries
one: conjugate gradients preconditioned by a smoothed-aggregation AMG V-cycle (pyamg), whose
hierarchy is kept across Newton iterations and increments (:class:`AMGSolver`, defined here
and not in lasmp).  For Miura sheets of m × m cells, from ~10³ to ~10⁵ free DOFs, the first
``--increments`` (3) increments of the loading path from the stress-free state are followed
twice in the same run, interleaved per size: with the gmres solver and with AMG-PCG.  Per
size: CPU ms per Newton iteration spent in the solver's ``solve`` (LU, triangular solves and
GMRES; or AMG setups and CG), and the whole iteration; LU factorisations or AMG setups; GMRES
or CG iterations per right-hand side; the Newton iterations of each increment, and the
largest difference of u between the two paths relative to max |u|.  Then the fitted log–log
exponent (least squares, numpy.polyfit of log ms on log DOFs; 1 = linear) of either solver.

The AMG solver: ``pyamg.smoothed_aggregation_solver(K, B, max_coarse=300,
coarse_solver="splu")`` with B the six rigid-body modes (3 translations, 3 rotations) of the
current node coordinates restricted to the free DOFs; ``aspreconditioner("V")``;
``scipy.sparse.linalg.cg`` to rtol 1e-10 (atol 0), the first right-hand side started from the
previous solve's solution.  The hierarchy is rebuilt on the current tangent when a solve needs
more than 1.5× the CG iterations of the first solve after the last setup; if CG fails, it is
rebuilt at once and CG retried, and if that fails too the system is solved by a fresh
``splu``.  CG needs a symmetric positive definite K: true along this part of the path (no
follower loads, before any limit point); not in general (see :mod:`lasmp.origami.linear`).

Times are CPU seconds of this process (``time.process_time``), one run each, with one BLAS
thread; a tiny 4 × 4 sheet is run with both solvers first as a warm-up (imports, caches).

Measured (2026-12-16, 2 shared cores, CPU time; the full sizes, run by this script's prototype
with the same solvers and timing, both in one run), solver ms per Newton iteration along the
first 3 increments:

| free DOFs | 1089 | 3401 | 10527 | 31863 | 100899 |
|---|---|---|---|---|---|
| gmres | 4.5 | 17.5 | 106 | 408 | 2278 |
| AMG-PCG | 19.3 | 81.8 | 188 | 914 | 3791 |
| AMG / gmres | 4.29 | 4.67 | 1.77 | 2.24 | 1.66 |

Fitted exponents 10³–10⁵: gmres 1.38, AMG-PCG 1.15 (1.33 from 10⁴ to 10⁵).  The CG iterations
per right-hand side stay bounded (25 along the path at 10³–10⁴ DOFs, 35–43 on tangents captured
from the path at 3·10⁴ and 10⁵; in the --quick run one hierarchy served all 3 increments), but the cost of a CG
iteration (a V-cycle, operator complexity 1.5, and a product with K) is memory-bound and grows
faster than n; at 10⁵ DOFs AMG-PCG is still 1.66× slower than gmres, which factorises once per
increment and otherwise needs a few GMRES iterations on the reused factors.  The fitted lines
cross near 7·10⁵ DOFs (the last two sizes alone: 7·10⁵ too): an extrapolation, not a
measurement.

Measured with ``--quick`` (2026-12-16, 2 shared cores, CPU time, load average 1.25–1.36, 12 s in all):

| m | free DOFs | gmres: solver | total | LU | GMRES its / rhs | AMG-PCG: solver | total | setups | setup ms | CG its / rhs | fallbacks | AMG / gmres | Newton its gmres | Newton its AMG | max Δu / max u | load |
|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|
| 10 | 1089 | 4.5 | 11.6 | 4 | 2.7 | 30.5 | 39.9 | 1 | 14 | 24.6 | 0 | 6.76 | [5, 4, 4] | [5, 4, 4] | 1e-12 | 1.25 |
| 18 | 3401 | 21.4 | 45.4 | 4 | 2.7 | 82.5 | 109.8 | 1 | 46 | 25.4 | 0 | 3.85 | [5, 4, 4] | [5, 4, 4] | 4e-13 | 1.31 |
| 32 | 10527 | 98.8 | 164.8 | 4 | 2.6 | 235.1 | 301.0 | 1 | 99 | 25.2 | 0 | 2.38 | [5, 4, 4] | [5, 4, 4] | 2e-12 | 1.36 |

Fitted exponents 1089–10527 DOFs: solver gmres 1.36, AMG-PCG 0.90; whole iteration gmres 1.17,
AMG-PCG 0.89 — below 10⁴ AMG-PCG scales linearly, above it (the full run) it does not.  Same
Newton iterations, one AMG setup per path, no fallback.  An earlier --quick run of the same
code (minutes before, load 1.0–1.3): AMG / gmres 4.54, 3.35, 1.86.
"""

from __future__ import annotations

import argparse
import logging
import os
import sys
import time

# one BLAS thread, as in bench_origami_scale.py (a second thread on the 2 shared cores waits
# for its time slice)
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import scipy.sparse.linalg as spla  # noqa: E402

try:
    import pyamg  # noqa: E402
except ImportError:
    pyamg = None

from lasmp.origami import mgdcm, patterns  # noqa: E402
from lasmp.origami.linear import SingularTangent  # noqa: E402
from lasmp.origami.mgdcm import follow_path  # noqa: E402

MIURA = (10, 18, 32, 56, 100)  # m = n cells: 1089, 3401, 10527, 31863, 100899 free DOFs
QUICK = MIURA[:3]  # up to ~10⁴ DOFs


def rigid_body_modes(nodes, free, u_free):
    """The 6 rigid-body modes (columns: x, y, z translations, rotations about z, x, y) of the
    nodes displaced by ``u_free``, restricted to the free DOFs: shape (free.size, 6)."""
    u = np.zeros(nodes.size)
    u[free] = u_free
    x = nodes + u.reshape(-1, 3)
    x = x - x.mean(axis=0)
    B = np.zeros((nodes.size, 6))
    for axis in range(3):
        B[axis::3, axis] = 1.0
    B[0::3, 3], B[1::3, 3] = -x[:, 1], x[:, 0]  # about z
    B[1::3, 4], B[2::3, 4] = -x[:, 2], x[:, 1]  # about x
    B[0::3, 5], B[2::3, 5] = x[:, 2], -x[:, 0]  # about y
    return B[free]


class AMGSolver:
    """CG preconditioned by a reused smoothed-aggregation AMG hierarchy (module docstring).

    The interface of :mod:`lasmp.origami.linear`'s solvers (``name``, ``solve(K, rhs)``, the
    counters ``factorizations``, ``solves``, ``krylov_iterations``), plus ``u``: the free
    displacements of the state whose tangent is solved next, set by :class:`_Increments`
    below (the rigid-body modes of a setup need the current coordinates).

    Attributes
    ----------
    setups, fallbacks : int
        AMG hierarchies built; solves done by ``splu`` after CG failed twice.
    setup_time : float
        CPU seconds of the setups.
    """

    name = "amg"

    def __init__(self, model, rtol=1e-10, rebuild_factor=1.5, maxiter=200):
        self.nodes, self.free = model.structure.nodes, model.free
        self.rtol, self.rebuild_factor, self.maxiter = rtol, rebuild_factor, maxiter
        self.u = np.zeros(self.free.size)
        self.preconditioner = None
        self.base_iterations = None  # CG iterations of the first solve after the last setup
        self.x_previous = None
        self.factorizations = self.solves = self.krylov_iterations = 0
        self.setups = self.fallbacks = 0
        self.setup_time = 0.0

    def _setup(self, K):
        t = time.process_time()
        B = rigid_body_modes(self.nodes, self.free, self.u)
        hierarchy = pyamg.smoothed_aggregation_solver(K, B=B, max_coarse=300, coarse_solver="splu")
        self.preconditioner = hierarchy.aspreconditioner(cycle="V")
        self.preconditioner(np.ones(K.shape[0]))  # the coarse LU is factorised on first use
        self.base_iterations = None
        self.setups += 1
        self.setup_time += time.process_time() - t

    def _cg(self, K, b, x0):
        count = [0]

        def counter(_):
            count[0] += 1

        x, info = spla.cg(K, b, x0=x0, M=self.preconditioner, rtol=self.rtol, atol=0.0, maxiter=self.maxiter,
                          callback=counter)
        return x, count[0], info == 0 and bool(np.all(np.isfinite(x)))

    def solve(self, K, rhs):
        """K⁻¹ rhs; ``rhs`` of shape (n,) or (n, k).  Raises :class:`SingularTangent`."""
        self.solves += 1
        rhs = np.asarray(rhs, dtype=float)
        columns = rhs.reshape(rhs.shape[0], -1)
        K = K.tocsr()
        if self.preconditioner is None:
            self._setup(K)
        out = np.empty_like(columns)
        most = 0
        for j in range(columns.shape[1]):
            x0 = self.x_previous if j == 0 else None
            x, its, ok = self._cg(K, columns[:, j], x0)
            if not ok:  # rebuild on this tangent and retry once, then a fresh LU
                self._setup(K)
                x, more, ok = self._cg(K, columns[:, j], None)
                its += more
                if not ok:
                    self.fallbacks += 1
                    self.factorizations += 1
                    try:
                        x = spla.splu(K.tocsc()).solve(columns[:, j])
                    except RuntimeError as err:
                        raise SingularTangent(str(err)) from None
            out[:, j] = x
            self.krylov_iterations += its
            most = max(most, its)
        if self.base_iterations is None:
            self.base_iterations = most
        elif most > self.rebuild_factor * self.base_iterations:
            self.preconditioner = None  # rebuilt at the next solve
        self.x_previous = out[:, 0].copy()
        return out.reshape(rhs.shape)


class _Increments(mgdcm._Increments):
    """mgdcm's Newton driver with the AMG solver (for ``linear_solver="amg"``, which
    follow_path would refuse: it is given "gmres" and the solver replaced here), the CPU time
    of the solver's ``solve`` accumulated in ``solve_time``, and the state's u passed on to
    the AMG solver before its tangent is solved."""

    use_amg = False
    last = None  # the instance of the latest path

    def __init__(self, model, *args, **kwargs):
        super().__init__(model, *args, **kwargs)
        if self.use_amg:
            self.solver = AMGSolver(model)
        self.solve_time = 0.0
        type(self).last = self

    def residual_state(self, u, lam, reference):
        if isinstance(self.solver, AMGSolver):
            self.solver.u = np.array(u)
        return super().residual_state(u, lam, reference)

    def solve(self, st, R):
        t = time.process_time()
        try:
            return super().solve(st, R)
        finally:
            self.solve_time += time.process_time() - t


def run_path(m, solver, increments):
    """The first ``increments`` of the loading path of an m × m Miura sheet with ``solver``
    ("gmres" or "amg"): the path, the solver (its counters) and the CPU ms per iteration."""
    problem = patterns.miura(m, m)
    model = problem.model()
    saved = mgdcm._Increments
    _Increments.use_amg = solver == "amg"
    mgdcm._Increments = _Increments  # follow_path builds its driver from the module's name
    try:
        t = time.process_time()
        path = follow_path(model, target=1.0, max_increments=increments, linear_solver="gmres",
                           **problem.solver_options)
        cpu = time.process_time() - t
    finally:
        mgdcm._Increments = saved
    steps = _Increments.last
    s = steps.solver
    return {"path": path, "solver": s, "dofs": model.free.size, "its": s.solves,
            "solver_ms": 1e3 * steps.solve_time / s.solves, "total_ms": 1e3 * cpu / s.solves}


def fit(dofs, ms):
    """Least-squares slope of log ms on log DOFs."""
    return float(np.polyfit(np.log(dofs), np.log(ms), 1)[0]) if len(dofs) >= 2 else float("nan")


def bench(sizes, increments):
    run_path(4, "gmres", 1), run_path(4, "amg", 1)  # warm-up
    print(f"CPU ms per Newton iteration along the first {increments} increments of the Miura loading path "
          "(solver = the tangent solves; total = the whole iteration)\n")
    print("| m | free DOFs | gmres: solver | total | LU | GMRES its / rhs | AMG-PCG: solver | total | setups | "
          "setup ms | CG its / rhs | fallbacks | AMG / gmres | Newton its gmres | Newton its AMG | "
          "max Δu / max u | load |")
    print("|" + "---|" * 17)
    rows = []
    for m in sizes:
        g, a = run_path(m, "gmres", increments), run_path(m, "amg", increments)
        pg, pa = g["path"], a["path"]
        same = pg.u.shape == pa.u.shape
        dev = float(np.abs(pg.u - pa.u).max() / max(np.abs(pg.u).max(), 1e-300)) if same else float("nan")
        sg, sa = g["solver"], a["solver"]
        print(f"| {m} | {g['dofs']} | {g['solver_ms']:.1f} | {g['total_ms']:.1f} | {sg.factorizations} | "
              f"{sg.krylov_iterations / sg.solves / 2:.1f} | {a['solver_ms']:.1f} | {a['total_ms']:.1f} | "
              f"{sa.setups} | {1e3 * sa.setup_time / max(sa.setups, 1):.0f} | "
              f"{sa.krylov_iterations / sa.solves / 2:.1f} | {sa.fallbacks} | {a['solver_ms'] / g['solver_ms']:.2f} | "
              f"{pg.iterations[1:].tolist()} | {pa.iterations[1:].tolist()} | {dev:.0e} | "
              f"{os.getloadavg()[0]:.2f} |", flush=True)
        rows.append((g["dofs"], g["solver_ms"], a["solver_ms"], g["total_ms"], a["total_ms"]))
    dofs, gs, ams, gt, at = (np.array(c, float) for c in zip(*rows))
    print(f"\nFitted log–log exponent, {int(dofs.min())}–{int(dofs.max())} DOFs (1 = linear): solver gmres "
          f"{fit(dofs, gs):.2f}, AMG-PCG {fit(dofs, ams):.2f}; whole iteration gmres {fit(dofs, gt):.2f}, "
          f"AMG-PCG {fit(dofs, at):.2f}")
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help=f"Miura sizes {QUICK} only (up to ~10⁴ DOFs)")
    parser.add_argument("--sizes", help="m of the m × m Miura sheets, comma-separated (default: "
                        f"{','.join(map(str, MIURA))})")
    parser.add_argument("--increments", type=int, default=3, help="increments of each path")
    args = parser.parse_args()
    if pyamg is None:
        print("bench_origami_amg.py: pyamg is not installed; pip install pyamg (not a dependency of lasmp) "
              "to run this benchmark", file=sys.stderr)
        return 0
    logging.getLogger(mgdcm.__name__).setLevel(logging.ERROR)  # "3 increments done, … not reached the target"
    sizes = tuple(map(int, args.sizes.split(","))) if args.sizes else (QUICK if args.quick else MIURA)
    print(f"pyamg {pyamg.__version__}; load average at start: {os.getloadavg()[0]:.2f} (2 cores shared with "
          "other jobs)\n")
    bench(sizes, args.increments)
    return 0


if __name__ == "__main__":
    sys.exit(main())
