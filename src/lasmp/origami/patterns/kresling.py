"""The Kresling tower (§4.5, Fig. 4.7–4.8)."""

from __future__ import annotations

import numpy as np

from lasmp.origami.builder import Materials, PatternBuilder, check_count, check_force, check_length, check_nodes
from lasmp.origami.loads import NodalLoad
from lasmp.origami.patterns import pattern
from lasmp.origami.problem import OrigamiProblem, RelativeHeight


@pattern(Materials.table_4_1("kresling"))
def kresling(
    layers: int = 4,
    nodes_per_layer: int = 12,
    *,
    D: float = 0.1,
    h: float = 0.05,
    force: float = 11.0,
    initial_step: float = 0.1,
    **options,
) -> OrigamiProblem:
    """Kresling tower (§4.5, Fig. 4.7–4.8).

    ``layers`` rings of ``nodes_per_layer`` nodes on circles of diameter D, ring
    spacing h, each ring directly above the last; node j of ring r is node
    r·n + j, at polar angle 2πj/n.  Between rings r and r + 1 the triangles
    (j, j+1, (j+2)′) and (j, (j+1)′, (j+2)′) (primes: ring r + 1, indices mod n),
    so node j is joined to its ring neighbours and to nodes j+1 and j+2 of the
    ring above.  The bottom ring is fixed; a constant force f acts downwards (−z)
    on every top node.  Response η = H/H0, H0 = (layers − 1) h.

    Parameters
    ----------
    layers : int
        Number of rings, ≥ 2.
    nodes_per_layer : int
        Nodes per ring, ≥ 4; layers × nodes_per_layer at most
        :data:`~lasmp.params.origami.MAX_PATTERN_NODES`.
    D, h : float
        Ring diameter and spacing (m), in :data:`~lasmp.params.vocabulary.LENGTH_RANGE`.
    force : float
        Downward force per top node (N), |f| ≤ :data:`~lasmp.params.origami.MAX_FORCE`.
    initial_step : float
        Initial load-factor increment Δε0.
    **options
        Materials ``mu``, ``KF``, ``Kstar``, ``area``, ``theta1``, ``theta2`` (Pa, N, N,
        m², deg, deg; default Table 4.1 / §4.1) and path options of
        :func:`lasmp.origami.mgdcm.follow_path` (see :class:`~lasmp.origami.builder.PatternBuilder`).
    """
    b = PatternBuilder.registered("kresling", initial_step=initial_step, **options)
    L, n = check_count("layers", layers, 2), check_count("nodes_per_layer", nodes_per_layer, 4)
    check_nodes("kresling", L * n, layers=L, nodes_per_layer=n)
    check_length(D=D, h=h)
    check_force("force", force, signed=True)  # (downwards; a negative one pulls the tower up)
    phi = 2 * np.pi * np.arange(n) / n
    ring = np.column_stack([0.5 * D * np.cos(phi), 0.5 * D * np.sin(phi), np.zeros(n)])
    nodes = np.vstack([ring + [0.0, 0.0, r * h] for r in range(L)])
    panels = []
    for r in range(L - 1):
        lo, up = r * n, (r + 1) * n
        for j in range(n):
            panels.append((lo + j, lo + (j + 1) % n, up + (j + 2) % n))
            panels.append((lo + j, up + (j + 1) % n, up + (j + 2) % n))
    supports = [(j, 1, 1, 1) for j in range(n)]
    s = b.structure(nodes, panels, supports)
    top = np.arange((L - 1) * n, L * n)
    load = NodalLoad(top, [0.0, 0.0, -force])
    return b.problem(s, loads=(load,), response=RelativeHeight(tuple(top.tolist()), tuple(range(n)), (L - 1) * h),
                     parameters={"layers": L, "nodes_per_layer": n, "D": D, "h": h, "force": force})
