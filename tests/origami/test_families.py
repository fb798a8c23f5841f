"""Element families: one protocol for bars, folds and bends; topology apart from the laws;
the second network as a new, composed family."""

import numpy as np
import pytest
from derivatives import central_difference
from test_elements import two_panel_structure

from lasmp.origami import patterns, shape_memory_cycle
from lasmp.origami.assembly import Model
from lasmp.origami.bars import MultiNetworkOgdenLaw, OgdenLaw
from lasmp.origami.families import BarFamily, HingeFamily, Irradiated, SecondNetwork
from lasmp.origami.hinges import EnhancedLinearLaw, enhanced_linear_law, irradiated_fold_law

T1, T2 = np.radians(15.0), np.radians(345.0)


@pytest.fixture(scope="module")
def structure():
    return two_panel_structure(np.radians(130.0), np.random.default_rng(3), 0.0)[0]


def test_a_structure_splits_into_bars_folds_and_bends(structure):
    s = structure
    bars, folds, bends = s.families()
    assert (bars.name, folds.name, bends.name) == ("bars", "folds", "bends")
    assert isinstance(bars, BarFamily) and isinstance(folds, HingeFamily) and isinstance(bends, HingeFamily)
    # topology: connectivity and reference geometry
    np.testing.assert_array_equal(bars.connectivity, s.bars)
    np.testing.assert_array_equal(bars.rest_length, s.bar_length)
    np.testing.assert_array_equal(np.vstack([folds.connectivity, bends.connectivity]), s.hinges)
    np.testing.assert_array_equal(folds.length, s.hinge_length[: s.n_folds])
    # constitutive data: the laws
    assert isinstance(bars.law, OgdenLaw) and isinstance(folds.law, EnhancedLinearLaw)
    np.testing.assert_array_equal(bars.law.mu, s.bar_mu)
    np.testing.assert_array_equal(bars.law.area, s.bar_area)
    assert np.all(folds.law.modulus == 1.3) and np.all(bends.law.modulus == 4.0)
    np.testing.assert_array_equal(bends.law.theta0, s.hinge_rest_angle[s.n_folds :])
    assert not bars.has_angles and folds.has_angles and bends.has_angles


def test_a_model_without_bends_has_no_bend_family():
    assert [f.name for f in patterns.kresling().model().families] == ["bars", "folds"]


def family_check(family, x0, reference, rng):
    """Force = ∂energy/∂x and stiffness = ∂force/∂x of every element of ``family`` by
    central differences, through the family protocol only."""
    n, k, _ = x0.shape
    for e in range(n):
        def energy(v, e=e):
            x = x0.copy()
            x[e] = v.reshape(k, 3)
            return family.evaluate(x, reference).energy[e]

        def force(v, e=e):
            x = x0.copy()
            x[e] = v.reshape(k, 3)
            return family.evaluate(x, reference).force[e]

        ev = family.evaluate(x0, reference)
        scale = np.abs(x0).max()
        f_fd = central_difference(energy, x0[e].ravel(), 1e-7 * scale)
        k_fd = central_difference(force, x0[e].ravel(), 1e-7 * scale)
        assert np.allclose(ev.force[e], f_fd, rtol=1e-5, atol=1e-6 * np.abs(ev.force[e]).max() + 1e-12)
        assert np.allclose(ev.stiffness[e], k_fd, rtol=1e-5, atol=1e-6 * np.abs(ev.stiffness[e]).max())
        # a chunk of the family gives the same numbers as the whole family
        part = family.evaluate(x0[e : e + 1], None if reference is None else reference[e : e + 1], slice(e, e + 1))
        np.testing.assert_array_equal(part.stiffness[0], ev.stiffness[e])


