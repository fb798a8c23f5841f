"""K* from the light: the dose through the scene's photochemistry and attenuation, averaged over
the hinge thickness — against independent integrals, K* given directly, and bad input."""

import numpy as np
import pytest
from scipy.integrate import quad

from lasmp.origami import patterns, shape_memory_cycle
from lasmp.origami.irradiation import Light, Thickness, programme
from lasmp.scene import Scene

DEFAULTS = {"I0": 1000.0, "T": 600.0, "A": 2e-5, "sigma0": 5000.0, "t_hinge": 5e-4}


def closed_form(A, I, T):
    return A * I * T / (1 + A * I * T)  # (2.5)


def alpha_bar(weight, A, I0, T, sigma0, t):
    """∫ weight(ζ) α(ζ) dζ over the thickness, ζ = s − ½, I = I0 e^{−σ0 t s} (1.15), α of (2.5)."""
    return quad(lambda s: weight(s - 0.5) * closed_form(A, I0 * np.exp(-sigma0 * t * s), T), 0.0, 1.0,
                epsabs=1e-14, epsrel=1e-13)[0]


def bending(z):
    return 12.0 * z**2


def membrane(z):
    return 1.0


def fold_kstar(problem=None, scene=None, **light):
    """K* of the folds that :func:`programme` gives (no cycle), per fold."""
    problem = problem or patterns.bird()
    families = {f.name: f for f in problem.model().families}
    prog = programme(problem, families, ["folds"], Scene.coerce(scene or {}), light=light)
    return prog.moduli("folds", prog.stage(0)["folds"])


def test_the_light_gives_the_thickness_average_of_the_closed_form():
    p = patterns.bird()
    r = shape_memory_cycle(p, light={})
    expected = p.Kstar * alpha_bar(bending, **{k: DEFAULTS[k] for k in ("A", "I0", "T", "sigma0")},
                                   t=DEFAULTS["t_hinge"])
    assert r.ok and r.Kstar[0] == pytest.approx(expected, rel=1e-11, abs=0)
    assert 0.5 * p.Kstar < r.Kstar[0] < p.Kstar  # partly formed and attenuated
    assert r.history.attrs["Kstar"] == r.Kstar[0] and r.history["fold_Kstar"].values[0] == r.Kstar[0]


def test_the_quadrature_integrates_the_weights_and_a_sharp_front():
    for optical in (0.0, 0.3, 2.5, 40.0, 1000.0):
        q = Thickness.for_decay(optical)
        assert q.membrane.sum() == pytest.approx(1.0, rel=1e-14, abs=0) and q.bending.sum() == pytest.approx(1.0, rel=1e-13, abs=0)
    # a dose whose front lies well inside a strongly attenuating hinge
    light = {"T": 1e5, "sigma0": 4e4, "t_hinge": 5e-4}
    expected = 2.0 * alpha_bar(bending, A=2e-5, I0=1000.0, T=1e5, sigma0=4e4, t=5e-4)
    assert fold_kstar(**light)[0] == pytest.approx(expected, rel=1e-8, abs=0)


def test_the_thickness_quadrature_of_a_steep_dose_matches_closed_forms():
    """α(s) = d e^{−τ s}/(1 + d e^{−τ s}) through a hinge of optical thickness τ = 20: its mean is
    ln((1 + d)/(1 + d e^{−τ}))/τ in closed form, its bending average 12∫(s − ½)² α ds by mpmath."""
    import mpmath

    tau, d = 20.0, 1.0
    q = Thickness.for_decay(tau)
    alpha = d * np.exp(-tau * q.depth) / (1.0 + d * np.exp(-tau * q.depth))
    mean = np.log((1.0 + d) / (1.0 + d * np.exp(-tau))) / tau
    mpmath.mp.dps = 30
    bend = 12 * mpmath.quad(lambda s: (s - 0.5) ** 2 * d * mpmath.exp(-tau * s) / (1 + d * mpmath.exp(-tau * s)),
                            [0, 0.05, 0.1, 0.2, 0.5, 1])
    assert alpha @ q.membrane == pytest.approx(mean, rel=1e-14, abs=0)
    assert alpha @ q.bending == pytest.approx(float(bend), rel=1e-14, abs=0)


