"""Load factors are finite and at most MAX_LOAD_FACTOR = 1e6 in magnitude: follow_path's start and target,
a cycle stage's load_factor (at 1e300 the load ε f overflowed with numpy's warnings)."""

import pytest

from lasmp.origami import follow_path, patterns, shape_memory_cycle
from lasmp.params.origami import MAX_LOAD_FACTOR


@pytest.mark.parametrize("key", ["load_factor0", "target"])
def test_follow_path_refuses_a_load_factor_beyond_max_load_factor(key):
    with pytest.raises(ValueError, match=rf"parameter '{key}' = 1e\+300 is out of range: must be >= -1e\+06 and "
                                         r"<= 1e\+06"):
        follow_path(patterns.bird().model(), **{key: 1e300})


def test_follow_path_refuses_a_displacement_target_beyond_length_range():
    with pytest.raises(ValueError, match=r"parameter 'target' = 1e\+300 m is out of range: must be >= -1e\+09 m and "
                                         r"<= 1e\+09 m"):
        follow_path(patterns.bird().model(), control="displacement", control_dof=2, target=1e300)


def test_the_load_factor_bound_itself_is_followed():
    assert MAX_LOAD_FACTOR == 1e6
    r = follow_path(patterns.bird().model(), target=MAX_LOAD_FACTOR, max_increments=1)
    assert r.status == 3 and 0 < r.load_factor[-1] < MAX_LOAD_FACTOR  # (max increments: the target is allowed)
    r = follow_path(patterns.bird().model(), load_factor0=-MAX_LOAD_FACTOR, target=-MAX_LOAD_FACTOR)
    assert r.status == 0 and r.load_factor[-1] == -MAX_LOAD_FACTOR


def test_a_stage_load_factor_beyond_max_load_factor_is_refused():
    with pytest.raises(ValueError, match=r"parameter 'stage 0: load_factor' = 1e\+300 is out of range: must be "
                                         r">= -1e\+06 and <= 1e\+06"):
        shape_memory_cycle(patterns.bird(), stages=[{"load_factor": 1e300}])
