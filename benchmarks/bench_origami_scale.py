"""Origami models up to ~10⁵ DOFs (issue 13), run by hand:
``PYTHONPATH=src .venv/bin/python benchmarks/bench_origami_scale.py [--quick]``.

Side by side in the same run, today's path (a fresh ``splu`` of every tangent, SuperLU's
default COLAMD ordering) and the large-model path (GMRES preconditioned by a reused LU
with the MMD(Kᵀ+K) ordering, :mod:`lasmp.origami.linear`):

1. The parts of one Newton iteration per size, for Kresling towers (12 nodes per ring) and
   Miura sheets (m × m cells) from ~10³ to ~10⁵ free DOFs: element evaluation, sparse
   assembly (:meth:`Model.element_values`, :meth:`Model.assemble`), the factorisation
   with either ordering and its fill, and two solves.
2. The cost of a Newton iteration along a real path (the first increments of the loading
   path from the stress-free state) with either solver, split into its parts (element
   evaluation, assembly, factorisations, solves, the rest) by wrapping the model's methods
   and ``linear.splu``: ms per iteration, factorisations per iteration, GMRES iterations
   per solve, and whether the two paths agree (same iterations; largest difference of u
   relative to max |u|).  The fitted log–log exponent (least squares) of the cost per
   iteration against the free DOFs from ~10³ to ~10⁵ (1 = linear).
3. Memory per DOF: the model's arrays, the temporaries of one state (tracemalloc peak),
   the LU factors (values and row indices of L and U), and the peak RSS of a fresh process
   that builds the model and solves two tangents with the gmres solver (Python, numpy and
   scipy themselves take ~100 MiB of it).
4. One whole shape-memory cycle of a large model with either solver (the splu baseline
   with ``linear.AUTO_THRESHOLD`` set to ∞, so that its re-equilibrations use splu too):
   a Miura sheet of ~2·10⁴ DOFs and a Kresling tower of 85 rings (3024 DOFs) — a tower's
   path grows with its rings (they snap one after another: 240 Newton iterations to load 30
   rings, 2310 for 200), so a cycle of a 2·10⁴-DOF tower takes hours here.

Times are CPU seconds of this process (``time.process_time``, all threads; less sensitive
than wall time to other jobs on the shared cores) unless marked wall; the parts best of
``repeats`` after a warm-up, the paths and the cycle one run each.

Measured (2026-12-16, 2 cores shared with other workers, load average 1.0–4.4 during the
run, 24 min in all), section 2: CPU ms per Newton iteration along the first 3 increments,
assembly = element evaluation + sparse assembly; peak RSS of a fresh process less the
107 MiB of the imports:

| model | free DOFs | splu: assembly | LU | solve | total | gmres: assembly | LU | solve | total | speed-up | peak RSS / DOF |
|---|---|---|---|---|---|---|---|---|---|---|---|
| kresling 30 | 1044 | 6.2 | 5.3 | 0.5 | 12.4 | 6.0 | 3.4 | 1.9 | 11.6 | 1.07 | 14.6 kB |
| kresling 85 | 3024 | 14.7 | 17.1 | 1.7 | 34.0 | 14.7 | 13.0 | 3.8 | 31.8 | 1.07 | 9.7 kB |
| kresling 280 | 10044 | 49.2 | 63.1 | 6.4 | 119.7 | 52.3 | 56.9 | 15.8 | 126.1 | 0.95 | 8.8 kB |
| kresling 850 | 30564 | 152.0 | 184.3 | 18.4 | 357.4 | 149.8 | 158.8 | 42.3 | 353.3 | 1.01 | 7.5 kB |
| kresling 2800 | 100764 | 584.8 | 610.4 | 60.8 | 1264.5 | 576.3 | 567.7 | 156.1 | 1308.5 | 0.97 | 7.0 kB |
| miura 10 | 1089 | 5.7 | 6.9 | 0.4 | 13.4 | 5.7 | 1.2 | 2.7 | 9.8 | 1.37 | 14.1 kB |
| miura 18 | 3401 | 18.0 | 35.3 | 2.0 | 56.0 | 18.1 | 6.0 | 9.3 | 33.9 | 1.65 | 10.0 kB |
| miura 32 | 10527 | 54.7 | 239.1 | 12.3 | 307.4 | 64.5 | 43.9 | 53.0 | 163.1 | 1.89 | 8.9 kB |
| miura 56 | 31863 | 173.8 | 1663.8 | 62.2 | 1903.6 | 184.4 | 233.7 | 217.9 | 641.4 | 2.97 | 9.4 kB |
| miura 100 | 100899 | 789.6 | 9814.6 | 271.5 | 10887.9 | 743.2 | 1395.0 | 755.9 | 2910.6 | 3.74 | 10.4 kB |

Fitted exponents of the total per iteration, 10³ to 10⁵ DOFs: Kresling splu 1.01, gmres
1.04; Miura splu 1.50, gmres 1.27, auto (splu below 2000 DOFs) 1.21; element evaluation +
assembly 1.00 (Kresling) and 1.07 (Miura).  A tower is a banded matrix (fill 3.8, constant),
so its LU is linear and cheap, and its tangent changes so much as the rings snap that GMRES
rarely helps (0.97 factorisations per iteration): gmres ≈ splu.  A sheet's LU grows like
n^1.6 (COLAMD, fill 5.5 → 27) or n^1.5 (MMD, fill 4 → 15); gmres factorises once per
increment (the first corrector after the predictor misfits the old factors: ‖b − K x0‖/‖b‖ ≈
0.65, and on a 32 × 32 sheet GMRES did not converge within 40 iterations from there), so the factorisation
still dominates at 10⁵ DOFs and the exponent stays at 1.27 — an ordering cannot fix that
for a 2D sheet (nested dissection is n^1.5 too); a linear cost would need a multigrid-like
preconditioner.  The paths agree to 8e-14 … 4e-11 of max |u| with the same iterations,
except two towers (280 rings: 124 against 123 iterations, 3e-10; 2800 rings: 177 against
170, 3e-6): a tower of identical rings is sensitive to round-off — splu with the MMD
ordering instead of COLAMD (only the round-off changes) gives the same extra iteration and
3e-10 at 280 rings.  The splu baseline at 10⁵ DOFs took 11 s per iteration (Miura), slow but
measured.  Memory: model arrays 1.8–2.1 kB per DOF, one state's temporaries 2.2 kB, LU
factors 1.8 (tower) to 6.0 kB (sheet, MMD; 10.4 kB with COLAMD) per DOF at 10⁵.  Whole
cycles (section 4): Miura 44 × 44 (19755 DOFs) 103 s splu, 43.6 s gmres, same 112
iterations, temporary shapes equal to 3e-16; Kresling 85 rings 37.1 s against 32.4 s, same
1109 iterations, 4e-14.
"""

