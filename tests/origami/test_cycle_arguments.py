"""The cycle's and the FOLD reader's arguments: a wrong type is named, not taken for something else."""

import json
from pathlib import Path

import numpy as np
import pytest

from lasmp.origami import fold, patterns, shape_memory_cycle
from lasmp.origami.cycle import check_cycle

DATA = Path(__file__).parents[1] / "data" / "fold"


@pytest.mark.parametrize("call", [shape_memory_cycle, check_cycle])
def test_a_pattern_name_is_not_a_problem(call):
    """shape_memory_cycle("bird") was an AttributeError ('str' object has no attribute 'solver_options')."""
    with pytest.raises(ValueError, match=r"problem = 'bird' is not an OrigamiProblem: pass patterns\.bird\(\) "
                                         r"\(lasmp\.origami\.patterns; registered patterns: 'bird', 'beelze', "
                                         r"'beelze_n', 'kresling'"):
        call("bird")
    with pytest.raises(ValueError, match=r"problem = 'brid' is not an OrigamiProblem: pass a pattern's problem "
                                         r"such as patterns\.bird\(\)"):
        call("brid")
    with pytest.raises(ValueError, match=r"problem = None is not an OrigamiProblem"):
        call(None)


@pytest.mark.parametrize("value", ["no", "False", 0, 1, None])
def test_check_intersections_is_a_bool(value):
    """check_intersections="no" counted the intersections (bool("no") is True)."""
    with pytest.raises(ValueError, match=rf"parameter 'check_intersections' = {value!r} is not allowed: "
                                         r"must be True or False"):
        shape_memory_cycle(patterns.bird(), check_intersections=value)


def test_a_flag_is_a_bool_a_numpy_bool_or_a_0d_bool_array():
    # np.array(True) was refused while np.True_ was taken (as check_number takes 0-d arrays)
    from lasmp.params.checks import check_flag

    assert check_flag("f", np.array(True)) is True and check_flag("f", np.array(False)) is False
    assert check_flag("f", np.True_) is True
    for value in (np.array([True]), np.array(1), np.array("True")):
        with pytest.raises(ValueError, match=r"parameter 'f' = .* is not allowed: must be True or False"):
            check_flag("f", value)


def test_check_intersections_false_skips_the_count():
    r = shape_memory_cycle(patterns.bird(), check_intersections=np.False_)
    assert r.ok and r.first_intersection_step is None


@pytest.mark.parametrize("value, match", [
    (-1, r"parameter 'angle_tol' = -1 deg is out of range: must be > 0 deg"),
    (0.0, r"parameter 'angle_tol' = 0 deg is out of range: must be > 0 deg"),
    (np.nan, r"parameter 'angle_tol' = nan is out of range"),
    (np.inf, r"parameter 'angle_tol' = inf is out of range: must be finite"),
    ([0.1], r"parameter 'angle_tol' = \[0.1\] is not allowed: must be one number \(deg\)"),
])
def test_the_fold_angle_tolerance_is_a_positive_angle(value, match):
    """fold.read(angle_tol=-1) was accepted (every 3D file then failed its fold-angle check)."""
    raw = json.loads((DATA / "two_triangles_3d.fold").read_text())
    with pytest.raises(ValueError, match=match):
        fold.read(raw, angle_tol=value)
    assert fold.read(raw, angle_tol=0.5) is not None


def test_the_fold_writer_s_lasmp_switch_is_a_bool(tmp_path):
    with pytest.raises(ValueError, match=r"parameter 'lasmp' = 'no' is not allowed: must be True or False"):
        fold.write(tmp_path / "bird.fold", patterns.bird(), lasmp="no")


@pytest.mark.parametrize("recovery", [{"T_recovery": 1e300, "I_recovery": 1e300},
                                      {"T_recovery": np.inf, "I_recovery": 1e110, "B": 1e-5}])
def test_a_cleaving_light_faster_than_a_photo_dose_bound_per_second_is_refused(recovery):
    """B·I_recovery = 2e295 1/s leaked numpy's overflow warning from √(b (4a + b)) of the kinetics (1.22)."""
    with pytest.raises(ValueError, match=r"the cleaving light's rate B·I_recovery = .* 1/s \(B = .*, I_recovery = "
                                         r"1e\+\d+\) is not allowed: at most 1e\+100 1/s"):
        shape_memory_cycle(patterns.bird(), recovery=recovery)


def test_the_cleaving_light_s_rate_bound_is_inclusive_and_ignored_without_recovery():
    from lasmp.origami.lighting import Recovery

    assert Recovery.coerce({"T_recovery": 1.0, "I_recovery": 1e100, "B": 1.0}).values()["I_recovery"] == 1e100
    assert Recovery.coerce({"T_recovery": 0.0, "I_recovery": 1e300, "B": 1.0}).values()["T_recovery"] == 0.0
