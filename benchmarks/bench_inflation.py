"""Temporary-radius solves: the vectorised solver against the naive quad + brentq loop.

Run by hand:  .venv/bin/python benchmarks/bench_inflation.py [--quick]

For each geometry:
1. a 10,000-point sweep (T × R̄i/Ri, the thesis's Figs 2.4–2.5 / 2.9–2.10, other
   parameters at the defaults; and the same at σ0 = 1e6 1/m, a thin boundary layer) solved in one call at rtol = 1e-10 (best of 5 runs)
   by the default solver (Gauss–Legendre on panels placed at the boundary layer, safeguarded
   Newton with analytic slopes; nfev = ΔP evaluations, neval = integrand nodes per point);
2. the naive loop (scipy.integrate.quad + scipy.optimize.brentq at their default
   tolerances, one point at a time) timed on a subsample (best of 3), per point;
3. both methods' relative error against the mpmath reference on a few points of
   the sweep;
4. the naive loop's silent failure once σ0 (Ro − Ri) ≳ 1e4: its ri − Ri against
   the reference's and the solver's;
5. the floor the host's elementary functions set: in the same 10,000-point sweeps (σ0 = 5000),
   how many elements each NumPy transcendental (exp, expm1, log, log1p, cbrt, arctanh, and the
   reciprocal for scale) is evaluated on per point, timed again on the very arguments it got
   (best of 5), and the µs a point they alone cost.  NumPy has SIMD float64 versions of these only
   with AVX-512; elsewhere each element is a call of the C library's scalar routine (9–27 ns on
   the AMD EPYC host), and this table shows what that leaves of the solve's time.  The functions
   are counted by wrapping ``numpy.<name>`` for the call (lasmp calls them so); ``**`` powers are
   not counted.

Timings are wall-clock on a shared machine: treat them as noisy (the minimum of
repeated runs is reported for the sweep).
"""

from __future__ import annotations

import time

import numpy as np

from lasmp import reference
from lasmp.bench import quick_option
from lasmp.inflation import temporary_radius_result
from lasmp.params.inflation import RBAR_RATIO, defaults

QUICK = quick_option(__doc__, __name__)
N_SIDE = 100  # 100 × 100 = 10,000 points
N_NAIVE = 10 if QUICK else 40
N_REF = 3 if QUICK else 8


def base(geometry):
    d = defaults(geometry)
    return {k: d[k] for k in ("Ri", "Ro", "mu1", "mu2", "sigma0", "A", "power", "T")}


def sweep(geometry):
    T = np.logspace(0, 4, N_SIDE)[:, None]
    Rbar_i = 0.03 * np.linspace(1.2, RBAR_RATIO[geometry] * 1.5, N_SIDE)[None, :]
    return T, Rbar_i


def timed(fn, repeats=1):
    best, out = np.inf, None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return out, best


def rel(a, b):
    return float(abs((a - b) / b))


#: the NumPy functions :func:`floor` counts (those the solve calls by name, lasmp.inflation and lasmp.light)
TRANSCENDENTALS = ("exp", "expm1", "log", "log1p", "cbrt", "arctanh", "reciprocal")


def floor(geometry):
    """(rows, µs a point of the solve): per function, (name, elements a point, ns an element, µs a point)."""
    p = base(geometry)
    T, Rbar_i = sweep(geometry)
    kw = {k: v for k, v in p.items() if k != "T"}
    seen = {name: [] for name in TRANSCENDENTALS}
    originals = {name: getattr(np, name) for name in TRANSCENDENTALS}

    def counted(name):
        def call(x, *args, **kwargs):
            seen[name].append(np.array(x, dtype=float, copy=True))  # the argument, to time the function on again
            return originals[name](x, *args, **kwargs)
        return call

    for name in TRANSCENDENTALS:
        setattr(np, name, counted(name))
    try:
        temporary_radius_result(geometry, rtol=1e-10, T=T, Rbar_i=Rbar_i, **kw)
    finally:
        for name in TRANSCENDENTALS:
            setattr(np, name, originals[name])
    _, t_solve = timed(lambda: temporary_radius_result(geometry, rtol=1e-10, T=T, Rbar_i=Rbar_i, **kw), repeats=5)
    points = T.size * Rbar_i.size
    rows = []
    with np.errstate(all="ignore"):
        for name in TRANSCENDENTALS:
            if not seen[name]:
                continue
            args = [a for a in seen[name] if a.size]
            size = sum(a.size for a in args)
            fn = originals[name]
            _, t = timed(lambda: [fn(a) for a in args], repeats=5)
            rows.append((name, size / points, 1e9 * t / size, 1e6 * t / points))
    return rows, 1e6 * t_solve / points