from __future__ import annotations

import argparse
import math
import os
import resource
import subprocess
import sys
import time
import tracemalloc

# one BLAS thread: on the 2 shared cores a second OpenBLAS thread waits for its time slice,
# and a dot product of 10⁴ numbers then takes milliseconds (measured: the whole path 2x slower)
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402
from scipy.sparse.linalg import splu  # noqa: E402

from lasmp.origami import linear, patterns, shape_memory_cycle  # noqa: E402
from lasmp.origami.mgdcm import follow_path  # noqa: E402

from bench_origami import best_time  # noqa: E402  (benchmarks/ is the script's folder)

KRESLING = (30, 85, 280, 850, 2800)  # layers: 1044 … 100764 free DOFs
MIURA = (10, 18, 32, 56, 100)  # m = n cells: ~1.1e3 … ~1.0e5 free DOFs


def best(fun, repeats):
    """Best CPU time of ``repeats`` calls after a warm-up (s)."""
    return best_time(fun, repeats, time.process_time)


def problem_of(kind, size):
    return patterns.kresling(layers=size) if kind == "kresling" else patterns.miura(size, size)


def model_bytes(model):
    """Bytes of the numpy arrays a model holds (its pattern, and its families' data)."""
    seen, total = set(), 0

    def add(obj, depth):
        nonlocal total
        if isinstance(obj, np.ndarray):
            if id(obj) not in seen and obj.base is None:
                seen.add(id(obj))
                total += obj.nbytes
        elif depth < 3 and hasattr(obj, "__dict__"):
            for value in vars(obj).values():
                add(value, depth + 1)
        elif depth < 3 and isinstance(obj, (tuple, list)):
            for value in obj:
                add(value, depth + 1)

    add(model, 0)
    for fam in model.families:
        for name in ("connectivity", "rest_length", "length"):
            add(getattr(fam, name, None), 3)
        add(getattr(fam, "law", None), 1)
    return total


def factor_bytes(lu):
    return (lu.L.nnz + lu.U.nnz) * 12 + (lu.L.shape[0] + 1) * 8 * 2


