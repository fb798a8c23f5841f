"""Recovery of the strip by cleaving light (lasmp.strip.recovery): limits, closed forms, ratios, errors.

* T_recovery = 0 (or B = 0, or no recovery light) leaves the temporary shape itself;
* T_recovery → ∞ (and a huge B) cleaves every bond: the original strip, stretch 1, curvature 0;
* a uniform α (σ0 = 0) cleaved uniformly (σ0_recovery = 0) keeps α e^{−B I T_rec}: the strip
  stays flat with the closed-form stretch μ1(λ² − λ⁻²) + μ2 α((λ/λ̄)² − (λ̄/λ)²) = 0;
* fixity and recovery ratios on known values, and on the result;
* the recovered shape broadcasts with every parameter, as temporary_shape does;
* bad input is a ValueError naming the parameter, its value and what is allowed.
"""

import warnings

import numpy as np
import pytest

from lasmp.strip import fixity, recovered_shape, recovered_shape_result, recovery_ratio, temporary_shape
from lasmp.strip import temporary_shape_result

DEFAULTS = dict(stretch=1.5, H=1e-3, I0=1000.0, sigma0=5000.0, A=2e-5, T=600.0, mu1=1e6, mu2=5e6)
SHAPE = ("curvature", "angle_per_length", "stretch_mid", "stretch_front", "stretch_back", "thickness")


@pytest.mark.parametrize("change", [{"T_recovery": 0.0}, {"T_recovery": 600.0, "B": 0.0},
                                    {"T_recovery": 600.0, "I0_recovery": 0.0}])
@pytest.mark.parametrize("face", ["front", "back"])
def test_no_cleaving_dose_leaves_the_temporary_shape(change, face):
    temp = temporary_shape_result(**DEFAULTS)
    rec = recovered_shape_result(**DEFAULTS, **change, face=face)
    assert rec.status == 0
    for f in (*SHAPE, "error", "stretch_error"):  # the temporary shape itself, its error estimates too
        assert np.array_equal(getattr(rec, f), getattr(temp, f)), f
    assert rec.recovery == 0.0 and rec.recovery_curvature == 0.0


@pytest.mark.parametrize("B", [None, 1e-6])
def test_the_temporary_shape_of_a_recovery_is_temporary_shape_with_the_same_arguments(B):
    """A programming schedule that also cleaves (regime ``both``) reads B: a given B is the material's, for
    both lights; without one the programming keeps its default (0) and the recovery's is A."""
    kinetics = {"photochemistry": "kinetics"}
    schedule = [{"duration": 600.0, "regime": "both"}]
    rec = recovered_shape_result(**DEFAULTS, T_recovery=100.0, B=B, scene=kinetics, schedule=schedule)
    alone = temporary_shape_result(**DEFAULTS, scene=kinetics, schedule=schedule, **({} if B is None else {"B": B}))
    uncleaved = temporary_shape_result(**DEFAULTS, scene=kinetics, schedule=schedule)
    cleaving = temporary_shape_result(**DEFAULTS, scene=kinetics, schedule=schedule, B=2e-5)
    assert rec.temporary.curvature == alone.curvature
    assert abs(cleaving.curvature - uncleaved.curvature) > 1e-3 * abs(uncleaved.curvature)  # (the schedule reads B)
    assert rec.status == 0 and rec.recovery_curvature > 0  # (cleaving the lit face first may overshoot: > 1)


@pytest.mark.parametrize("change", [{"T_recovery": 1e12}, {"T_recovery": 600.0, "B": 1e3}])
@pytest.mark.parametrize("face", ["front", "back"])
@pytest.mark.parametrize("program", [None, [{"face": "front"}, {"face": "back", "stretch": 1.2, "T": 60.0}]])
def test_cleaving_every_bond_gives_the_original_strip(change, face, program):
    rec = recovered_shape_result(**DEFAULTS, **change, face=face, program=program)
    assert rec.status == 0
    assert abs(float(rec.temporary.curvature)) > 1.0
    assert float(rec.curvature) == 0.0 and float(rec.stretch_mid) == 1.0
    assert float(rec.thickness) == DEFAULTS["H"]
    assert float(rec.recovery) == 1.0 and float(rec.recovery_curvature) == 1.0


