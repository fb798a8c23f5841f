"""Multi-stage programming of the strip (lasmp.strip.program): tests that could fail.

* one stage is today's temporary shape, bit for bit, from either face (the back face: the mirror
  image, curvature of the other sign);
* two stages on one face at one stretch and intensity are one stage of the summed time
  (f = 1/(1 + d1 + d2));
* the two faces lit with mirrored doses at one stretch give a flat strip (symmetric networks):
  curvature 0 to ~1e-12 of a one-face curvature, and the fixed stretch of the flat closed form
  μ1(λ² − λ⁻²) + μ2 ᾱ((λ/λ̄)² − (λ̄/λ)²) = 0 with ᾱ the thickness mean of 1 − 1/(1 + d1 + d2),
  computed here independently (mpmath quadrature, the quadratic in λ²);
* malformed programmes are ValueErrors naming the stage, key, value and what is allowed.
"""

import mpmath as mp
import numpy as np
import pytest

from lasmp.strip import recovered_shape_result, temporary_shape, temporary_shape_result

DEFAULTS = dict(stretch=1.5, H=1e-3, I0=1000.0, sigma0=5000.0, A=2e-5, T=600.0, mu1=1e6, mu2=5e6)
FIELDS = ("curvature", "angle_per_length", "stretch_mid", "stretch_front", "stretch_back", "thickness", "status")


@pytest.mark.parametrize("p", [DEFAULTS, dict(DEFAULTS, stretch=np.array([1.2, 2.0]), T=np.array([[10.0], [1e4]])),
                               dict(DEFAULTS, sigma0=0.0)])
def test_one_stage_is_the_model_without_a_programme_bit_for_bit(p):
    plain = temporary_shape_result(**p)
    for program in ([{}], [{"face": "front"}], [{"stretch": p["stretch"], "T": p["T"], "I0": p["I0"]}]):
        staged = temporary_shape_result(**p, program=program)
        for f in FIELDS:
            assert np.array_equal(getattr(staged, f), getattr(plain, f)), f


def test_one_stage_through_the_back_face_is_the_mirror_image():
    front = temporary_shape_result(**DEFAULTS)
    back = temporary_shape_result(**DEFAULTS, program=[{"face": "back"}])
    assert back.status == 0 and float(front.curvature) > 10.0
    assert float(back.curvature) == pytest.approx(-float(front.curvature), rel=1e-12, abs=0)
    assert float(back.stretch_mid) == pytest.approx(float(front.stretch_mid), rel=1e-13, abs=0)
    assert float(back.stretch_front) == pytest.approx(float(front.stretch_back), rel=1e-13, abs=0)


@pytest.mark.parametrize("T1, T2", [(50.0, 50.0), (10.0, 590.0), (1e3, 3e4)])
@pytest.mark.parametrize("face", ["front", "back"])
def test_two_stages_on_one_face_are_one_stage_of_the_summed_time(T1, T2, face):
    two = temporary_shape_result(**DEFAULTS, rtol=1e-12, program=[{"T": T1, "face": face}, {"T": T2, "face": face}])
    one = temporary_shape_result(**DEFAULTS, rtol=1e-12, program=[{"T": T1 + T2, "face": face}])
    assert two.status == 0 and one.status == 0
    assert float(two.curvature) == pytest.approx(float(one.curvature), rel=1e-11, abs=0)
    assert float(two.stretch_mid) == pytest.approx(float(one.stretch_mid), rel=1e-13, abs=0)


def mean_bonded(p, T_front, T_back):
    """ᾱ = (1/H)∫ (1 − 1/(1 + d1 + d2)) dX, d = A I0 T e^{−σ0 depth/λ̄}, by mpmath (30 digits)."""
    with mp.workdps(30):
        H, lam, s = mp.mpf(p["H"]), mp.mpf(p["stretch"]), mp.mpf(p["sigma0"])
        def f(X):
            d1 = p["A"] * p["I0"] * T_front * mp.exp(-s * X / lam)
            d2 = p["A"] * p["I0"] * T_back * mp.exp(-s * (H - X) / lam)
            return 1 - 1 / (1 + d1 + d2)
        return mp.quad(f, mp.linspace(0, H, 21)) / H


