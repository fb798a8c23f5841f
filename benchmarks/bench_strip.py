"""The strip's temporary shape: the vectorised flexure solver against the naive quad + fsolve loop.

Run by hand:  .venv/bin/python benchmarks/bench_strip.py [--quick]

1. a 10,000-point sweep (T × σ0, 100 × 100 log-spaced, T ∈ [1, 1e6] s, σ0 ∈ [1, 1e6] 1/m,
   other parameters at the defaults; and the same at λ̄ = 3, μ2/μ1 = 100: strong curls)
   solved in one call at rtol = 1e-10 (best of 5 runs after an untimed one, lasmp.bench.time_call;
   nit = Newton iterations, neval = integrand nodes per point over all rules; bad = status ≠ 0:
   here −5, where α is nearly uniform and saturated and rounding limits the curvature);
2. the naive loop (lasmp.strip.naive: scipy.integrate.quad of both equations inside
   scipy.optimize.fsolve, one point at a time, α from the scene's effects at each node) timed
   on a subsample, per point: at the routines' default tolerances, and at rtol = 1e-10
   (quad's epsrel and fsolve's xtol) for equal accuracy;
3. every method's relative error of the curvature against the mpmath reference
   (lasmp.strip.reference) on a few points of the subsample.

Timings are wall-clock on a shared machine: the load is printed before and after.
"""

from __future__ import annotations

import os
import sys

import numpy as np

from lasmp.bench import time_call
from lasmp.strip import naive, reference, temporary_shape_result
from lasmp.strip.problem import set_up

QUICK = "--quick" in sys.argv
N_SIDE = 100  # 100 × 100 = 10,000 points
N_NAIVE = 8 if QUICK else 30
N_TIGHT = 4 if QUICK else 10
N_REF = 3 if QUICK else 6
BASE = dict(stretch=1.5, H=1e-3, I0=1000.0, A=2e-5, mu1=1e6, mu2=5e6)
CASES = {"defaults": {}, "λ̄=3, μ2/μ1=100": {"stretch": 3.0, "mu2": 1e8}}


def load() -> float:
    return round(os.getloadavg()[0], 2)


def main():
    print(__doc__.split("\n\n")[0])
    print(f"machine load (1 min): {load()}\n")
    T, sigma0 = np.broadcast_arrays(np.logspace(0, 6, N_SIDE)[:, None], np.logspace(0, 6, N_SIDE)[None, :])
    T, sigma0 = T.ravel(), sigma0.ravel()
    rows = []
    for case, change in CASES.items():
        p = {**BASE, **change}
        fast, t_fast = time_call(lambda: temporary_shape_result(T=T, sigma0=sigma0, rtol=1e-10, **p), repeats=5)
        sub = np.random.default_rng(1).choice(T.size, N_NAIVE, replace=False)
        prob = set_up({**p, "T": T[sub], "sigma0": sigma0[sub]})
        loose, t_loose = time_call(lambda: naive.solve(prob, None), repeats=1, warmup=0)
        tight_prob = set_up({**p, "T": T[sub[:N_TIGHT]], "sigma0": sigma0[sub[:N_TIGHT]]})
        tight, t_tight = time_call(lambda: naive.solve(tight_prob, 1e-10), repeats=1, warmup=0)
        errors = {"fast": [], "loose": [], "tight": []}
        for j, i in enumerate(sub[:N_REF]):
            q = {**p, "T": T[i], "sigma0": sigma0[i]}
            ref = float(reference.temporary_shape(guess=(float(fast.stretch_front[i]), float(fast.angle_per_length[i])),
                                                  dps=30, **q)[0])
            errors["fast"].append(abs(fast.curvature[i] / ref - 1))
            errors["loose"].append(abs(loose.curvature[j] / ref - 1))
            if j < N_TIGHT:
                errors["tight"].append(abs(tight.curvature[j] / ref - 1))
        us = 1e6 * t_fast / T.size
        rows.append((case, T.size, t_fast, us, 1e6 * t_loose / N_NAIVE, 1e6 * t_tight / N_TIGHT,
                     {k: max(v) for k, v in errors.items()}, int(np.sum(fast.status != 0)), fast.nit.mean(),
                     fast.neval.mean(), int(np.sum(loose.status != 0)), int(np.sum(tight.status != 0))))
    print("Temporary shape, 10,000-point sweep T x sigma0 in [1, 1e6]^2, rtol = 1e-10 (solver) vs naive quad + fsolve "
          "per point (default tolerances; rtol = 1e-10)")
    print(f"{'case':17} {'points':>6} {'sweep s':>8} {'µs/pt':>7} {'naive µs/pt':>12} {'speed-up':>9} "
          f"{'tight µs/pt':>12} {'speed-up':>9} {'max rel err':>12} {'naive err':>10} {'tight err':>10} "
          f"{'bad':>4} {'nit':>4} {'neval':>6} {'naive bad':>9}")
    for r in rows:
        e = r[6]
        print(f"{r[0]:17} {r[1]:6d} {r[2]:8.3f} {r[3]:7.1f} {r[4]:12.0f} {r[4] / r[3]:8.0f}x {r[5]:12.0f} "
              f"{r[5] / r[3]:8.0f}x {e['fast']:12.1e} {e['loose']:10.1e} {e['tight']:10.1e} {r[7]:4d} {r[8]:4.1f} "
              f"{r[9]:6.0f} {r[10] + r[11]:9d}")
    print(f"(naive timed on {N_NAIVE} points of the sweep at default tolerances and {N_TIGHT} at rtol = 1e-10; errors "
          f"of the curvature against mpmath on {N_REF} of them; machine load (1 min) now: {load()})")


if __name__ == "__main__":
    main()
