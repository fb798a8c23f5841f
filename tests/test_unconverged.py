"""A point that did not converge says so in its error and in the ratios made from it (adversarial review).

Before: ``maxiter=1`` gave status −2 with error 0 (inflation) or 9.5e-14 (the strip, whose
curvature was 106.94 against 104.93), and the fixity and recovery ratios of such points were
finite numbers; a flat temporary strip (curvature 1e-14, within its error) had a recovery of −3e16.
"""

import numpy as np
import pytest

from lasmp.inflation import recovered_radius_result, temporary_radius_result
from lasmp.ratios import where_measured
from lasmp.strip import recovered_shape_result, temporary_shape_result


def test_an_unconverged_radius_is_bounded_by_its_bracket():
    exact = temporary_radius_result("cylinder", T=[60.0, 600.0])
    for maxiter in (1, 2):
        res = temporary_radius_result("cylinder", T=[60.0, 600.0], maxiter=maxiter)
        assert np.all(res.status == -2)
        assert np.all(res.error > 0)
        assert np.all(np.abs(res.x - exact.x) <= res.error)  # the bound holds


def test_an_unconverged_strip_has_no_error_estimate():
    res = temporary_shape_result(maxiter=1)
    assert res.status == -2
    assert np.isnan(res.error) and np.isnan(res.stretch_error)


def test_ratios_of_unconverged_shapes_are_nan():
    hollow = recovered_radius_result("cylinder", T_recovery=600.0, maxiter=1)
    strip = recovered_shape_result(T_recovery=600.0, maxiter=1)
    assert hollow.temporary.status == -2 and strip.temporary.status == -2
    assert np.isnan(hollow.fixity) and np.isnan(hollow.recovery)
    assert np.isnan(strip.fixity) and np.isnan(strip.recovery) and np.isnan(strip.recovery_curvature)
    converged = recovered_radius_result("cylinder", T_recovery=600.0)  # the same call, converged: numbers
    assert converged.status == 0 and 0 < converged.fixity < 1 and 0 < converged.recovery < 1


def test_a_curvature_within_its_error_has_no_recovery():
    # front then back: the two faces' networks cancel, the temporary strip is flat to round-off
    res = recovered_shape_result(T_recovery=600.0, program=[{"face": "front"}, {"face": "back"}])
    assert res.status == 0
    assert abs(res.temporary.curvature) <= res.temporary.error
    assert np.isnan(res.recovery_curvature)
    assert np.isfinite(res.recovery) and np.isfinite(res.fixity)  # the stretch was fixed: its ratios stand


def test_where_measured():
    ratio = np.array([0.5, 0.5, 0.5, 0.5])
    usable = np.array([True, False, True, True])
    fixed = np.array([1e-3, 1e-3, 1e-14, -1e-3])
    error = np.full(4, 1e-12)
    out = where_measured(ratio, usable, fixed, error)
    assert np.array_equal(np.isnan(out), [False, True, True, False])
    assert where_measured(np.array(0.25), True) == pytest.approx(0.25, rel=0, abs=0)
