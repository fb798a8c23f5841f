"""Public contract of lasmp.inflation: names, shapes, defaults, bad input."""

import re

import numpy as np
import pytest

from lasmp.inflation import (
    alpha_profile, pressure_difference, recovered_radius_result, temporary_radius, temporary_radius_result,
)
from lasmp.params.inflation import defaults

GEOMETRIES = ["cylinder", "ball"]


@pytest.mark.parametrize("geometry", GEOMETRIES)
@pytest.mark.parametrize("model", ["general", "simple"])
def test_defaults_solve_within_bounds(geometry, model):
    d = defaults(geometry)
    res = temporary_radius_result(geometry, model=model)
    assert res.status == 0 and res.success
    assert d["Ri"] < res.x < d["Rbar_i"]
    # ΔP vanishes at the returned radius, relative to the size of either network's pressure
    dp = pressure_difference(geometry, res.x, model=model)
    dp1 = pressure_difference(geometry, res.x, network="original", model=model)
    assert abs(dp) < 1e-9 * abs(dp1)
    assert res.nfev > 0 and res.error < 1e-9 * res.x


@pytest.mark.parametrize("geometry", GEOMETRIES)
def test_temporary_radius_equals_result_x(geometry):
    assert temporary_radius(geometry) == temporary_radius_result(geometry).x


@pytest.mark.parametrize("geometry", GEOMETRIES)
def test_sweep_equals_pointwise(geometry):
    T = np.array([1e-3, 60.0, 600.0, 1e5])
    sigma0 = np.array([[0.0], [5000.0], [1e6]])
    sweep = temporary_radius(geometry, T=T, sigma0=sigma0)
    assert sweep.shape == (3, 4)
    for i in range(3):
        for j in range(4):
            single = temporary_radius(geometry, T=T[j], sigma0=sigma0[i, 0])
            assert sweep[i, j] == pytest.approx(float(single), rel=1e-12, abs=0)


@pytest.mark.parametrize("geometry", GEOMETRIES)
def test_pressure_and_alpha_broadcast(geometry):
    d = defaults(geometry)
    ri = np.linspace(d["Ri"], d["Rbar_i"], 5)
    mu2 = np.array([[1e6], [5e6]])
    dp = pressure_difference(geometry, ri, mu2=mu2)
    assert dp.shape == (2, 5) and np.all(np.isfinite(dp))
    depth = np.linspace(0, 1, 7)
    a = alpha_profile(geometry, depth, T=np.array([[1.0], [600.0]]))
    assert a.shape == (2, 7) and np.all((a >= 0) & (a <= 1))


@pytest.mark.parametrize(
    "kwargs, words",
    [
        ({"Ri": -0.01}, ["'Ri'", "-0.01", ">= 1e-09 m"]),
        ({"Ri": 0.0}, ["'Ri'", ">= 1e-09 m"]),
        ({"Ro": 0.03}, ["'Ro'", "0.03", "> Ri"]),
        ({"Rbar_i": 0.02}, ["'Rbar_i'", "0.02", ">= Ri"]),
        ({"sigma0": -1.0}, ["'sigma0'", "-1", ">= 0"]),
        ({"T": -5.0}, ["'T'", "-5", ">= 0"]),
        ({"mu1": -1.0}, ["'mu1'", "> 0"]),
        ({"mu2": -1.0}, ["'mu2'", ">= 0"]),
        ({"A": -1e-5}, ["'A'", ">= 0"]),
        ({"power": -3.0}, ["'power'", ">= 0"]),
        ({"T": np.array([1.0, np.nan])}, ["'T'", "nan"]),
        ({"sigma": 5.0}, ["'sigma'", "did you mean 'sigma0'"]),
        ({"Rbari": 0.05}, ["did you mean 'Rbar_i'"]),
    ],
)
@pytest.mark.parametrize("geometry", GEOMETRIES)
def test_bad_parameters(geometry, kwargs, words):
    with pytest.raises(ValueError) as err:
        temporary_radius(geometry, **kwargs)
    for w in words:
        assert w in str(err.value)


