"""Programmes and recovery against the independent mpmath reference (lasmp.strip.reference, 30 digits).

The reference finds the stationary point of the strip's energy with its own light, its own
stage kinetics and, for recovery, the cleaving light at the *radial* depth |r(0) − r(X)| (or
|r(X) − r(H)|) of its own temporary flexure — the fast path uses 2X/(λ(0) + λ(X)), the
programme's closed forms and the stress equations (F3).  Points: the defaults lit for recovery
through either face, a steep cleaving layer, a thin one (σ0 H/λ̄ ≈ 40), a strip nearly recovered
(its cleaving front beyond the far face: what is left is a sliver there), a compressed strip,
a two-stage programme from the two faces at two stretches, with its recovery, a stiff second
stage after a nearly saturating first one, and thin layers (3e-9 of the thickness) on both faces.
Curvature and mid-surface stretch within 1e-10 relative, the error estimate bounding the error.
"""

import functools

import numpy as np
import pytest

from lasmp.strip import recovered_shape_result, reference, temporary_shape_result

BASE = dict(stretch=1.5, H=1e-3, I0=1000.0, sigma0=5000.0, A=2e-5, T=600.0, mu1=1e6, mu2=5e6)
TWO = [{"stretch": 1.8, "T": 600.0, "face": "front"}, {"stretch": 1.4, "T": 100.0, "face": "back"}]
SATURATING = [{"stretch": 1.5, "T": 5e9, "face": "front"}, {"stretch": 0.7, "T": 5e9, "face": "front"}]
THIN_BOTH = [{"stretch": 1.5, "T": 2.07e7 / 2e-2, "face": "front"}, {"stretch": 2.05, "T": 2.65e8 / 2e-2, "face": "back"}]

CASES = {  # name: (parameters, programme or None, recovery or None)
    "front": (BASE, None, dict(T_recovery=600.0, face="front")),
    "back": (BASE, None, dict(T_recovery=600.0, face="back")),
    "steep-layer": (BASE, None, dict(T_recovery=60.0, sigma0_recovery=2e4, face="front")),
    "thin": (dict(BASE, sigma0=1e5, stretch=2.5), None, dict(T_recovery=1e3, sigma0_recovery=1e5, B=5e-5,
                                                             face="front")),
    "nearly-recovered": (BASE, None, dict(T_recovery=2e4, face="front")),
    "compressed": (dict(BASE, stretch=0.8), None, dict(T_recovery=300.0, I0_recovery=300.0, face="front")),
    "two-stage": (BASE, TWO, None),
    "two-stage-recovered": (BASE, TWO, dict(T_recovery=300.0, face="back")),
    # a first stage of dose 1e8 leaves f ≈ 1e-8 free, and a stiff second network (μ2 α2 ~ μ1) at another stretch
    # rests on f² — f as 1 − α1 had it to 1e-8 of itself: 73 rtol off, status −5 with an estimate 5.8x too small
    "saturating-first-stage": (dict(BASE, mu2=5e13), SATURATING, None),
    # layers 3e-9 of the thickness on both faces (σ0 H/λ̄ = 5.8e9): the back one's light from 1 − fl(ξ) was off by
    # ~4e-7 of itself, and the curvature 4 rtol off, 7.8 times its estimate, with status 0
    "thin-layers-both-faces": (dict(BASE, sigma0=5.84e9 * 1.5 / 1e-3, mu2=5.37e6), THIN_BOTH, None),
}


def stages_of(p, program):
    if program is None:
        return [{"stretch": p["stretch"], "T": p["T"], "I0": p["I0"], "face": "front"}]
    return [{"stretch": s.get("stretch", p["stretch"]), "T": s.get("T", p["T"]), "I0": s.get("I0", p["I0"]),
             "face": s.get("face", "front")} for s in program]


