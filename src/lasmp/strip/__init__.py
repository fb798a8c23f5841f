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
  error estimates;
- both take ``program=``: multi-stage programming, a network per stage, each stage at its own
  stretch, time and intensity, lit through the ``front`` or ``back`` face
  (:mod:`lasmp.strip.program`);
- :func:`recovered_shape`, :func:`recovered_shape_result` — the released strip irradiated with
  cleaving light for ``T_recovery`` through one face, uncurling; the result carries the
  temporary shape and the fixity and recovery ratios (:mod:`lasmp.strip.recovery`);
- :func:`fixity`, :func:`recovery_ratio` — the ratios.

Modules, each one concern:

``api``         the public functions, and the free-width (uniaxial) closed form;
``problem``     parameters → flat arrays (vocabulary), scene → effects, the programme of
                irradiation stages and the networks' fields they give (and a cleavage's);
``program``     the programme's stages: their form, checks and kinetics (derivation);
``recovery``    the cleaving light in the curled strip (its depth in the flexure), the
                recovered shape, the ratios;
``flexure``     the mechanics: derivation, the integrals of the equations and their Hessian,
                closed forms, the shape from the solution;
``quadrature``  panels at the light's boundary layers and graded towards the pole of 1/s;
``newton``      damped Newton on the convex energy, per point, and the error estimate;
``result``      :class:`StripShapeResult` and its status codes;
``naive``       the per-point scipy quad + fsolve baseline (benchmarks);
``reference``   an independent mpmath solution (energy stationarity over the flexure), for tests.

The strip is the geometry ``strip`` (:data:`lasmp.geometries.GEOMETRIES`), lit by the face
source (:mod:`lasmp.light.face`); its study kinds are ``strip_shape``
(:mod:`lasmp.studies.strip_shape`) and ``strip_cycle`` (:mod:`lasmp.studies.strip_cycle`).
"""

from lasmp.strip.api import (
    TemporaryShape,
    recovered_shape,
    recovered_shape_result,
    temporary_shape,
    temporary_shape_result,
)
from lasmp.strip.problem import MODES
from lasmp.strip.program import FACES
from lasmp.strip.recovery import RecoveredShapeResult, fixity, recovery_ratio
from lasmp.strip.result import STATUS, StripShapeResult

__all__ = ["FACES", "MODES", "STATUS", "RecoveredShapeResult", "StripShapeResult", "TemporaryShape", "fixity",
           "recovered_shape", "recovered_shape_result", "recovery_ratio", "temporary_shape", "temporary_shape_result"]
