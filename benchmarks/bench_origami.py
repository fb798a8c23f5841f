"""Speed of the origami solver (run by hand: ``.venv/bin/python benchmarks/bench_origami.py``).

1. Whole shape-memory cycles of the thesis's patterns (wall time, best of a few
   repeats after a warm-up) with their increments and Newton iterations, against
   the targets of issue 3 (Kresling and BeelzeN cycles under 0.5 s).
2. Cost of one Newton iteration (assemble + factorise + solve for the two MGDCM
   right-hand sides) against the number of free DOFs for Kresling towers of 4 to
   200 rings, with the fitted log-log slope (1 = linear).  Side by side, in the
   same run, the baselines the design avoids: assembling through a fresh COO →
   CSC conversion each iteration (instead of the precomputed pattern) and a dense
   LU factorisation (scipy.linalg.lu_factor, up to ~2000 DOFs).

3. The light-programmed cycle (issue 14) beside today's, in the same run: the Kresling
   cycle with folds and bars light-reactive and the panel-intersection check at every
   state, against the folds-only cycle without the check (the cycle before issue 14), with
   the target of under 2× its time; and the cost of the check alone per state.

Options: ``--quick`` (fewer sizes and repeats).
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import scipy.linalg
import scipy.sparse as sp
from scipy.sparse.linalg import splu

from lasmp.origami import patterns, shape_memory_cycle
from lasmp.origami.assembly import Model


def best_time(fun, repeats, clock=time.perf_counter):
    """Best of ``repeats`` calls after a warm-up, on ``clock`` (wall or CPU time)."""
    fun()  # warm-up
    times = []
    for _ in range(repeats):
        t = clock()
        fun()
        times.append(clock() - t)
    return min(times)


def cpu_time(fun, repeats):
    """CPU time of this process (all threads): less sensitive than wall time to
    other jobs sharing the cores."""
    return best_time(fun, repeats, time.process_time)


def bench_cycles(repeats):
    print("## Whole shape-memory cycles (best of", repeats, "after a warm-up)\n")
    print(f"| {'pattern':<10} | {'free DOFs':>9} | {'wall time [s]':>13} | {'CPU time [s]':>12} | {'increments':>10} | "
          f"{'Newton its':>10} | {'ms / iteration':>14} | {'target [s]':>10} | status |")
    print("|" + "|".join("-" * w for w in (12, 11, 15, 14, 12, 12, 16, 12, 8)) + "|")
    for name, target in (("bird", None), ("beelze", None), ("beelze_n", 0.5), ("kresling", 0.5)):
        problem = getattr(patterns, name)()
        result = shape_memory_cycle(problem)
        wall = best_time(lambda: shape_memory_cycle(problem), repeats)
        cpu = cpu_time(lambda: shape_memory_cycle(problem), repeats)
        n_free = problem.structure.free_dofs.size
        print(f"| {name:<10} | {n_free:>9} | {wall:>13.3f} | {cpu:>12.3f} | {result.n_increments:>10} | "
              f"{result.n_iterations:>10} | {1e3 * wall / result.n_iterations:>14.2f} | "
              f"{'' if target is None else target:>10} | {result.status:>6} |")
    print()


def coo_assembly(model: Model, stiffnesses):
    """Baseline: the same element matrices (one per family) assembled by COO → CSC every time."""
    blocks = list(zip(model._family_dofs, stiffnesses))
    rows = np.concatenate([np.repeat(d, d.shape[1], axis=1).ravel() for d, _ in blocks])
    cols = np.concatenate([np.tile(d, (1, d.shape[1])).ravel() for d, _ in blocks])
    vals = np.concatenate([k.ravel() for _, k in blocks])
    red = model._reduced
    keep = (red[rows] >= 0) & (red[cols] >= 0)
    n = model.free.size
    return sp.coo_matrix((vals[keep], (red[rows][keep], red[cols][keep])), shape=(n, n)).tocsc()


def bench_iteration(layer_counts, repeats):
    print("## One Newton iteration against size (Kresling towers, 12 nodes per ring)\n")
    print(f"| {'rings':>5} | {'free DOFs':>9} | {'assemble [ms]':>13} | {'COO baseline [ms]':>17} | "
          f"{'splu [ms]':>9} | {'dense LU [ms]':>13} | {'solve x2 [ms]':>13} | {'iteration [ms]':>14} | "
          f"{'iteration CPU [ms]':>18} |")
    print("|" + "|".join("-" * w for w in (7, 11, 15, 19, 11, 15, 15, 16, 20)) + "|")
    rng = np.random.default_rng(0)
    sizes, costs, cpus = [], [], []
    for layers in layer_counts:
        problem = patterns.kresling(layers=layers)
        model = problem.model()
        u = np.zeros(model.n_dofs)
        u[model.free] = 1e-4 * rng.normal(size=model.free.size)  # a generic, deformed state
        reference = model.hinge_angles(u)
        t_assemble = best_time(lambda: model.state(u, 0.5, reference), repeats)
        st = model.state(u, 0.5, reference)
        x = model.coordinates(u)
        ks = [fam.evaluate(x[fam.connectivity], reference[model.angle_slice(fam.name)] if fam.has_angles else None)
              .stiffness for fam in model.families]
        K_coo = coo_assembly(model, ks)
        assert abs(K_coo - st.tangent).max() <= 1e-9 * abs(st.tangent).max()
        # baseline: element evaluation as in state() plus COO → CSC conversion
        t_coo = t_assemble + best_time(lambda: coo_assembly(model, ks), repeats)
        t_lu = best_time(lambda: splu(st.tangent), repeats)
        n_free = model.free.size
        dense = st.tangent.toarray()
        t_dense = best_time(lambda: scipy.linalg.lu_factor(dense, check_finite=False), repeats) if n_free <= 2000 else np.nan
        lu = splu(st.tangent)
        rhs = np.column_stack([st.load, st.internal_force])
        t_solve = best_time(lambda: lu.solve(rhs), repeats)
        total = t_assemble + t_lu + t_solve

        def iteration():
            state = model.state(u, 0.5, reference)
            splu(state.tangent).solve(np.column_stack([state.load, state.internal_force]))

        cpu = cpu_time(iteration, repeats)
        sizes.append(n_free)
        costs.append(total)
        cpus.append(cpu)
        dense_text = f"{1e3 * t_dense:>13.2f}" if np.isfinite(t_dense) else f"{'–':>13}"
        print(f"| {layers:>5} | {n_free:>9} | {1e3 * t_assemble:>13.2f} | {1e3 * t_coo:>17.2f} | {1e3 * t_lu:>9.2f} | "
              f"{dense_text} | {1e3 * t_solve:>13.2f} | {1e3 * total:>14.2f} | {1e3 * cpu:>18.2f} |")
    sizes = np.array(sizes)
    big = sizes >= 500
    for label, values in (("wall", costs), ("CPU", cpus)):
        values = np.array(values)
        slope_all = np.polyfit(np.log(sizes), np.log(values), 1)[0]
        slope_big = np.polyfit(np.log(sizes[big]), np.log(values[big]), 1)[0] if big.sum() >= 2 else np.nan
        print(f"fitted log-log slope of the iteration cost ({label} time): {slope_all:.2f} over all sizes, "
              f"{slope_big:.2f} for >= 500 DOFs (1 = linear)")
    print()


def bench_light(repeats):
    print("## The light-programmed cycle beside today's (Kresling, same run)\n")
    from lasmp.origami.intersections import IntersectionCheck

    problem = patterns.kresling()
    cases = (
        ("folds only, no intersection check (before issue 14)", {"check_intersections": False}),
        ("folds only, intersection check", {}),
        ("folds + bars, intersection check", {"scene": {"light_reactive": ["folds", "bars"]}}),
        ("folds + bars, K* from the light, intersection check",
         {"scene": {"light_reactive": ["folds", "bars"]}, "light": {}}),
    )
    print(f"| {'cycle':<52} | {'wall time [s]':>13} | {'CPU time [s]':>12} | {'ratio (CPU)':>11} | "
          f"{'states':>6} | {'Newton its':>10} |")
    print("|" + "|".join("-" * w for w in (54, 15, 14, 13, 8, 12)) + "|")
    base = None
    for label, kwargs in cases:
        result = shape_memory_cycle(problem, **kwargs)
        wall = best_time(lambda: shape_memory_cycle(problem, **kwargs), repeats)
        cpu = cpu_time(lambda: shape_memory_cycle(problem, **kwargs), repeats)
        base = cpu if base is None else base
        print(f"| {label:<52} | {wall:>13.3f} | {cpu:>12.3f} | {cpu / base:>11.2f} | "
              f"{result.history.sizes['step']:>6} | {result.n_iterations:>10} |")
    result = shape_memory_cycle(problem)
    check = IntersectionCheck(problem.structure)
    x = problem.nodes[None] + result.history.displacement.values
    angles = result.history.fold_angle.values
    states = len(x)
    t = cpu_time(lambda: check.along(x, angles), repeats)
    print(f"\nintersection check alone: {1e3 * t / states:.3f} ms per state ({states} states, "
          f"{len(problem.triangles)} triangles); target: folds + bars with the check under 2x the first row\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="fewer sizes and repeats")
    args = parser.parse_args()
    repeats = 2 if args.quick else 5
    layers = (4, 16, 64, 200) if args.quick else (4, 8, 16, 32, 64, 128, 200)
    import os

    print(f"load average at start: {os.getloadavg()[0]:.2f} (2 cores shared with other jobs)\n")
    bench_cycles(repeats)
    bench_light(repeats)
    bench_iteration(layers, repeats)


if __name__ == "__main__":
    main()
