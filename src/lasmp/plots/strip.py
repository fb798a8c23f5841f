"""Figures of the strip studies (kind ``strip_shape``): curvature and stretch curves, and the shapes to scale.

As everywhere in :mod:`lasmp.plots`, every number drawn is read from a store; the shapes are the
flexure the store describes — arcs of radius λ(X)/|κ| through the angle κ L, the irradiated face
X = 0 drawn in orange — not recomputed physics.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import xarray as xr  # noqa: E402

from lasmp.params.vocabulary import QUANTITIES  # noqa: E402
from lasmp.plots import _is_log, _mark_failures, _scene_dim, _style, axis_label  # noqa: E402

#: colour of the irradiated face
FACE = "tab:orange"


def _param(ds: xr.Dataset, name: str) -> xr.DataArray:
    """A parameter's value: its coordinate (swept, or selected down to a scalar) or the stored ``<name>_used``."""
    return ds[name] if name in ds.coords else ds[f"{name}_used"]


def _optical(ds: xr.Dataset, x: str) -> bool:
    """Whether to draw against σ0·H (σ0 or H swept: the strip's shape depends on the product only)."""
    return x in ("sigma0", "H")


def shape_curves(ds: xr.Dataset, x: str, per: str | None = None) -> plt.Figure:
    """Curvature and mid-surface stretch against ``x`` (or σ0·H), one line per value of ``per``.

    ``ds``: a strip_shape store with the geometry (and, if ``per`` is a swept parameter, the
    model/scene) selected.  Where σ0 or H is swept the abscissa is the optical thickness σ0·H and
    the curvature is drawn as curvature · H (both dimensionless: then the lines of different
    thicknesses fall on one).  The band about each stretch spans the two faces' stretches.
    """
    per = per or _scene_dim(ds)
    optical = _optical(ds, x)
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
    for i, value in enumerate(ds[per].values):
        one = ds.sel({per: value})
        H = _param(one, "H")
        xs = (_param(one, "sigma0") * H).values if optical else one[x].values
        curv = (one["curvature"] * H).values if optical else one["curvature"].values
        if per in ds.dims and per not in (_scene_dim(ds),):
            q = QUANTITIES.get(per)
            text = f"{per} = {float(value):g} {q.unit_text if q else ''}".rstrip()
            style = "-"
        else:
            text, style = str(value), _style(str(value), i)
        line, = left.plot(xs, curv, style, label=text)
        _mark_failures(left, xs, curv, one["status"].values)
        right.plot(xs, one["stretch_mid"].values, style, color=line.get_color(), label=text)
        right.fill_between(xs, one["stretch_back"].values, one["stretch_front"].values, color=line.get_color(),
                           alpha=0.15, lw=0)
    left.axhline(0.0, color="0.7", lw=0.6)
    xlabel = r"optical thickness, $\sigma_0 H$ (–)" if optical else axis_label(ds[x], x)
    for ax in (left, right):
        if _is_log(ds, x) or (optical and any(_is_log(ds, d) for d in ("sigma0", "H"))):
            ax.set_xscale("log")
        ax.set_xlabel(xlabel)
    left.set_ylabel(r"curvature × thickness, $H/r_m$ (–)" if optical else r"curvature, $1/r_m$ (1/m)")
    right.set_ylabel(r"stretch of the mid-surface, $\lambda_m$ (–)")
    left.set_title("curvature (> 0: irradiated face convex)", fontsize="small")
    right.set_title("photo-fixed stretch (band: back face to irradiated face)", fontsize="small")
    left.legend(title=per, fontsize="small")
    fig.suptitle(f"{ds['geometry'].item()}: temporary shape after irradiation and release")
    fig.tight_layout()
    return fig


def _picks(values: np.ndarray, at) -> list[int]:
    """Indices of the grid values nearest to ``at`` (default: up to five spread over the sweep)."""
    if len(at):
        return list(dict.fromkeys(int(np.argmin(np.abs(values - a))) for a in at))
    return list(dict.fromkeys(np.linspace(0, values.size - 1, min(values.size, 5)).round().astype(int).tolist()))


def sector(kappa, lam_front, lam_back, lam_mid, thickness, length, centre=(0.0, 0.0), n=200):
    """Outline (x, y) of the temporary shape of a strip of original length ``length`` [m].

    The flexure: arcs of radius λ(X)/|κ| through the angle κ L, the mid-surface's midpoint at
    ``centre``, the irradiated face on top (outside where κ > 0).  κ = 0: a rectangle of
    length λ L and the thickness.  Returns (front face, back face) as arrays (2, n).
    """
    x0, y0 = centre
    if kappa == 0:
        half = 0.5 * lam_mid * length
        xs = np.linspace(x0 - half, x0 + half, n)
        return (np.stack([xs, np.full(n, y0 + thickness / 2)]), np.stack([xs, np.full(n, y0 - thickness / 2)]))
    sign, k = np.sign(kappa), abs(kappa)
    r_mid = lam_mid / k
    cx, cy = x0, y0 - sign * r_mid  # centre of curvature below (κ > 0) or above the strip
    phi = sign * np.pi / 2 + np.linspace(-0.5, 0.5, n) * k * length
    arcs = [np.stack([cx + (lam / k) * np.cos(phi), cy + (lam / k) * np.sin(phi)]) for lam in (lam_front, lam_back)]
    return arcs[0], arcs[1]