@functools.lru_cache(maxsize=None)
def solved(name):
    p, program, rec = CASES[name]
    mech = {k: p[k] for k in ("H", "sigma0", "A", "mu1", "mu2")}
    stages = stages_of(p, program)
    if rec is None:
        fast = temporary_shape_result(**p, program=program)
        temp = fast
    else:
        fast = recovered_shape_result(**p, program=program, **rec)
        temp = fast.temporary
    t_ref = reference.programmed_shape(stages=stages, guess=(float(temp.stretch_front), float(temp.angle_per_length)),
                                       dps=30, **mech)
    if rec is None:
        return fast, t_ref
    light = dict(T_recovery=rec["T_recovery"], B=rec.get("B", p["A"]), I0_recovery=rec.get("I0_recovery", p["I0"]),
                 sigma0_recovery=rec.get("sigma0_recovery", p["sigma0"]), face=rec["face"])
    r_ref = reference.recovered_shape(stages=stages, temporary=t_ref[2:], guess=(float(fast.stretch_front),
                                      float(fast.angle_per_length)), dps=30, **light, **mech)
    return fast, r_ref


@pytest.mark.parametrize("name", list(CASES))
def test_matches_reference(name):
    fast, (curvature, stretch_mid, _, _) = solved(name)
    curvature, stretch_mid = float(curvature), float(stretch_mid)
    assert fast.status == 0
    err = abs(float(fast.curvature) - curvature)
    assert err <= 1e-10 * abs(curvature), err / abs(curvature)
    serr = abs(float(fast.stretch_mid) - stretch_mid)
    assert serr <= 1e-10 * stretch_mid
    assert err <= float(fast.error)  # the estimate bounds the error
    assert serr <= float(fast.stretch_error) + 1e-16 * stretch_mid


def test_the_points_are_what_they_claim():
    assert float(solved("front")[0].curvature) < 0 < float(solved("front")[0].temporary.curvature)  # curls back
    assert float(solved("back")[0].curvature) > float(solved("back")[0].temporary.curvature)  # curls more
    near = solved("nearly-recovered")[0]
    assert 0 < float(near.stretch_mid) - 1 < 1e-2 * (float(near.temporary.stretch_mid) - 1)
    assert float(solved("compressed")[0].temporary.curvature) < 0
    assert 0.05 < float(solved("thin")[0].recovery_curvature) < 0.95  # the cleaving front inside the thin layer


def test_a_small_cleaving_dose_in_a_thin_layer_is_resolved():
    """A flat temporary strip (A I0 T = 1e20: α = 1 to the doubles) lit with a cleaving dose of 5e-7 in a layer
    1e-3 of the thickness (σ_rec H = 1e3) curls: all of the recovered curvature is that layer's.  Without panels
    for a dose below rtol it came out −1e-14 against −3.34e-10 1/m at rtol 1e-6, with status 0 and an estimate
    255 times below the error (its stretch 22 times beyond its estimate).  Against the reference (30 digits):
    the error within the estimate and 1e-3 of the curvature (the estimate is the flat temporary shape's
    rounding bound, ~4e-3 of it: status −5 is honest there)."""
    p = dict(BASE, T=5e18)
    rec = dict(T_recovery=2.5e-8, sigma0_recovery=1e6, face="front")
    fast = recovered_shape_result(**p, **rec, rtol=1e-6)
    mech = {k: p[k] for k in ("H", "sigma0", "A", "mu1", "mu2")}
    stages = stages_of(p, None)
    temporary = reference.programmed_shape(stages=stages, guess=(1.5, 1e-6), dps=30, **mech)
    curvature, stretch_mid, _, _ = reference.recovered_shape(
        stages=stages, temporary=temporary[2:], guess=(float(fast.stretch_front), float(fast.angle_per_length)),
        dps=30, T_recovery=2.5e-8, B=p["A"], I0_recovery=p["I0"], sigma0_recovery=1e6, face="front", **mech)
    err = abs(float(fast.curvature) - float(curvature))
    assert fast.status in (0, -5)
    assert err <= float(fast.error) and err <= 1e-3 * abs(float(curvature))
    assert abs(float(fast.stretch_mid) - float(stretch_mid)) <= float(fast.stretch_error)


