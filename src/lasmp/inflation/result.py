"""Outcome of a temporary-radius solve: per-point arrays and the status codes that explain them.

The codes are the inflation rows of the project's one status table (:mod:`lasmp.status`);
``STATUS`` is code → message for them (success, 0, included).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from lasmp.scene import Scene
from lasmp.status import messages

#: status codes of :class:`TemporaryRadiusResult` → message (those < 0 and 0 are find_root's, plus −5).
STATUS: dict[int, str] = messages("inflation")


#: a converged point whose error estimate exceeds this many times rtol · ri gets status −5
INACCURATE_FACTOR = 10


def flag_inaccurate(status, error, x, rtol: float) -> None:
    """Status −5 (in place) where a converged point's error estimate exceeds 10 · rtol · x (:mod:`lasmp.status`)."""
    status[(status == 0) & (error > INACCURATE_FACTOR * rtol * x)] = -5


#: the per-point arrays of a result, as :meth:`TemporaryRadiusResult.from_flat` takes them
FIELDS = ("x", "displacement", "status", "error", "nfev", "neval", "nit")


@dataclass
class TemporaryRadiusResult:
    """Per-point outcome of a temporary-radius solve (like scipy.optimize.elementwise's results).

    Attributes
    ----------
    x : ndarray
        Temporary inner radius ri [m].
    displacement : ndarray
        ri − Ri [m], computed without cancellation (use this, not ``x - Ri``,
        where the displacement is tiny).
    status : ndarray of int
        0 = converged; see ``STATUS`` for the other codes.
    success : ndarray of bool
        ``status == 0``.
    error : ndarray
        Estimated absolute error of ri [m]: the root's (Newton's predicted error
        after the last step, or find_root's final bracket) plus the quadrature
        error (difference to the rule with 2 more nodes per panel, whose step
        Newton's result includes, or tanhsinh's own estimate) and the bound on
        the boundary layer's cut-off tail, propagated through the slope of ΔP.
        It bounds the error of ``displacement`` and of ri in exact arithmetic; the
        float ri = Ri + displacement carries its own rounding besides, up to
        eps·ri (2.2e-16 relative), which an estimate below that does not include
        (an independent audit found ri 1.2e-16 off where the estimate was 1585×
        smaller, the displacement within it).
    nfev : ndarray of int
        Evaluations of ΔP(ri) by the root search (a Newton evaluation gives ΔP
        and its slope at once).
    neval : ndarray of int
        Evaluations of the second network's integrand: nodes of weight > 0 summed
        (kernel, with its ri-derivative in a Newton step), including the error
        estimate's finer rule.
    nit : ndarray of int
        Root-search iterations (Newton's plus find_root's).
    """

    x: np.ndarray
    displacement: np.ndarray
    status: np.ndarray
    success: np.ndarray
    error: np.ndarray
    nfev: np.ndarray
    neval: np.ndarray
    nit: np.ndarray
    scene: Scene = field(default=None)

    def fields(self) -> dict:
        """The per-point arrays (:data:`FIELDS`) by name, flat."""
        return {n: np.asarray(getattr(self, n)).reshape(-1) for n in FIELDS}

    def __repr__(self) -> str:
        return (
            f"TemporaryRadiusResult(x={self.x!r}, status={self.status!r}, error={self.error!r}, "
            f"nfev={self.nfev!r})"
        )

    @classmethod
    def from_flat(cls, shape, scene, *, x, displacement, status, error, nfev, neval, nit) -> TemporaryRadiusResult:
        """The result of a solve over flat point arrays, reshaped to the parameters' broadcast ``shape``."""
        return cls(
            x=x.reshape(shape),
            displacement=displacement.reshape(shape),
            status=status.reshape(shape),
            success=(status == 0).reshape(shape),
            error=error.reshape(shape),
            nfev=nfev.reshape(shape),
            neval=np.asarray(neval).reshape(shape),
            nit=nit.reshape(shape),
            scene=scene,
        )
