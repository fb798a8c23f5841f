"""The mpmath references of the inflation (lasmp.reference, lasmp.reference.cycle): their range and failures.

At working precision dps ≥ 30 the root is right to dps − 5 digits for radii anywhere in LENGTH_RANGE
(ratios up to 1e18), checked against things that could disagree: the simple model's closed form at
150 digits (the conftest's uniform_root) and the reference itself at twice the digits.  Before, at
nodes r near ri the integrands' r^k − ri^k cancelled: the simple cylinder of Ri = 1e-9, Ro = R̄i = 1e9 m
came out 1.6e-3 off at dps 30 and the ball of Ri = 1e-9, Ro = 2e-9, R̄i = 1e9 m failed with an mpc;
and mpmath.quad's absolute error test leaves integrals ≪ 1 few digits (the cylinder of Ri = 2.5e8 m,
u ~ 1e-19, 4e-25 off at dps 40 without quad_relative).  What the references cannot answer is a ValueError, never a returned
mpc, NaN or an endless search.
"""

import mpmath as mp
import pytest

from lasmp import reference
from lasmp.inflation import temporary_radius_result
from lasmp.params.inflation import defaults
from lasmp.params.vocabulary import LENGTH_RANGE
from lasmp.reference import cycle

LO, HI = LENGTH_RANGE
K = {"cylinder": 2, "ball": 3}
MU = dict(mu1=1e6, mu2=5e6)
DARK = dict(sigma0=0.0, A=0.0, power=0.0, T=0.0)


def relative(value, exact):
    with mp.workdps(160):
        return abs(value - exact) / abs(exact)


@pytest.mark.parametrize("dps", [30, 40])
@pytest.mark.parametrize("geometry, Ri, Ro, Rbar_i", [
    ("cylinder", LO, 2 * LO, HI),  # was 1.2e-14 off at dps 30
    ("cylinder", LO, LO * (1 + 1e-9), HI),  # 6.1e-15
    ("cylinder", LO, HI, HI),  # 1.6e-3
    ("ball", LO, 2 * LO, HI),  # an mpc at dps 30, 3.7e-6 off at dps 40
    ("ball", LO, LO * (1 + 1e-9), HI),  # an mpc at dps 30, 1.3e-5 off at dps 40
])
def test_the_simple_model_at_the_far_corners_against_its_closed_form(geometry, Ri, Ro, Rbar_i, dps, uniform_root):
    exact = uniform_root(K[geometry], Ri, Ro, Rbar_i, MU["mu1"], MU["mu2"], dps=150, as_mpf=True)
    ri, disp = reference.temporary_radius(geometry, model="simple", dps=dps, guess=float(exact) - Ri,
                                          Ri=Ri, Ro=Ro, Rbar_i=Rbar_i, **MU, **DARK)
    assert relative(ri, exact) <= 10.0 ** (5 - dps)
    with mp.workdps(160):
        assert relative(disp, exact - mp.mpf(Ri)) <= 10.0 ** (5 - dps)


@pytest.mark.parametrize("geometry, Ri, Ro, Rbar_i", [
    ("cylinder", LO, 2 * LO, HI), ("ball", LO, 2 * LO, HI), ("ball", LO, LO * (1 + 1e-9), HI),
    # u ~ 1e-19: ΔP's integrals ~1e-20, 4e-25 off at dps 40 under mpmath.quad's absolute test once the digits a
    # guess used to add (~log10(1/u)) were gone with the cancellation they made up for
    ("cylinder", HI / 4, HI / 2, 3 * HI / 4),
])
def test_the_general_model_agrees_with_itself_at_twice_the_digits(geometry, Ri, Ro, Rbar_i):
    radii = dict(Ri=Ri, Ro=Ro, Rbar_i=Rbar_i)
    p = {k: v for k, v in defaults(geometry).items() if k in ("mu1", "mu2", "sigma0", "A", "power", "T")}
    guess = float(temporary_radius_result(geometry, **radii).displacement)
    ri40, disp40 = reference.temporary_radius(geometry, dps=40, guess=guess, **p, **radii)
    ri80, disp80 = reference.temporary_radius(geometry, dps=80, guess=float(disp40), **p, **radii)
    assert relative(ri40, ri80) <= 1e-35
    assert relative(disp40, disp80) <= 1e-35


