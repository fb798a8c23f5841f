"""What each digit costs, as a table (run by hand: ``.venv/bin/python benchmarks/bench_accuracy.py``).

For every problem of the work-precision study (lasmp.accuracy) and every method:
the cheapest measured time (minimum over repeats after a warm-up) at which the
error against the reference (of ri, then of ri − Ri, for the inflation) is at
most 1e-6 and 1e-10, and the ratio to the
baseline of the same run — the naive quad + brentq loop for the inflation, MGDCM
for the origami.  "—" means no tolerance of the sweep reached that error.

Options: ``--store results/accuracy.h5`` reads the study the pipeline wrote
(``snakemake --cores 2 accuracy``) instead of measuring; ``--problems`` picks
problems; ``--repeats`` overrides the repeats.
"""

from __future__ import annotations

import argparse

import numpy as np

from lasmp import accuracy
from lasmp.store import open_store

TARGETS = (1e-6, 1e-10)
BASELINE = {"inflation": "quad", "origami": "mgdcm"}


def cheapest(one, method, target, error):
    """(time, tolerance) of the cheapest converged point with ``error`` ≤ target, or None."""
    m = one.sel({"method": method})
    ok = (m["status"].values == 0) & (m[error].values <= target)
    if not ok.any():
        return None
    i = np.flatnonzero(ok)[np.argmin(m["time"].values[ok])]
    return float(m["time"].values[i]), float(m["tolerance"].values[i])


def table(ds, error="error", solvers=("inflation", "origami")):
    head = f"| {'problem':<31} | {'method':<14} |" + "".join(
        f" {'time [ms] at err ≤ ' + format(t, 'g'):>22} | {'vs baseline':>11} |" for t in TARGETS)
    print(head)
    print("|" + "|".join("-" * (len(c) + 0) for c in head.split("|")[1:-1]) + "|")
    for problem in ds["problem"].values:
        one = ds.sel(problem=problem)
        solver = accuracy.PROBLEMS[str(problem)].solver
        if solver not in solvers:
            continue
        methods = [m for m in one["method"].values if (one.sel({"method": m})["status"] != accuracy.STATUS_NOT_MEASURED).any()]
        for method in methods:
            row = f"| {str(problem):<31} | {str(method):<14} |"
            for target in TARGETS:
                here, base = cheapest(one, method, target, error), cheapest(one, BASELINE[solver], target, error)
                if here is None:
                    row += f" {'—':>22} | {'':>11} |"
                    continue
                ratio = f"{here[0] / base[0]:.2f}×" if base is not None else "—"
                row += f" {1e3 * here[0]:>13.2f} (tol {here[1]:<5.0e}) | {ratio:>11} |"
            print(row)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--store", help="read this accuracy store instead of measuring")
    parser.add_argument("--problems", nargs="*", default=list(accuracy.PROBLEMS))
    parser.add_argument("--repeats", type=int)
    args = parser.parse_args()
    if args.store:
        ds = open_store(args.store)
    else:
        ds = accuracy.combine(accuracy.measure(p, repeats=args.repeats) for p in args.problems)
    print("## Work precision: cheapest time to reach an error (baseline: quad for inflation, mgdcm for origami)\n")
    print("Error of ri (inflation) and of the temporary shape (origami):\n")
    table(ds)
    print("\nError of the displacement ri − Ri (inflation):\n")
    table(ds, "error_displacement", ("inflation",))


if __name__ == "__main__":
    main()