@pytest.mark.parametrize("tau", [1e3, 3e3, 1e4, 1e5])
@pytest.mark.parametrize("d", [1e-6, 12.0, 1e8, 1e40])
def test_a_hinge_many_e_foldings_thick_keeps_its_averages(tau, d):
    """The audit's case: 256 intervals over the whole thickness lost accuracy from τ ≈ 128 on, silently (3e-5
    at τ = 3000, 99 % at 1e5).  Against the closed-form mean and an mpmath bending average (30 digits, with
    breakpoints at the front x = ln d)."""
    import mpmath

    mpmath.mp.dps = 30
    q = Thickness.for_decay(tau, d)
    alpha = d * np.exp(-tau * q.depth) / (1.0 + d * np.exp(-tau * q.depth))
    dm = mpmath.mpf(d)
    mean = mpmath.log((1 + dm) / (1 + dm * mpmath.exp(-tau))) / tau
    front = float(mpmath.log(dm)) / tau
    points = sorted({0.0, 1.0, *(min(1.0, max(0.0, front + k / tau)) for k in (-40, -10, -3, -1, 0, 1, 3, 10, 40, 80))})
    bend = 12 * mpmath.quad(lambda s: (s - 0.5) ** 2 * dm * mpmath.exp(-tau * s) / (1 + dm * mpmath.exp(-tau * s)),
                            points)
    assert alpha @ q.membrane == pytest.approx(float(mean), rel=1e-13, abs=0)
    assert alpha @ q.bending == pytest.approx(float(bend), rel=1e-13, abs=0)
    assert q.depth.size <= 8 * (2 * 271 + 1)  # at most ln(1e100) + 40 e-foldings resolved, whatever τ


def test_the_cycle_resolves_a_thick_hinge_from_its_own_dose():
    # σ0 t_hinge = 1e4 (σ0 = 2e7 1/m): K* against the independent integral of (2.5) through the thickness
    light = {"sigma0": 2e7, "t_hinge": 5e-4}
    expected = 2.0 * alpha_bar(bending, A=2e-5, I0=1000.0, T=600.0, sigma0=2e7, t=5e-4)
    assert fold_kstar(**light)[0] == pytest.approx(expected, rel=1e-8, abs=0)


