"""Inflation of light-activated shape-memory hollow cylinders (k = 2) and balls (k = 3).

Public API (SI units; every parameter may be an array, arrays broadcast):

- :func:`temporary_radius` — inner radius of the unloaded irradiated body;
- :func:`temporary_radius_result` — the same with per-point status, error, nfev;
- :func:`pressure_difference` — ΔP(ri), total or per network;
- :func:`alpha_profile` — α against normalised depth in the irradiation configuration.

Modules: ``kinematics`` (radii, one formula for both k), ``pressure`` (closed
form of a uniform network, kernel of the second network), ``quadrature``
(panels placed at the boundary layer, Gauss–Legendre), ``assemble`` (scene →
effects), ``solve`` (the root search), ``naive`` (the quad + brentq baseline).
"""

from lasmp.inflation.solve import (
    NETWORKS,
    QUADRATURES,
    STATUS,
    TemporaryRadiusResult,
    alpha_profile,
    pressure_difference,
    temporary_radius,
    temporary_radius_result,
)

__all__ = [
    "NETWORKS",
    "QUADRATURES",
    "STATUS",
    "TemporaryRadiusResult",
    "alpha_profile",
    "pressure_difference",
    "temporary_radius",
    "temporary_radius_result",
]