@pytest.mark.parametrize("geometry, Ri, Ro, Rbar_i", [("cylinder", LO, 2 * LO, HI), ("ball", LO, 2 * LO, HI)])
def test_the_cycle_reference_at_the_far_corners_against_the_closed_form(geometry, Ri, Ro, Rbar_i, uniform_root):
    # the same integrands and quadrature (before: 1.9e-15 off, and an mpc)
    exact = uniform_root(K[geometry], Ri, Ro, Rbar_i, MU["mu1"], MU["mu2"], dps=150, as_mpf=True)
    ri, _ = cycle.program_temporary_radius(geometry, stages=[(Rbar_i, 600.0)], model="simple", dps=30,
                                           guess=float(exact) - Ri, Ri=Ri, Ro=Ro, **MU, sigma0=0.0, A=0.0, power=0.0)
    assert relative(ri, exact) <= 1e-25


def test_an_integral_much_smaller_than_one_keeps_its_relative_digits():
    # mpmath.quad stops at an absolute error ε/8: for this integral of 3.8e-59 it gave 13 digits at dps 30
    c, b = mp.mpf(2.5e8), mp.mpf("6e-4")
    with mp.workdps(30):
        value = reference.quad_relative(lambda s: mp.mpf("1e-30") / (c + s) ** 3, [mp.mpf(0), b / 3, b])
    with mp.workdps(80):
        exact = mp.mpf("1e-30") * b * (2 * c + b) / (2 * c**2 * (c + b) ** 2)
    assert relative(value, exact) <= 1e-28


@pytest.mark.parametrize("bad", [mp.mpc(1, 1), mp.nan, mp.inf])
def test_a_pressure_that_is_not_a_finite_real_number_is_an_error(monkeypatch, bad):
    monkeypatch.setattr(reference, "_pressure", lambda *args: bad)
    with pytest.raises(ValueError, match=r"ΔP/μ1 of the cylinder came out .*, not a finite real number, at Ri=0\.03"):
        reference.temporary_radius("cylinder", Ri=0.03, Ro=0.04, Rbar_i=0.09, **MU, **DARK)
    with pytest.raises(ValueError, match=r"not a finite real number"):
        reference.pressure_difference("cylinder", 0.05, Ri=0.03, Ro=0.04, Rbar_i=0.09, **MU)


def test_an_integrand_that_is_not_a_finite_real_number_is_an_error():
    with pytest.raises(ValueError, match=r"the integrand came out mpc.*not a finite real number"):
        reference.quad_relative(lambda s: mp.sqrt(s - 1), [mp.mpf(0), mp.mpf(1)])


@pytest.mark.parametrize("change, message", [
    ({"Ri": -1.0}, r"parameter 'Ri' = -1\.0 m is not allowed: must be > 0"),
    ({"Ro": 0.02}, r"parameter 'Ro' = 0\.02 m is not allowed: must be > Ri \(0\.03 m\)"),
    ({"Rbar_i": 0.02}, r"parameter 'Rbar_i' = 0\.02 m is not allowed: must be >= Ri \(0\.03 m\)"),
    ({"T": float("nan")}, r"parameter 'T' = nan is not allowed: must be finite"),
    ({"dps": 20}, r"parameter 'dps' = 20 is not allowed: must be an integer >= 30"),
])
def test_parameters_out_of_the_domain_are_refused_by_name(change, message):
    p = dict(Ri=0.03, Ro=0.04, Rbar_i=0.09, **MU, **DARK) | change
    with pytest.raises(ValueError, match=message):
        reference.temporary_radius("cylinder", model="simple", **p)


def test_the_root_search_brackets_a_root_thousands_of_decades_down():
    """A programme recovered under B I T = 5600 keeps α ~ e^{−4500}: its displacement is 9e-1875 m.  With hi shrinking
    by 1e4 a step the search reached u = 4e-1602 in its 400 bisections and raised; the factor squared each step."""
    with mp.workdps(30):
        root = mp.mpf("1e-3000")
        u = reference.solve_displacement(lambda u: (u - root) * (1 + u), mp.mpf(1), None, 25)
        assert abs(u - root) <= mp.mpf("1e-25") * root


def test_the_root_search_refuses_a_bracket_without_a_sign_change_and_is_bounded(monkeypatch):
    with mp.workdps(30):
        with pytest.raises(ValueError, match=r"does not change sign on \[Ri, R̄i\].*: no root to find at the point"):
            reference.solve_displacement(lambda u: u + 1, mp.mpf(1), None, 25, where=" at the point")
        monkeypatch.setattr(reference, "MAX_SECANT_STEPS", 1)
        with pytest.raises(ValueError, match=r"the secant steps did not reach 25 digits in 1 steps"):
            reference.solve_displacement(lambda u: mp.exp(u) - 2, mp.mpf(1), None, 25)
        monkeypatch.setattr(reference, "MAX_BISECTIONS", 2)
        with pytest.raises(ValueError, match=r"did not bracket ΔP = 0 to 0.5 in 2 bisections"):
            reference.solve_displacement(lambda u: mp.exp(u) - 2, mp.mpf(1), None, 25)


