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

