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
   path from the stress-free state) with either solver: ms per iteration, factorisations
   per iteration, GMRES iterations per solve, and whether the two paths agree (same
   iterations; largest difference of u relative to max |u|).  The fitted log–log exponent
   of the cost per iteration against the DOFs (1 = linear).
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
    solver (a factorisation, then GMRES on the reused factors); print the peak RSS (bytes)."""
    model = problem_of(kind, size).model()
    u = np.zeros(model.n_dofs)
    u[model.free] = 1e-4 * np.random.default_rng(0).normal(size=model.free.size)
    solver = linear.ReusedFactorizationSolver()
    for scale in (1.0, 1.01):
        st = model.state(scale * u, 0.5, model.hinge_angles(u))
        solver.solve(st.tangent, np.column_stack([st.load, st.load - st.internal_force]))
    print(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024)


def fresh_process_rss(kind, size):
    """Peak RSS (bytes) of a fresh Python process holding and solving one model."""
    out = subprocess.run([sys.executable, __file__, "--rss", f"{kind}:{size}"], capture_output=True, text=True,
                         check=True)
    return int(out.stdout.split()[-1])


def along_path(problem, model, increments):
    """Section 2: the first ``increments`` of the loading path with either solver."""
    out = {}
    for name in ("splu", "gmres"):
        t, w = time.process_time(), time.perf_counter()
        path = follow_path(model, target=1.0, max_increments=increments, linear_solver=name,
                           **problem.solver_options)
        cpu, wall = time.process_time() - t, time.perf_counter() - w
        its = int(path.iterations.sum())
        out[name] = {"path": path, "ms": 1e3 * cpu / its, "wall_ms": 1e3 * wall / its, "its": its,
                     "factorizations": path.factorizations, "krylov": path.krylov_iterations}
    a, b = out["splu"]["path"], out["gmres"]["path"]
    same = a.u.shape == b.u.shape and np.array_equal(a.iterations, b.iterations)
    out["agree"] = float(np.abs(a.u - b.u).max() / max(np.abs(a.u).max(), 1e-300)) if a.u.shape == b.u.shape else np.nan
    out["same_iterations"] = same
    return out


def fit(sizes, costs):
    sizes, costs = np.asarray(sizes, float), np.asarray(costs, float)
    keep = sizes >= 900
    return np.polyfit(np.log(sizes[keep]), np.log(costs[keep]), 1)[0] if keep.sum() >= 2 else np.nan


def bench_sizes(kinds, sizes, repeats, increments):
    rng = np.random.default_rng(0)
    rows = []
    print("## 1–2. One Newton iteration against size (CPU ms; load average "
          f"{os.getloadavg()[0]:.2f} at the start)\n")
    print("| pattern | size | free DOFs | elements | assembly | splu LU (COLAMD) | fill | solve ×2 | "
          "MMD LU | fill | solve ×2 | path: splu ms/it | path: gmres ms/it | speed-up | gmres: LU per it | "
          "GMRES its per solve | same path (Δu) | load |")
    print("|" + "---|" * 18)
    for kind in kinds:
        for size in sizes[kind]:
            problem, model, row = parts(kind, size, repeats, rng)
            path = along_path(problem, model, increments)
            row.update(path=path)
            rows.append(row)
            g = path["gmres"]
            print(f"| {kind} | {size} | {row['dofs']} | {1e3 * row['elements']:.1f} | {1e3 * row['assembly']:.1f} | "
                  f"{1e3 * row['lu_colamd']:.1f} | {row['fill_colamd']:.1f} | {1e3 * row['solve_colamd']:.1f} | "
                  f"{1e3 * row['lu_mmd']:.1f} | {row['fill_mmd']:.1f} | {1e3 * row['solve_mmd']:.1f} | "
                  f"{path['splu']['ms']:.1f} | {g['ms']:.1f} | {path['splu']['ms'] / g['ms']:.2f} | "
                  f"{g['factorizations'] / g['its']:.2f} | {g['krylov'] / max(g['its'], 1) / 2:.1f} | "
                  f"{'yes' if path['same_iterations'] else 'NO'} ({path['agree']:.0e}) | {os.getloadavg()[0]:.2f} |",
                  flush=True)
    print()
    for kind in kinds:
        mine = [r for r in rows if r["kind"] == kind]
        dofs = [r["dofs"] for r in mine]
        for label, cost in (("splu path", lambda r: r["path"]["splu"]["ms"]),
                            ("gmres path", lambda r: r["path"]["gmres"]["ms"]),
                            ("elements + assembly", lambda r: r["elements"] + r["assembly"]),
                            ("splu LU (COLAMD)", lambda r: r["lu_colamd"]), ("MMD LU", lambda r: r["lu_mmd"])):
            print(f"{kind}: fitted log–log exponent of {label} from {min(dofs)} to {max(dofs)} DOFs: "
                  f"{fit(dofs, [cost(r) for r in mine]):.2f}")
    print("\n## 3. Memory per free DOF (bytes)\n")
    print("| pattern | free DOFs | model arrays | state temporaries (tracemalloc peak) | LU factors COLAMD | "
          "LU factors MMD | peak RSS of a process holding and solving the model (gmres) |")
    print("|" + "---|" * 7)
    for r in rows:
        n = r["dofs"]
        print(f"| {r['kind']} {r['size']} | {n} | {r['model_bytes'] / n:.0f} | {r['state_peak'] / n:.0f} | "
              f"{r['factor_bytes_colamd'] / n:.0f} | {r['factor_bytes_mmd'] / n:.0f} | {r['rss'] / n:.0f} |")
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
