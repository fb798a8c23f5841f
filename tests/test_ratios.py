"""lasmp.ratios: the fixity and recovery ratios every body reports, and the bodies' own forms of them."""

import numpy as np
import pytest

from lasmp import inflation, ratios, strip
from lasmp.origami.history import shape_ratios


def test_the_definitions_on_known_values_broadcast():
    np.testing.assert_allclose(ratios.fixity([0.5, 1.5], 2.0, 1.0), [-0.5, 0.5])
    np.testing.assert_allclose(ratios.recovery_ratio(1.5, [1.5, 1.25, 1.0, 0.5], 1.0), [0.0, 0.5, 1.0, 2.0])


def test_nan_where_nothing_was_programmed_or_fixed():
    assert np.isnan(ratios.fixity(1.0, 1.0, 1.0)) and np.isnan(ratios.recovery_ratio(1.0, 0.7, 1.0))
    assert np.isnan(ratios.fixity(np.nan, 2.0, 1.0)) and np.isnan(ratios.recovery_ratio(1.5, np.nan, 1.0))


def test_each_body_uses_them_on_its_own_measure():
    # hollow bodies: ri against Ri and R̄i, NaN unless R̄i > Ri (and ri_temp > Ri for the recovery)
    np.testing.assert_allclose(inflation.fixity(0.06, 0.03, 0.09), 0.5)
    assert np.isnan(inflation.fixity(0.06, 0.03, 0.02)) and np.isnan(inflation.recovery_ratio(0.02, 0.03, 0.03))
    np.testing.assert_allclose(inflation.recovery_ratio(0.06, 0.045, 0.03), 0.5)
    # the strip: the stretch against 1, the curvature against 0
    np.testing.assert_allclose(strip.fixity(1.25, 1.5), 0.5)
    np.testing.assert_allclose(strip.recovery_ratio(80.0, -20.0, 0.0), 1.25)  # curled the other way
    # origami: the response at the original, loaded, temporary and recovered steps
    assert shape_ratios([0.0, 135.0, 90.0, 45.0], 1, 2, 3) == (2.0 / 3.0, 0.5)
    fixity, recovery = shape_ratios([0.0, 135.0, 90.0], 1, 2, None)
    assert fixity == 2.0 / 3.0 and np.isnan(recovery)


def test_a_programme_that_shrinks_the_body_has_the_same_ratios():
    """Compression (r_loaded < r_orig, r_temp < r_orig): both denominators are negative and the ratios
    keep their meaning — fixity (0.8 − 1)/(0.5 − 1) = 0.4, recovery (0.8 − 0.9)/(0.8 − 1) = 0.5."""
    assert float(ratios.fixity(0.8, 0.5, 1.0)) == pytest.approx(0.4, rel=1e-15)
    assert float(ratios.recovery_ratio(0.8, 0.9, 1.0)) == pytest.approx(0.5, rel=1e-15)
    np.testing.assert_allclose(strip.fixity(0.9, 0.8), 0.5)  # the strip programmed in compression


def test_where_measured_needs_a_fixed_change_larger_than_its_error_either_way():
    """A recovery is kept where |r_temp − r_orig| exceeds its error, whichever the change's sign; a change
    equal to its error is not larger than it (NaN), and neither is one below it."""
    out = ratios.where_measured(np.full(4, 0.5), [True, True, True, False], fixed=[-0.1, 1e-3, 5e-4, 0.1],
                                error=[1e-3, 1e-3, 1e-3, 1e-3])
    assert out[0] == 0.5 and np.all(np.isnan(out[1:]))


@pytest.mark.parametrize("bad", [None, "1.2", True, 1 + 2j, 10**400, {"a": 1}, np.timedelta64(5, "s")],
                         ids=["None", "text", "True", "complex", "huge int", "dict", "duration"])
def test_a_ratio_of_no_number_names_the_argument(bad):
    # None gave NaN, "1.2" and True were taken as numbers, the others raised numpy's TypeError or
    # OverflowError (and inflation.recovery_ratio numpy.maximum's)
    with pytest.raises(ValueError, match=r"parameter 'temporary' = .* is not a number|'temporary' = .* largest float"):
        ratios.fixity(bad, 2.0, 1.0)
    with pytest.raises(ValueError, match=r"parameter 'recovered' = .* is not a number|'recovered' = .* largest float"):
        ratios.recovery_ratio(1.5, bad, 1.0)
    with pytest.raises(ValueError, match=r"parameter 'ri_temp' = .* is not a number|'ri_temp' = .* largest float"):
        inflation.recovery_ratio(bad, 0.045, 0.03)
    with pytest.raises(ValueError, match=r"parameter 'Rbar_i' = .* is not a number|'Rbar_i' = .* largest float"):
        inflation.fixity(0.06, 0.03, bad)
    with pytest.raises(ValueError, match=r"parameter 'stretch_programmed' = .* is not a number|.* largest float"):
        strip.fixity(1.25, bad)


def test_arrays_that_do_not_broadcast_are_named_with_their_shapes():
    # (numpy's "operands could not be broadcast together with shapes (3,) (4,)" named none of them)
    with pytest.raises(ValueError, match=r"do not broadcast to one shape: ri_temp \(3,\), Ri \(4,\)"):
        inflation.fixity(np.full(3, 0.05), np.full(4, 0.03), 0.06)
    with pytest.raises(ValueError, match=r"do not broadcast to one shape: temporary \(2,\), recovered \(3,\)"):
        ratios.recovery_ratio([1.5, 1.4], [1.2, 1.1, 1.0], 1.0)
    with pytest.raises(ValueError, match=r"do not broadcast to one shape: stretch_temp \(2,\), stretch_programmed \(3,\)"):
        strip.fixity([1.2, 1.3], [1.5, 1.5, 1.5])


def test_dataarrays_on_different_dims_are_refused_not_paired():
    # the ratios broadcast by position: r_temp over (T, Rbar_i) against Rbar_i on its own dim would be paired by
    # position, not crossed by name
    import xarray as xr

    from lasmp.inflation.recovery import fixity as inflation_fixity

    r_temp = xr.DataArray(np.full((2, 3), 0.05), dims=("T", "Rbar_i"))
    Rbar_i = xr.DataArray([0.06, 0.07, 0.09], dims="Rbar_i")
    with pytest.raises(ValueError, match=r"xarray arguments on different dimensions: ri_temp \(dims \('T', 'Rbar_i'\)\), "
                                         r"Rbar_i \(dims \('Rbar_i',\)\)"):
        inflation_fixity(r_temp, 0.03, Rbar_i)
    with pytest.raises(ValueError, match=r"xarray arguments on different dimensions: temporary .*, loaded"):
        ratios.fixity(r_temp, Rbar_i, 0.03)
    a, b = xr.broadcast(r_temp, Rbar_i)  # (once on one set of dims: numpy's answer)
    np.testing.assert_allclose(inflation_fixity(a, 0.03, b), (0.05 - 0.03) / (np.array([0.06, 0.07, 0.09]) - 0.03)[None, :]
                               * np.ones((2, 1)), rtol=1e-15)
