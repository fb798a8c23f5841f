"""The cycle animation's frames: a subsample of the history that keeps every phase's ends."""

import numpy as np
import pytest

from lasmp.plots.origami import animation_steps


@pytest.fixture(scope="module")
def bird():
    """The default Bird's cycle (its store's dataset)."""
    from lasmp.studies import kind

    spec = {"kind": "origami_cycle", "cycles": [{"pattern": "bird", "Kstar": None, "label": "bird-default"}]}
    return kind("origami_cycle").run(spec).isel(cycle=0)


def test_short_histories_show_every_step():
    phase = np.array([0, 0, 0, 1, 1])
    assert animation_steps(phase, 80).tolist() == [0, 1, 2, 3, 4]


def test_long_histories_are_subsampled_keeping_each_phase_s_first_and_last_state():
    phase = np.concatenate([np.zeros(150, int), np.ones(97, int), np.full(40, 2)])
    steps = animation_steps(phase, 60)
    assert len(steps) <= 60 and np.all(np.diff(steps) > 0)
    assert {0, 149, 150, 246, 247, 286} <= set(steps.tolist())  # loaded, irradiated, temporary, recovered
    assert np.max(np.diff(steps)) <= 2 * len(phase) / 60 + 1  # evenly spread in between


def test_blitted_frames_equal_frames_drawn_whole(bird):
    # CycleAnimation.frames draws only what moves over a copy of the static parts; each frame
    # must be the picture a full redraw of the figure gives (the 3-D shape included)
    import matplotlib.pyplot as plt
    from PIL import Image, ImageChops

    from lasmp.plots.origami import CycleAnimation

    blitted = CycleAnimation(bird, max_frames=8).frames()
    whole = CycleAnimation(bird, max_frames=8)
    canvas = whole.fig.canvas
    for frame, image in enumerate(blitted):
        whole.draw(frame)
        canvas.draw()
        size = canvas.get_width_height(physical=True)
        drawn = Image.frombuffer("RGBA", size, canvas.buffer_rgba(), "raw", "RGBA", 0, 1).convert("RGB")
        assert ImageChops.difference(drawn, image).getbbox() is None, frame
    assert ImageChops.difference(blitted[0], blitted[-1]).getbbox() is not None  # the shape moved
    plt.close("all")


def test_the_gif_holds_every_frame_close_to_its_drawing(bird, tmp_path):
    # each frame's own palette (fast octree, no dithering): every frame is in the file with its
    # duration, and its pixels are within a few levels of the RGB drawing (measured: 1.1 on average,
    # 14 at most of 255; a palette shared by all frames was 3 on average, Pillow's dithered median cut
    # 56 at most)
    from PIL import Image

    from lasmp.plots.origami import CycleAnimation

    frames = CycleAnimation(bird).frames()
    CycleAnimation(bird).save(tmp_path / "bird.gif")
    gif = Image.open(tmp_path / "bird.gif")
    assert gif.n_frames == len(frames) > 10
    differences = []
    for k, frame in enumerate(frames):
        gif.seek(k)
        # 8 frames/s (125 ms, which GIF keeps in hundredths: 120), the last held 2 s
        assert gif.info["duration"] == (120 if k < len(frames) - 1 else 2000)
        differences.append(np.abs(np.asarray(gif.convert("RGB"), float) - np.asarray(frame, float)))
    assert np.mean([d.mean() for d in differences]) < 2.0
    assert max(d.max() for d in differences) <= 24
