"""Origami figures from the ``origami_cycle`` stores: the cycle's shapes and paths, and sweeps.

No physics here: every number drawn is read from a store (results/<study>.h5).  Each cycle
is also animated (:func:`cycle_animation`: a GIF through matplotlib's Pillow writer).  A cycle
whose panels pass through each other (``first_intersection_step`` ≥ 0, see
:mod:`lasmp.origami.intersections`) is flagged in red: in the title of its figure, on its
path, and on the sweep's points.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import xarray as xr
from PIL import Image
from matplotlib.animation import FuncAnimation
from mpl_toolkits.mplot3d.art3d import Poly3DCollection

from lasmp.plots import _is_log, _mark_failures, axis_label

#: phases of an origami history: 0 = loading the original structure, 1 = unloading the irradiated one,
#: 2 = recovery under the cleaving light, 3 = loading between irradiation stages
PHASE_LABELS = ((0, "original structure (loading)", "-"), (1, "irradiated structure (unloading)", "--"),
                (2, "recovery (cleaving light, ε = 0)", ":"), (3, "between irradiation stages", "-."))
#: what a figure says about panels passing through each other
INTERSECTION_WARNING = "panels pass through each other"


def _draw_shape(ax, nodes: np.ndarray, triangles: np.ndarray, colour: str, title: str) -> None:
    """One shape as shaded triangles, on equal axes (NaN-padded nodes and -1 rows skipped)."""
    triangles = triangles[(triangles >= 0).all(axis=1)]
    keep = ~np.isnan(nodes).any(axis=1)
    ax.add_collection3d(Poly3DCollection(nodes[triangles], facecolor=colour, edgecolor="k", linewidths=0.3,
                                         alpha=0.7))
    pts = nodes[keep]
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    centre, half = (lo + hi) / 2, max(float((hi - lo).max()) / 2, 1e-9)
    for setter, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
        setter(c - half, c + half)
    for setter, name in zip((ax.set_xlabel, ax.set_ylabel, ax.set_zlabel), "xyz"):
        setter(f"{name} (m)", fontsize="x-small", labelpad=-2)
    ax.tick_params(labelsize="xx-small", pad=0)
    ax.locator_params(nbins=4)
    ax.set_title(title, fontsize="small")


def _response_label(ds: xr.Dataset) -> str:
    units = {"1": "–", "degree": "°"}.get(ds["response_units"].item(), ds["response_units"].item())
    return f"{ds['response_long_name'].item()} ({units})"


def _first_intersection(ds: xr.Dataset):
    """The first step with intersecting panels, or None (also for stores written before the check)."""
    if "first_intersection_step" not in ds:
        return None
    first = int(ds["first_intersection_step"])
    return first if first >= 0 else None


def origami_cycle(ds: xr.Dataset, x: str | None = None) -> plt.Figure:
    """Original, irradiated and temporary (and recovered) shapes in 3D beside the paths (Figs 4.2-4.8).

    ``ds`` is one pattern (and point of a sweep) of an origami store: ``nodes_original``,
    ``nodes_loaded`` (the irradiated shape), ``nodes_temporary`` (and ``nodes_recovered``
    when the cycle recovered) over (node, xyz), ``triangles``, and the history over
    ``step``: ``load_factor``, ``phase``, the pattern's ``response`` and
    ``intersecting_pairs``.
    """
    recovered = "phase" in ds and bool((ds["phase"] == 2).any()) and "nodes_recovered" in ds
    rows, cols = (2, 3) if recovered else (2, 2)
    fig = plt.figure(figsize=(14, 7.5) if recovered else (10, 7.5))
    triangles = ds["triangles"].transpose("triangle", "corner").values.astype(int)
    shapes = [("nodes_original", "original shape", "tab:blue"), ("nodes_loaded", "irradiated shape", "tab:orange"),
              ("nodes_temporary", "temporary shape", "tab:green")]
    if recovered:
        shapes.append(("nodes_recovered", "recovered shape", "tab:purple"))
    for k, (name, title, colour) in enumerate(shapes):
        ax = fig.add_subplot(rows, cols, k + 1, projection="3d")
        nodes = ds[name].transpose("node", "xyz").values
        if np.isnan(nodes).all():
            ax.set_title(f"{title}: not reached (status {int(ds['status'])})", fontsize="small")
            continue
        _draw_shape(ax, nodes, triangles, colour, title)
    ax = fig.add_subplot(rows, cols, rows * cols)
    for phase, text, style in PHASE_LABELS:
        on = (ds["phase"] == phase).values
        if on.any() or phase < 2:
            ax.plot(ds["response"].values[on], ds["load_factor"].values[on], style, label=text)
    first = _first_intersection(ds)
    if first is not None:
        hit = (ds["intersecting_pairs"] > 0).values
        ax.plot(ds["response"].values[hit], ds["load_factor"].values[hit], "rx", label=INTERSECTION_WARNING)
    ax.set_xlabel(_response_label(ds))
    ax.set_ylabel(r"load factor, $\varepsilon$ (–)")
    ax.legend(fontsize="small")
    ax.set_title("equilibrium paths", fontsize="small")
    fig.suptitle(f"{ds['pattern'].item()}: shape-memory cycle, K* = {float(ds['Kstar_used']):g} N")
    if first is not None:
        fig.text(0.5, 0.925, f"warning: {INTERSECTION_WARNING} from step {first} "
                 f"({int(ds['intersecting_pairs'].max())} pair(s) at most) — no contact in the model",
                 color="red", ha="center", fontsize="small")
    fig.subplots_adjust(left=0.04, right=0.97, bottom=0.08, top=0.88 if first is not None else 0.92, wspace=0.15,
                        hspace=0.2)
    return fig


def origami_sweep(ds: xr.Dataset, x: str = "Kstar") -> plt.Figure:
    """The temporary (and recovered) shape's response against a swept parameter, one panel per pattern.

    Points whose cycle let panels pass through each other are marked in red.
    """
    patterns = ds["pattern"].values
    fig, axes = plt.subplots(1, len(patterns), figsize=(3.8 * len(patterns), 3.8), squeeze=False)
    for ax, pattern in zip(axes[0], patterns):
        one = ds.sel(pattern=pattern)
        ax.plot(one[x], one["response_temporary"], "o-", label="temporary shape")
        ax.plot(one[x], one["response_loaded"], "k--", label="irradiated (loaded) shape")
        if "recovery" in one and np.any(np.nan_to_num(one["recovery"].values) != 0):
            ax.plot(one[x], one["response_recovered"], "s:", color="tab:purple", label="recovered shape")
        _mark_failures(ax, one[x].values, one["response_temporary"].values, one["status"].values)
        if "first_intersection_step" in one:
            hit = one["first_intersection_step"].values >= 0
            if hit.any():
                ax.plot(one[x].values[hit], one["response_temporary"].values[hit], "r^", label=INTERSECTION_WARNING)
        if _is_log(ds, x):
            ax.set_xscale("log")
        ax.set_xlabel(axis_label(ds[x], x))
        ax.set_ylabel(_response_label(one.isel({x: 0})), fontsize="small")
        ax.set_title(str(pattern))
        ax.legend(fontsize="x-small")
    fig.tight_layout()
    return fig


def kstar_sweep(ds: xr.Dataset, x: str = "Kstar") -> plt.Figure:
    """The temporary shape's response measure against K*, one panel per pattern (:func:`origami_sweep`)."""
    return origami_sweep(ds, x)