SETTINGS = [
    ({"maxiter": 0}, ["'maxiter' = 0", "integer >= 1"]),  # (was ri = Ri with status 0)
    ({"maxiter": 2.5}, ["'maxiter' = 2.5", "integer >= 1"]),
    ({"nodes": 0}, ["'nodes' = 0", "integer >= 1"]),
    ({"rtol": 0.0}, ["'rtol' = 0", ">= 1e-15 and <= 0.1"]),  # (was a ZeroDivisionError in recovered_radius)
    ({"rtol": [1e-5]}, ["'rtol' = [1e-05]", "one number"]),
    ({"time_rtol": np.nan, "scene": {"attenuation": "coupled"}}, ["'time_rtol' = nan"]),  # (never ended)
    ({"time_rtol": -1.0, "scene": {"attenuation": "coupled"}}, ["'time_rtol' = -1", ">= 1e-15"]),
]


@pytest.mark.parametrize("kwargs, words", SETTINGS)
@pytest.mark.parametrize("function", ["temporary", "recovered"])
def test_bad_solver_settings_are_named_before_any_work(function, kwargs, words):
    call = (lambda **k: temporary_radius_result("ball", **k)) if function == "temporary" else \
        (lambda **k: recovered_radius_result("ball", T_recovery=600.0, **k))
    with pytest.raises(ValueError) as info:
        call(**kwargs)
    for w in words:
        assert w in str(info.value)


def test_pressure_difference_checks_its_tolerance():
    with pytest.raises(ValueError, match=r"'rtol' = nan is out of range"):
        pressure_difference("cylinder", 0.05, rtol=np.nan)


def test_bad_choices():
    with pytest.raises(ValueError, match=r"geometry 'sphere' is not allowed; allowed values: 'cylinder', 'ball'$"):
        temporary_radius("sphere")
    with pytest.raises(ValueError, match="model 'simpel'.*did you mean 'simple'"):
        temporary_radius("ball", model="simpel")
    with pytest.raises(ValueError, match="network 'first'.*allowed values"):
        pressure_difference("ball", 0.04, network="first")
    with pytest.raises(ValueError, match="quadrature 'simpson'"):
        temporary_radius_result("ball", quadrature="simpson")
    with pytest.raises(ValueError, match="'depth' = 1.5"):
        alpha_profile("ball", 1.5)
    with pytest.raises(ValueError, match="'ri' = -1"):
        pressure_difference("ball", -1.0)


def test_rbar_i_follows_given_ri():
    """Ri given without Rbar_i: Rbar_i = 3 Ri (cylinder) or 2 Ri (ball)."""
    for geometry, ratio in (("cylinder", 3.0), ("ball", 2.0)):
        a = temporary_radius(geometry, Ri=0.02)
        b = temporary_radius(geometry, Ri=0.02, Rbar_i=ratio * 0.02)
        assert a == b


def test_non_converged_points_warn_and_are_nan(monkeypatch):
    """A point that fails keeps its status in the result; temporary_radius makes it NaN, loudly."""
    from lasmp.inflation import api as solve

    res = temporary_radius_result("cylinder", T=np.array([1.0, 600.0]), maxiter=1)
    assert np.all(res.status == -2) and not np.any(res.success)
    original = solve.temporary_radius_result
    monkeypatch.setattr(solve, "temporary_radius_result", lambda *a, **k: original(*a, maxiter=1, **k))
    with pytest.warns(RuntimeWarning, match="2 point.*did not converge.*status -2"):
        x = solve.temporary_radius("cylinder", T=np.array([1.0, 600.0]))
    assert np.all(np.isnan(x))


