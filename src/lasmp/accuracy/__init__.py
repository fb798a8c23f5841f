"""The work-precision study: what each digit of accuracy costs, for both solvers.

Built on :func:`lasmp.bench.work_precision`.  Each *problem* fixes one physical
case and one knob; its *methods* are run for every value of the knob (the
``tolerance`` coordinate) and compared with a reference that does not come from
the method under test:

* inflation — the temporary inner radius ri of (2.28, 2.52) for rtol = 1e-3 …
  1e-13, once per quadrature the solver offers (``gauss_legendre``: fixed
  composite rule; ``tanhsinh``: scipy's adaptive routine on the same panels;
  ``quad``: the naive per-point scipy quad + brentq loop), against the 34-digit
  mpmath reference (:mod:`lasmp.reference`, an independent code path), for the
  cylinder and the ball at the thesis defaults and at the thin boundary layer
  σ0 = 1e6 1/m.  The error of ri is ``error``; that of the displacement ri − Ri
  (what a thin boundary layer makes hard, as ri is then Ri to many digits) is
  ``error_displacement``;
* the shape-memory cycle (also ``solver = "inflation"``, ``quantity`` says which radius) — the
  radius after recovery by cleaving light in the temporary light (over rtol, against the 34-digit
  mpmath reference :mod:`lasmp.reference.cycle`) and in the current light, and the temporary
  radius with the extinction coupled to α, over the time (or depth) integrator's tolerance
  ``time_rtol`` and over the depth resolution (Gauss–Legendre ``nodes`` per panel), against
  :mod:`lasmp.reference.time_stepping` (fixed-step RK4 with a brentq root at every stage, or
  the method of lines in time, on a uniform grid: a different method, at a tighter accuracy);
* origami — the temporary shape (node displacements after the full
  shape-memory cycle, §3.5) of the Bird and Kresling patterns, over the initial
  load step Δε0 and over the Newton tolerance (``rtol_force`` =
  ``rtol_displacement``), once per path control (``mgdcm``, ``load``), against a
  tight-tolerance MGDCM run (:data:`ORIGAMI_REFERENCE_OPTIONS`).

The combined Dataset (:func:`combine`) has dimensions ``problem``, ``method`` and
``tolerance``; a (problem, method, tolerance) that a problem does not measure has
status :data:`STATUS_NOT_MEASURED`, while a measured point that failed keeps its
solver status with ``error = NaN`` (and its time).  The variable ``knob`` (along
``problem``) says what ``tolerance`` means there.

Modules: :mod:`~lasmp.accuracy.problems` (the declarations, light enough for planning),
:mod:`~lasmp.accuracy.methods` (the methods and their references), :mod:`~lasmp.accuracy.measure`
(one problem measured, the study combined).
"""

from lasmp.accuracy.problems import (  # noqa: F401  (the study's declarations: read when the pipeline plans)
    HARD_SIGMA0, KNOBS, ORIGAMI_REFERENCE_OPTIONS, PATH_CONTROLS, PROBLEMS, RECOVERY_TIMES, STATUS_NOT_MEASURED,
    TOLERANCES, AccuracyProblem, cycle_problems,
)
from lasmp.accuracy.methods import (  # noqa: F401
    cycle_methods, cycle_point, cycle_reference, inflation_methods, inflation_point, inflation_reference,
    mp_relative_error, origami_methods, origami_reference,
)
from lasmp.accuracy.measure import combine, measure, measured  # noqa: F401