def flat_stretch(mu1, mu2_alpha, stretch):
    """λ of μ1(λ² − λ⁻²) + μ2ᾱ((λ/λ̄)² − (λ̄/λ)²) = 0: λ⁴ = (μ1 + μ2ᾱ λ̄²)/(μ1 + μ2ᾱ/λ̄²)."""
    with mp.workdps(30):
        return mp.sqrt(mp.sqrt((mu1 + mu2_alpha * stretch**2) / (mu1 + mu2_alpha / stretch**2)))


@pytest.mark.parametrize("p", [DEFAULTS, dict(DEFAULTS, stretch=2.5, sigma0=2e4, mu2=5e7),
                               dict(DEFAULTS, stretch=0.8, T=20.0)])
def test_mirrored_doses_from_the_two_faces_give_a_flat_strip_with_the_closed_form_stretch(p):
    T = p["T"]
    for order in (("front", "back"), ("back", "front")):
        res = temporary_shape_result(**p, program=[{"face": order[0]}, {"face": order[1]}])
        one_face = temporary_shape_result(**p)
        assert res.status == 0
        assert abs(float(res.curvature)) <= 1e-12 * abs(float(one_face.curvature))
        alpha = mean_bonded(p, T, T)
        lam = flat_stretch(mp.mpf(p["mu1"]), mp.mpf(p["mu2"]) * alpha, mp.mpf(p["stretch"]))
        assert float(res.stretch_mid) == pytest.approx(float(lam), rel=1e-12, abs=0)
        assert float(res.stretch_front) == pytest.approx(float(res.stretch_back), rel=1e-12, abs=0)


def test_a_stage_after_a_nearly_saturating_one_forms_its_network_to_a_few_ulps():
    """The free fraction after stage 1 is f1 = 1/(1 + d1), not 1 − α1: at d1 = 1e11 (f1 ≈ 1e-11) the
    difference keeps f1 to ~1e-5 of itself, and α2 = f1² d2/(1 + f1 d2), ∝ f1², to ~2e-5.  α of both
    stages, at nodes through the thickness, against the closed forms in mpmath (40 digits), to 1e-15 and
    1e-14 (the light e^{−x} carries ε x/2 of its own)."""
    from lasmp.strip.problem import set_up

    d1, d2 = 1e11, 3e10  # doses on the lit face (A I0 T)
    prog = [{"T": d1 / (DEFAULTS["A"] * DEFAULTS["I0"]), "stretch": 1.5},
            {"T": d2 / (DEFAULTS["A"] * DEFAULTS["I0"]), "stretch": 0.7}]
    prob = set_up(DEFAULTS, program=prog)
    xi = np.linspace(0.0, 1.0, 7)[None, :]
    alpha1, alpha2 = prob.extents(xi, np.zeros((1, 1), dtype=int))
    with mp.workdps(40):
        for x, a1, a2 in zip(xi[0], alpha1[0], alpha2[0]):
            # both stages through the front face, at the depth X/λ_j of their own block
            l1, l2 = (mp.exp(-mp.mpf(DEFAULTS["sigma0"]) * DEFAULTS["H"] * mp.mpf(x) / s["stretch"]) for s in prog)
            f1 = 1 / (1 + d1 * l1)
            assert float(a1) == pytest.approx(float(1 - f1), rel=1e-15, abs=0)
            assert float(a2) == pytest.approx(float(f1**2 * d2 * l2 / (1 + f1 * d2 * l2)), rel=1e-14, abs=0)