def test_a_point_less_accurate_than_asked_is_kept_with_a_warning():
    """Status −5 (converged, error estimate above 10 rtol ri): temporary_radius returns the value, and says so."""
    res = temporary_radius_result("cylinder", nodes=3)
    assert res.status == -5 and res.error > 10 * 1e-10 * res.x
    with pytest.warns(RuntimeWarning, match=r"1 point\(s\) are less accurate than rtol asks .* status -5"):
        value = temporary_radius("cylinder", nodes=3)
    assert value == res.x


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
def test_status_minus_5_is_exactly_an_error_estimate_above_10_rtol_ri(geometry):
    """The threshold of status −5 (lasmp.status): on converged points, −5 if and only if error > 10 rtol ri —
    checked over estimates that fall on both sides of it, some between 10 and 1000 rtol ri."""
    rtol = 1e-10
    runs = [temporary_radius_result(geometry, rtol=rtol, nodes=n, sigma0=np.array([5e3, 1e5, 1e7])) for n in (3, 4, 5, 7)]
    status = np.concatenate([r.status for r in runs])
    ratio = np.concatenate([r.error / (rtol * r.x) for r in runs])
    assert np.isin(status, (0, -5)).all()
    np.testing.assert_array_equal(status == -5, ratio > 10)
    assert np.any((ratio > 10) & (ratio < 1000)) and np.any(ratio <= 10)


@pytest.mark.parametrize("call, words", [
    (lambda: temporary_radius_result("cylinder", program=[{"Rbar_i": [.05, .06]}, {"Rbar_i": [.05, .06, .07]}]),
     ["program stage 1: Rbar_i (2,)", "program stage 2: Rbar_i (3,)"]),
    (lambda: recovered_radius_result("cylinder", T_recovery=[1.0, 2.0, 3.0], B=[1e-5, 2e-5]),
     ["T_recovery (3,)", "B (2,)"]),
    (lambda: pressure_difference("cylinder", [0.04, 0.05], T=[1.0, 2.0, 3.0]), ["T (3,)", "ri (2,)"]),
    (lambda: alpha_profile("cylinder", [0.1, 0.2], T=[1.0, 2.0, 3.0]), ["T (3,)", "depth (2,)"]),
])
def test_arrays_that_do_not_broadcast_are_named_with_their_shapes(call, words):
    """Parameters, program stages and the call's own arrays alike (numpy's 'shape mismatch' named none)."""
    with pytest.raises(ValueError) as info:
        call()
    assert "do not broadcast to one shape" in str(info.value)
    for w in words:
        assert w in str(info.value)


def test_an_integer_beyond_the_largest_float_is_named():
    for T in (10**400, [1, 10**400]):
        with pytest.raises(ValueError, match=r"parameter 'T' = .* is beyond the largest float"):
            temporary_radius_result("cylinder", T=T)


@pytest.mark.parametrize("geometry", ["cylinder", "ball"])
@pytest.mark.parametrize("radii, name", [
    ({"Rbar_i": [1e200, 0.09]}, "Rbar_i"), ({"Rbar_i": 1.01e9}, "Rbar_i"), ({"Ro": 2e9}, "Ro"),
    ({"Ri": 1e300, "Ro": 2e300, "Rbar_i": 3e300}, "Ri"), ({"Ri": 1e-60, "Ro": 2e-60, "Rbar_i": 3e-60}, "Ri"),
])
def test_radii_beyond_the_verified_box_are_refused(geometry, radii, name):
    # beyond LENGTH_RANGE the powers overflowed or cancelled: R̄i = 1e200 m had crashed (a NaN panel count), then
    # given ri = Ri with status 0; R̄i = 1e120 m and Ri = 1e-60 m gave wrong radii with status 0
    with pytest.raises(ValueError, match=rf"parameter '{name}' = [^ ]+ m (\(at index \(0,\)\) )?is out of range: must be .*<= 1e\+09 m"):
        temporary_radius_result(geometry, **radii)