def parts(kind, size, repeats, rng):
    """Section 1 and the memory of section 3 for one model."""
    problem = problem_of(kind, size)
    model = problem.model()
    u = np.zeros(model.n_dofs)
    u[model.free] = 1e-4 * rng.normal(size=model.free.size)  # a generic deformed state
    reference = model.hinge_angles(u)
    x = model.coordinates(u)
    t_elements = best(lambda: model.element_values(x, reference), repeats)
    values = model.element_values(x, reference)
    t_assembly = best(lambda: model.assemble(x, 0.5, values[0].copy(), *values[1:]), repeats)
    tracemalloc.start()
    st = model.state(u, 0.5, reference)
    state_peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    K = st.tangent
    rhs = np.column_stack([st.load, st.load - st.internal_force])
    row = {"kind": kind, "size": size, "dofs": K.shape[0], "nnz": K.nnz, "elements": t_elements,
           "assembly": t_assembly, "model_bytes": model_bytes(model), "state_peak": state_peak}
    lu_repeats = min(repeats, 3 if K.shape[0] < 30000 else 1)
    for label, options in (("colamd", {}), ("mmd", linear.PRECONDITIONER_LU)):
        row[f"lu_{label}"] = best(lambda: splu(K, **options), lu_repeats)
        lu = splu(K, **options)
        row[f"solve_{label}"] = best(lambda: lu.solve(rhs), repeats)
        row[f"fill_{label}"] = (lu.L.nnz + lu.U.nnz) / K.nnz
        row[f"factor_bytes_{label}"] = factor_bytes(lu)
        del lu
    row["rss"] = fresh_process_rss(kind, size)
    return problem, model, row


def rss_of_one_model(kind, size):
    """In this (fresh) process: build the model, solve two nearby tangents with the gmres
    solver (a factorisation, then GMRES on the reused factors); print the peak RSS (bytes).
    ``kind`` "none": only the imports (the baseline of a process)."""
    if kind == "none":
        return print(peak_rss())
    model = problem_of(kind, size).model()
    u = np.zeros(model.n_dofs)
    u[model.free] = 1e-4 * np.random.default_rng(0).normal(size=model.free.size)
    solver = linear.ReusedFactorizationSolver()
    for scale in (1.0, 1.01):
        st = model.state(scale * u, 0.5, model.hinge_angles(u))
        solver.solve(st.tangent, np.column_stack([st.load, st.load - st.internal_force]))
    print(peak_rss())


def peak_rss():
    """Peak resident memory of this process's address space (bytes): VmHWM of /proc/self/status.

    Not ``getrusage``'s ru_maxrss, which survives ``exec`` and so holds the RSS of the parent
    that spawned this process (measured: a process that only imports reported 276 MiB)."""
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) * 1024
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024


def fresh_process_rss(kind, size):
    """Peak RSS (bytes) of a fresh Python process holding and solving one model."""
    out = subprocess.run([sys.executable, __file__, "--rss", f"{kind}:{size}"], capture_output=True, text=True,
                         check=True)
    return int(out.stdout.split()[-1])


class _Timed:
    """CPU time (s) and calls accumulated by the wrapped callables of one path."""

    def __init__(self):
        self.time, self.calls = {}, {}

    def wrap(self, key, fun):
        def timed(*args, **kwargs):
            t = time.process_time()
            try:
                return fun(*args, **kwargs)
            finally:
                self.time[key] = self.time.get(key, 0.0) + time.process_time() - t
                self.calls[key] = self.calls.get(key, 0) + 1
        return timed


def timed_path(problem, model, increments, name):
    """The first ``increments`` of the loading path with the solver ``name``, its CPU time
    split into the parts of a Newton iteration: element evaluation and sparse assembly
    (wrapping the model's methods), the factorisations (wrapping ``linear.splu``, which
    both solvers call), the solves (``solve`` of the solver, less its factorisations:
    triangular solves and GMRES) and the rest (Newton's bookkeeping, the convergence test)."""
    clock = _Timed()
    saved = {"splu": linear.splu, "direct": linear.DirectSolver.solve,
             "reused": linear.ReusedFactorizationSolver.solve}
    model.element_values = clock.wrap("elements", model.element_values)  # instance attributes,
    model.assemble = clock.wrap("assembly", model.assemble)  # found by Model.state before the class's
    linear.splu = clock.wrap("lu", saved["splu"])
    linear.DirectSolver.solve = clock.wrap("solver", saved["direct"])
    linear.ReusedFactorizationSolver.solve = clock.wrap("solver", saved["reused"])
    try:
        t, w = time.process_time(), time.perf_counter()
        path = follow_path(model, target=1.0, max_increments=increments, linear_solver=name,
                           **problem.solver_options)
        cpu, wall = time.process_time() - t, time.perf_counter() - w
    finally:
        del model.element_values, model.assemble
        linear.splu = saved["splu"]
        linear.DirectSolver.solve, linear.ReusedFactorizationSolver.solve = saved["direct"], saved["reused"]
    its = clock.calls["solver"]  # one tangent solve per Newton iteration (predictors included)
    part = {key: clock.time.get(key, 0.0) for key in ("elements", "assembly", "lu", "solver")}
    ms = {"elements": part["elements"], "assembly": part["assembly"], "lu": part["lu"],
          "solve": part["solver"] - part["lu"],
          "other": cpu - part["elements"] - part["assembly"] - part["solver"], "total": cpu}
    return {"path": path, "its": its, "wall_ms": 1e3 * wall / its, **{k: 1e3 * v / its for k, v in ms.items()},
            "lu_per_it": path.factorizations / its, "krylov_per_solve": path.krylov_iterations / its / 2}