@pytest.mark.parametrize("T_recovery, face", [(3.9442060594e4, "front"), (6.2802914418e4, "back")])
def test_a_nearly_recovered_strip_is_judged_on_the_cycle_s_curvature(T_recovery, face):
    """The default strip programmed for T = 43.3 s and recovered for 3.9e4 s (front) or 6.3e4 s (back): κ_rec =
    −7.5e-5 and 1.0e-6 1/m beside κ_T = 284 1/m.  What it inherits from the temporary estimate through the light
    (lasmp.strip.recovery.inherited_errors) is ~1.0e-9 and 1.5e-9 of κ_rec, −5 on its own size (as 156 of the
    20,000 points of benchmarks/bench_strip.py's cycle sweep); against the reference (33 digits) it is right to
    ~1e-14 of itself, so the tolerance is measured on the cycle's curvature max(|κ_rec|, |κ_T|) (flag_inaccurate's
    ``scale``), as the hollow bodies' on ri."""
    p = dict(BASE, T=43.287612810830595)
    mech = {k: p[k] for k in ("H", "sigma0", "A", "mu1", "mu2")}
    fast = recovered_shape_result(**p, T_recovery=T_recovery, face=face, rtol=1e-10)
    stages = stages_of(p, None)
    temporary = reference.programmed_shape(stages=stages, guess=(float(fast.temporary.stretch_front),
                                                                 float(fast.temporary.angle_per_length)),
                                           dps=33, **mech)
    curvature, stretch_mid, _, _ = reference.recovered_shape(
        stages=stages, temporary=temporary[2:], guess=(float(fast.stretch_front), float(fast.angle_per_length)),
        dps=33, T_recovery=T_recovery, B=p["A"], I0_recovery=p["I0"], sigma0_recovery=p["sigma0"], face=face, **mech)
    err = abs(float(fast.curvature) - float(curvature))
    assert fast.status == 0
    assert float(fast.error) > 10 * 1e-10 * abs(float(fast.curvature))  # (its own size would have been −5)
    assert err <= 1e-10 * abs(float(curvature)) and err <= float(fast.error)
    assert abs(float(fast.stretch_mid) - float(stretch_mid)) <= float(fast.stretch_error)


#: the simple model's points of the default study (config/sweeps/strip_recovery.yaml: T_recovery from 1 to 1e5 s,
#: 41 log-spaced) that were −5: the flat temporary strip nearly recovered
FLAT_NEARLY_RECOVERED = [2.3713737057e4, 3.1622776602e4, 4.2169650343e4, 5.6234132519e4]


@pytest.mark.parametrize("T_recovery", FLAT_NEARLY_RECOVERED)
def test_a_flat_temporary_strip_nearly_recovered_is_right_and_converged(T_recovery):
    """The simple model (α = 1: the temporary strip flat, κ_T = 0 ± 5.7e-13 1/m) recovered for 2.4e4–5.6e4 s through
    its front: κ_rec = −4.7e-4 … −2.9e-12 1/m.  With the temporary estimate inherited in full these were −5 on an
    estimate of 5.7e-13; the light's depth moves by ~1e-19 m with κ_T, and their estimates are now 1.1e-16 …
    1.1e-24 1/m.
    Against the reference (40 digits; its temporary strip is the flat closed form λ⁴ = (μ1 + μ2 λ̄²)/(μ1 + μ2/λ̄²),
    κ_T = 1e-30 1/m, and α = d/(1 + d) at d ≥ 1e40, 1 to far beyond the doubles) the error is 2–3.5 % of the estimate
    and the status 0."""
    import mpmath as mp

    mech = {k: BASE[k] for k in ("H", "sigma0", "A", "mu1", "mu2")}
    fast = recovered_shape_result(**BASE, T_recovery=T_recovery, model="simple", rtol=1e-10)
    ratio = mp.mpf(BASE["mu2"]) / BASE["mu1"]
    with mp.workdps(40):
        flat = mp.root((1 + ratio * mp.mpf(BASE["stretch"]) ** 2) / (1 + ratio / mp.mpf(BASE["stretch"]) ** 2), 4)
    stages = [{"stretch": BASE["stretch"], "T": 1e45, "I0": BASE["I0"], "face": "front"}]
    curvature, stretch_mid, _, _ = reference.recovered_shape(
        stages=stages, temporary=(flat, mp.mpf("1e-30")), guess=(float(fast.stretch_front),
                                                                   float(fast.angle_per_length)),
        dps=40, T_recovery=T_recovery, B=BASE["A"], I0_recovery=BASE["I0"], sigma0_recovery=BASE["sigma0"],
        face="front", **mech)
    assert float(fast.temporary.curvature) == 0.0 and abs(float(fast.temporary.stretch_mid) / float(flat) - 1) < 1e-15
    err = abs(float(fast.curvature) - float(curvature))
    assert fast.status == 0
    assert err <= float(fast.error) <= 1e-9 * abs(float(curvature))
    assert abs(float(fast.stretch_mid) - float(stretch_mid)) <= float(fast.stretch_error)


