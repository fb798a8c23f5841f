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


def test_blitted_frames_equal_frames_drawn_whole(tmp_path):
    # CycleAnimation.frames draws only what moves over a copy of the static parts; each frame
    # must be the picture a full redraw of the figure gives (the 3-D shape included)
    import matplotlib.pyplot as plt
    from PIL import Image, ImageChops

    from lasmp.plots.origami import CycleAnimation
    from lasmp.studies import kind

    spec = {"kind": "origami_cycle", "cycles": [{"pattern": "bird", "Kstar": None, "label": "bird-default"}]}
    ds = kind("origami_cycle").run(spec).isel(cycle=0)
    blitted = CycleAnimation(ds, max_frames=8).frames()
    whole = CycleAnimation(ds, max_frames=8)
    canvas = whole.fig.canvas
    for frame, image in enumerate(blitted):
        whole.draw(frame)
        canvas.draw()
        size = canvas.get_width_height(physical=True)
        drawn = Image.frombuffer("RGBA", size, canvas.buffer_rgba(), "raw", "RGBA", 0, 1).convert("RGB")
        assert ImageChops.difference(drawn, image).getbbox() is None, frame
    assert ImageChops.difference(blitted[0], blitted[-1]).getbbox() is not None  # the shape moved
    plt.close("all")