def test_recovery_is_gradual_and_tends_to_the_original_strip():
    T_rec = np.array([1.0, 10.0, 1e2, 1e3, 1e4, 1e5, 1e6, 1e8])
    rec = recovered_shape_result(**DEFAULTS, T_recovery=T_rec)
    assert np.all(rec.status == 0)
    assert np.all(np.diff(rec.stretch_mid[:5]) < 0) and np.all(rec.stretch_mid[:5] > 1.0)  # bonds only ever go
    assert rec.stretch_mid[4] - 1.0 < 1e-3 * (rec.temporary.stretch_mid[0] - 1.0)  # 1e4 s: nearly recovered
    assert np.all(rec.stretch_mid[5:] == 1.0)  # every bond cleaved (but the far face's e^{-L} ~ 1e-20 and less)
    assert np.all(np.abs(rec.curvature[5:]) <= 1e-18 * abs(rec.temporary.curvature[0]))
    # light on the programming face takes the front network first: the strip curls the other way
    assert np.any(rec.curvature < 0) and np.all(rec.temporary.curvature > 0)


@pytest.mark.parametrize("stretch", [0.8, 1.5, 3.0])
@pytest.mark.parametrize("T_rec, B, I_rec", [(60.0, None, None), (600.0, 1e-5, 300.0), (1e4, 2e-6, None)])
def test_uniform_alpha_cleaved_uniformly_stays_flat_with_the_closed_form_stretch(stretch, T_rec, B, I_rec):
    from scipy.optimize import brentq

    p = {**DEFAULTS, "sigma0": 0.0, "stretch": stretch}
    res = recovered_shape_result(**p, T_recovery=T_rec, B=B, I0_recovery=I_rec, sigma0_recovery=0.0)
    d = 2e-5 * 1000.0 * 600.0
    alpha = d / (1 + d) * np.exp(-(B if B is not None else 2e-5) * (I_rec if I_rec is not None else 1000.0) * T_rec)

    def f(lam):  # μ1(λ² − λ⁻²) + μ2 α((λ/λ̄)² − (λ̄/λ)²)
        return 1e6 * (lam**2 - lam**-2) + 5e6 * alpha * ((lam / stretch) ** 2 - (stretch / lam) ** 2)

    lam = brentq(f, *sorted((1.0, stretch)), xtol=1e-15, rtol=1e-15)
    assert res.status == 0 and res.curvature == 0.0 and res.temporary.curvature == 0.0
    assert float(res.stretch_mid) == pytest.approx(lam, rel=1e-14, abs=0)
    assert float(res.thickness) == pytest.approx(1e-3 / lam, rel=1e-14, abs=0)


def test_ratio_definitions_on_known_values():
    assert fixity(1.2, 1.5) == pytest.approx(0.4, rel=1e-15, abs=0)
    assert fixity(1.5, 1.5) == 1.0 and fixity(1.0, 1.5) == 0.0
    assert np.isnan(fixity(1.0, 1.0))
    assert recovery_ratio(1.2, 1.05, 1.0) == pytest.approx(0.75, rel=1e-14, abs=0)
    assert recovery_ratio(100.0, -20.0, 0.0) == pytest.approx(1.2, rel=1e-15, abs=0)  # curls the other way
    assert recovery_ratio(100.0, 100.0, 0.0) == 0.0 and np.isnan(recovery_ratio(0.0, 0.0, 0.0))
    np.testing.assert_array_equal(fixity(np.array([1.1, 1.3]), 1.5), [(1.1 - 1) / 0.5, (1.3 - 1) / 0.5])


def test_ratios_of_a_result_follow_their_definitions():
    prog = [{"face": "front", "stretch": 1.8}, {"face": "back", "stretch": 1.4, "T": 100.0}]
    rec = recovered_shape_result(**DEFAULTS, T_recovery=np.array([30.0, 300.0]), program=prog)
    t = rec.temporary
    np.testing.assert_array_equal(rec.programmed, [1.4, 1.4])  # released from the last stage's stretch
    np.testing.assert_allclose(rec.fixity, (t.stretch_mid - 1) / 0.4, rtol=1e-15)
    np.testing.assert_allclose(rec.recovery, (t.stretch_mid - rec.stretch_mid) / (t.stretch_mid - 1), rtol=1e-15)
    np.testing.assert_allclose(rec.recovery_curvature, (t.curvature - rec.curvature) / t.curvature, rtol=1e-15)


