"""The quadrature's error estimate: today's finer rule against a null-rule estimate on the same nodes.

Run by hand:  .venv/bin/python benchmarks/bench_error_estimate.py [--side 40]

Why: the error estimate of :class:`lasmp.inflation.second_network.GaussLegendre` is
|Q_{n+2} − Q_n| at the root, a second rule with α at n + 2 new nodes a panel — about a quarter of
a temporary radius's cost (README, "Scale / performance"), the largest part that issue 13's
≤ 3 µs a point could still lose.  A *null rule* estimates the error from the n nodes already
evaluated: on a panel, the Legendre coefficients of the integrand f from the n Gauss values,
c_m = (2m + 1)/2 Σ_i w_i f(x_i) P_m(x_i) (weights on [−1, 1]), decay like ρ^{−m} when f is
analytic inside the Bernstein ellipse E_ρ, and the n-point error like ρ^{−2n}; so

    E ≈ C · h (|c_{n−1}| + |c_{n−2}|) · ρ^{−(n+1)},   ρ = 2.4,

with h the panel's width in its variable (summed over the panels), where ρ = 2.4 is the bound
the panels are built for (:mod:`lasmp.inflation.quadrature`) and C is a constant to calibrate.
An adaptive variant takes the decay rate per panel from (|c_{n−1}| + |c_{n−2}|)/(|c_{n−3}| +
|c_{n−4}|) (at most 1/2.4 a degree).

For each geometry and σ0 this prints, over a T × R̄i/Ri sweep solved at rtol = 1e-10 (n = 7),
true/estimate (median, 99th percentile, max) of each estimate against the error of the n-point
sum at the root measured against a 40-node rule on the same panels; and the CPU time of each
estimate on that sweep: building and summing the finer rule, against the contraction of the
n-point terms with the two null-rule vectors (both from the rule's own node function).

Measured (2026-12-16, load about 1, 1600 points each, n = 7): the finer rule's estimate has
true/estimate median 1.0, max 1.0–1.3; the fixed-ρ null rule overestimates by a constant
factor: true/estimate 0.8e-5–4.2e-5 (median 0.8e-5–2.6e-5), i.e. after calibration (C ≈ 4e-5)
within a factor of 5 of the truth everywhere here, like today's estimate; the adaptive variant
scatters more (median 2e-4–4e-4, max up to 0.03).  CPU, as this script computes them (one
unchunked pass; inside the solver the finer rule costs about 0.9 µs a point): finer rule
1.95–2.46 µs a point, null rules 0.52–0.60 µs.  Mind that the finer rule does more than
estimate: :func:`lasmp.inflation.root_search.newton` also moves the root by −(Q_{n+2} − Q_n)/slope,
so today's results carry the finer rule's accuracy; a null rule alone would return the n-point
root, and NODES_FOR_RTOL would have to be calibrated again for it.  Not adopted yet: it needs C calibrated
for every n of ``NODES_FOR_RTOL``, every scene and the material-coordinate (recovery)
integrands, against mpmath, and a look at which points would then be flagged −5.
"""

from __future__ import annotations

import argparse
import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402
from numpy.polynomial import legendre  # noqa: E402

from lasmp.inflation import quadrature, temporary_radius_result  # noqa: E402
from lasmp.inflation.pressure import kernel_exponent  # noqa: E402
from lasmp.inflation.problem import set_up  # noqa: E402
from lasmp.inflation.second_network import GaussLegendre  # noqa: E402
from lasmp.params.inflation import RBAR_RATIO  # noqa: E402

RHO = 2.4  # the Bernstein-ellipse parameter the panels are built for
REFERENCE_NODES = 40


def terms(rule: GaussLegendre, n: int, b):
    """wa_i K_i at the nodes of the n-point rule on ``rule``'s panels, node-major (nodes, points)."""
    k = rule.prob.k
    z, wa, wy = rule._rule_nodes(n, np.arange(b.size))
    t = z + b[None, :]
    return (wa * t + wy) / t ** kernel_exponent(k)


