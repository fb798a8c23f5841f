"""Inflation of light-activated shape-memory hollow cylinders (k = 2) and balls (k = 3).

Public API (SI units; every parameter may be an array, arrays broadcast):

- :func:`temporary_radius` — inner radius of the unloaded irradiated body;
- :func:`temporary_radius_result` — the same with per-point status, error, nfev;
- :func:`pressure_difference` — ΔP(ri), total or per network;
- :func:`alpha_profile` — α against normalised depth in the irradiation configuration;
- :func:`recovered_radius`, :func:`recovered_radius_result` — the inner radius after recovery
  by cleaving light (:mod:`~lasmp.inflation.recovery`), and :func:`fixity`,
  :func:`recovery_ratio` of the shape-memory cycle.

``program=`` (all of them but alpha_profile) programs the body in stages, one network each
(:mod:`~lasmp.inflation.program`); ``attenuation: coupled`` couples the light to α (1.24,
:mod:`~lasmp.inflation.coupled`).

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
``quadrature``      panels placed at the boundary layer, Gauss–Legendre nodes;
``material``        the networks' integral over the material coordinate Z, any number of them;
``program``         multi-stage programming: stages, their networks' kinetics and equilibrium;
``recovery``        recovery by cleaving light, fixity and recovery ratios;
``current``         recovery with the light following the body (a time integration);
``coupled``         the extinction coupled to α, solved along each ray (1.14, 1.24).
"""

from lasmp.inflation.api import (
    NETWORKS,
    QUADRATURES,
    alpha_profile,
    pressure_difference,
    temporary_radius,
    temporary_radius_result,
)
from lasmp.inflation.recovery import (
    RecoveredRadiusResult,
    fixity,
    recovered_radius,
    recovered_radius_result,
    recovery_ratio,
)
from lasmp.inflation.result import STATUS, TemporaryRadiusResult

__all__ = [
    "NETWORKS",
    "QUADRATURES",
    "RecoveredRadiusResult",
    "STATUS",
    "TemporaryRadiusResult",
    "alpha_profile",
    "fixity",
    "pressure_difference",
    "recovered_radius",
    "recovered_radius_result",
    "recovery_ratio",
    "temporary_radius",
    "temporary_radius_result",
]
