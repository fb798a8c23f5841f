"""The root search: analytic slopes, Newton's efficiency and honesty, the find_root fallback.

Slopes are checked against scipy.differentiate.derivative (finite differences of the same
discrete functions, which are smooth in u because the nodes do not depend on ri); the
Newton result against the bracketing find_root alone, which shares only ΔP with it.
"""

import numpy as np
import pytest
from scipy.differentiate import derivative

from lasmp.inflation import root_search, temporary_radius_result
from lasmp.inflation.problem import Problem, set_up
from lasmp.params.inflation import defaults


def flat(fn, prob):
    """(u, points) → fn(prob, u, points) for scipy.differentiate (which passes the points by args=)."""

    def f(u, points):
        u, points = np.broadcast_arrays(u, points)
        return fn(prob, u.reshape(-1), points.reshape(-1).astype(int)).reshape(u.shape)

    return f


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
@pytest.mark.parametrize("model", ["general", "simple"])
def test_analytic_slopes_match_finite_differences(geometry, model):
    d = defaults(geometry)
    T = np.array([1e-2, 600.0, 1e6])
    sigma0 = np.array([[0.0], [5000.0], [1e6]])
    prob = set_up(geometry, model, None, dict(T=T, sigma0=sigma0, Ro=np.array([[[1.001 * d["Ri"]]], [[0.04]]])))
    points = np.arange(prob.p["Ri"].size)
    second = prob.second_network(1e-10)
    for frac in (1e-6, 0.3, 0.9):
        u = frac * prob.p["ubar"]
        for net, value_slope, value in (("original", Problem.original_pressure_slope, Problem.original_pressure),
                                        ("second", lambda pr, uu, ii: second.pressure_slope(uu, ii),
                                         lambda pr, uu, ii: second.pressure(uu, ii))):
            P, dP = value_slope(prob, u, points)
            np.testing.assert_allclose(P, value(prob, u, points), rtol=1e-13)
            # steps on the scale of the bracket ū (ΔP2 is nearly constant on the scale of a tiny u)
            fd = derivative(flat(value, prob), u, args=(points.astype(float),), initial_step=0.01 * prob.p["ubar"])
            # (status −1 where round-off stops the extrapolation: its estimate is still the best one)
            assert np.all(np.isin(fd.status, (0, -1)))
            np.testing.assert_allclose(dP, fd.df, rtol=1e-7)
            if net == "second" or geometry == "cylinder":  # (the ball's ΔP1 has a maximum, Fig 2.8)
                assert np.all(dP > 0)  # ΔP rises with ri (ΔP2 towards 0 at R̄i)


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
def test_newton_needs_few_evaluations_and_agrees_with_find_root(geometry, monkeypatch):
    d = defaults(geometry)
    T = np.logspace(-3, 8, 12)[:, None]
    Rbar_i = d["Ri"] * np.array([1.0001, 1.5, 2.0, 4.0])[None, :]
    sigma0 = np.array([0.0, 5000.0, 1e6])[:, None, None]
    newton = temporary_radius_result(geometry, T=T, Rbar_i=Rbar_i, sigma0=sigma0)
    assert np.all(newton.status == 0)
    assert newton.nfev.max() <= 6 and newton.nfev.mean() <= 4.5
    assert np.all(newton.nit == newton.nfev)
    # with Newton cut to one step every point is finished by find_root from Newton's bracket
    monkeypatch.setattr(root_search, "NEWTON_MAXITER", 1)
    bracketed = temporary_radius_result(geometry, T=T, Rbar_i=Rbar_i, sigma0=sigma0)
    assert np.all(bracketed.status == 0)
    assert np.all(bracketed.nfev > 2)
    np.testing.assert_allclose(newton.displacement, bracketed.displacement, rtol=1e-9, atol=0)
    # both error estimates cover the difference between the two roots
    gap = np.abs(newton.x - bracketed.x)
    assert np.all(gap <= 10 * (newton.error + bracketed.error) + 4 * np.spacing(newton.x))