def temporary_shapes(ds: xr.Dataset, x: str, length: float = 0.02, at=()) -> plt.Figure:
    """The temporary shapes, to scale, for a few values of the swept parameter ``x``.

    ``ds``: a strip_shape store with geometry and model/scene selected, swept over ``x``;
    ``length``: the original length of the strip drawn [m]; ``at``: the values of ``x`` to draw
    (the nearest points of the sweep; default five spread over it).  Above them, the programmed
    strip (stretched by λ̄, lit from the top face) where λ̄ is the same for all.
    """
    values = ds[x].values
    picks = _picks(values, at)
    fig, ax = plt.subplots(figsize=(2.6 * len(picks) + 1.5, 4.8))
    q = QUANTITIES.get(x)
    unit = q.unit_text if q else ""
    width = 0.0
    shapes = []
    for i in picks:
        one = ds.isel({x: i})
        front, back = sector(float(one["angle_per_length"]), float(one["stretch_front"]), float(one["stretch_back"]),
                             float(one["stretch_mid"]), float(one["thickness"]), length)
        shapes.append((one, front, back))
        width = max(width, np.ptp(np.concatenate([front[0], back[0]])))
    step = 1.15 * width
    low = min(min(f[1].min(), b[1].min()) for _, f, b in shapes)
    high = max(max(f[1].max(), b[1].max()) for _, f, b in shapes)
    for j, (one, front, back) in enumerate(shapes):
        dx = j * step
        outline = np.concatenate([front, back[:, ::-1]], axis=1)
        ax.fill((outline[0] + dx) * 1e3, outline[1] * 1e3, color="0.85", ec="0.3", lw=0.6)
        ax.plot((front[0] + dx) * 1e3, front[1] * 1e3, color=FACE, lw=2.0)
        text = (f"{x} = {float(one[x]):.4g} {unit}".rstrip() + f"\ncurvature {float(one['curvature']):.3g} 1/m"
                + f"\nstretch {float(one['stretch_mid']):.4g}")
        if int(one["status"]) != 0:
            text += f"\n(status {int(one['status'])})"
        ax.text(dx * 1e3, (low - 0.05 * width) * 1e3, text, ha="center", va="top", fontsize="small")
    bottom, top = low - 0.45 * width, high + 0.1 * width
    stretch = _param(ds, "stretch")
    H = _param(ds, "H")
    if stretch.ndim == 0 and H.ndim == 0:  # the programmed strip, lit from the top face
        lam, h = float(stretch), float(H)
        base = high + 0.25 * width
        xs = np.array([-0.5, 0.5, 0.5, -0.5]) * lam * length + 0.5 * step * (len(shapes) - 1)
        ys = base + np.array([0.0, 0.0, 1.0, 1.0]) * h / lam
        ax.fill(xs * 1e3, ys * 1e3, color="0.92", ec="0.3", lw=0.6)
        ax.plot(xs[2:] * 1e3, ys[2:] * 1e3, color=FACE, lw=2.0)
        for a in np.linspace(xs[0], xs[1], 9)[1:-1]:
            ax.annotate("", (a * 1e3, ys[2] * 1e3), (a * 1e3, (ys[2] + 0.12 * width) * 1e3),
                        arrowprops={"arrowstyle": "->", "color": FACE, "lw": 0.8})
        ax.text(xs[:2].mean() * 1e3, (ys[2] + 0.15 * width) * 1e3,
                f"programmed: stretched by {lam:g}, lit from the top face, then released", ha="center",
                va="bottom", fontsize="small")
        top = ys[2] + 0.3 * width
    ax.set_ylim(bottom * 1e3, top * 1e3)
    ax.set_xlim((-0.6 * step) * 1e3, ((len(shapes) - 0.4) * step) * 1e3)
    wide = fig.get_size_inches()[0]
    fig.set_size_inches(wide, max(2.5, 0.85 * wide * (top - bottom) / (len(shapes) * step) + 1.3))  # to the data
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    dim = _scene_dim(ds)
    ax.set_title(f"{ds['geometry'].item()}, {ds[dim].item()}: temporary shapes of a strip {length * 1e3:g} mm long "
                 "(to scale; orange: the irradiated face)", fontsize="small")
    fig.tight_layout()
    return fig