def test_a_programme_broadcasts_with_the_parameters_and_each_point_is_its_own_call():
    T2 = np.array([10.0, 100.0, 1000.0])
    stretch = np.array([[1.2], [1.8]])
    prog = [{"face": "front"}, {"face": "back", "T": T2, "stretch": 1.4}]
    res = temporary_shape(**{**DEFAULTS, "stretch": stretch}, program=prog)
    assert res.curvature.shape == (2, 3)
    for i, j in np.ndindex(2, 3):
        one = temporary_shape(**{**DEFAULTS, "stretch": float(stretch[i, 0])},
                              program=[{"face": "front"}, {"face": "back", "T": float(T2[j]), "stretch": 1.4}])
        assert float(res.curvature[i, j]) == pytest.approx(float(one.curvature), rel=1e-13, abs=1e-12)
        assert float(res.stretch_mid[i, j]) == pytest.approx(float(one.stretch_mid), rel=1e-14, abs=0)


@pytest.mark.parametrize("program, words", [
    ([], ["'program'", "empty", "'stretch'"]),
    ({"T": 1.0}, ["'program'", "list"]),
    ([{"time": 1.0}], ["stage 1", "'time'", "'T'"]),
    ([{}, {"face": "side"}], ["stage 2", "'side'", "'front', 'back'"]),
    ([{"T": -1.0}], ["stage 1", "'T'", "-1", ">= 0"]),
    ([{"stretch": 0.0}], ["stage 1", "'stretch'"]),
    (["front"], ["stage 1", "mapping"]),
])
def test_malformed_programmes_are_refused_saying_what_is_allowed(program, words):
    with pytest.raises(ValueError) as info:
        temporary_shape(**DEFAULTS, program=program)
    for w in words:
        assert w in str(info.value), (w, str(info.value))


@pytest.mark.parametrize("call, words", [
    (lambda prog: temporary_shape_result(**DEFAULTS, program=prog), []),
    (lambda prog: recovered_shape_result(**DEFAULTS, program=prog, T_recovery=np.ones(5)), ["T_recovery (5,)"]),
])
def test_stage_arrays_that_do_not_broadcast_are_named_with_their_shapes(call, words):
    """(numpy's 'shape mismatch: ... arg 0 with shape (3,) and arg 1 with shape (4,)' named none of them)"""
    with pytest.raises(ValueError) as info:
        call([{"T": np.ones(3)}, {"T": np.ones(4), "face": "back"}])
    for w in ["do not broadcast to one shape", "program stage 1: T (3,)", "program stage 2: T (4,)", *words]:
        assert w in str(info.value), (w, str(info.value))
    with pytest.raises(ValueError, match=r"program stage 2: stretch \(4,\).*T_recovery \(5,\)"):
        recovered_shape_result(**DEFAULTS, program=[{}, {"stretch": np.full(4, 1.2)}], T_recovery=np.ones(5))


def test_a_programme_takes_kinetics_without_a_schedule_and_refuses_one_with_it():
    """Kinetics with formation only is the closed form (1.22 with B = 0 integrates to (2.5)), so a programme
    of two stages under ``kinetics`` without a schedule is the closed form's programme; a schedule cannot be
    split into the stages' irradiations, and a programme of several stages refuses it."""
    program = [{"T": 200.0}, {"face": "back", "stretch": 1.2, "T": 60.0}]
    kinetics = temporary_shape_result(**DEFAULTS, program=program, scene={"photochemistry": "kinetics"})
    closed = temporary_shape_result(**DEFAULTS, program=program, scene={"photochemistry": "closed_form"})
    assert kinetics.status == 0 and float(closed.curvature) != 0.0
    assert float(kinetics.curvature) == pytest.approx(float(closed.curvature), rel=1e-12, abs=0)
    assert float(kinetics.stretch_mid) == pytest.approx(float(closed.stretch_mid), rel=1e-14, abs=0)
    with pytest.raises(ValueError, match="with a schedule"):
        temporary_shape_result(**{k: v for k, v in DEFAULTS.items() if k != "T"}, program=program,
                               scene={"photochemistry": "kinetics"}, schedule=[(600.0,)])
