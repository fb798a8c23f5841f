"""Light-reactive bars and bending hinges: a single bar against its closed form, the Bird against
(4.3), the direction the other patterns move in, and the derivatives of the new elements."""

from dataclasses import dataclass

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq
from test_families import family_check
from test_light_dose import alpha_bar, membrane

from lasmp.origami import NodalLoad, OrigamiProblem, build_structure, patterns, shape_memory_cycle
from lasmp.origami.assembly import Model
from lasmp.origami.bars import MultiNetworkOgdenLaw
from lasmp.origami.families import SecondNetwork


def ogden_stress(stretch, mu):
    """S(λ) of (3.10) with (4.2): μ/2 (λ³ − 1/λ), written out again."""
    return 0.5 * mu * (stretch**3 - 1.0 / stretch)


@dataclass(frozen=True)
class Stretch:
    """λ of the bar (the response of the one-bar problem)."""

    L0: float
    name: str = "stretch"
    long_name: str = "bar stretch"
    units: str = "1"

    def __call__(self, x, fold_angles):
        return float(np.linalg.norm(x[1] - x[0]) / self.L0)


def one_bar(force, mu=1e6, area=1e-6, L0=0.1, Kstar=3.0, KF=1.5):
    nodes = np.array([[0.0, 0.0, 0.0], [L0, 0.0, 0.0]])
    s = build_structure(nodes, [], [(0, 1, 1, 1), (1, 0, 1, 1)], mu=mu, area=area, extra_bars=[(0, 1)])
    return OrigamiProblem("bar", s, (NodalLoad([1], [force, 0.0, 0.0]),), KF, Kstar, Stretch(L0),
                          solver_options={"initial_step": 0.1})


@pytest.mark.parametrize("force", [0.5, -0.3])
def test_one_irradiated_bar_has_the_closed_form_temporary_length(force):
    # loaded: A S1(λ*) λ* = f (the axial force of (3.7) on the volume A L0); irradiated at L* = λ* L0
    # with μ2 = μ K*/KF; unloaded: dU/dℓ = A [S1(λ) λ + S2(λ/λ*) λ/λ*²] = 0 (volume A L0 for both)
    mu, area, Kstar, KF = 1e6, 1e-6, 3.0, 1.5
    mu2 = mu * Kstar / KF
    lam_star = brentq(lambda lam: area * ogden_stress(lam, mu) * lam - force, 0.3, 3.0, xtol=1e-15)
    lam_temp = brentq(lambda lam: ogden_stress(lam, mu) + ogden_stress(lam / lam_star, mu2) / lam_star**2,
                      0.3, 3.0, xtol=1e-15)
    assert abs(lam_temp - 1) > 0.5 * abs(lam_star - 1)  # the second network holds most of it
    r = shape_memory_cycle(one_bar(force), scene={"light_reactive": "bars"})
    assert r.ok, r.message
    h = r.history
    assert h.response.values[h.phase.values == 0][-1] == pytest.approx(lam_star, rel=1e-13, abs=0)  # measured 1e-16
    assert h.response.values[-1] == pytest.approx(lam_temp, rel=1e-13, abs=0)  # measured 4e-16
    (net,) = r.networks["bars"]
    assert net.modulus[0] == pytest.approx(mu2, rel=1e-15, abs=0) and net.memory[0] == pytest.approx(0.1 * lam_star)
    assert r.fixity == pytest.approx((lam_temp - 1) / (lam_star - 1), rel=1e-12, abs=0)


def test_the_bars_modulus_follows_the_light_with_the_mean_extent():
    p = one_bar(0.5)
    r = shape_memory_cycle(p, light={}, scene={"light_reactive": "bars"})
    (net,) = r.networks["bars"]
    abar = alpha_bar(membrane, A=2e-5, I0=1000.0, T=600.0, sigma0=5000.0, t=5e-4)
    assert net.modulus[0] == pytest.approx(1e6 * (3.0 / 1.5) * abar, rel=1e-11, abs=0)  # μ2 = μ (K2/KF) ᾱ_m


