"""Arguments numpy would misread without a word: xarray DataArrays on different dims, masked arrays.

The solvers broadcast by position.  Two DataArrays on different dims were paired element by
element (3 points for a 3 × 3 question), and a masked array's values under its mask were solved
for.  Both are refused, naming the arguments; what means the same either way is accepted and
gives numpy's answer.
"""

import numpy as np
import pytest
import xarray as xr

from lasmp.inflation import alpha_profile, pressure_difference, recovered_radius_result, temporary_radius_result
from lasmp.inflation.blocks import BLOCK
from lasmp.params.checks import as_numbers, check_plain_arrays
from lasmp.strip import recovered_shape_result, temporary_shape_result

T = xr.DataArray([10.0, 100.0, 1000.0], dims="T")
RBAR = xr.DataArray([0.04, 0.05, 0.06], dims="Rbar_i")
MASKED = np.ma.masked_array([10.0, 100.0, -1.0], mask=[False, False, True])

DIFFERENT_DIMS = [
    ("temporary radius", lambda: temporary_radius_result("cylinder", T=T, Rbar_i=RBAR), ("T (dims ('T',))", "Rbar_i (dims ('Rbar_i',))")),
    ("recovered radius", lambda: recovered_radius_result("ball", T_recovery=T, Rbar_i=RBAR), ("T_recovery", "Rbar_i")),
    ("a program's stages", lambda: temporary_radius_result("cylinder", program=[{"T": T, "Rbar_i": RBAR}]),
     ("program stage 1: T", "program stage 1: Rbar_i")),
    ("pressure difference", lambda: pressure_difference("cylinder", xr.DataArray([0.04, 0.05], dims="ri"), T=T), ("ri", "T")),
    ("alpha profile", lambda: alpha_profile("ball", xr.DataArray([0.0, 1e-3], dims="depth"), T=T), ("depth", "T")),
    ("a blocked call", lambda: temporary_radius_result(
        "cylinder", T=xr.DataArray(np.linspace(1.0, 100.0, BLOCK + 1), dims="T"), Rbar_i=RBAR), ("T", "Rbar_i")),
    ("strip", lambda: temporary_shape_result(T=T, stretch=xr.DataArray([1.2, 1.5, 2.0], dims="stretch")), ("T", "stretch")),
    ("strip recovery", lambda: recovered_shape_result(T_recovery=T, I0=xr.DataArray([1e3, 2e3, 3e3], dims="I0")),
     ("T_recovery", "I0")),
]


@pytest.mark.parametrize("call, names", [c[1:] for c in DIFFERENT_DIMS], ids=[c[0] for c in DIFFERENT_DIMS])
def test_dataarrays_on_different_dims_are_refused_by_name(call, names):
    with pytest.raises(ValueError, match="xarray arguments on different dimensions") as info:
        call()
    for name in names:
        assert name in str(info.value)
    assert "xarray.broadcast" in str(info.value)


def test_dataarrays_broadcast_by_name_give_the_outer_product():
    """After xarray.broadcast both have dims (T, Rbar_i): the numpy outer product, point for point."""
    a, b = xr.broadcast(T, RBAR)
    labelled = temporary_radius_result("cylinder", T=a, Rbar_i=b)
    plain = temporary_radius_result("cylinder", T=T.values[:, None], Rbar_i=RBAR.values[None, :])
    assert labelled.x.shape == (3, 3)
    np.testing.assert_array_equal(labelled.x, plain.x)


def test_dataarrays_on_one_dim_and_plain_arrays_beside_them_are_accepted():
    same = xr.DataArray([0.04, 0.05, 0.06], dims="T")  # the same dim: position and name agree
    a = temporary_radius_result("cylinder", T=T, Rbar_i=same, Ri=np.array(0.03))
    b = temporary_radius_result("cylinder", T=T.values, Rbar_i=same.values, Ri=0.03)
    np.testing.assert_array_equal(a.x, b.x)
    # a 0-d DataArray is a number, whatever the other dims
    c = temporary_radius_result("cylinder", T=T, Rbar_i=xr.DataArray(0.05))
    np.testing.assert_array_equal(c.x, temporary_radius_result("cylinder", T=T.values, Rbar_i=0.05).x)


def test_dims_in_another_order_are_refused():
    grid = xr.DataArray(np.ones((2, 3)), dims=("a", "b"))
    with pytest.raises(ValueError, match=r"T \(dims \('a', 'b'\)\), Rbar_i \(dims \('b', 'a'\)\)"):
        check_plain_arrays({"T": 100 * grid, "Rbar_i": 0.05 * grid.T})


@pytest.mark.parametrize("call, name", [
    (lambda: temporary_radius_result("cylinder", T=MASKED), "T"),
    (lambda: temporary_radius_result("ball", program=[{"T": MASKED}]), "program stage 1: T"),
    (lambda: pressure_difference("cylinder", np.ma.masked_array([0.04, 0.05], mask=[True, False])), "ri"),
    (lambda: temporary_shape_result(T=MASKED), "T"),
    (lambda: recovered_shape_result(T_recovery=MASKED), "T_recovery"),
], ids=["temporary radius", "program stage", "pressure difference ri", "strip", "strip recovery"])
def test_masked_elements_are_refused_naming_the_parameter_and_index(call, name):
    with pytest.raises(ValueError, match=rf"parameter '{name}' is a masked array with 1 masked element\(s\)"):
        call()


def test_the_first_masked_index_is_named():
    value = np.ma.masked_array(np.ones((2, 2)), mask=[[False, False], [False, True]])
    with pytest.raises(ValueError, match=r"the first at index \(1, 1\)"):
        as_numbers("mu2", value)


def test_a_masked_array_without_masked_elements_is_its_values():
    unmasked = np.ma.masked_array([10.0, 100.0], mask=False)
    a = temporary_radius_result("cylinder", T=unmasked)
    np.testing.assert_array_equal(a.x, temporary_radius_result("cylinder", T=[10.0, 100.0]).x)