def test_recovered_shape_broadcasts_and_each_point_is_its_own_call():
    T_rec = np.array([[10.0], [300.0], [3000.0]])
    stretch = np.array([1.2, 2.0])
    faces = {}
    for face in ("front", "back"):
        res = recovered_shape(**{**DEFAULTS, "stretch": stretch}, T_recovery=T_rec, face=face)
        assert res.curvature.shape == (3, 2)
        for i, j in np.ndindex(3, 2):
            one = recovered_shape(**{**DEFAULTS, "stretch": float(stretch[j])}, T_recovery=float(T_rec[i, 0]),
                                  face=face)
            assert float(res.curvature[i, j]) == pytest.approx(float(one.curvature), rel=1e-13, abs=0)
            assert float(res.stretch_mid[i, j]) == pytest.approx(float(one.stretch_mid), rel=1e-14, abs=0)
        faces[face] = res
    assert np.all(faces["front"].curvature[1:] < faces["back"].curvature[1:])


def test_recovered_shape_is_the_result_where_converged():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        res = recovered_shape(**DEFAULTS, T_recovery=600.0)
    full = recovered_shape_result(**DEFAULTS, T_recovery=600.0)
    assert res.curvature == full.curvature and res.stretch_mid == full.stretch_mid


@pytest.mark.parametrize("change, words", [
    ({"face": "side"}, ["'face'", "'side'", "'front', 'back'"]),
    ({"T_recovery": [1.0, 2.0, 3.0], "B": [1e-5, 2e-5]}, ["do not broadcast", "T_recovery (3,)", "B (2,)"]),
    ({"T_recovery": -1.0}, ["'T_recovery'", "-1", ">= 0"]),
    ({"B": -1e-5}, ["'B'", "-1e-05", ">= 0"]),
    ({"sigma0_recovery": -1.0}, ["'sigma0_recovery'", ">= 0"]),
    ({"I0_recovery": -1.0}, ["'I0_recovery'", ">= 0"]),
    ({"scene": {"recovery_light": "current"}}, ["recovery_light", "'current'", "'temporary'"]),
    ({"program": []}, ["'program'", "empty"]),
    ({"program": [{"stretch": 1.5, "dose": 3}]}, ["stage 1", "'dose'", "'stretch', 'T', 'face', 'I0'"]),
    ({"rtol": 0.5}, ["'rtol'", "0.5"]),
])
def test_bad_input_is_refused_naming_parameter_value_and_what_is_allowed(change, words):
    kw = {"T_recovery": 60.0, **change}
    with pytest.raises(ValueError) as info:
        recovered_shape(**DEFAULTS, **kw)
    for w in words:
        assert w in str(info.value), (w, str(info.value))


def test_the_temporary_shape_refuses_the_recovery_parameters():
    with pytest.raises(ValueError, match="parameter 'T_recovery' is the recovery light's: a temporary shape does not "
                                         "read it"):
        temporary_shape(**DEFAULTS, T_recovery=60.0)


def test_a_temporary_shape_less_accurate_than_asked_makes_the_recovered_one_so():
    """A temporary status −5 passes on to the recovered shape — as for the hollow bodies — whatever the error it
    inherits (here 4.8e-16 1/m at T_rec = 1000 s, beside the temporary's 3.7e-12: the light's front has nearly
    crossed the strip); a strip stretched 4× and irradiated nearly to saturation through both faces, at rtol 1e-12."""
    res = recovered_shape_result(T_recovery=np.array([10.0, 1000.0]), rtol=1e-12, sigma0=1e3, T=10**4.5, stretch=4.0)
    assert np.all(res.temporary.status == -5)
    assert np.all(res.status == -5) and np.all(np.isfinite(res.error) & (res.error > 0))
    # and it is still recovered: bonds only go, so the stretch falls, the more the longer the light
    assert res.stretch_mid[1] < res.stretch_mid[0] < res.temporary.stretch_mid[0]


def _recovered_from(prob, temporary, rec, face, rtol, e, k):
    """(e, k) of the recovered shape from the temporary flexure (e, k) put in place of ``temporary``'s."""
    from dataclasses import replace

    from lasmp.strip import flexure
    from lasmp.strip.recovery import recover

    shape = flexure.shape(np.atleast_1d(e), np.atleast_1d(k), prob.p["H"])
    moved = replace(temporary, **{f: getattr(shape, f).reshape(prob.shape) for f in flexure.Shape.__dataclass_fields__})
    res = recover(prob, moved, rec, face, rtol)
    lam0 = float(res.stretch_front)
    return np.array([(lam0 - 1.0) * (lam0 + 1.0), float(res.angle_per_length) * prob.p["H"][0]])