def test_kstar_given_directly_is_the_saturated_uniform_light():
    p = patterns.kresling()
    direct = shape_memory_cycle(p, Kstar=5.0, scene={"light_reactive": ["folds", "bars"]})
    light = shape_memory_cycle(p, light={"K2": 5.0}, scene={"light_reactive": ["folds", "bars"],
                                                            "photochemistry": "saturated"})
    assert direct.ok and light.ok
    np.testing.assert_array_equal(light.Kstar, direct.Kstar)
    np.testing.assert_allclose(light.nodes_temporary, direct.nodes_temporary, rtol=1e-12, atol=1e-15)
    # and the light's K* given back directly: the same cycle to round-off
    made = shape_memory_cycle(p, light={})
    again = shape_memory_cycle(p, Kstar=float(made.Kstar[0]))
    np.testing.assert_allclose(again.nodes_temporary, made.nodes_temporary, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(again.history.response.values, made.history.response.values, rtol=1e-12)


def test_every_photochemistry_and_attenuation_applies():
    kinetics = fold_kstar(scene={"photochemistry": "kinetics"})
    assert kinetics[0] == pytest.approx(fold_kstar()[0], rel=1e-12, abs=0)  # one formation phase = (2.5)
    assert fold_kstar(scene={"photochemistry": "saturated"})[0] == 2.0  # α = 1: K2
    clear = fold_kstar(scene={"attenuation": "none"})[0]
    assert clear == pytest.approx(2.0 * closed_form(2e-5, 1000.0, 600.0), rel=1e-14, abs=0)  # uniform α
    assert fold_kstar(sigma0=0.0)[0] == clear


@pytest.mark.parametrize("name, values", [("T", np.geomspace(1.0, 1e6, 13)), ("I0", np.geomspace(1.0, 1e6, 13))])
def test_kstar_grows_with_the_irradiation_time_and_the_intensity(name, values):
    k = np.array([fold_kstar(**{name: v})[0] for v in values])
    assert np.all(np.diff(k) > 0) and k[-1] < 2.0 and k[-1] > 0.99 * 2.0 and k[0] < 0.01 * 2.0


def test_kstar_falls_with_the_optical_thickness_and_depends_on_it_alone():
    products = np.array([0.0, 0.5, 1.0, 2.5, 5.0, 10.0, 50.0])
    k = np.array([fold_kstar(sigma0=5000.0, t_hinge=x / 5000.0 if x else 5e-4)[0] if x else
                  fold_kstar(sigma0=0.0)[0] for x in products])
    assert np.all(np.diff(k) < 0)
    assert fold_kstar(sigma0=2500.0, t_hinge=8e-4)[0] == pytest.approx(fold_kstar(sigma0=5000.0, t_hinge=4e-4)[0],
                                                                       rel=1e-13, abs=0)


def test_a_mask_lights_only_its_folds():
    p = patterns.beelze()
    r = shape_memory_cycle(p, light={"mask": {"folds": [0, 2]}})
    assert r.ok and r.Kstar[0] > 0 and r.Kstar[2] == r.Kstar[0] and r.Kstar[1] == 0 and r.Kstar[3] == 0
    boolean = shape_memory_cycle(p, light={"mask": {"folds": np.array([True, False, True, False])}})
    np.testing.assert_array_equal(boolean.nodes_temporary, r.nodes_temporary)
    dark = shape_memory_cycle(p, light={"I0": 0.0})
    assert np.all(dark.Kstar == 0) and np.allclose(dark.nodes_temporary, p.nodes, atol=1e-9)


@pytest.mark.parametrize("kwargs, message", [
    ({"light": {"T": -1.0}}, r"parameter 'T' = -1 s is out of range: must be >= 0 s"),
    ({"light": {"I0": -5.0}}, r"parameter 'I0' = -5 W/m\^2 is out of range: must be >= 0"),
    ({"light": {"t_hinge": 0.0}}, r"parameter 't_hinge' = 0 m is out of range: must be > 0 m"),
    ({"stages": [{"T": -2.0}]}, r"parameter 'T' = -2 s is out of range"),
    ({"stages": [{"I0": -1.0}]}, r"parameter 'I0' = -1 W/m\^2 is out of range"),
    ({"recovery": -1.0}, r"parameter 'T_recovery' = -1 s is out of range: must be >= 0 s"),
    ({"recovery": {"I_recovery": -3.0, "T_recovery": 1.0}}, r"parameter 'I_recovery' = -3 W/m\^2 is out of range"),
    ({"recovery": -np.inf}, r"parameter 'T_recovery' = -inf s is out of range"),  # (+inf: complete cleavage)
    ({"recovery": {"T_recovery": 1.0, "steps": 0}}, r"recovery steps = 0 is not allowed: must be an integer >= 1"),
    # (inf was an OverflowError, None a TypeError)
    ({"recovery": {"T_recovery": 1.0, "steps": np.inf}}, r"recovery steps = inf is not allowed: must be an integer >= 1"),
    ({"recovery": {"T_recovery": 1.0, "steps": None}}, r"recovery steps = None is not allowed: must be an integer >= 1"),
    # one number each (a list was a TypeError from float(), a string one from numpy's isposinf)
    ({"light": {"T": [1.0, 2.0]}}, r"parameter 'T' = \[1.0, 2.0\] is not allowed: must be one number"),
    ({"stages": [{"I0": [1.0, 2.0]}]}, r"parameter 'I0' = \[1.0, 2.0\] is not allowed: must be one number"),
    ({"stages": [{"load_factor": [0.5, 1.0]}]}, r"parameter 'stage 0: load_factor' = \[0.5, 1.0\] is not allowed: "
                                                r"must be one number"),
    ({"recovery": {"T_recovery": "600"}}, r"parameter 'T_recovery' = '600' is not a number"),
    ({"light": {"mask": {"folds": []}}}, r"mask 'folds' = \[\] is empty: name at least one element \(the folds are "
                                         r"numbered 0 … 3\)"),
    ({"light": {"mask": {"folds": [1, 4]}}}, r"mask 'folds': element 4 is out of range: the folds are numbered 0 … 3"),
    ({"light": {"mask": {"folds": [-1]}}}, r"mask 'folds': element -1 is out of range"),
    ({"light": {"mask": {"fold": [0]}}}, r"mask: unknown family 'fold' \(did you mean 'folds'\?\); allowed: 'folds', "
                                         r"'bars', 'bending'"),
    ({"light": {"mask": {"bars": [0]}}}, r"mask: the family 'bars' is not light-reactive in this scene"),
    ({"light": {"mask": {"folds": [0.5]}}}, r"mask 'folds' = \[0.5\] is not allowed: give element indices"),
    ({"light": {"Tt": 1.0}}, r"light: unknown key 'Tt' \(did you mean 'T'\?\)"),
    ({"stages": [{"load": 1.0}]}, r"stage: unknown key 'load'"),
    ({"stages": []}, r"stages = \[\] is not allowed: give a non-empty list"),
    ({"light": {}, "Kstar": 1.0}, r"give either Kstar= .* or light="),
    ({"scene": {"light_reactive": ["folds", "hinges"]}}, r"light_reactive 'hinges' is not allowed; allowed values: "
                                                         r"'folds', 'bars', 'bending'"),
])
def test_bad_light_input_names_it_its_value_and_what_is_allowed(kwargs, message):
    with pytest.raises(ValueError, match=message):
        shape_memory_cycle(patterns.beelze(), **kwargs)


def test_light_coerces_and_checks():
    assert Light.coerce(None) == Light() and Light.coerce({"T": 1.0}).T == 1.0
    with pytest.raises(ValueError, match=r"light = 3 is not allowed"):
        Light.coerce(3)


@pytest.mark.parametrize("photochemistry", ["closed_form", "kinetics"])
@pytest.mark.parametrize("kwargs, message", [
    ({"light": {"A": 1e305}}, r"the photo-dose \(rate constant × time × intensity at the lit surface\) of the light "
                              r"\((closed_form|kinetics) law\) is inf \(A = 1e\+305, T = 600, I0 = 1000\): at most "
                              r"1e\+100 is allowed"),
    ({"light": {"A": 1e300, "T": 1e10}}, r"photo-dose .* is inf \(A = 1e\+300, T = 1e\+10, I0 = 1000\)"),
    ({"light": {"A": 1e95}}, r"photo-dose .* is 6e\+100 \(A = 1e\+95, T = 600, I0 = 1000\): at most 1e\+100"),
    ({"light": {"A": 1e150}, "stages": [{"T": 1e150, "I0": 1e10}, {"T": 1e150, "I0": 1e5}]},
     r"photo-dose .* of the light's 2 stages .* is inf \(A = 1e\+150, T = 1.00001e\+150, I0 = 1e\+10\)"),
])
def test_a_photo_dose_that_overflows_is_refused_before_any_step(photochemistry, kwargs, message):
    """light={"A": 1e305}: A·T·I0 overflowed, α = inf/inf = NaN, and the cycle ended with status 2 "tangent stiffness
    singular" and K* = NaN."""
    from lasmp.origami.cycle import check_cycle

    for call in (shape_memory_cycle, check_cycle):
        with pytest.raises(ValueError, match=message):
            call(patterns.bird(), scene={"photochemistry": photochemistry}, **kwargs)


def test_a_huge_formation_constant_is_fine_when_the_dose_is_finite_or_not_read():
    bright = shape_memory_cycle(patterns.bird(), light={"A": 1e90})  # A T I0 = 6e95 ≤ 1e100: α = 1 to round-off
    assert bright.ok and np.all(np.isfinite(bright.Kstar)) and bright.Kstar[0] == pytest.approx(2.0, rel=1e-15)
    saturated = shape_memory_cycle(patterns.bird(), light={"A": 1e305}, scene={"photochemistry": "saturated"})
    assert saturated.ok and saturated.Kstar[0] == 2.0  # A accepted without effect
    dark = shape_memory_cycle(patterns.bird(), light={"A": 1e305, "I0": 0.0})  # no light: no dose
    assert dark.ok and dark.Kstar[0] == 0.0


def test_a_modulus_that_is_not_finite_never_reaches_the_mechanics():
    p = patterns.bird()
    present = {f.name: f for f in p.model().families}
    prog = programme(p, present, ["folds"], Scene(), light={"T": 1.0})
    with pytest.raises(ValueError, match=r"the folds' second network: the modulus of element 0 is nan \(not finite\)"):
        prog.moduli("folds", np.full((1, prog.thickness.depth.size), np.nan))


@pytest.mark.parametrize("time", [30.0, 100.0])
def test_the_cleaving_light_is_attenuated_through_the_thickness_with_kstar_given_directly(time):
    """``Kstar=`` is the saturated, uniform network, but the cleaving light is attenuated through the
    thickness all the same (module docstring): after a time t of it the folds' K* is
    K* ∫ 12 ζ² exp(−B I_r e^{−σ0 t_hinge s} t) ds (1.22 with formation off), not the lit face's fraction."""
    problem = patterns.bird()
    families = {f.name: f for f in problem.model().families}
    B, I_r = 4e-5, 500.0  # a dose of 2 at the lit face after 100 s; σ0 t_hinge = 2.5 (the defaults)
    prog = programme(problem, families, ["folds"], Scene(), Kstar=2.0,
                     recovery={"T_recovery": 100.0, "I_recovery": I_r, "B": B})
    left = prog.moduli("folds", prog.cleaved(prog.stage(0)["folds"], time))
    expected = 2.0 * quad(lambda s: bending(s - 0.5) * np.exp(-B * I_r * np.exp(-5000.0 * 5e-4 * s) * time), 0.0, 1.0,
                          epsabs=1e-14, epsrel=1e-13)[0]
    assert left[0] == pytest.approx(expected, rel=1e-10, abs=0)


def test_a_mask_mixing_flags_and_indices_is_refused():
    from lasmp.origami.lighting import lit_elements

    # numpy reads [True, 2] as the indices [1, 2]
    with pytest.raises(ValueError, match=r"mask 'folds' = \[True, 2\] mixes True/False with indices"):
        lit_elements({"folds": [True, 2]}, {"folds": 4})
    assert lit_elements({"folds": [True, False, False, True]}, {"folds": 4})["folds"].tolist() == [True, False, False, True]
    assert lit_elements({"folds": [0, 3]}, {"folds": 4})["folds"].tolist() == [True, False, False, True]


def test_a_recovery_time_is_one_number_in_any_of_numpys_forms():
    """recovery=np.array(5.0) (a 0-d array) was refused while np.float64(5.0) was taken."""
    from lasmp.origami.cycle import check_cycle
    from lasmp.origami.lighting import Recovery

    for value in (5, 5.0, np.float64(5.0), np.float32(5.0), np.int64(5), np.array(5.0), np.array(5)):
        assert Recovery.coerce(value) == Recovery(T_recovery=5.0), repr(value)
        check_cycle(patterns.beelze(), recovery=value)
    assert Recovery.coerce(np.array(np.inf)).T_recovery == np.inf  # (complete cleavage)
    for value in (np.array([5.0]), np.array(True), True, "5"):  # (not one number)
        with pytest.raises(ValueError, match=r"recovery = .* is not allowed: give T_recovery \(s\) or a mapping"):
            Recovery.coerce(value)
    with pytest.raises(ValueError, match=r"parameter 'T_recovery' = np.complex128\(5\+1j\) is not a number"):
        check_cycle(patterns.beelze(), recovery=np.complex128(5 + 1j))  # (float() dropped the imaginary part)


@pytest.mark.parametrize("kwargs, message", [
    ({"light": {"T": np.nan}}, r"parameter 'T' = nan is not finite: must be a finite number >= 0 s$"),
    ({"light": {"I0": np.array(np.nan)}}, r"parameter 'I0' = nan is not finite: must be a finite number >= 0 W/m\^2$"),
    ({"light": {"t_hinge": np.nan}}, r"parameter 't_hinge' = nan is not finite: must be a finite number > 0 m$"),
    ({"light": {"T": np.inf}}, r"parameter 'T' = inf is not finite: must be a finite number >= 0 s$"),
    ({"stages": [{"T": np.nan}]}, r"parameter 'T' = nan is not finite: must be a finite number >= 0 s$"),
    ({"stages": [{"I0": np.inf}]}, r"parameter 'I0' = inf is not finite: must be a finite number >= 0 W/m\^2$"),
    ({"recovery": np.nan}, r"parameter 'T_recovery' = nan is not finite: must be a number >= 0 s "
                           r"\(inf: complete cleavage\)$"),
    ({"recovery": {"T_recovery": 1.0, "I_recovery": np.nan}}, r"parameter 'I_recovery' = nan is not finite: must be "
                                                              r"a finite number >= 0 W/m\^2$"),
])
def test_a_light_value_that_is_not_finite_is_named_with_its_range(kwargs, message):
    """light={"T": nan} said "must be a number", which NaN (a float) seems to be, and gave no range."""
    with pytest.raises(ValueError, match=message):
        shape_memory_cycle(patterns.beelze(), **kwargs)
