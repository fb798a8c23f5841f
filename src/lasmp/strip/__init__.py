"""A stretched LASMP strip irradiated from one face: its photo-fixed stretch and curvature.

The experiment that made LASMPs known (Lendlein et al., Nature 2005): a film is stretched,
irradiated from one side and released; it keeps part of the stretch, and because the light
is absorbed near the irradiated face, it curls (Long, Dunn, Qi et al., JMPS 2009).  lasmp
solves it exactly for the incompressible two-network neo-Hookean LASMP in plane strain: the
temporary shape is a Rivlin flexure whose two unknowns solve two integral equations
(derivation in :mod:`lasmp.strip.flexure`).

Public API (SI units; every parameter may be an array, arrays broadcast):

- :func:`temporary_shape` — curvature, angle per length, mid-surface stretch, thickness;
- :func:`temporary_shape_result` — the same with the face stretches, per-point status and
  error estimates.

Modules, each one concern:

``api``         the two functions, and the free-width (uniaxial) closed form;
``problem``     parameters → flat arrays (vocabulary), scene → effects, the programme of
                irradiation stages and the networks' fields they give;
``flexure``     the mechanics: derivation, the integrals of the equations and their Hessian,
                closed forms, the shape from the solution;
``quadrature``  panels at the light's boundary layers and graded towards the pole of 1/s;
``newton``      damped Newton on the convex energy, per point, and the error estimate;
``result``      :class:`StripShapeResult` and its status codes;
``naive``       the per-point scipy quad + fsolve baseline (benchmarks);
``reference``   an independent mpmath solution (energy stationarity over the flexure), for tests.

The strip is the geometry ``strip`` (:data:`lasmp.geometries.GEOMETRIES`), lit by the face
source (:mod:`lasmp.light.face`); its study kind is ``strip_shape``
(:mod:`lasmp.studies.strip_shape`).
"""

from lasmp.strip.api import TemporaryShape, temporary_shape, temporary_shape_result
from lasmp.strip.problem import MODES
from lasmp.strip.result import STATUS, StripShapeResult

__all__ = ["MODES", "STATUS", "StripShapeResult", "TemporaryShape", "temporary_shape", "temporary_shape_result"]