@pytest.mark.parametrize("face", ["front", "back"])
def test_a_temporary_shape_off_by_its_estimate_leaves_the_recovered_one_within_its_estimate(face, monkeypatch):
    """A strongly curled strip (λ̄ = 5, μ2/μ1 = 50: κ_T H = 0.22) at rtol 1e-6, recovered for 3000 s:
    κ_rec = −1.9e-4 (front) and 2.1e-4 1/m (back) beside κ_T = 49.7 1/m ± 3.8e-6.  The fast temporary shape
    is right to far below its estimate, so it is moved by its estimates, c_T ± error and λ_mid ± stretch_error
    (the four corners), and recovered from there: against the reference recovered from the true temporary
    shape (30 digits) the error is the inherited one — 1.2e-11 1/m, 0.38 of the estimate, where the recovery's
    own estimate (INHERITED_FACTOR = 0) is 2.3e-17 — and within the estimate of the recovery from the unmoved
    shape too, which inherits 1e-5 of the temporary estimate, not all of it."""
    from dataclasses import replace

    from lasmp.scene import resolve
    from lasmp.strip import flexure, recovery
    from lasmp.strip.api import solve_problem
    from lasmp.strip.problem import set_up

    rtol = 1e-6
    p = dict(BASE, stretch=5.0, mu2=5e7)
    mech = {k: p[k] for k in ("H", "sigma0", "A", "mu1", "mu2")}
    lit = ("front", "back").index(face)
    prob = set_up(p, resolve("general", None))
    rec = recovery.recovery_parameters(p, {"T_recovery": np.asarray(3000.0)}, prob.shape, prob.size)
    temp = solve_problem(prob, rtol)
    fast = recovery.recover(prob, temp, rec, lit, rtol)
    stages = stages_of(p, None)
    t_ref = reference.programmed_shape(stages=stages, guess=(float(temp.stretch_front), float(temp.angle_per_length)),
                                       dps=30, **mech)
    curvature = float(reference.recovered_shape(
        stages=stages, temporary=t_ref[2:], guess=(float(fast.stretch_front), float(fast.angle_per_length)), dps=30,
        T_recovery=3000.0, B=p["A"], I0_recovery=p["I0"], sigma0_recovery=p["sigma0"], face=face, **mech)[0])
    assert fast.status == 0 and abs(float(fast.curvature) - curvature) <= float(fast.error)
    assert float(fast.error) < 1e-4 * float(temp.error)  # what it inherits, not the temporary estimate in full
    H = p["H"]
    worst = 0.0
    for sc, ss in ((-1, -1), (-1, 1), (1, -1), (1, 1)):
        c, lam_mid = temp.curvature + sc * temp.error, temp.stretch_mid + ss * temp.stretch_error
        k = c * lam_mid * H  # κ_T = c λ_mid, λ_mid² = 1 + e − k
        shape = flexure.shape((lam_mid - 1.0) * (lam_mid + 1.0) + k, k, H)
        moved = replace(temp, **{f: getattr(shape, f) for f in flexure.Shape.__dataclass_fields__})
        res = recovery.recover(prob, moved, rec, lit, rtol)
        err = abs(float(res.curvature) - curvature)
        assert res.status == 0 and err <= float(res.error), (sc, ss, err, float(res.error))
        worst = max(worst, err / float(res.error))
        monkeypatch.setattr(recovery, "INHERITED_FACTOR", 0.0)
        assert err > 1e3 * float(recovery.recover(prob, moved, rec, lit, rtol).error)  # the inherited error matters
        monkeypatch.undo()
    assert worst > 0.1  # (the estimate is a bound, not far above it)