def test_the_networks_of_a_program_keep_their_digits_where_the_dose_is_tiny():
    # α_j = f_{j−1} − f_j cancelled where the dose d f ≪ 1 (deep in a thin layer, d ~ 1e-35: α kept 4 of 39 digits at
    # dps 39, and the quadrature's estimate of the noisy integrand never converged); against the closed form
    # α_j = f_{j−1}² d_j/(1 + f_{j−1} d_j), f_j = f_{j−1}/(1 + f_{j−1} d_j), at 80 digits
    stages = [(mp.mpf("0.013"), mp.mpf("32.3")), (mp.mpf("0.02"), mp.mpf("5"))]
    p = {n: mp.mpf(v) for n, v in dict(Ri=0.00215, Ro=0.00386, mu1=3.47e5, mu2=2.87e5, sigma0=1.4e6, A=2.16e-7,
                                       power=0.0498).items()}
    body = cycle._Body("cylinder", stages, p, "general")
    for Z, deep in (("1e-9", False), ("1.3e-6", True), ("5e-6", True)):
        Z = mp.mpf(Z)
        with mp.workdps(39):
            got = body.alphas(Z)
        with mp.workdps(80):
            f, exact = mp.mpf(1), []
            for Rbar_i, T in stages:
                d = p["A"] * T * cycle._intensity(2, p["power"], p["sigma0"], Rbar_i, Z)
                exact.append(f * f * d / (1 + f * d))
                f = f / (1 + f * d)
            assert (max(exact) < mp.mpf("1e-20")) == deep  # (the deep points: tiny doses)
            for a, e in zip(got, exact):
                assert relative(a, e) < mp.mpf("1e-36")


@pytest.mark.parametrize("k", [2, 3])
@pytest.mark.parametrize("sigma", ["0", "1.5", "2.4e4"])
def test_the_radius_of_a_cleaving_exposure_level_gives_that_level(k, sigma):
    # _exposure_level inverts E(ρ) = E0 (a/ρ)^{k−1} e^{−σ(ρ − a)} by Lambert's W (by a power for σ = 0): E at the
    # radius it returns, evaluated directly, is the level asked for
    with mp.workdps(40):
        inner, sigma, exposure = mp.mpf("0.23"), mp.mpf(sigma), mp.mpf("1.97e5")
        for level in (exposure / 2, exposure - 1, mp.mpf("1.85e5") + 8, mp.mpf(3)):
            rho = cycle._exposure_level(k, inner, sigma, exposure, level)
            assert rho > inner
            E = exposure * (inner / rho) ** (k - 1) * mp.exp(-sigma * (rho - inner))
            assert abs(E - level) / level < mp.mpf("1e-35")


@pytest.mark.parametrize("params, recovery", [
    # a tiny formation dose deep in a thin layer (σ0 (Ro − Ri) = 2400): the recursion's cancellation (above)
    (dict(Ri=0.00215, Ro=0.00386, Rbar_i=0.013, mu1=3.47e5, mu2=2.87e5, sigma0=1.4e6, A=2.16e-7, power=0.0498,
          T=32.3), dict(T_recovery=737.0, B=2.09e-6, sigma0_recovery=2.39e4, power_recovery=327.0)),
    # cleaved through a nearly transparent wall (σ_r (Ro − Ri) = 0.016, the exposure 1.85e5 … 1.97e5 across it): the
    # layer of e^{−E} at the outer surface, where no offset of the front (beyond the wall) fell
    (dict(Ri=0.23, Ro=0.241, Rbar_i=0.314, mu1=6.36e6, mu2=2.41e5, sigma0=5.66e5, A=5.67e-5, power=69.4, T=254.0),
     dict(T_recovery=1.65e5, B=2.13e-4, sigma0_recovery=1.48, power_recovery=8.1e3)),
])
def test_the_recovery_reference_converges_where_its_quadrature_did_not(params, recovery):
    # both raised "the quadrature did not converge ... after 6 halvings" (random points of a wide box); now the
    # reference's recovered displacement lies within the fast solver's error estimate of its own
    from lasmp.inflation import recovered_radius_result

    fast = recovered_radius_result("cylinder", rtol=1e-10, **recovery, **params)
    assert int(fast.status) == 0
    _, _, disp = cycle.recovered_radius("cylinder", **recovery, **params)
    assert abs(float(fast.displacement) - disp) <= float(fast.error)
