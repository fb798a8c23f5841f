"""The fast solvers against the mpmath references at random points of a wide box (run by hand, 10–40 minutes).

``.venv/bin/python benchmarks/audit_references.py [--points N] [--seed S] [--rtol R] [--only NAME ...]``

Not a timing: the accuracy contract over parameters drawn log-uniformly from a box wider than the tests'
corners (``BOXES``), for each solver and geometry:

* ``temporary`` — :func:`lasmp.inflation.temporary_radius_result` against :func:`lasmp.reference.temporary_radius`;
* ``program`` — 2–4 stages of programming against :func:`lasmp.reference.cycle.program_temporary_radius`;
* ``recovery`` — recovery in the temporary light against :func:`lasmp.reference.cycle.recovered_radius`;
* ``strip`` — :func:`lasmp.strip.temporary_shape_result` against :func:`lasmp.strip.reference.temporary_shape`.

A point is **bad** if the solver's status is 0 but its error estimate does not bound the reference's
difference, or its status is not 0 where the estimate says rtol is reachable (a −5 point, whose estimate
exceeds 10 rtol of the radius or curvature, is counted apart: the solver says it could not).  Counted apart
too: points whose relative error of ri − Ri (or κ) exceeds rtol while the estimate bounds it — a recovery
that returns the body to within ~rtol·ri of Ri has fewer relative digits of its displacement (the docstring
of ``recovered_radius_result``) — and points the reference refused (a ValueError, never a value).

Measured 2026-12-17 (the AMD EPYC host, 12 min): ``--points 40 --only temporary program`` and ``--points 40
--only recovery strip`` side by side — temporary radius 80 points, programs 80, strip 40: all fine; recovery
80: 78 fine and 2 near-total returns of the ball (ri − Ri = 2e-62 and 1e-160 m) above rtol within their
estimates. The session's own scripts before this one: temporary radius 580 points (rtol 1e-10 and 1e-6),
programs 80, recovery 240 (the reference refused 7 of the first 120 before 0f98f59, none of them since),
strip 120 (one −5 point of curvature 1e-9/H): nothing bad.
"""

from __future__ import annotations

import argparse
from collections import Counter

import numpy as np

from lasmp import reference
from lasmp.inflation import recovered_radius_result, temporary_radius_result
from lasmp.reference import cycle as reference_cycle
from lasmp.strip import reference as strip_reference
from lasmp.strip import temporary_shape_result

#: log-uniform ranges of the draws; σ0 is drawn as the optical thickness σ0 (Ro − Ri) or σ0 H
BOXES = {
    "inflation": dict(Ri=(1e-3, 1.0), Ro_ratio=(1.0001, 100), Rbar_ratio={"cylinder": (1.0001, 10), "ball": (1.0001, 5)},
                      mu1=(1e4, 1e8), mu2_ratio=(1e-6, 1e6), optical=(1e-3, 1e7), A=(1e-7, 1e-3), power=(1e-2, 1e4),
                      T=(1e-4, 1e8)),
    "recovery": dict(T_recovery=(1e-3, 1e6), B=(1e-7, 1e-3), optical=(1e-2, 1e5), power_recovery=(1e-2, 1e4)),
    "strip": dict(H=(1e-5, 1e-1), shorter=(0.3, 0.99), longer=(1.01, 5), I0=(1e-1, 1e5), optical=(1e-2, 1e3),
                  A=(1e-7, 1e-3), T=(1e-2, 1e6), mu1=(1e4, 1e8), mu2_ratio=(1e-4, 1e4)),
}


class Draw:
    """Log-uniform draws from a seeded generator."""

    def __init__(self, seed):
        self.rng = np.random.default_rng(seed)

    def __call__(self, bounds):
        lo, hi = bounds
        return float(np.exp(self.rng.uniform(np.log(lo), np.log(hi))))


def body(draw, geometry):
    """Inflation parameters of one point (SI)."""
    b = BOXES["inflation"]
    Ri = draw(b["Ri"])
    p = dict(Ri=Ri, Ro=Ri * draw(b["Ro_ratio"]), Rbar_i=Ri * draw(b["Rbar_ratio"][geometry]), mu1=draw(b["mu1"]))
    p.update(mu2=p["mu1"] * draw(b["mu2_ratio"]), sigma0=draw(b["optical"]) / (p["Ro"] - p["Ri"]), A=draw(b["A"]),
             power=draw(b["power"]), T=draw(b["T"]))
    return p


def temporary(draw, geometry, rtol):
    p = body(draw, geometry)
    fast = temporary_radius_result(geometry, rtol=rtol, **p)
    return fast, lambda: reference.temporary_radius(geometry, guess=float(fast.displacement), **p)[1]