@pytest.mark.parametrize("ri, shown", [(1e300, "1e+300"), (1e-300, "1e-300"), ([0.04, 2e9], "2e+09")])
def test_a_current_radius_beyond_the_lengths_a_body_may_have_is_refused(ri, shown):
    # ri = 1e300 m overflowed ri^k (a RuntimeWarning), 1e-300 m rounded ri/Ri − 1 to −1 (ΔP = −inf)
    with pytest.raises(ValueError, match=rf"parameter 'ri' = {re.escape(shown)} m (\(at index \(1,\)\) )?is out of "
                                         r"range: must be >= 1e-09 m and <= 1e\+09 m"):
        pressure_difference("ball", ri)


def test_a_number_given_as_text_is_refused():
    # numpy would read "600" as 600.0 (a config's "1e5", YAML 1.1's reading of 1e5, is converted when planned)
    with pytest.raises(ValueError, match=r"parameter 'T' = '600' is not a number"):
        temporary_radius_result("cylinder", T="600")


def test_a_nan_parameter_is_said_to_be_no_number():
    from lasmp.params.checks import check_range

    with pytest.raises(ValueError, match=r"parameter 'mu1' = nan is out of range: must be > 0 Pa \(NaN is no number\)"):
        temporary_radius_result("cylinder", mu1=float("nan"))
    with pytest.raises(ValueError, match=r"parameter 'mu' = nan is out of range: must be >= 0 \(NaN is no number\)"):
        check_range("mu", float("nan"), lower=0.0)
    # without bounds (a follow_path target, a stage's load factor) it said only "must be a number", which NaN is
    with pytest.raises(ValueError, match=r"parameter 'target' = nan is out of range: must be a finite number "
                                         r"\(NaN is no number\)"):
        check_range("target", float("nan"))


@pytest.mark.parametrize("T", [np.datetime64("2020-01-01"), np.timedelta64(600, "s"), [600.0, True], [[600.0], [np.True_]],
                               np.array([600.0, "600"], dtype=object)],
                         ids=["date", "duration", "list with True", "nested np.True_", "object text"])
def test_dates_durations_and_flags_in_lists_are_no_numbers(T):
    # numpy read a date as its days since 1970, a duration as its count, True in a list as 1.0 and an object
    # array's text as its number: each was solved for as a time in seconds
    with pytest.raises(ValueError, match=r"parameter 'T' = .* is not a number or an array of numbers"):
        temporary_radius_result("cylinder", T=T)


def test_a_complex_array_is_refused_without_numpy_s_warning():
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")  # (numpy's ComplexWarning came first, from the blocks' gathering)
        with pytest.raises(ValueError, match=r"parameter 'Ri' = array\(\[0.03\+0.j\]\) is not a number"):
            temporary_radius_result("cylinder", Ri=np.array([0.03 + 0j]))


def test_solver_counts_that_are_no_integers_or_too_large_are_refused():
    # a count written as text is its number (YAML 1.1 reads a config's 1e3 as text), other text is refused;
    # nodes=10**30 raised OverflowError from int(), deep in the quadrature
    assert temporary_radius_result("cylinder", maxiter="3") == temporary_radius_result("cylinder", maxiter=3)
    with pytest.raises(ValueError, match=r"parameter 'maxiter' = 'three' is out of range: must be an integer >= 1"):
        temporary_radius_result("cylinder", maxiter="three")
    with pytest.raises(ValueError, match=r"parameter 'nodes' = 10{30} is out of range: must be an integer >= 1 "
                                         r"and <= 1000".replace("10{30}", str(10**30))):
        temporary_radius_result("cylinder", nodes=10**30)
    with pytest.raises(ValueError, match=r"parameter 'nodes' = 1001 is out of range: must be an integer >= 1 and <= 1000"):
        temporary_radius_result("cylinder", nodes=1001)


def test_a_mapping_given_as_model_is_named():
    # model= of a mapping raised "TypeError: unhashable type: 'dict'" (a mapping of options is a scene=)
    with pytest.raises(ValueError, match=r"model \{'photochemistry': 'saturated'\} is not allowed; allowed values: "
                                         r"'general', 'simple'"):
        temporary_radius_result("cylinder", model={"photochemistry": "saturated"})