def test_bird_with_reactive_bars_keeps_its_analytic_fold_result():
    # rigid bars (25 GPa) hardly strain: (4.3) still gives 135° loaded, 90° temporary
    folds = shape_memory_cycle(patterns.bird())
    both = shape_memory_cycle(patterns.bird(), scene={"light_reactive": ["folds", "bars"]})
    assert both.ok and both.light_reactive == ("folds", "bars")
    h = both.history
    assert abs(h.response.values[h.phase.values == 0][-1] - 135.0) <= 0.01
    assert abs(h.response.values[-1] - 90.0) <= 0.01
    assert abs(h.response.values[-1] - folds.history.response.values[-1]) <= 1e-6
    assert both.networks["bars"][0].modulus == pytest.approx(25e9 * 2.0 / 1.0)  # μ2 = μ K*/KF


@pytest.fixture(scope="module")
def fixities():
    out = {}
    for name in ("beelze", "beelze_n", "kresling"):
        p = getattr(patterns, name)()
        folds = shape_memory_cycle(p)
        both = shape_memory_cycle(p, scene={"light_reactive": ["folds", "bars"]})
        out[name] = (folds, both)
    return out


@pytest.mark.parametrize("name", ["beelze", "beelze_n", "kresling"])
def test_reactive_bars_hold_the_temporary_shape_nearer_the_loaded_one(fixities, name):
    # a second network stress-free in the loaded state resists the spring-back: the temporary
    # response lies further from the original, towards the loaded one, and both have the same loaded shape
    folds, both = fixities[name]
    assert folds.ok and both.ok
    np.testing.assert_array_equal(both.nodes_loaded, folds.nodes_loaded)
    assert folds.fixity < both.fixity < 1.0
    temp_f, temp_b = folds.history.response.values[-1], both.history.response.values[-1]
    loaded = folds.history.response.values[folds.history.phase.values == 0][-1]
    assert abs(loaded - temp_b) < abs(loaded - temp_f)


def test_reactive_bending_hinges_behave_like_folds():
    p = patterns.miura()
    folds = shape_memory_cycle(p)
    bends = shape_memory_cycle(p, scene={"light_reactive": ["folds", "bending"]})
    assert bends.ok and bends.light_reactive == ("folds", "bends")
    (net,) = bends.networks["bends"]
    KB = p.structure.hinge_modulus[p.structure.n_folds:]
    np.testing.assert_allclose(net.modulus, KB * p.Kstar / p.KF, rtol=1e-15)  # K*_B = KB K*/KF
    assert bends.fixity >= folds.fixity - 1e-12


def test_a_bend_irradiated_outside_its_linear_zone_is_re_equilibrated():
    p = patterns.miura()
    r = shape_memory_cycle(p, scene={"light_reactive": "bending"})
    assert r.ok and r.light_reactive == ("bends",) and "folds" not in r.networks


@pytest.fixture(scope="module")
def structure():
    from test_elements import two_panel_structure

    return two_panel_structure(np.radians(130.0), np.random.default_rng(3), 0.0)[0]


@pytest.mark.parametrize("which", ["bars", "folds", "bends"])
def test_forces_and_tangents_of_twice_irradiated_families_are_derivatives_of_the_energy(structure, which):
    rng = np.random.default_rng(11)
    model = Model(structure)
    x = structure.nodes + 2e-3 * rng.normal(size=structure.nodes.shape)
    family = model.family(which)
    reference = family.measure(x[family.connectivity]) if family.has_angles else None
    n, scale = len(family.connectivity), 1e9 if which == "bars" else 1.0
    for k in (1, 2):  # two stages, formed in two other states (angles θ*, lengths L*)
        memory = reference + 0.3 * k if family.has_angles else structure.bar_length * (1.0 + 0.05 * k)
        family = family.with_second_network(SecondNetwork(np.full(n, 0.5 + k) * scale, memory))
    assert len(family.networks) == 2
    if which == "bars":
        assert isinstance(family.law, MultiNetworkOgdenLaw) and len(family.law.networks) == 2
    family_check(family, x[family.connectivity], reference, rng)


def test_thickness_average_weights_are_the_mean_and_the_squared_distance():
    # the two averages of a profile α(s) = s (light from the far face, say): 1/2 and 12 ∫ (s − ½)² s ds = 1/2
    assert quad(lambda s: 12 * (s - 0.5) ** 2 * s, 0, 1)[0] == pytest.approx(0.5)
    from lasmp.origami.irradiation import Thickness

    q = Thickness.for_decay(3.0)
    assert q.depth @ q.membrane == pytest.approx(0.5, rel=1e-14, abs=0) and q.depth @ q.bending == pytest.approx(0.5, rel=1e-13, abs=0)
