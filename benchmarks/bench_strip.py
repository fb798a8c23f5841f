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
   (lasmp.strip.reference) on a few points of the subsample;
4. the cycle: recovered_shape_result (temporary shape, then the cleaving light frozen in it and
   the recovered shape: two solves) on a 10,000-point sweep T × T_recovery (100 × 100
   log-spaced, T ∈ [1, 1e6] s, T_recovery ∈ [1, 1e5] s), beside temporary_shape_result on the
   same points in the same run, at rtol = 1e-10 — recovery through the lit face, through the
   other face, and after a two-stage programme from the two faces (stage 2: λ̄ = 1.3, 60 s
   through the back) — with the recovered curvature's relative error against the mpmath
   reference (lasmp.strip.reference.recovered_shape) on a few points.

Timings are wall-clock on a shared machine: the load is printed before and after.
"""

from __future__ import annotations

import os

import numpy as np

from lasmp.bench import quick_option, time_call
from lasmp.strip import naive, recovered_shape_result, reference, temporary_shape_result
from lasmp.strip.problem import set_up

QUICK = quick_option(__doc__, __name__)
N_SIDE = 100  # 100 × 100 = 10,000 points
N_NAIVE = 8 if QUICK else 30
N_TIGHT = 4 if QUICK else 10
N_REF = 3 if QUICK else 6
BASE = dict(stretch=1.5, H=1e-3, I0=1000.0, A=2e-5, mu1=1e6, mu2=5e6)
CASES = {"defaults": {}, "λ̄=3, μ2/μ1=100": {"stretch": 3.0, "mu2": 1e8}}
TWO = [{"face": "front"}, {"face": "back", "stretch": 1.3, "T": 60.0}]
CYCLES = {"front face": (None, "front"), "back face": (None, "back"), "two faces, front": (TWO, "front")}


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


def cycle():
    """Section 4: µs per point of the recovered shape beside the temporary shape's, and accuracy against mpmath."""
    T, T_rec = np.broadcast_arrays(np.logspace(0, 6, N_SIDE)[:, None], np.logspace(0, 5, N_SIDE)[None, :])
    T, T_rec = T.ravel(), T_rec.ravel()
    p = {**BASE, "sigma0": 5000.0}
    mech = {k: p[k] for k in ("H", "A", "mu1", "mu2", "sigma0")}
    rows = []
    for case, (program, face) in CYCLES.items():
        temp, t_temp = time_call(lambda: temporary_shape_result(T=T, rtol=1e-10, program=program, **p), repeats=3)
        rec, t_rec = time_call(lambda: recovered_shape_result(T=T, T_recovery=T_rec, face=face, rtol=1e-10,
                                                               program=program, **p), repeats=3)
        errors = []
        for i in np.random.default_rng(2).choice(T.size, N_REF, replace=False):
            stages = [{"stretch": s.get("stretch", p["stretch"]), "T": s.get("T", T[i]), "I0": p["I0"],
                       "face": s.get("face", "front")} for s in (program or [{}])]
            t = rec.temporary
            if t.curvature[i] == 0 or rec.curvature[i] == 0:
                continue
            t_ref = reference.programmed_shape(stages=stages, guess=(t.stretch_front[i], t.angle_per_length[i]),
                                               dps=30, **mech)
            r_ref = reference.recovered_shape(stages=stages, temporary=t_ref[2:], T_recovery=T_rec[i], B=p["A"],
                                              I0_recovery=p["I0"], sigma0_recovery=p["sigma0"], face=face,
                                              guess=(rec.stretch_front[i], rec.angle_per_length[i]), dps=30, **mech)
            errors.append(abs(rec.curvature[i] / float(r_ref[0]) - 1))
        rows.append((case, T.size, 1e6 * t_temp / T.size, 1e6 * t_rec / T.size, max(errors) if errors else np.nan,
                     len(errors), int(np.sum(rec.status != 0)), rec.nit.mean(), temp.nit.mean()))
    print("\nThe cycle, 10,000-point sweep T x T_recovery in [1, 1e6] x [1, 1e5], rtol = 1e-10: recovered_shape_result "
          "(both solves) beside temporary_shape_result in the same run")
    print(f"{'case':17} {'points':>6} {'temporary µs/pt':>16} {'recovered µs/pt':>16} {'ratio':>6} "
          f"{'max rel err (mpmath)':>21} {'bad':>4} {'nit rec':>8} {'nit temp':>8}")
    for r in rows:
        print(f"{r[0]:17} {r[1]:6d} {r[2]:16.1f} {r[3]:16.1f} {r[3] / r[2]:6.2f} {r[4]:13.1e} (of {r[5]}) {r[6]:4d} "
              f"{r[7]:8.1f} {r[8]:8.1f}")
    print(f"(best of 3 runs after an untimed one; machine load (1 min) now: {load()})")


if __name__ == "__main__":
    main()
    cycle()
