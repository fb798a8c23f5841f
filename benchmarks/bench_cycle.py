"""The shape-memory cycle's solves: recovery, the current light, the coupled extinction, against the temporary radius.

Run by hand:  .venv/bin/python benchmarks/bench_cycle.py [--quick]

Single-threaded BLAS, as the pipeline's jobs run (``threads: 1``): set below before numpy
loads (a multi-threaded BLAS on a shared 2-core machine stalls the time integrations' small
matrix products).  For each geometry, side by side in the same run (interleaved, best of 5):

1. µs per point of ``temporary_radius_result`` on the 10,000-point sweep T × R̄i/Ri of
   ``bench_inflation.py``, against ``recovered_radius_result`` in the temporary light (rtol = 1e-10)
   on the recovery sweep T_recovery × R̄i/Ri (T at its default, 600 s: 100 programmed bodies,
   whose temporary radius is solved once each) and on T_recovery = T × R̄i/Ri (10,000 bodies,
   each temporary solve paid) — a recovery includes its temporary solve; ratio: to the first row;
2. µs per point of the current light (``recovery_light: current``), of the coupled extinction
   (``attenuation: coupled``, programming) and of both, at rtol = 1e-6 and 1e-10, on smaller
   sweeps (points in the table; best of 2).
Timings are wall-clock on a shared machine (the load is printed): treat them as noisy.
"""

from __future__ import annotations

import os

for _name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_name, "1")

import time  # noqa: E402

import numpy as np  # noqa: E402

from lasmp.bench import quick_option  # noqa: E402
from lasmp.inflation import recovered_radius_result, temporary_radius_result  # noqa: E402
from lasmp.params.inflation import RBAR_RATIO  # noqa: E402

QUICK = quick_option(__doc__, __name__)
N_SIDE = 100  # 100 × 100 = 10,000 points
SMALL = (5, 4) if QUICK else (10, 10)  # the costlier solves' sweep
CURRENT = {"recovery_light": "current"}
COUPLED = {"attenuation": "coupled"}


def grid(geometry, n_time, n_radius):
    times = np.logspace(0, 4, n_time)[:, None]
    Rbar_i = 0.03 * np.linspace(1.2, RBAR_RATIO[geometry] * 1.5, n_radius)[None, :]
    return times, Rbar_i


def interleaved(fns, repeats):
    """Minimum wall time of each callable, run in turns (so a change of load hits all alike)."""
    best = [np.inf] * len(fns)
    outs = [fn() for fn in fns]  # warm-up
    for _ in range(repeats):
        for i, fn in enumerate(fns):
            t0 = time.perf_counter()
            outs[i] = fn()
            best[i] = min(best[i], time.perf_counter() - t0)
    return outs, best


def main():
    print(__doc__.split("\n\n")[0])
    print(f"machine load (1 min): {os.getloadavg()[0]:.2f}\n")
    print("1. Recovery in the temporary light against the temporary radius, 10,000 points, rtol = 1e-10")
    print(f"{'geometry':9} {'solve':46} {'bodies':>6} {'µs/pt':>7} {'ratio':>6} {'bad':>4} {'nfev':>5} {'neval':>6}")
    for geometry in ("cylinder", "ball"):
        times, Rbar_i = grid(geometry, N_SIDE, N_SIDE)
        cases = [  # (label, distinct programmed bodies, call)
            ("temporary_radius, T × R̄i/Ri", N_SIDE**2,
             lambda: temporary_radius_result(geometry, T=times, Rbar_i=Rbar_i)),
            # the recovery sweep: T at its default, so 100 bodies, each solved once (recovery.distinct_temporary)
            ("recovered_radius, T_recovery × R̄i/Ri", N_SIDE,
             lambda: recovered_radius_result(geometry, T_recovery=times, Rbar_i=Rbar_i)),
            # every point its own body: the temporary solve of each point is paid in full
            ("recovered_radius, T_recovery = T × R̄i/Ri", N_SIDE**2,
             lambda: recovered_radius_result(geometry, T_recovery=times, T=times, Rbar_i=Rbar_i)),
        ]
        outs, best = interleaved([call for _, _, call in cases], repeats=3 if QUICK else 5)
        n = times.size * Rbar_i.size
        for (label, bodies, _), res, t in zip(cases, outs, best):
            print(f"{geometry:9} {label:46} {bodies:6d} {1e6 * t / n:7.2f} {t / best[0]:6.2f} "
                  f"{int(np.sum(res.status != 0)):4d} {res.nfev.mean():5.2f} {res.neval.mean():6.0f}")
    print(f"(machine load now: {os.getloadavg()[0]:.2f})\n")

    print(f"2. The time-dependent solves, {SMALL[0] * SMALL[1]}-point sweeps (T or T_recovery × R̄i/Ri), best of 2")
    print(f"{'geometry':9} {'solve':34} {'rtol':>6} {'µs/pt':>10} {'bad':>4}")
    for geometry in ("cylinder", "ball"):
        times, Rbar_i = grid(geometry, *SMALL)
        n = times.size * Rbar_i.size
        cases = [
            ("recovery, temporary light", lambda rtol: recovered_radius_result(
                geometry, T_recovery=times, Rbar_i=Rbar_i, rtol=rtol)),
            ("recovery, current light", lambda rtol: recovered_radius_result(
                geometry, T_recovery=times, Rbar_i=Rbar_i, rtol=rtol, scene=CURRENT)),
            ("coupled extinction, programming", lambda rtol: temporary_radius_result(
                geometry, T=times, Rbar_i=Rbar_i, rtol=rtol, scene=COUPLED)),
            ("coupled, recovery in temporary light", lambda rtol: recovered_radius_result(
                geometry, T_recovery=times, Rbar_i=Rbar_i, rtol=rtol, scene=COUPLED)),
            ("coupled, recovery in current light", lambda rtol: recovered_radius_result(
                geometry, T_recovery=times, Rbar_i=Rbar_i, rtol=rtol, scene=COUPLED | CURRENT)),
        ]
        for label, solve in cases:
            for rtol in (1e-6, 1e-10):
                (res,), (t,) = interleaved([lambda: solve(rtol)], repeats=1 if QUICK else 2)
                print(f"{geometry:9} {label:34} {rtol:6.0e} {1e6 * t / n:10.0f} {int(np.sum(res.status != 0)):4d}")
    print(f"(machine load now: {os.getloadavg()[0]:.2f})")


if __name__ == "__main__":
    main()