@pytest.mark.parametrize("which", ["bars", "folds", "bends", "irradiated folds"])
def test_forces_and_tangents_are_derivatives_of_the_energy_family_by_family(structure, which):
    rng = np.random.default_rng(5)
    model = Model(structure)
    x = structure.nodes + 2e-3 * rng.normal(size=structure.nodes.shape)
    name = which.split()[-1]
    family = model.family(name)
    reference = None
    if family.has_angles:
        reference = family.measure(x[family.connectivity])
    if which.startswith("irradiated"):
        theta_star = reference + 0.4  # a network formed at another angle
        family = family.with_second_network(SecondNetwork(np.full(len(reference), 2.5), theta_star))
    family_check(family, x[family.connectivity], reference, rng)


def test_the_irradiated_fold_law_is_the_thesis_law_not_two_springs():
    s = patterns.bird().structure
    folds = s.families()[1]
    KF, Kstar, theta_star = folds.law.modulus, 2.0, np.array([np.radians(10.0)])  # inside the θ1 zone
    irradiated = folds.with_second_network(SecondNetwork(np.full(1, Kstar), theta_star))
    assert isinstance(irradiated, Irradiated) and irradiated.original is folds
    assert irradiated.name == "folds" and irradiated.connectivity is folds.connectivity
    # the stored numbers: K̄ and θ̄ of (3.22) in the same enhanced-linear law, to the last bit
    K_bar, theta_bar = irradiated_fold_law(KF, Kstar, folds.law.theta0, theta_star)
    np.testing.assert_array_equal(irradiated.law.modulus, K_bar)
    np.testing.assert_array_equal(irradiated.law.theta0, theta_bar)
    assert irradiated.law.modulus[0] == 3.0 and irradiated.law.theta0[0] == pytest.approx((np.pi + 2 * theta_star[0]) / 3)
    # the original family is untouched (no copy-and-mutate)
    assert np.all(folds.law.modulus == 1.0) and np.all(folds.law.theta0 == s.hinge_rest_angle[:1])
    # (3.15) is linear in (K, K θ0) jointly, so the moment of the thesis's law equals that of
    # two springs (K, θ0) and (K*, θ*) with the same θ1, θ2 — in the tangent zones too (up to
    # rounding); the energy differs by the constant KF K* (θ0 − θ*)²/(2 K̄) L
    L = folds.length[0]
    for theta in np.radians([3.0, 8.0, 40.0, 200.0, 350.0]):
        thesis = enhanced_linear_law(theta, theta_bar[0], K_bar[0], L, T1, T2)
        one = enhanced_linear_law(theta, np.pi, KF[0], L, T1, T2)
        two = enhanced_linear_law(theta, theta_star[0], Kstar, L, T1, T2)
        assert thesis[1] == pytest.approx(one[1] + two[1], rel=1e-12, abs=1e-15)
        assert thesis[2] == pytest.approx(one[2] + two[2], rel=1e-12, abs=0)
        constant = L * KF[0] * Kstar * (np.pi - theta_star[0]) ** 2 / (2 * K_bar[0])
        assert one[0] + two[0] - thesis[0] == pytest.approx(constant, rel=1e-9, abs=0)



def test_a_fold_without_stiffness_keeps_its_rest_angle():
    """(3.22b) θ̄ = (KF θ0 + K* θ*)/(KF + K*) is 0/0 where KF = K* = 0 (a fold with no modulus, never lit):
    such a fold keeps θ0, not NaN; with stiffness the weighted mean."""
    K_bar, theta_bar = irradiated_fold_law(np.array([0.0, 1.0]), np.array([0.0, 3.0]), np.array([2.5, 2.0]),
                                           np.array([1.0, 1.0]))
    np.testing.assert_array_equal(K_bar, [0.0, 4.0])
    np.testing.assert_array_equal(theta_bar, [2.5, (2.0 + 3.0) / 4.0])