def program(draw, geometry, rtol):
    p = body(draw, geometry)
    stages = [(p["Ri"] * draw(BOXES["inflation"]["Rbar_ratio"][geometry]), draw(BOXES["inflation"]["T"]))
              for _ in range(int(draw.rng.integers(2, 5)))]
    del p["Rbar_i"], p["T"]
    fast = temporary_radius_result(geometry, rtol=rtol, program=[{"Rbar_i": R, "T": T} for R, T in stages], **p)
    return fast, lambda: reference_cycle.program_temporary_radius(geometry, stages=stages,
                                                                  guess=float(fast.displacement), **p)[1]


def recovery(draw, geometry, rtol):
    p = body(draw, geometry)
    b = BOXES["recovery"]
    q = dict(T_recovery=draw(b["T_recovery"]), B=draw(b["B"]), sigma0_recovery=draw(b["optical"]) / (p["Ro"] - p["Ri"]),
             power_recovery=draw(b["power_recovery"]))
    fast = recovered_radius_result(geometry, rtol=rtol, **q, **p)
    return fast, lambda: reference_cycle.recovered_radius(geometry, **q, **p)[2]


def strip(draw, geometry, rtol):
    b = BOXES["strip"]
    H = draw(b["H"])
    stretch = draw(b["shorter"]) if draw.rng.random() < 0.5 else draw(b["longer"])
    p = dict(stretch=stretch, H=H, I0=draw(b["I0"]), sigma0=draw(b["optical"]) / H, A=draw(b["A"]), T=draw(b["T"]),
             mu1=draw(b["mu1"]))
    p["mu2"] = p["mu1"] * draw(b["mu2_ratio"])
    fast = temporary_shape_result(rtol=rtol, **p)
    guess = (float(fast.stretch_front), float(fast.angle_per_length))
    return fast, lambda: strip_reference.temporary_shape(guess=guess, **p)[0]


#: audit → (its function, the geometries it runs, the fast result's value that is compared)
AUDITS = {"temporary": (temporary, ("cylinder", "ball"), "displacement"),
          "program": (program, ("cylinder", "ball"), "displacement"),
          "recovery": (recovery, ("cylinder", "ball"), "displacement"),
          "strip": (strip, ("strip",), "curvature")}


def audit(name, geometry, points, seed, rtol):
    """Counter of outcomes over ``points`` random points, and the lines describing the ones not plainly fine."""
    make, _, field = AUDITS[name]
    draw, tally, notes = Draw(seed), Counter(), []
    for i in range(points):
        fast, exact = make(draw, geometry, rtol)
        status, value, estimate = int(fast.status), float(getattr(fast, field)), float(fast.error)
        if status not in (0, -5):
            tally["bad"] += 1
            notes.append(f"  point {i}: status {status}")
            continue
        if field == "curvature" and value == 0:  # the flat strip: a closed form, not the reference's case
            tally["flat"] += 1
            continue
        try:
            ref = float(exact())
        except ValueError as err:
            tally["reference refused"] += 1
            notes.append(f"  point {i}: the reference refused: {str(err)[:160]}")
            continue
        diff = abs(value - ref)
        if diff > estimate:
            tally["bad"] += 1
            notes.append(f"  point {i}: error {diff:.3g} above its estimate {estimate:.3g} (status {status})")
        elif status == -5:
            tally["status -5, within its estimate"] += 1
        elif ref != 0 and diff > rtol * abs(ref):
            tally["above rtol, within its estimate"] += 1
            notes.append(f"  point {i}: relative error {diff / abs(ref):.3g} of a value {ref:.3g}, estimate {estimate:.3g}")
        else:
            tally["fine"] += 1
    return tally, notes


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--points", type=int, default=40, help="points per audit and geometry (default 40)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--rtol", type=float, default=1e-10)
    parser.add_argument("--only", nargs="+", choices=list(AUDITS), default=list(AUDITS))
    args = parser.parse_args()
    print(f"{args.points} random points per audit and geometry, rtol = {args.rtol:g}, seed {args.seed}")
    for offset, name in enumerate(args.only):
        for j, geometry in enumerate(AUDITS[name][1]):
            tally, notes = audit(name, geometry, args.points, args.seed + 10 * offset + j, args.rtol)
            print(f"{name:10} {geometry:9} " + ", ".join(f"{k} {v}" for k, v in sorted(tally.items())), flush=True)
            for line in notes:
                print(line, flush=True)


if __name__ == "__main__":
    main()
