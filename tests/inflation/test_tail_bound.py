"""The bound on the α a quadrature leaves past its cut-off (quadrature.layer_cutoff, tail_constant).

Past x0 + L (x0 the farthest layer centre, L = ln(100/rtol), depth x in units of 1/σ0) the
integrals stop, and the error estimate counts tail ≤ C e^{−L} × ∫ α up to there, with C from the
weight c of the doses acting on that α (its law's ``tail_weight``, 1 + 2j for a programme's
stage j, one more after cleavage).  Checked here on the α profiles themselves, integrated by a
fine composite Gauss–Legendre rule of their own (0.25-wide panels of 20 nodes to x0 + L + 60,
far finer than the solvers'), for the photochemistry laws, multi-stage programmes and
recovered networks over random doses and schedules; and the worst kinetics schedule shows why
1.5, the constant of (2.5), was not enough for it.
"""

import numpy as np
import pytest

from lasmp.inflation.quadrature import layer_cutoff, tail_constant
from lasmp.photochem import LAWS
from lasmp.photochem.formulas import cleaved_fraction_left, stage_extent

RTOL = 1e-6
L = layer_cutoff(RTOL)


def tail_ratio(alpha, x0):
    """(∫ α beyond x0 + L) / (∫ α over [0, x0 + L]) · e^{L}, α a vectorised function of the depth x."""
    x, w = np.polynomial.legendre.leggauss(20)

    def integral(a, b):
        edges = np.linspace(a, b, int(np.ceil((b - a) / 0.25)) + 1)
        mid, half = (edges[1:] + edges[:-1]) / 2, np.diff(edges) / 2
        nodes = (mid[:, None] + half[:, None] * x).ravel()
        return float(np.sum(alpha(nodes) * (half[:, None] * w).ravel()))

    end = x0 + L
    return integral(end, end + 60.0) / integral(0.0, end) * np.exp(L)


def centre(*exposures):
    """The farthest layer centre x0 = max(ln(dose at the surface), 0) (quadrature.depth_breakpoints)."""
    return max([max(np.log(e), 0.0) for e in exposures if e > 0])


def test_kinetics_schedules_stay_within_their_constant_and_beyond_that_of_2_5():
    law = LAWS["kinetics"]()
    rng = np.random.default_rng(1)
    worst = 0.0
    for _ in range(400):
        I0 = 10 ** rng.uniform(-2, 4)
        schedule = [{"regime": str(rng.choice(["formation", "both"])), "duration": float(10 ** rng.uniform(-2, 4)),
                     "scale": float(10 ** rng.uniform(-1, 1))}]
        schedule += [{"regime": str(rng.choice(["formation", "cleavage", "both"])),
                      "duration": float(10 ** rng.uniform(-2, 4)), "scale": float(10 ** rng.uniform(-1, 1))}
                     for _ in range(rng.integers(0, 3))]
        p = {"A": 10 ** rng.uniform(-6, 2), "B": 10 ** rng.uniform(-6, 4), "schedule": schedule, "T": 1.0}
        x0 = centre(*(float(e) * I0 for e in law.exposures(p)))
        ratio = tail_ratio(lambda x: law.extent(I0 * np.exp(-x), p), x0)
        worst = max(worst, ratio)
        assert ratio <= tail_constant(law.tail_weight), (p, I0)
    assert worst > 1.5  # the (2.5) constant alone would not bound the kinetics' tail (1.57 at this seed)


def test_the_closed_form_stays_within_1_5():
    law = LAWS["closed_form"]()
    for dose in np.logspace(-8, 12, 41):
        p = {"A": dose, "T": 1.0}
        assert tail_ratio(lambda x: law.extent(np.exp(-x), p), centre(dose)) <= tail_constant(law.tail_weight) == 1.5


@pytest.mark.parametrize("stages", [2, 3, 5])
def test_every_stage_of_a_programme_stays_within_its_constant(stages):
    """α_j of stage_extent, the groups shared (1/f = 1 + Σ d_m), all stages lit alike in one configuration."""
    rng = np.random.default_rng(stages)
    worst = np.zeros(stages)
    for _ in range(100):
        doses = 10 ** rng.uniform(-6, 12, size=stages)
        x0 = centre(*doses)

        def alpha_of(j):
            def alpha(x):
                free = 1.0
                for m in range(j + 1):
                    a = stage_extent(free, doses[m] * np.exp(-x))
                    free = free - a
                return a
            return alpha

        for j in range(stages):
            ratio = tail_ratio(alpha_of(j), x0)
            worst[j] = max(worst[j], ratio)
            assert ratio <= tail_constant(1.0 + 2.0 * j), (j, doses)
    assert worst[-1] > 1.5  # a later stage needs more than (2.5)'s constant


def test_a_recovered_network_stays_within_its_constant():
    """α (2.5) × exp(−d_R): the cleaving layer's centre counts among the centres (RecoveryLight.reach)."""
    rng = np.random.default_rng(7)
    worst = 0.0
    for _ in range(300):
        formed, cleaving = 10 ** rng.uniform(-6, 12), 10 ** rng.uniform(-6, 14)
        x0 = centre(formed, cleaving)
        ratio = tail_ratio(lambda x: stage_extent(1.0, formed * np.exp(-x)) * cleaved_fraction_left(cleaving * np.exp(-x)),
                           x0)
        worst = max(worst, ratio)
        assert ratio <= tail_constant(LAWS["closed_form"]().tail_weight + 1.0), (formed, cleaving)
    assert worst > 1.5


def test_a_law_without_a_tail_weight_is_named():
    from lasmp.photochem import tail_weight

    class Unbounded:
        name = "my_law"

    with pytest.raises(TypeError, match=r"'my_law' declares no tail_weight.*A new photochemistry law"):
        tail_weight(Unbounded())
    assert [tail_weight(LAWS[n]()) for n in ("closed_form", "kinetics", "saturated", "none", "uniform")] == [1, 3, 0, 0, 0]
