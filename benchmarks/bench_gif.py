"""The cycle animation's GIF: each frame's palette by Pillow's default against the fast octree.

Run by hand:  .venv/bin/python benchmarks/bench_gif.py [--repeat N]

One cycle of each pattern of the default ``origami`` study (bird, beelze, beelze_n, kresling) is
solved, and its animation's frames drawn once (``CycleAnimation.frames``, RGB). Then, side by side
and alternating ``--repeat`` times (default 3), each way turns every frame into a palette image and
writes the GIF to memory:

* ``adaptive`` — what Pillow does with an RGB frame given to its GIF writer (and what lasmp did
  before): ``convert("P", palette=ADAPTIVE)``, a median-cut palette per frame, with dithering;
* ``octree`` — what ``CycleAnimation.save`` does now: ``quantize(256, FASTOCTREE)`` per frame,
  without dithering.

Printed per pattern: the frames, the seconds of each way (best run), and how far the GIF's frames
are from the RGB frames (mean and largest difference of a channel, in levels of 255).
"""

from __future__ import annotations

import argparse
import io
import time

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
from PIL import Image  # noqa: E402

from lasmp.plots.origami import GIF_COLOURS, CycleAnimation  # noqa: E402
from lasmp.studies import kind  # noqa: E402

PATTERNS = ("bird", "beelze", "beelze_n", "kresling")


def adaptive(frames):
    return [f.convert("P", palette=Image.Palette.ADAPTIVE) for f in frames]


def octree(frames):
    return [f.quantize(GIF_COLOURS, method=Image.Quantize.FASTOCTREE, dither=Image.Dither.NONE) for f in frames]


def write(images) -> bytes:
    out = io.BytesIO()
    images[0].save(out, format="GIF", save_all=True, append_images=images[1:], duration=125, loop=0)
    return out.getvalue()


def distance(gif: bytes, frames) -> tuple[float, float]:
    """Mean and largest |difference| of a channel between the GIF's frames and ``frames`` (levels)."""
    image, diffs = Image.open(io.BytesIO(gif)), []
    for k, frame in enumerate(frames):
        image.seek(k)
        diffs.append(np.abs(np.asarray(image.convert("RGB"), float) - np.asarray(frame, float)))
    return float(np.mean([d.mean() for d in diffs])), float(max(d.max() for d in diffs))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    print(f"{'pattern':10s} {'frames':>6s} {'adaptive s':>11s} {'octree s':>9s} {'speed-up':>9s} "
          f"{'adaptive mean/max':>18s} {'octree mean/max':>16s}")
    totals = {"adaptive": 0.0, "octree": 0.0}
    for pattern in PATTERNS:
        spec = {"kind": "origami_cycle", "cycles": [{"pattern": pattern, "Kstar": None, "label": pattern}]}
        animation = CycleAnimation(kind("origami_cycle").run(spec).isel(cycle=0))
        frames = animation.frames()
        best, gifs = {}, {}
        for _ in range(args.repeat):
            for name, way in (("adaptive", adaptive), ("octree", octree)):
                start = time.perf_counter()
                gifs[name] = write(way(frames))
                best[name] = min(best.get(name, np.inf), time.perf_counter() - start)
        far = {name: distance(gif, frames) for name, gif in gifs.items()}
        for name in totals:
            totals[name] += best[name]
        print(f"{pattern:10s} {len(frames):6d} {best['adaptive']:11.3f} {best['octree']:9.3f} "
              f"{best['adaptive'] / best['octree']:8.1f}x {far['adaptive'][0]:10.2f} / {far['adaptive'][1]:3.0f} "
              f"{far['octree'][0]:9.2f} / {far['octree'][1]:3.0f}")
    print(f"{'all':10s} {'':6s} {totals['adaptive']:11.3f} {totals['octree']:9.3f} "
          f"{totals['adaptive'] / totals['octree']:8.1f}x")


if __name__ == "__main__":
    main()
