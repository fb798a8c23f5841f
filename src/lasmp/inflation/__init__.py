"""Inflation of light-activated shape-memory hollow cylinders (k = 2) and balls (k = 3).

Public API (SI units; every parameter may be an array, arrays broadcast):

- :func:`temporary_radius` — inner radius of the unloaded irradiated body;
- :func:`temporary_radius_result` — the same with per-point status, error, nfev;
- :func:`pressure_difference` — ΔP(ri), total or per network;
- :func:`alpha_profile` — α against normalised depth in the irradiation configuration.

Modules, each one concern:

``api``             the four functions above;
``result``          :class:`TemporaryRadiusResult` and the status codes (``STATUS``, from
                    :mod:`lasmp.status`);
``assemble``        scene → effects, and the numerics: the second network's integrator and
                    the solver (``METHODS``, the values of ``quadrature=``);
``problem``         parameters → flat arrays; kinematics in u = ri/Ri − 1 and the original
                    network's ΔP1;
``second_network``  the integrators of ΔP2: closed form (uniform α), Gauss–Legendre, tanhsinh;
``root_search``     Newton with analytic slopes, then ``find_root``, per point;
``naive``           the per-point quad + brentq baseline;
``kinematics``      radii and powers of radii (one formula for both k);
``pressure``        closed form of a uniform network, kernel of the second network;
``quadrature``      panels placed at the boundary layer, Gauss–Legendre nodes.
"""

from lasmp.inflation.api import (
    NETWORKS,
    QUADRATURES,
    alpha_profile,
    pressure_difference,
    temporary_radius,
    temporary_radius_result,
)
from lasmp.inflation.result import STATUS, TemporaryRadiusResult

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
