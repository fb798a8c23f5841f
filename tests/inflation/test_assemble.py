"""Assembly: scene options → effects → the second network's integrator and the solver.

The null members reach all the way down: the dark scene is the null photochemistry, reads no
light or chemistry parameter, builds no quadrature and evaluates no α; a uniform α is
integrated in closed form.  Shown with what the solver reports (neval, nfev) and with
parameters whose defaults raise when read.
"""

import dataclasses

import numpy as np
import pytest

from lasmp import photochem
from lasmp.inflation import assemble, naive, root_search, second_network, temporary_radius_result
from lasmp.inflation.problem import set_up
from lasmp.params import vocabulary
from lasmp.params.inflation import defaults
from lasmp.scene import Scene

GEOMETRIES = ["cylinder", "ball"]
LIGHT_AND_CHEMISTRY = ("sigma0", "A", "B", "T", "power", "schedule")
LAWS_THAT_READ_LIGHT = [n for n in photochem.LAWS if photochem.LAWS[n]().reads_light]


@pytest.fixture
def unreadable_light_and_chemistry(monkeypatch):
    """Make the light's and the chemistry's defaults raise if anything asks for them."""

    def refuse(case, given):
        raise AssertionError("a default of the light or the chemistry was read")

    for name in LIGHT_AND_CHEMISTRY:
        monkeypatch.setitem(vocabulary.QUANTITIES, name,
                            dataclasses.replace(vocabulary.QUANTITIES[name], default=refuse))


@pytest.mark.parametrize("geometry", GEOMETRIES)
@pytest.mark.parametrize("law", LAWS_THAT_READ_LIGHT)
def test_dark_scene_is_the_null_photochemistry(geometry, law):
    fx = assemble.effects(Scene({"light_source": "none", "photochemistry": law}), geometry)
    assert isinstance(fx.photochemistry, photochem.NoPhotochemistry)
    assert fx.parameters == ()
    assert fx.second_network is second_network.Uniform  # closed form: no quadrature is built


@pytest.mark.parametrize("geometry", GEOMETRIES)
@pytest.mark.parametrize("quadrature", ["gauss_legendre", "tanhsinh", "quad"])
def test_dark_scene_evaluates_nothing_and_springs_back(geometry, quadrature):
    T = np.array([1.0, 600.0, 1e5])
    res = temporary_radius_result(geometry, scene={"light_source": "none"}, quadrature=quadrature, T=T)
    Ri = defaults(geometry)["Ri"]
    assert np.all(res.status == 0) and np.all(res.x == Ri) and np.all(res.displacement == 0.0)
    if quadrature != "quad":  # (the naive baseline integrates α ≡ 0 with quad: its honest cost)
        assert np.all(res.neval == 0) and np.all(res.nfev == 0) and np.all(res.error == 0.0)
    prob = set_up(geometry, scene={"light_source": "none"}, params={}, quadrature=quadrature)
    assert not set(prob.p) & set(LIGHT_AND_CHEMISTRY)  # no light or chemistry parameter set up


@pytest.mark.parametrize("geometry", GEOMETRIES)
def test_dark_scene_without_light_or_chemistry_parameters(geometry, unreadable_light_and_chemistry):
    res = temporary_radius_result(geometry, scene={"light_source": "none", "photochemistry": "kinetics"})
    assert res.status == 0 and res.x == vocabulary.QUANTITIES["Ri"].default_for(geometry) and res.neval == 0
    with pytest.raises(AssertionError, match="was read"):  # the lit scene does read them
        temporary_radius_result(geometry)


@pytest.mark.parametrize("geometry", GEOMETRIES)
@pytest.mark.parametrize("quadrature", ["gauss_legendre", "tanhsinh"])
def test_uniform_alpha_is_closed_form_whatever_the_quadrature(geometry, quadrature, unreadable_light_and_chemistry):
    fx = assemble.effects(Scene.named("simple"), geometry, quadrature)
    assert fx.second_network is second_network.Uniform and fx.parameters == ()
    res = temporary_radius_result(geometry, model="simple", quadrature=quadrature)
    assert res.status == 0 and res.neval == 0 and res.nfev > 0


@pytest.mark.parametrize("geometry", GEOMETRIES)
def test_integrator_and_solver_are_chosen_in_assembly(geometry):
    general = Scene()
    assert assemble.effects(general, geometry).second_network is second_network.GaussLegendre
    assert assemble.effects(general, geometry, "tanhsinh").second_network is second_network.TanhSinh
    quad = assemble.effects(general, geometry, "quad")
    assert quad.second_network is None and quad.solver is naive.solve
    assert assemble.effects(general, geometry).solver is root_search.solve
    # the root search asks the integrator what it can do
    assert second_network.GaussLegendre.provides_slope and second_network.Uniform.provides_slope
    assert not second_network.TanhSinh.provides_slope
    with pytest.raises(ValueError, match="quadrature 'gauss' is not allowed.*'gauss_legendre'"):
        assemble.effects(general, geometry, "gauss")


@pytest.mark.parametrize("geometry", GEOMETRIES)
@pytest.mark.parametrize("law", list(photochem.LAWS))
def test_naive_baseline_uses_the_scene_effects_for_every_law(geometry, law):
    """The quad + brentq loop asks the same effect objects for α: every registered law (kinetics
    with cleavage too) gives the vectorised solver's ri, none silently ri = Ri."""
    extra = {"B": 1e-5, "schedule": [{"duration": 600.0}, {"duration": 300.0, "regime": "cleavage"}]} \
        if law == "kinetics" else {}
    scene = {"photochemistry": law}
    naive_res = temporary_radius_result(geometry, scene=scene, quadrature="quad", rtol=1e-10, **extra)
    fast = temporary_radius_result(geometry, scene=scene, **extra)
    assert naive_res.status == 0 and fast.status == 0
    assert naive_res.displacement == pytest.approx(float(fast.displacement), rel=1e-8, abs=0)