def main():
    print(__doc__.split("\n\n")[0])
    print(f"machine load (1 min): {np.round(__import__('os').getloadavg()[0], 2)}\n")
    rows = []
    for geometry, sigma0 in (("cylinder", 5000.0), ("ball", 5000.0), ("cylinder", 1e6), ("ball", 1e6)):
        p = base(geometry) | {"sigma0": sigma0}
        T, Rbar_i = sweep(geometry)
        _, warm = timed(lambda: temporary_radius_result(geometry, T=T[:5], Rbar_i=Rbar_i[:, :5], **{k: v for k, v in p.items() if k != "T"}))
        fast, t_fast = timed(lambda: temporary_radius_result(geometry, rtol=1e-10, T=T, Rbar_i=Rbar_i,
                                                              **{k: v for k, v in p.items() if k != "T"}), repeats=5)
        Tf, Rf = np.broadcast_arrays(T, Rbar_i)
        Tf, Rf = Tf.ravel(), Rf.ravel()
        rng = np.random.default_rng(1)
        sub = rng.choice(Tf.size, N_NAIVE, replace=False)
        pp = {k: v for k, v in p.items() if k != "T"}
        naive, t_naive = timed(lambda: temporary_radius_result(geometry, quadrature="quad", rtol=None, T=Tf[sub],
                                                               Rbar_i=Rf[sub], **pp), repeats=3)
        err_fast, err_naive = [], []
        for i in sub[:N_REF]:
            q = pp | {"T": Tf[i], "Rbar_i": Rf[i]}
            j = np.flatnonzero(sub == i)[0]
            ri, _ = reference.temporary_radius(geometry, guess=float(fast.displacement.ravel()[i]), **q)
            err_fast.append(rel(fast.x.ravel()[i], ri))
            err_naive.append(rel(naive.x[j], ri))
        us_fast = 1e6 * t_fast / Tf.size
        us_naive = 1e6 * t_naive / N_NAIVE
        rows.append((f"{geometry} σ0={sigma0:g}", Tf.size, t_fast, us_fast, us_naive, us_naive / us_fast, max(err_fast), max(err_naive),
                     int(np.sum(fast.status != 0)), fast.nfev.mean(), fast.neval.mean()))
    print("Temporary radius, 10,000-point sweep T ∈ [1, 1e4] s × R̄i/Ri, rtol = 1e-10 (solver) vs "
          "naive quad+brentq at default tolerances")
    print(f"{'case':18} {'points':>6} {'sweep s':>8} {'µs/pt':>7} {'naive µs/pt':>12} {'speed-up':>9} "
          f"{'max rel err':>12} {'naive err':>10} {'bad':>4} {'nfev':>5} {'neval':>6}")
    for r in rows:
        print(f"{r[0]:18} {r[1]:6d} {r[2]:8.3f} {r[3]:7.1f} {r[4]:12.0f} {r[5]:8.0f}× {r[6]:12.1e} {r[7]:10.1e} "
              f"{r[8]:4d} {r[9]:5.1f} {r[10]:6.0f}")
    print(f"(naive timed on {N_NAIVE} points of the sweep, errors against mpmath on {N_REF} of them; "
          f"machine load (1 min) now: {np.round(__import__('os').getloadavg()[0], 2)})\n")

    print("The elementary functions' share, 10,000-point sweep at σ0 = 5000, rtol = 1e-10 (each function timed again "
          "on the arguments it got)")
    print(f"{'case':9} {'function':>10} {'elements/pt':>12} {'ns/element':>11} {'µs/pt':>7}")
    for geometry in ("cylinder", "ball"):
        rows, us_solve = floor(geometry)
        for name, per_point, ns, us in rows:
            print(f"{geometry:9} {name:>10} {per_point:12.1f} {ns:11.1f} {us:7.2f}")
        total = sum(r[3] for r in rows)
        print(f"{geometry:9} {'together':>10} {'':12} {'':11} {total:7.2f}  of the solve's {us_solve:.2f} µs a point "
              f"({100 * total / us_solve:.0f} %); the rest {us_solve - total:.2f}")
    print(f"(machine load (1 min) now: {np.round(__import__('os').getloadavg()[0], 2)})\n")

    print("Silent failure of the naive loop at a thin boundary layer (cylinder, defaults otherwise)")
    print(f"{'sigma0 1/m':>10} {'σ0(Ro−Ri)':>10} {'ref ri−Ri m':>12} {'solver rel err':>15} {'status':>6} "
          f"{'naive ri−Ri m':>14} {'naive rel err':>14} {'naive status':>12}")
    p = base("cylinder")
    for sigma0 in (5e3, 1e5, 3e5, 1e6, 1e7):
        q = p | {"sigma0": sigma0, "Rbar_i": RBAR_RATIO["cylinder"] * p["Ri"]}
        fast = temporary_radius_result("cylinder", **q)
        naive = temporary_radius_result("cylinder", quadrature="quad", rtol=None, **q)
        _, disp = reference.temporary_radius("cylinder", guess=float(fast.displacement), **q)
        print(f"{sigma0:10.0e} {sigma0 * (p['Ro'] - p['Ri']):10.0e} {float(disp):12.5e} "
              f"{rel(fast.displacement, disp):15.1e} {int(fast.status):6d} {float(naive.displacement):14.5e} "
              f"{rel(naive.displacement, disp):14.1e} {int(naive.status):12d}")


if __name__ == "__main__":
    main()
