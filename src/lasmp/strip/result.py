"""Outcome of a temporary-shape solve of the strip: per-point arrays and the status codes.

The codes are those of the project's status table (:mod:`lasmp.status`) that the strip's
solver can end with: 0 converged, −2 iteration limit (or a face's λ² lost to rounding:
:mod:`lasmp.strip.newton`), −3 non-finite value, −5 converged but the error estimate exceeds the
tolerance (:func:`flag_inaccurate`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from lasmp.inflation.result import INACCURATE_FACTOR
from lasmp.scene import Scene
from lasmp.status import STATUS as _TABLE

#: status codes of :class:`StripShapeResult` → message
STATUS: dict[int, str] = {0: "converged (closed form where the networks are uniform)",
                          -2: _TABLE[-2].message, -3: _TABLE[-3].message,
                          -5: "converged, but the error estimate exceeds the tolerance"}


def flag_inaccurate(status, curvature, error, stretch, stretch_error, rtol: float, scale=0.0) -> None:
    """Status −5 (in place) where a converged point's estimate exceeds 10 rtol of its curvature or stretch.

    As the hollow bodies' (:func:`lasmp.inflation.result.flag_inaccurate`, 10 rtol ri), on the two
    values the strip reports with estimates: ``stretch_error`` > 10 rtol ``stretch`` (the mid-surface
    stretch), or ``error`` > 10 rtol |``curvature``| — save where the curvature is zero within its
    estimate, |curvature| ≤ error (a flat or symmetric strip: κ = 0 known to the rounding bound,
    which no relative tolerance can reach).  A curvature measured as not zero must meet the
    tolerance like any value: before, one within 100 times the rounding bound passed as flat, and
    status 0 came with a curvature 0.26 % off at rtol 1e-8 (μ2/μ1 = 3e28) and 7.7e-4 off at
    rtol 1e-10 (a flat strip curled by a cleaving dose of 1e-7), their estimates honest.

    ``scale`` [1/m]: a curvature the tolerance is also measured on, 10 rtol max(|curvature|, scale).  A
    recovered shape passes the temporary one's |κ_T|, as the hollow bodies judge a recovered ri on ri,
    not on ri − Ri.  Its estimate carries what it inherits from the temporary shape's through the
    cleaving light (:func:`lasmp.strip.recovery.inherited_errors`): where the light's front has nearly
    crossed the strip the recovered curvature is a small remainder, and its inherited estimate a
    fraction of κ_T's estimate that on κ_rec's own size can exceed 10 rtol although the value is right.
    On 2 × 10,000 points of benchmarks/bench_strip.py's cycle sweep (lit through the front and the back,
    rtol 1e-10) judging on |κ_rec| alone made 80 and 76 points −5, their estimates 1.0–5.1e-9 of κ_rec
    (the inherited part ≥ 99.99 % of it at the median), their errors ≤ 1e-11 of it on the 6 checked
    against the mpmath reference: so the scale is kept.  A flat temporary strip (κ_T ≈ 0) leaves the
    recovered curvature its own scale.
    """
    with np.errstate(invalid="ignore"):
        size = np.maximum(np.abs(curvature), np.abs(scale))
        loose = (stretch_error > INACCURATE_FACTOR * rtol * stretch) | (
            (error > INACCURATE_FACTOR * rtol * size) & (np.abs(curvature) > error))
    status[(status == 0) & loose] = -5


@dataclass
class StripShapeResult:
    """Per-point temporary shape of the released strip (arrays of the parameters' broadcast shape).

    Attributes
    ----------
    curvature : ndarray
        Curvature of the mid-surface X = H/2 in the temporary shape [1/m], positive when the
        irradiated face X = 0 is on the convex side.
    angle_per_length : ndarray
        κ [rad/m]: the angle between the end sections per metre of original length (same sign).
    stretch_mid : ndarray
        Length stretch of the mid-surface relative to the original strip [-].
    stretch_front, stretch_back : ndarray
        Length stretch of the irradiated face X = 0 and of the back face X = H [-].
    thickness : ndarray
        Current thickness [m] (∫ dX/λ over the original thickness).
    status : ndarray of int
        0 = converged; see ``STATUS``.
    success : ndarray of bool
        ``status == 0``.
    error : ndarray
        Estimated absolute error of ``curvature`` [1/m]: the last Newton step, the quadrature
        error (the step of the rule with two more nodes per panel, which the result includes)
        and the bound on rounding in the sums, carried through the Hessian.
    stretch_error : ndarray
        The same for ``stretch_mid`` [-].
    nit : ndarray of int
        Newton iterations (0 where the closed form applies).
    neval : ndarray of int
        Integrand nodes of weight > 0 summed, over all rules (per evaluation).
    scene : Scene
    mode : str
        ``"plane_strain"`` or ``"uniaxial"``.
    """

    curvature: np.ndarray
    angle_per_length: np.ndarray
    stretch_mid: np.ndarray
    stretch_front: np.ndarray
    stretch_back: np.ndarray
    thickness: np.ndarray
    status: np.ndarray
    success: np.ndarray
    error: np.ndarray
    stretch_error: np.ndarray
    nit: np.ndarray
    neval: np.ndarray
    scene: Scene = field(default=None)
    mode: str = "plane_strain"

    def __repr__(self) -> str:
        return (f"StripShapeResult(curvature={self.curvature!r}, stretch_mid={self.stretch_mid!r}, "
                f"status={self.status!r}, error={self.error!r})")

    @classmethod
    def from_flat(cls, prob, shape, *, status, error, stretch_error, nit, neval) -> StripShapeResult:
        """The result of a solve over flat arrays (``shape``: a :class:`lasmp.strip.flexure.Shape`)."""
        def r(v):
            return np.asarray(v).reshape(prob.shape)

        return cls(curvature=r(shape.curvature), angle_per_length=r(shape.angle_per_length),
                   stretch_mid=r(shape.stretch_mid), stretch_front=r(shape.stretch_front),
                   stretch_back=r(shape.stretch_back), thickness=r(shape.thickness), status=r(status),
                   success=r(status == 0), error=r(error), stretch_error=r(stretch_error), nit=r(nit),
                   neval=r(neval), scene=prob.scene, mode=prob.mode)