def along_path(problem, model, increments):
    """Section 2: the first ``increments`` of the loading path with either solver."""
    out = {name: timed_path(problem, model, increments, name) for name in ("splu", "gmres")}
    a, b = out["splu"]["path"], out["gmres"]["path"]
    out["same_iterations"] = a.u.shape == b.u.shape and np.array_equal(a.iterations, b.iterations)
    out["agree"] = float(np.abs(a.u - b.u).max() / max(np.abs(a.u).max(), 1e-300)) if a.u.shape == b.u.shape else np.nan
    return out


def fit(sizes, costs):
    sizes, costs = np.asarray(sizes, float), np.asarray(costs, float)
    keep = sizes >= 900
    return np.polyfit(np.log(sizes[keep]), np.log(costs[keep]), 1)[0] if keep.sum() >= 2 else np.nan


def bench_sizes(kinds, sizes, repeats, increments):
    rng = np.random.default_rng(0)
    rows = []
    print("## 1. The parts of one Newton iteration at a generic state (CPU ms, best of "
          f"{repeats}; load average {os.getloadavg()[0]:.2f})\n")
    print("| pattern | size | free DOFs | nnz(K) | elements | assembly | splu LU (COLAMD) | fill | solve ×2 | "
          "MMD LU | fill | solve ×2 | load |")
    print("|" + "---|" * 13)
    for kind in kinds:
        for size in sizes[kind]:
            problem, model, row = parts(kind, size, repeats, rng)
            print(f"| {kind} | {size} | {row['dofs']} | {row['nnz']} | {1e3 * row['elements']:.1f} | "
                  f"{1e3 * row['assembly']:.1f} | {1e3 * row['lu_colamd']:.1f} | {row['fill_colamd']:.1f} | "
                  f"{1e3 * row['solve_colamd']:.1f} | {1e3 * row['lu_mmd']:.1f} | {row['fill_mmd']:.1f} | "
                  f"{1e3 * row['solve_mmd']:.1f} | {os.getloadavg()[0]:.2f} |", flush=True)
            row["path"] = along_path(problem, model, increments)
            rows.append(row)
            del problem, model
    print(f"\n## 2. CPU ms per Newton iteration along the path (the first {increments} increments of the "
          "loading path), the baseline splu and gmres side by side\n")
    print("| pattern | free DOFs | solver | Newton its | elements | assembly | LU | solve | other | total | "
          "wall | LU per it | GMRES its per solve | speed-up | same path (max Δu / max u) |")
    print("|" + "---|" * 15)
    for r in rows:
        p = r["path"]
        for name in ("splu", "gmres"):
            t = p[name]
            tail = (f"{p['splu']['total'] / t['total']:.2f} | {'yes' if p['same_iterations'] else 'NO'} "
                    f"({p['agree']:.0e}) |" if name == "gmres" else " | |")
            print(f"| {r['kind']} {r['size']} | {r['dofs']} | {name} | {t['its']} | {t['elements']:.1f} | "
                  f"{t['assembly']:.1f} | {t['lu']:.1f} | {t['solve']:.1f} | {t['other']:.1f} | "
                  f"{t['total']:.1f} | {t['wall_ms']:.1f} | {t['lu_per_it']:.2f} | {t['krylov_per_solve']:.1f} | "
                  + tail)
    print("\nFitted log–log exponent (least squares of log cost on log DOFs; 1 = linear):\n")
    print("| pattern | DOFs | splu: total per it | gmres: total per it | auto (splu below "
          f"{linear.AUTO_THRESHOLD}) | elements + assembly per it | splu LU per it | gmres: LU + solve per it |")
    print("|" + "---|" * 8)
    auto = lambda r: r["path"]["splu" if r["dofs"] < linear.AUTO_THRESHOLD else "gmres"]["total"]  # noqa: E731
    for kind in kinds:
        mine = [r for r in rows if r["kind"] == kind]
        dofs = [r["dofs"] for r in mine]
        costs = (lambda r: r["path"]["splu"]["total"], lambda r: r["path"]["gmres"]["total"], auto,
                 lambda r: r["path"]["gmres"]["elements"] + r["path"]["gmres"]["assembly"],
                 lambda r: r["path"]["splu"]["lu"], lambda r: r["path"]["gmres"]["lu"] + r["path"]["gmres"]["solve"])
        print(f"| {kind} | {min(dofs)}–{max(dofs)} | " + " | ".join(f"{fit(dofs, [c(r) for r in mine]):.2f}"
                                                           for c in costs) + " |")
    print("\n## 3. Memory per free DOF (bytes)\n")
    print("| pattern | free DOFs | model arrays | state temporaries (tracemalloc peak) | LU factors COLAMD | "
          "LU factors MMD | peak RSS of a process holding and solving the model (gmres) | the same less "
          "the imports' |")
    print("|" + "---|" * 8)
    base = fresh_process_rss("none", 0)
    for r in rows:
        n = r["dofs"]
        print(f"| {r['kind']} {r['size']} | {n} | {r['model_bytes'] / n:.0f} | {r['state_peak'] / n:.0f} | "
              f"{r['factor_bytes_colamd'] / n:.0f} | {r['factor_bytes_mmd'] / n:.0f} | {r['rss'] / n:.0f} | "
              f"{(r['rss'] - base) / n:.0f} |")
    print(f"\n(a process that only imports numpy, scipy and lasmp: {base / 2**20:.0f} MiB)")
    print()
    return rows