@pytest.mark.parametrize("model", ["general", "simple"])
@pytest.mark.parametrize("face", [0, 1])
@pytest.mark.parametrize("T_recovery", [300.0, 3162.0, 3e4])
def test_the_recovered_shapes_sensitivity_to_the_light_is_that_of_full_solves(model, face, T_recovery):
    """∂(e, k)/∂θ of :func:`lasmp.strip.recovery.light_sensitivity` (−H⁻¹ ∂∇Π/∂θ, θ = κ_T H and the lit face's
    stretch λ_f of the temporary shape the light is frozen in) against central differences of full recovery solves
    from the temporary flexure moved by 1e-6 in κ_T H (0.14, or 0) and by 1e-6 of λ_f: a curled (general)
    and a flat (simple: α = 1, κ_T = 0) temporary strip, lit through either face, its front in the strip, half
    way and nearly across (κ_rec ~ 1e-8 of κ_T).  They agree to 3e-4 or better (1e-3 asked)."""
    from dataclasses import replace

    from lasmp.scene import resolve
    from lasmp.strip.api import solve_problem
    from lasmp.strip.problem import set_up
    from lasmp.strip.recovery import cleavage, light_sensitivity, recovery_parameters

    rtol = 1e-12
    prob = set_up(DEFAULTS, resolve(model, None))
    rec = recovery_parameters(DEFAULTS, {"T_recovery": np.asarray(T_recovery)}, prob.shape, prob.size)
    temp = solve_problem(prob, rtol)
    H = prob.p["H"][0]
    k_t = float(temp.angle_per_length) * H
    lam_f = float(temp.stretch_front if face == 0 else temp.stretch_back)
    if model == "simple":
        assert k_t == 0.0

    def solve_at(k, lam):  # the temporary flexure of θ = (k, λ_f): e from λ_f at its face (F1)
        return _recovered_from(prob, temp, rec, face, rtol, lam * lam - 1.0 + (2.0 * k if face else 0.0), k)

    base = solve_at(k_t, lam_f)
    light_on, _ = cleavage(prob, temp, rec, face)
    de_k, dk_k, de_l, dk_l = light_sensitivity(replace(prob, cleavages=[light_on]), light_on, base[:1], base[1:],
                                               np.arange(1), rtol)
    h_k, h_l = 1e-6 * max(abs(k_t), 1.0), 1e-6 * lam_f
    fd_k = (solve_at(k_t + h_k, lam_f) - solve_at(k_t - h_k, lam_f)) / (2 * h_k)
    fd_l = (solve_at(k_t, lam_f + h_l) - solve_at(k_t, lam_f - h_l)) / (2 * h_l)
    np.testing.assert_allclose(np.concatenate([de_k, dk_k]), fd_k, rtol=1e-3)
    np.testing.assert_allclose(np.concatenate([de_l, dk_l]), fd_l, rtol=1e-3)
    assert abs(fd_k[1]) > 1e-8 and abs(fd_l[1]) > 1e-8  # (a change the solves resolve: 1e-14 and more)


@pytest.mark.parametrize("face", [0, 1])
def test_flexure_depth_is_the_integral_of_the_thickness_stretch_and_plane_at_depth_inverts_it(face):
    """The current depth below the lit face is ∫ dξ'/λ(ξ') (λ(ξ)² = λ(0)² − 2kξ, F1): checked against scipy's
    quad from either face of a hard-curled flexure (λ(1) = λ(0)/3); :func:`plane_at_depth` takes it back to ξ."""
    from scipy.integrate import quad

    from lasmp.strip.recovery import flexure_depth, plane_at_depth

    lf, k = 2.4, 2.56  # λ(1)² = 5.76 − 5.12 = 0.64
    lb = np.sqrt(lf * lf - 2 * k)
    xi = np.array([0.0, 0.1, 0.37, 0.8, 0.99, 1.0])
    depth = flexure_depth(xi, lf, lb, k, face)
    lam = lambda x: np.sqrt(lf * lf - 2 * k * x)  # noqa: E731
    exact = [quad(lambda x: 1 / lam(x), *((0.0, x) if face == 0 else (x, 1.0)), epsabs=1e-15, epsrel=1e-13)[0] for x in xi]
    np.testing.assert_allclose(depth, exact, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(plane_at_depth(depth, lf, lb, k, face), xi, rtol=1e-13, atol=1e-15)