#: what each frame of a cycle's animation says it shows, by phase code (see :data:`PHASE_LABELS`)
FRAME_PHASES = {0: "loading", 1: "unloading (irradiated)", 2: "recovery (cleaving light)",
                3: "loading between irradiation stages"}
#: the shape's colour in each phase
PHASE_COLOURS = {0: "tab:blue", 1: "tab:orange", 2: "tab:purple", 3: "tab:cyan"}
#: colours of each GIF frame's own palette (GIF's most)
GIF_COLOURS = 256


def animation_steps(phase: np.ndarray, max_frames: int = 80) -> np.ndarray:
    """The history steps an animation shows: every step if there are at most ``max_frames``, else
    evenly spaced ones that keep the first and last state of every phase (the loaded, irradiated,
    temporary and recovered shapes)."""
    n = int(np.size(phase))
    if n <= max_frames:
        return np.arange(n)
    change = np.flatnonzero(np.diff(phase) != 0)
    keep = np.unique(np.concatenate([[0, n - 1], change, change + 1]))
    spare = max(max_frames - keep.size, 0)  # the union has at most max_frames steps (or just ``keep``)
    return np.unique(np.concatenate([keep, np.round(np.linspace(0, n - 1, spare)).astype(int)]))


class CycleAnimation:
    """The animation of one stored shape-memory cycle: the 3-D shape at each shown step beside the
    equilibrium path (response against load factor) traced so far, the phase and load factor on
    each frame.  Drawn from the store only (``nodes_original``, the history's ``displacement``,
    ``load_factor``, ``phase``, ``response`` over ``step``, the ``triangles``).

    Parameters
    ----------
    ds : xarray.Dataset
        One pattern (and point) of an ``origami_cycle`` store.
    max_frames : int
        Most frames (steps are subsampled, see :func:`animation_steps`).
    fps : float
        Frames per second; the last frame is held ``hold`` seconds.
    dpi : float
        Pixels per inch of the 9 × 4 in frames.
    """

    def __init__(self, ds: xr.Dataset, max_frames: int = 60, fps: float = 8.0, hold: float = 2.0, dpi: float = 72.0):
        valid = np.isfinite(ds["load_factor"].values)
        self.load_factor = ds["load_factor"].values[valid]
        self.phase = ds["phase"].values[valid].astype(int)
        self.response = ds["response"].values[valid]
        x0 = ds["nodes_original"].transpose("node", "xyz").values
        nodes = ~np.isnan(x0).any(axis=1)
        self.x = x0[nodes][None] + ds["displacement"].transpose("step", "node", "xyz").values[valid][:, nodes]
        triangles = ds["triangles"].transpose("triangle", "corner").values.astype(int)
        self.triangles = triangles[(triangles >= 0).all(axis=1)]
        self.steps = animation_steps(self.phase, max_frames)
        self.fps, self.hold, self.dpi = fps, hold, dpi
        self.pattern = str(ds["pattern"].item())
        self.kstar = float(ds["Kstar_used"])
        self._figure(ds)

    def _figure(self, ds):
        self.fig = plt.figure(figsize=(9, 4), dpi=self.dpi)  # the canvas is the frame (:meth:`frames`)
        grid = self.fig.add_gridspec(1, 2, width_ratios=(1.25, 1))
        ax = self.fig.add_subplot(grid[0], projection="3d")
        pts = self.x[self.steps].reshape(-1, 3)
        lo, hi = np.nanmin(pts, axis=0), np.nanmax(pts, axis=0)
        size = max(float((hi - lo).max()), 1e-9)
        ranges = np.maximum(hi - lo, 0.1 * size)  # every frame inside, one scale on all three axes
        for setter, c, r in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), (lo + hi) / 2, ranges):
            setter(c - r / 2, c + r / 2)
        ax.set_box_aspect(ranges, zoom=1.3)
        ax.set_axis_off()  # the shape alone, at a fixed scale (and a third of the drawing time)
        ax.set_title(f"shape ({size * 1e3:.3g} mm across)", fontsize="small")
        self.shape = Poly3DCollection(self.x[0][self.triangles], facecolor=PHASE_COLOURS[0], edgecolor="k",
                                      linewidths=0.3, alpha=0.8)
        ax.add_collection3d(self.shape)
        path = self.fig.add_subplot(grid[1])
        path.plot(self.response, self.load_factor, color="0.85", lw=1.0)  # the whole path, faint
        self.traced = {}
        for phase, text, style in PHASE_LABELS:
            if (self.phase == phase).any():
                self.traced[phase], = path.plot([], [], style, color=PHASE_COLOURS[phase], label=text)
        self.marker, = path.plot([], [], "o", color="k", ms=5)
        path.set_xlabel(_response_label(ds), fontsize="small")
        path.set_ylabel(r"load factor, $\varepsilon$ (–)", fontsize="small")
        path.tick_params(labelsize="x-small")
        path.legend(fontsize="x-small", loc="best")
        path.set_title("equilibrium path", fontsize="small")
        self.title = self.fig.suptitle("", fontsize="medium")
        self.fig.subplots_adjust(left=0.02, right=0.97, bottom=0.13, top=0.86, wspace=0.2)

    def label(self, step: int) -> str:
        """What the frame of history ``step`` says: pattern, phase and load factor."""
        phase = int(self.phase[step])
        after_light = phase in (1, 3) and step > 0 and self.phase[step - 1] != phase
        what = "irradiation (networks formed, re-equilibrated)" if after_light else FRAME_PHASES.get(phase, "?")
        return (f"{self.pattern}, K* = {self.kstar:g} N: {what}\n"
                f"load factor ε = {self.load_factor[step]:.3f}, step {step} of {len(self.phase) - 1}")

    def draw(self, frame: int) -> str:
        """Draw frame ``frame`` (an index into :attr:`steps`); return its label."""
        step = int(self.steps[frame])
        phase = int(self.phase[step])
        self.shape.set_verts(self.x[step][self.triangles])
        self.shape.set_facecolor(PHASE_COLOURS.get(phase, "0.5"))
        for p, line in self.traced.items():
            on = np.flatnonzero(self.phase[: step + 1] == p)
            line.set_data(self.response[on], self.load_factor[on])
        self.marker.set_data([self.response[step]], [self.load_factor[step]])
        self.title.set_text(self.label(step))
        return self.title.get_text()

    def animation(self):
        """The :class:`matplotlib.animation.FuncAnimation` of the frames."""
        return FuncAnimation(self.fig, self.draw, frames=len(self.steps), interval=1000.0 / self.fps, repeat=False)

    def frames(self) -> list:
        """Every frame as a PIL image, drawn by blitting: the static parts (axes, ticks, labels, the
        faint whole path) are drawn once and copied, and each frame draws only what moves (the
        shape, the traced path, the marker, the title) over that copy — matplotlib's blitting
        recipe, which ``Animation.save`` does not use (it redraws every artist of every frame)."""
        canvas = self.fig.canvas
        moving = [self.shape, *self.traced.values(), self.marker, self.title]
        for artist in moving:
            artist.set_animated(True)
        canvas.draw()  # the static parts only: animated artists are left out
        background = canvas.copy_from_bbox(self.fig.bbox)
        size = canvas.get_width_height(physical=True)
        out = []
        for frame in range(len(self.steps)):
            self.draw(frame)
            canvas.restore_region(background)
            self.shape.do_3d_projection()  # what Axes3D.draw does for its collections, at the fixed view
            for artist in moving:
                self.fig.draw_artist(artist)
            out.append(Image.frombuffer("RGBA", size, canvas.buffer_rgba(), "raw", "RGBA", 0, 1).convert("RGB"))
        return out

    def save(self, path) -> None:
        """Write the animation as a GIF (Pillow, no ffmpeg) atomically, then close the figure."""
        from lasmp.store import atomic_path

        durations = [int(1000.0 / self.fps)] * len(self.steps)
        durations[-1] = int(1000.0 * self.hold)
        try:
            # a palette per frame by the fast octree, without dithering: 4 ms a frame against the 27 ms of
            # Pillow's default for RGB (median cut), 1 of 255 levels off on average (benchmarks/bench_gif.py)
            images = [im.quantize(GIF_COLOURS, method=Image.Quantize.FASTOCTREE, dither=Image.Dither.NONE)
                      for im in self.frames()]
            with atomic_path(path) as tmp:
                images[0].save(tmp, format="GIF", save_all=True, append_images=images[1:], duration=durations, loop=0)
        finally:
            plt.close(self.fig)


def cycle_animation(ds: xr.Dataset, x: str | None = None, **options) -> CycleAnimation:
    """The animated cycle of one pattern (and point) of an origami store (:class:`CycleAnimation`;
    ``options``: ``max_frames``, ``fps``, ``hold``, ``dpi``); its ``save(path)`` writes the GIF."""
    return CycleAnimation(ds, **options)
