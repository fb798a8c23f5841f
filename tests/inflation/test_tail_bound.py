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

from lasmp.inflation.material import to_depth, to_material
from lasmp.inflation.program import set_up_body
from lasmp.inflation.quadrature import layer_cutoff, tail_constant
from lasmp.photochem import LAWS
from lasmp.photochem.formulas import cleaved_fraction_left, stage_extent

RTOL = 1e-6
L = layer_cutoff(RTOL)


def tail_ratio(alpha, x0, end=None):
    """(∫ α beyond x0 + L) / (∫ α over [0, x0 + L]) · e^{L}, α a vectorised function of the depth x.

    ``end``: where the integral stops instead of x0 + L."""
    x, w = np.polynomial.legendre.leggauss(20)

    def integral(a, b):
        edges = np.linspace(a, b, int(np.ceil((b - a) / 0.25)) + 1)
        mid, half = (edges[1:] + edges[:-1]) / 2, np.diff(edges) / 2
        nodes = (mid[:, None] + half[:, None] * x).ravel()
        return float(np.sum(alpha(nodes) * (half[:, None] * w).ravel()))

    end = x0 + L if end is None else end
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


def test_every_stage_of_a_programme_lit_in_its_own_configuration_stays_within_its_constant():
    """The cut-off of Body.breakpoints for stages lit at different radii: the tail of α_j past it, in stage j's
    depth, within 1 + 2j's constant.  An earlier stage's front lies at another depth of stage j's (its dose is lit in
    its own configuration); with the cut-off L past stage j's own centre alone the ratio reached 580× the constant."""
    rng = np.random.default_rng(5)
    worst = 0.0
    for _ in range(60):
        geometry = str(rng.choice(["cylinder", "ball"]))
        k, n = (2 if geometry == "cylinder" else 3), int(rng.integers(2, 5))
        Ri, sigma0 = 0.03, 10 ** rng.uniform(3, 5)
        radii, doses = Ri * (1 + 10 ** rng.uniform(-3, 0.7, n)), 10 ** rng.uniform(-4, 8, n)
        power = 1000.0 if k == 2 else 20.0
        T = doses / (2e-5 * power / ((2 if k == 2 else 4) * np.pi * radii ** (k - 1)))  # dose A T I(R̄i)
        body = set_up_body(geometry, params={"Ri": Ri, "Ro": 0.3, "sigma0": sigma0},
                           program=[{"Rbar_i": R, "T": t} for R, t in zip(radii, T)])
        end = body.breakpoints(RTOL)[0, -1]
        assert end < body.prob.p["W"][0]  # (a wall of σ0 · 0.27 m ≥ 270 depth units: the cut-off comes first)
        for j in range(1, n):
            def alpha(x, j=j):
                Z = to_material(k, x / sigma0, radii[j])[None, :]
                return body.alpha(j, Z, np.array([0]))[0]
            stop = sigma0 * to_depth(k, np.array([end]), radii[j])[0]
            ratio = tail_ratio(alpha, 0.0, end=stop)
            worst = max(worst, ratio / tail_constant(1.0 + 2.0 * j))
            assert ratio <= tail_constant(1.0 + 2.0 * j), (geometry, j, radii, doses)
    assert worst > 0.05  # (the bound is not vacuous here: 0.42 of it reached)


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


def test_a_network_cleaved_in_another_configuration_stays_within_its_constant():
    """α (2.5) formed at R̄i, cleaved in a temporary shape ri_T ∈ [Ri, R̄i] at a rate σ_R of its own: the tail past the
    recovery's panels (Body.breakpoints continued to RecoveryLight.reach), in the network's own depth, within the
    recovered (2.5) network's constant (c = 2).  The tail falls as the formation dose, so the cut-off must lie
    ln(100/rtol) past the cleavage centre in the network's depth at σ0 (Body.reach_past); measured in the temporary
    shape's depth at σ_R alone, 33 of these 60 profiles exceeded the constant, by up to 1.5e5×."""
    from lasmp.inflation.quadrature import extend_breakpoints
    from lasmp.inflation.recovery import RecoveryLight
    from lasmp.scene import resolve

    rng = np.random.default_rng(11)
    worst = 0.0
    for _ in range(60):
        geometry = str(rng.choice(["cylinder", "ball"]))
        k, Ri, sigma0 = (2 if geometry == "cylinder" else 3), 0.03, 10 ** rng.uniform(3, 5)
        Rbi = Ri * (1 + 10 ** rng.uniform(-2, 0.8))
        riT = Ri + rng.uniform(0, 1) * (Rbi - Ri)
        power = 1000.0 if k == 2 else 20.0

        def intensity(a):
            return power / ((2 * np.pi if k == 2 else 4 * np.pi) * a ** (k - 1))

        dose, cleaving = 10 ** rng.uniform(-4, 8), 10 ** rng.uniform(0, 40)  # A T I(R̄i), B T_rec I(ri_T)
        p = {"Ri": Ri, "Ro": 0.3, "Rbar_i": Rbi, "sigma0": sigma0, "power": power, "A": 2e-5,
             "T": dose / (2e-5 * intensity(Rbi)), "T_recovery": cleaving / (2e-5 * intensity(riT)),
             "sigma0_recovery": sigma0 * 10 ** rng.uniform(-0.5, 0.5), "power_recovery": power}
        body = set_up_body(geometry, params=p)
        rec = RecoveryLight.of(body, geometry, resolve("general", None), 2e-5)
        inner, here = np.array([riT]), np.array([0])
        end = extend_breakpoints(body.breakpoints(RTOL), rec.reach(body, inner, RTOL), body.prob.p["W"])[0, -1]
        assert end < body.prob.p["W"][0]  # (the cut-off comes first: the tail is there)
        left = rec.left_after(inner)

        def alpha(x):
            Z = to_material(k, x / sigma0, Rbi)[None, :]
            return body.alpha(0, Z, here)[0] * left(Z, here)[0]

        ratio = tail_ratio(alpha, 0.0, end=sigma0 * to_depth(k, np.array([end]), Rbi)[0])
        worst = max(worst, ratio / tail_constant(2.0))
        assert ratio <= tail_constant(2.0), (geometry, Rbi, riT, p["sigma0_recovery"], dose, cleaving)
    assert worst > 0.05  # (not vacuous: 0.51 of it reached)


def test_a_law_without_a_tail_weight_is_named():
    from lasmp.photochem import tail_weight

    class Unbounded:
        name = "my_law"

    with pytest.raises(TypeError, match=r"'my_law' declares no tail_weight.*A new photochemistry law"):
        tail_weight(Unbounded())
    assert [tail_weight(LAWS[n]()) for n in ("closed_form", "kinetics", "saturated", "none", "uniform")] == [1, 3, 0, 0, 0]
