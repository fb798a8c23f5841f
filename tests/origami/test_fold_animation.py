"""The cycle animation's frames: a subsample of the history that keeps every phase's ends."""

import numpy as np

from lasmp.plots.origami import animation_steps


def test_short_histories_show_every_step():
    phase = np.array([0, 0, 0, 1, 1])
    assert animation_steps(phase, 80).tolist() == [0, 1, 2, 3, 4]


def test_long_histories_are_subsampled_keeping_each_phase_s_first_and_last_state():
    phase = np.concatenate([np.zeros(150, int), np.ones(97, int), np.full(40, 2)])
    steps = animation_steps(phase, 60)
    assert len(steps) <= 60 and np.all(np.diff(steps) > 0)
    assert {0, 149, 150, 246, 247, 286} <= set(steps.tolist())  # loaded, irradiated, temporary, recovered
    assert np.max(np.diff(steps)) <= 2 * len(phase) / 60 + 1  # evenly spread in between
