"""A Miura-ori sheet of m × n cells, built partly folded (a new pattern in one module).

Rigid-foldable Miura kinematics (Schenk & Guest, PNAS 110:3276, 2013).  A cell is 2 × 2
parallelogram panels with sides a and b and sector angle α (the acute angle between
them); the fold angle θ ∈ [0°, 90°) is the dihedral angle between every panel and the
xy-plane (0 = flat).  Then

    H = a sin θ sin α,               S = b cos θ tan α / √(1 + cos²θ tan²α),
    L = a √(1 − sin²θ sin²α),        V = b / √(1 + cos²θ tan²α),

and node (i, j), i = 0 … 2m along x and j = 0 … 2n along y, lies at

    x = i S,   y = j L + V [i odd],   z = H [j odd].

Panels are parallelograms of sides a (along j) and b (along i), hence planar, for every
θ; the sheet's projected length along x is 2m S(θ), from 2m b sin α when flat down to
0 when folded flat.

The given state is stress-free.  Supports remove the six rigid-body motions but not the
folding mechanism, keeping only coordinates that rigid folding keeps: the sheet lies on
a table — every node of the even rows (j even, the valleys, z = 0) is fixed in z, which
also keeps the sheet from bowing out of its plane under compression — and node (0, 0)
is fixed in x and y, node (2m, 0) in y.  Load: in-plane compression along x, a force f
on every node of the first and the last column (i = 0 along +x, i = 2m along −x), which
folds the sheet further (and, Miura's negative Poisson ratio, shortens it along y).  Response: the projected
length along x relative to the flat sheet's, 2m S/(2m b sin α) (1 when flat).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lasmp.origami.builder import (
    Materials, PatternBuilder, check_angle, check_count, check_force, check_length, check_nodes,
)
from lasmp.origami.loads import NodalLoad
from lasmp.origami.patterns import pattern
from lasmp.origami.problem import OrigamiProblem
from lasmp.params.checks import check_number
from lasmp.params.origami import MAX_HINGE_MODULUS


def miura_cell(a, b, sector_angle, fold_angle):
    """(S, L, H, V) of the rigid-folded Miura cell (m): half its projected width along x,
    half along y, its height and the zig-zag offset (angles in rad, see module docstring)."""
    t = np.tan(sector_angle)
    root = np.sqrt(1.0 + np.cos(fold_angle) ** 2 * t**2)
    S = b * np.cos(fold_angle) * t / root
    L = a * np.sqrt(1.0 - np.sin(fold_angle) ** 2 * np.sin(sector_angle) ** 2)
    H = a * np.sin(fold_angle) * np.sin(sector_angle)
    V = b / root
    return S, L, H, V


@dataclass(frozen=True)
class ProjectedLength:
    """Projected length along x relative to the flat sheet: mean x of the ``last`` column
    minus mean x of the ``first``, over ``flat_length``."""

    first: tuple
    last: tuple
    flat_length: float
    name: str = "length_ratio"
    long_name: str = "projected length along x relative to the flat sheet"
    units: str = "1"

    def __call__(self, x, fold_angles):
        return float((x[list(self.last), 0].mean() - x[list(self.first), 0].mean()) / self.flat_length)


@pattern(Materials(mu=0.25e9, KF=1.0, Kstar=1.0))
def miura(
    m: int = 3,
    n: int = 3,
    *,
    a: float = 0.02,
    b: float = 0.02,
    sector_angle: float = 60.0,
    fold_angle: float = 30.0,
    force: float = 3.0,
    bending_ratio: float = 10.0,
    initial_step: float = 0.1,
    **options,
) -> OrigamiProblem:
    """Miura-ori sheet of ``m`` × ``n`` cells, partly folded to ``fold_angle``.

    Parameters
    ----------
    m, n : int
        Cells along x and y, ≥ 1 (2m × 2n panels, (2m + 1)(2n + 1) nodes, at most
        :data:`~lasmp.params.origami.MAX_PATTERN_NODES`).
    a, b : float
        Panel sides along y and along the zig-zag x (m), in :data:`~lasmp.params.vocabulary.LENGTH_RANGE`.
    sector_angle : float
        Acute angle α between the sides (deg), 0 < α < 90.
    fold_angle : float
        θ, the angle between each panel and the xy-plane in the given (stress-free) state
        (deg), 0 < θ < 90; it must not be 0 — a flat sheet has no stiffness against folding.
    force : float
        In-plane compressive force f per node of the two end columns (N), 0 < f ≤
        :data:`~lasmp.params.origami.MAX_FORCE`; the default
        folds the 3 × 3 sheet from θ = 30° to about 40° (length ratio 0.96 → 0.91).
    bending_ratio : float
        KB/KF > 0: panels (bent about their shorter diagonal, N4B5) are this much stiffer
        than the creases; KB at most :data:`~lasmp.params.origami.MAX_HINGE_MODULUS`.
    initial_step : float
        Initial load-factor increment Δε0.
    **options
        Materials ``mu``, ``KF``, ``Kstar``, ``area``, ``theta1``, ``theta2`` (Pa, N, N,
        m², deg, deg; default μ = 0.25 GPa, KF = K* = 1 N and §4.1) and path options
        of :func:`lasmp.origami.mgdcm.follow_path`.
    """
    b_ = PatternBuilder.registered("miura", initial_step=initial_step, **options)
    m, n = check_count("m", m, 1), check_count("n", n, 1)
    check_nodes("miura", (2 * m + 1) * (2 * n + 1), m=m, n=n)
    check_length(a=a, b=b)
    check_force("force", force, positive=True)
    KF = b_.materials.KF  # KB = bending_ratio KF in the range of KF
    check_number("bending_ratio", bending_ratio, lower=0.0, lower_inclusive=False,
                 upper=MAX_HINGE_MODULUS / KF if KF > 0 else None, upper_name="MAX_HINGE_MODULUS / KF")
    check_angle("sector_angle", sector_angle, 90.0)
    check_angle("fold_angle", fold_angle, 90.0)
    alpha, theta = np.radians(sector_angle), np.radians(fold_angle)
    S, L, H, V = miura_cell(a, b, alpha, theta)
    i, j = np.meshgrid(np.arange(2 * m + 1), np.arange(2 * n + 1), indexing="ij")
    node = lambda i, j: i * (2 * n + 1) + j  # noqa: E731
    nodes = np.column_stack([(i * S).ravel(), (j * L + V * (i % 2)).ravel(), (H * (j % 2)).ravel()])
    panels = [(node(p, q), node(p + 1, q), node(p + 1, q + 1), node(p, q + 1))
              for p in range(2 * m) for q in range(2 * n)]
    supports = [(node(p, q), 0, 0, 1) for p in range(2 * m + 1) for q in range(0, 2 * n + 1, 2)]
    supports += [(node(0, 0), 1, 1, 1), (node(2 * m, 0), 0, 1, 1)]
    s = b_.structure(nodes, panels, supports, scheme="N4B5", KB=bending_ratio * b_.materials.KF)
    first = [node(0, q) for q in range(2 * n + 1)]
    last = [node(2 * m, q) for q in range(2 * n + 1)]
    load = NodalLoad(first + last, [[force, 0.0, 0.0]] * len(first) + [[-force, 0.0, 0.0]] * len(last))
    response = ProjectedLength(tuple(first), tuple(last), 2 * m * b * np.sin(alpha))
    return b_.problem(s, loads=(load,), response=response,
                      parameters={"m": m, "n": n, "a": a, "b": b, "sector_angle": sector_angle,
                                  "fold_angle": fold_angle, "force": force, "bending_ratio": bending_ratio})
