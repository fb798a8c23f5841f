"""Cost of each effect: one temporary-radius sweep per scene option value.

Run by hand:  .venv/bin/python benchmarks/bench_scene.py

Every row changes one option of the "general" scene and solves the same
10,000-point sweep (T × R̄i/Ri, cylinder and ball, rtol = 1e-10), reporting the
minimum wall time of 5 runs, µs per point, and the integrand evaluations per
point.  The machine is shared: treat the figures as noisy.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

from lasmp.inflation import temporary_radius_result
from lasmp.params.inflation import RBAR_RATIO
from lasmp.scene import Scene

VARIANTS = [
    ("general (central, beer_lambert, closed_form)", {}),
    ("light_source: none", {"light_source": "none"}),
    ("attenuation: none", {"attenuation": "none"}),
    ("photochemistry: kinetics (default schedule)", {"photochemistry": "kinetics"}),
    ("photochemistry: kinetics (formation + cleavage)", {"photochemistry": "kinetics"}),
    ("photochemistry: saturated (simple)", {"photochemistry": "saturated"}),
    ("photochemistry: uniform (alpha0 = 0.5)", {"photochemistry": "uniform"}),
    ("photochemistry: none", {"photochemistry": "none"}),
]
CLEAVAGE = {"B": 1e-5, "schedule": [{"duration": 600.0}, {"duration": 300.0, "regime": "cleavage"}]}


def best_time(fn, repeats=5):
    fn()  # warm-up
    best = np.inf
    out = None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return out, best


def main():
    argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter).parse_args()
    print(__doc__.split("\n\n")[0])
    print(f"machine load (1 min): {os.getloadavg()[0]:.2f}\n")
    print(f"{'scene':50} {'geometry':9} {'sweep s':>8} {'µs/pt':>7} {'neval/pt':>9} {'status≠0':>8}")
    for geometry in ("cylinder", "ball"):
        T = np.logspace(0, 4, 100)[:, None]
        Rbar_i = 0.03 * np.linspace(1.2, 1.5 * RBAR_RATIO[geometry], 100)[None, :]
        for label, options in VARIANTS:
            extra = CLEAVAGE if "cleavage" in label else {}
            scene = Scene(options)
            res, t = best_time(lambda: temporary_radius_result(geometry, scene=scene, T=T, Rbar_i=Rbar_i, **extra))
            print(f"{label:50} {geometry:9} {t:8.3f} {1e6 * t / res.x.size:7.1f} {res.neval.mean():9.0f} "
                  f"{int(np.sum(res.status != 0)):8d}")
    # the quadrature choice is not a scene option but is the other cost knob
    print()
    print(f"{'quadrature (general scene)':50} {'geometry':9} {'sweep s':>8} {'µs/pt':>7} {'neval/pt':>9} {'status≠0':>8}")
    for geometry in ("cylinder", "ball"):
        T = np.logspace(0, 4, 10)[:, None]
        Rbar_i = 0.03 * np.linspace(1.2, 1.5 * RBAR_RATIO[geometry], 10)[None, :]
        for quadrature in ("gauss_legendre", "tanhsinh"):
            res, t = best_time(lambda: temporary_radius_result(geometry, quadrature=quadrature, T=T, Rbar_i=Rbar_i),
                               repeats=3)
            print(f"{quadrature + ' (100 points)':50} {geometry:9} {t:8.3f} {1e6 * t / res.x.size:7.1f} "
                  f"{res.neval.mean():9.0f} {int(np.sum(res.status != 0)):8d}")


if __name__ == "__main__":
    main()