def null_vectors(n: int):
    """v_m(i) = (2m + 1) P_m(x_i) for m = n−1 … n−4: Σ_i v_m(i) · wa_i K_i is h c_m on a panel.

    (wa carries h · w_i with the unit rule's weights w_i on [0, 1], which are half those on
    [−1, 1]: h c_m = (2m + 1) Σ_i (h w_i) f(x_i) P_m(x_i).)
    """
    x, _ = quadrature.unit_rule(n)
    return {m: (2 * m + 1) * legendre.legval(2 * x - 1, np.eye(n)[m]) for m in range(n - 4, n)}


def null_estimates(values, n: int, panels: int):
    """Fixed-ρ and adaptive null-rule estimates per point from the n-point terms (nodes, points)."""
    v = null_vectors(n)
    per_panel = values[: panels * n].reshape(panels, n, -1)
    c = {m: np.abs(np.einsum("i,pin->pn", v[m], per_panel)) for m in v}
    last, before = c[n - 1] + c[n - 2], c[n - 3] + c[n - 4]
    fixed = (last * RHO ** -(n + 1)).sum(axis=0)
    with np.errstate(divide="ignore", invalid="ignore"):
        rate = np.nan_to_num(np.clip(np.sqrt(last / before), 0.0, 1.0 / RHO))
    adaptive = (last * rate ** (n + 1)).sum(axis=0)
    return fixed, adaptive


def compare(geometry: str, sigma0: float, side: int, n: int = 7):
    T = np.logspace(0, 4, side)[:, None]
    Rbar_i = 0.03 * np.linspace(1.05, RBAR_RATIO[geometry] * 1.5, side)[None, :]
    ri = temporary_radius_result(geometry, T=T, Rbar_i=Rbar_i, sigma0=sigma0).x.reshape(-1)
    prob = set_up(geometry, "general", None, {"T": T, "Rbar_i": Rbar_i, "sigma0": sigma0})
    b = ri ** prob.k
    rule = GaussLegendre(prob, n, 1e-10)
    panels = int(rule.panels.max())
    coarse = terms(rule, n, b)
    S = coarse.sum(axis=0)
    exact = terms(rule, REFERENCE_NODES, b).sum(axis=0)
    true = np.abs(S - exact)

    start = time.process_time()
    finer = np.abs(terms(rule, n + 2, b).sum(axis=0) - S)
    t_finer = time.process_time() - start
    start = time.process_time()
    fixed, adaptive = null_estimates(coarse, n, panels)
    t_null = time.process_time() - start

    keep = true > 1e-15 * np.abs(exact)  # (an error below round-off says nothing about an estimate)
    print(f"{geometry:8} σ0 = {sigma0:<7g} points {S.size} (with an error above round-off: {int(keep.sum())}); "
          f"true error / |S| at most {np.max(true / np.abs(exact)):.1e}")
    for label, est in (("finer rule |Q_{n+2} − Q_n|", finer), ("null rule, ρ = 2.4", fixed),
                       ("null rule, adaptive", adaptive)):
        r = true[keep] / est[keep]
        print(f"    {label:28} true/estimate median {np.median(r):8.2g}  p99 {np.quantile(r, 0.99):8.2g}  "
              f"max {r.max():8.2g}")
    print(f"    CPU: finer rule {1e6 * t_finer / S.size:.2f} µs a point, null rules {1e6 * t_null / S.size:.2f} µs "
          "(the null rules' terms come from the n-point rule, which the solve has)")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--side", type=int, default=40, help="points per axis of the T × R̄i/Ri sweep")
    args = parser.parse_args()
    print(f"load average {os.getloadavg()[0]:.2f}; n = 7 (rtol 1e-10), reference: {REFERENCE_NODES} nodes a panel")
    for geometry in ("cylinder", "ball"):
        for sigma0 in (5e3, 1e5):
            compare(geometry, sigma0, args.side)


if __name__ == "__main__":
    main()