def test_newton_does_not_stop_on_a_curvature_seen_far_from_the_root(monkeypatch):
    """Steps 9.8, 0.05, 2e-4 …: predicting the error after the third step from the first two
    (C ≈ |Δv2|/|Δv1|²) stopped here after two evaluations, 1e-9 off in the displacement; the
    prediction is used only once the previous step is small (QUADRATIC_REGIME)."""
    p = dict(Ri=0.03, Ro=0.04691, Rbar_i=0.05366, mu2=5.109e6, sigma0=3.036e4, T=4.525e4)
    newton = temporary_radius_result("cylinder", **p)
    monkeypatch.setattr(root_search, "NEWTON_MAXITER", 1)
    tight = temporary_radius_result("cylinder", rtol=1e-13, **p)
    assert newton.status == 0 and tight.status == 0
    assert abs(float(newton.displacement / tight.displacement) - 1) <= 1e-10
    assert abs(float(newton.x - tight.x)) <= 10 * float(newton.error)


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
@pytest.mark.parametrize("sigma0", [0.0, 5000.0, 1e6])
def test_error_estimate_covers_the_error_at_every_tolerance(geometry, sigma0):
    """Against the solve at rtol = 1e-13: the displacement meets rtol, and the error estimate
    (root + quadrature + the cut-off's tail bound, which is what σ0 = 1e6 shows) covers the
    error (measured within 1×; asserted within 3×)."""
    T = np.array([1e-3, 1.0, 600.0, 1e8])
    ref = temporary_radius_result(geometry, rtol=1e-13, sigma0=sigma0, T=T)
    for rtol in (1e-3, 1e-5, 1e-8, 1e-10, 1e-12):
        res = temporary_radius_result(geometry, rtol=rtol, sigma0=sigma0, T=T)
        assert np.all(res.status == 0)
        assert np.all(np.abs(res.displacement - ref.displacement) <= rtol * ref.displacement)
        assert np.all(np.abs(res.x - ref.x) <= 3 * res.error + 1e-15 * ref.x)


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
@pytest.mark.parametrize("mu2", [1e10, 1e12])
def test_the_estimate_covers_the_rounding_of_a_root_near_the_irradiation_radius(geometry, mu2):
    """A stiff saturated network holds ri within (μ1/μ2) of R̄i (q = 1 − u/ū → 0): −ΔP2 ∝ c̄ = Ri^k (Ē − E(u))
    then cancels, its rounding is relative to Ē, and the root is an ulp or two off.  Against the mpmath
    reference the estimate covers it (it was 60–30000× short: H's noise had been taken as 32 eps of
    −ΔP2 itself, scaled by q)."""
    from lasmp import reference

    d = defaults(geometry)
    res = temporary_radius_result(geometry, model="simple", mu2=mu2, rtol=1e-10)
    p = {k: d[k] for k in ("Ri", "Ro", "Rbar_i", "mu1", "sigma0", "A", "power", "T")}
    ri, disp = reference.temporary_radius(geometry, model="simple", mu2=mu2, dps=30, guess=float(res.displacement), **p)
    assert res.status == 0
    assert 1 - float(disp) / (d["Rbar_i"] - d["Ri"]) < 1e-3  # fixity near 1
    assert abs(float(res.displacement - disp)) <= res.error
    assert abs(float(res.x - ri)) <= res.error


def test_expit_and_logit_are_scipys_to_round_off_and_mpmaths():
    """root_search's own expit (scipy's formula: bit for bit) and logit (within 2 ulp of scipy's and of
    mpmath's ln(p/(1 − p)), also near p = 1/2 where the plain formula loses 1e-9), their limits and NaN."""
    import mpmath
    from scipy.special import expit as scipy_expit, logit as scipy_logit

    rng = np.random.default_rng(1)
    x = np.concatenate([rng.uniform(-40.0, 40.0, 10**5), rng.normal(0.0, 1e-3, 10**4),
                        [-800.0, -710.0, 0.0, 710.0, 800.0, np.inf, -np.inf]])
    assert np.array_equal(root_search.expit(x), scipy_expit(x))
    p = np.concatenate([rng.uniform(0.0, 1.0, 10**5), rng.uniform(0.49, 0.51, 10**4), 10 ** rng.uniform(-300, 0, 10**4),
                        1 - 10 ** rng.uniform(-16, 0, 10**4), [0.3, 0.65, 0.5, 1e-300]])
    ours, theirs = root_search.logit(p), scipy_logit(p)
    assert np.all(np.abs(ours - theirs) <= 2 * np.spacing(np.abs(theirs)))
    with mpmath.workdps(40):
        for q in p[rng.choice(p.size, 400, replace=False)].tolist() + [0.5 + 2**-30, 0.3, 0.65]:
            exact = mpmath.log(mpmath.mpf(q) / (1 - mpmath.mpf(q)))
            assert abs(float(root_search.logit(q)) - float(exact)) <= 2 * np.spacing(abs(float(exact))) + 1e-300
    assert root_search.logit(0.0) == -np.inf and root_search.logit(1.0) == np.inf and root_search.logit(0.5) == 0.0
    assert np.isnan(root_search.logit(np.array([-0.1, 1.1, np.nan]))).all()