def test_with_families_builds_a_new_model_and_keeps_the_old():
    p = patterns.bird()
    model = p.model()
    folds = model.family("folds")
    irradiated = folds.with_second_network(SecondNetwork(np.full(1, 2.0), np.array([2.0])))
    new = model.with_families({"folds": irradiated})
    assert new is not model and new.family("folds") is irradiated and model.family("folds") is folds
    assert new.family("bars") is model.family("bars")
    u = np.zeros(model.n_dofs)
    assert np.all(model.internal_force(u) == 0.0) and np.abs(new.internal_force(u)).max() > 0.0
    with pytest.raises(ValueError, match=r"no families \['bends'\]"):
        model.with_families({"bends": irradiated})
    other = HingeFamily(folds.connectivity[:, ::-1], folds.length, folds.law)
    with pytest.raises(ValueError, match=r"keep the connectivity"):
        model.with_families({"folds": other})


def test_a_second_network_of_the_bars_is_an_ogden_term_from_the_length_at_irradiation():
    bars = patterns.bird().model().family("bars")
    irradiated = bars.with_second_network(SecondNetwork(1e6, bars.rest_length))
    assert isinstance(irradiated.law, MultiNetworkOgdenLaw) and irradiated.law.base is bars.law
    # stress-free where it formed: at the rest lengths both networks carry nothing
    x = patterns.bird().nodes[bars.connectivity]
    ev = irradiated.evaluate(x)
    assert np.all(ev.energy == 0.0) and np.all(ev.force == 0.0)
    # irradiated again: one network more, the first kept
    twice = irradiated.with_second_network(SecondNetwork(2e6, 1.1 * bars.rest_length))
    assert twice.base is bars and len(twice.networks) == 2 and twice.networks[0] is irradiated.second


def test_the_cycle_irradiates_the_families_the_scene_names():
    r = shape_memory_cycle(patterns.bird())
    assert r.light_reactive == ("folds",) and r.scene["light_reactive"] == "folds"


@pytest.mark.parametrize("structure_arg, match", [
    ("x", r"structure = 'x' \(str\) is not a Structure: build one with lasmp.origami.build_structure"),
    ([], r"structure = \[\] \(list\) is not a Structure"),
    (None, r"structure = None \(NoneType\) is not a Structure"),
])
def test_what_is_not_a_structure_is_named(structure_arg, match):
    """Model("x", []) was an AttributeError ('str' object has no attribute 'n_nodes')."""
    with pytest.raises(ValueError, match=match):
        Model(structure_arg, [])


def test_a_problem_for_a_structure_is_named_with_the_way_out():
    with pytest.raises(ValueError, match=r"structure of type OrigamiProblem is not a Structure "
                                         r"\(an OrigamiProblem: pass problem.structure, or use problem.model\(\)\)"):
        Model(patterns.bird(), [])


def test_what_is_not_a_list_of_families_is_named(structure):
    """An empty list built a model without stiffness; a name or a family not in a list was an AttributeError
    or a TypeError; another structure's family an IndexError in the first solve."""
    bars = structure.families()[0]
    cases = [
        ([], r"families = \[\] is not allowed: a model needs at least one element family"),
        ("bars", r"families = 'bars' \(str\) is not allowed: give a list of element families"),
        (5, r"families = 5 \(int\) is not allowed: give a list of element families"),
        (bars, r"families of type BarFamily is not allowed: give a list of element families"),
        (["bars"], r"family 0 = 'bars' \(str\) is not an element family: give BarFamily, HingeFamily or Irradiated"),
        ([bars, BarFamily(bars.connectivity + 100, bars.rest_length, bars.law)],
         r"family 1 \(BarFamily 'bars'\) connectivity refers to node 10\d, which is out of range: nodes are numbered"),
        ([BarFamily(bars.connectivity[0], bars.rest_length, bars.law)],
         r"family 0 \(BarFamily 'bars'\) connectivity has shape \(2,\): must be \(elements, nodes per element\)"),
    ]
    for families, match in cases:
        with pytest.raises(ValueError, match=match):
            Model(structure, [], families)
    given = structure.families()
    assert all(a is b for a, b in zip(Model(structure, [], given).families, given, strict=True))