def bench_cycle(kind, size):
    problem = problem_of(kind, size)
    n = problem.structure.free_dofs.size
    print(f"## 4. One whole shape-memory cycle: {kind} {size} ({n} free DOFs), load average "
          f"{os.getloadavg()[0]:.2f}\n")
    print("| solver | CPU [s] | wall [s] | increments | Newton its | ms / it | status |")
    print("|---|---|---|---|---|---|---|")
    results = {}
    threshold = linear.AUTO_THRESHOLD
    for name in ("splu", "gmres"):
        linear.AUTO_THRESHOLD = math.inf if name == "splu" else 0  # the re-equilibrations too
        try:
            cpu, wall = time.process_time(), time.perf_counter()
            result = shape_memory_cycle(problem, check_intersections=False, linear_solver=name)
            cpu, wall = time.process_time() - cpu, time.perf_counter() - wall
        finally:
            linear.AUTO_THRESHOLD = threshold
        results[name] = result
        print(f"| {name} | {cpu:.2f} | {wall:.2f} | {result.n_increments} | {result.n_iterations} | "
              f"{1e3 * cpu / result.n_iterations:.1f} | {result.status} |", flush=True)
    a, b = results["splu"], results["gmres"]
    if a.ok and b.ok:
        d = np.abs(a.nodes_temporary - b.nodes_temporary).max() / np.abs(a.nodes_temporary).max()
        print(f"\ntemporary shapes agree to {d:.1e} of the largest coordinate; Newton iterations "
              f"{a.n_iterations} (splu) and {b.n_iterations} (gmres)\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="sizes up to ~10⁴ DOFs, one repeat")
    parser.add_argument("--increments", type=int, default=3, help="increments of each path in section 2")
    parser.add_argument("--cycle", default="miura:44,kresling:85",
                        help="KIND:SIZE[,KIND:SIZE…] of the whole cycles (section 4), or none")
    parser.add_argument("--no-sizes", action="store_true", help="only the cycles")
    parser.add_argument("--rss", help=argparse.SUPPRESS)  # KIND:SIZE, internal: see fresh_process_rss
    args = parser.parse_args()
    if args.rss:
        kind, size = args.rss.split(":")
        return rss_of_one_model(kind, int(size))
    repeats = 1 if args.quick else 3
    sizes = {"kresling": KRESLING[:3] if args.quick else KRESLING, "miura": MIURA[:3] if args.quick else MIURA}
    print(f"load average at start: {os.getloadavg()[0]:.2f} (2 cores shared with other jobs); "
          f"AUTO_THRESHOLD = {linear.AUTO_THRESHOLD} free DOFs\n")
    if not args.no_sizes:
        bench_sizes(("kresling", "miura"), sizes, repeats, args.increments)
    for spec in ([] if args.cycle == "none" else args.cycle.split(",")):
        kind, size = spec.split(":")
        bench_cycle(kind, int(size))


if __name__ == "__main__":
    main()
