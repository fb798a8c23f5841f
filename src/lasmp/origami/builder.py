"""The pattern builder: materials, discretisation and solver options → :class:`OrigamiProblem`.

Every pattern — the thesis's four in :mod:`lasmp.origami.patterns` and a user's own —
goes through :class:`PatternBuilder`::

    b = PatternBuilder("my_sheet", Materials(mu=1e9, KF=1.0, Kstar=2.0), **options)
    s = b.structure(nodes, panels, supports)           # build_structure with b.materials
    problem = b.problem(s, loads=(NodalLoad(...),), response=FoldAngleOffset(0),
                        parameters={"width": 0.1})

``options`` are the pattern's keyword arguments that are not geometry: the materials
``mu``, ``KF``, ``Kstar``, ``area`` (Pa, N, N, m²) and ``theta1``, ``theta2`` (deg),
each defaulting to the pattern's :class:`Materials`, plus ``initial_step`` and the
path options of :func:`lasmp.origami.mgdcm.follow_path`.  An unknown keyword is an
error with a "did you mean" suggestion.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from lasmp.origami.controls import PATH_OPTIONS
from lasmp.origami.loads import check_loads
from lasmp.origami.problem import OrigamiProblem
from lasmp.origami.structure import MATERIAL_RANGES, Structure, build_structure, equip
from lasmp.params.checks import check_count, check_number, suggest  # (check_count: used by the patterns)
from lasmp.params.origami import BAR_AREA, MAX_FORCE, MAX_PATTERN_NODES, THETA1, THETA2, table_4_1
from lasmp.params.vocabulary import LENGTH_RANGE

#: material keywords a pattern accepts (theta1, theta2 in degrees there)
MATERIAL_KEYWORDS = ("mu", "KF", "Kstar", "area", "theta1", "theta2")


@dataclass(frozen=True)
class Materials:
    """Materials of a pattern (SI units, angles in rad).

    Attributes
    ----------
    mu : float
        Ogden shear modulus of the bars μ (Pa), (4.2).
    KF : float
        Rotational modulus per length of the folds from the original network (N).
    Kstar : float
        K* of the light-made network (N).
    area : float
        Bar cross-section A (m²); §4.1: 1 mm².
    theta1, theta2 : float
        Linear zone of the enhanced-linear law (rad); §4.1: 15°, 345°.
    """

    mu: float
    KF: float
    Kstar: float
    area: float = BAR_AREA
    theta1: float = THETA1
    theta2: float = THETA2

    @classmethod
    def table_4_1(cls, pattern: str) -> "Materials":
        """The thesis's materials of ``pattern`` (Table 4.1 and §4.1)."""
        return cls(**table_4_1(pattern))

    def given(self, *, mu=None, KF=None, Kstar=None, area=None, theta1=None, theta2=None) -> "Materials":
        """These materials with the given ones replacing them (``theta1``, ``theta2`` in degrees)."""
        # the linear zone's ends in the degrees given (the structure checks them again, in rad)
        if theta1 is not None:
            check_number("theta1", theta1, lower=0.0, upper=180.0, upper_inclusive=False, unit="deg")
        if theta2 is not None:
            check_number("theta2", theta2, lower=180.0, upper=360.0, lower_inclusive=False, unit="deg")
        for name, value in (("mu", mu), ("KF", KF), ("area", area)):  # one number each, in range (the structure
            if value is not None:                                      # checks them again; a pattern may use them
                check_number(name, value, **MATERIAL_RANGES[name])     # first: Miura's KB = bending_ratio KF)
        m = Materials(
            mu=self.mu if mu is None else mu,
            KF=self.KF if KF is None else KF,
            Kstar=self.Kstar if Kstar is None else Kstar,
            area=self.area if area is None else area,
            theta1=self.theta1 if theta1 is None else np.radians(theta1),
            theta2=self.theta2 if theta2 is None else np.radians(theta2),
        )
        check_number("Kstar", m.Kstar, **MATERIAL_RANGES["Kstar"])  # (a list reached the cycle as a TypeError)
        return m

    def as_dict(self) -> dict:
        return asdict(self)


def solver_options(initial_step, **extra) -> dict:
    """Path-option defaults of a problem: Δε0 and any of ``PATH_OPTIONS`` (None dropped), checked by
    :func:`~lasmp.origami.controls.check_path_options` (Δε0 in (0, 1] for the load-factor controls)."""
    for key in extra:
        if key not in PATH_OPTIONS:
            raise ValueError(f"unknown option {key!r}{suggest(key, PATH_OPTIONS + MATERIAL_KEYWORDS)}; allowed: "
                             f"geometry and material keywords of the pattern and {', '.join(PATH_OPTIONS)}")
    given = {k: v for k, v in extra.items() if v is not None}
    from lasmp.origami.controls import check_path_options  # (a problem's options are checked where it is built)

    return check_path_options(initial_step=initial_step, **given)  # (as checked: "5" increments as 5)


def check_positive(unit: str = "", **values) -> None:
    """Each of ``values`` (name → value) must be one finite number > 0 (a ratio; a list was a TypeError where the
    pattern computed with it).  Lengths are :func:`check_length`'s, forces :func:`check_force`'s."""
    for name, value in values.items():
        check_number(name, value, lower=0.0, lower_inclusive=False, unit=unit)


def check_length(**values) -> None:
    """Each of ``values`` (name → value) must be one length in :data:`lasmp.params.vocabulary.LENGTH_RANGE` [m],
    1 nm to 10⁹ m as a hollow body's radii and the strip's thickness (beyond it a panel's area or a bar's
    stiffness left the doubles: "panel degenerate" at 1e-300 m, overflow warnings at 1e300 m)."""
    for name, value in values.items():
        check_number(name, value, lower=LENGTH_RANGE[0], upper=LENGTH_RANGE[1], unit="m")


def check_force(name: str, value, *, signed: bool = False, positive: bool = False) -> float:
    """A force [N]: one number, ≥ 0 (> 0 if ``positive``; of either sign if ``signed``) and at most
    :data:`lasmp.params.origami.MAX_FORCE` in magnitude."""
    lower = -MAX_FORCE if signed else 0.0
    return check_number(name, value, lower=lower, upper=MAX_FORCE, lower_inclusive=signed or not positive, unit="N")


def check_nodes(pattern: str, nodes: int, **counts) -> None:
    """Refuse a pattern whose ``counts`` (name → int, each checked ≥ its minimum) would make more than
    :data:`lasmp.params.origami.MAX_PATTERN_NODES` nodes, before anything is allocated (``layers`` = 1e300
    hung, ``N`` = 1e300 reached numpy's "Maximum allowed size exceeded").

    Raises
    ------
    ValueError
        Naming the counts, the node count they would make and the cap.
    """
    if nodes > MAX_PATTERN_NODES:
        given = ", ".join(f"{name} = {value if value < 10**15 else format(value, '.6g')}"
                          for name, value in counts.items())
        raise ValueError(f"{pattern}: {given} would make {nodes:.6g} nodes: at most MAX_PATTERN_NODES = "
                         f"{MAX_PATTERN_NODES} are allowed (lasmp.params.origami; about {3 * MAX_PATTERN_NODES:.0e} "
                         "degrees of freedom)")


def check_angle(name: str, value, upper: float) -> None:
    """An angle (deg): one number strictly between 0 and ``upper``."""
    check_number(name, value, lower=0.0, upper=upper, lower_inclusive=False, upper_inclusive=False, unit="deg")


class PatternBuilder:
    """Builds an :class:`OrigamiProblem` from a pattern's geometry, loads and response.

    Parameters
    ----------
    name : str
        Pattern name (stored with the problem and in the cycle's history).
    materials : Materials
        The pattern's default materials.
    initial_step : float
        Initial load-factor increment Δε0 of the path follower, in (0, 1].
    **options
        Material keywords (``mu``, ``KF``, ``Kstar``, ``area``; ``theta1``,
        ``theta2`` in degrees) overriding ``materials``, and path options.

    Attributes
    ----------
    materials : Materials
        The materials in use.
    solver_options : dict
        Path-option defaults of the problem.
    """

    def __init__(self, name: str, materials: Materials, *, initial_step: float = 0.1, **options):
        self.name = name
        self.materials = materials.given(**{k: options.pop(k) for k in MATERIAL_KEYWORDS if k in options})
        self.solver_options = solver_options(initial_step, **options)

    @classmethod
    def registered(cls, name: str, **options) -> "PatternBuilder":
        """A builder with the default materials of the registered pattern ``name``."""
        from lasmp.origami.patterns import PATTERNS

        return cls(name, PATTERNS[name].materials, **options)

    def structure(self, nodes, panels, supports, **kwargs) -> Structure:
        """:func:`~lasmp.origami.structure.build_structure` with these materials
        (``kwargs``: ``scheme``, ``KB``, ``fold_rest_angle``, ``extra_bars``,
        ``bend_edges``)."""
        m = self.materials
        return build_structure(nodes, panels, supports, mu=m.mu, area=m.area, KF=m.KF, theta1=m.theta1,
                               theta2=m.theta2, **kwargs)

    def equip(self, geometry: Structure, supports, **kwargs) -> Structure:
        """:func:`~lasmp.origami.structure.equip` with these materials: a discretised geometry
        (:func:`~lasmp.origami.structure.discretise`) as :meth:`structure` builds it
        (``kwargs``: ``KB``, ``fold_rest_angle``)."""
        m = self.materials
        return equip(geometry, supports, mu=m.mu, area=m.area, KF=m.KF, theta1=m.theta1, theta2=m.theta2, **kwargs)

    def problem(self, structure: Structure, loads, response, parameters=None) -> OrigamiProblem:
        """The problem: ``loads`` (load families at ε = 1), ``response`` (see
        :class:`OrigamiProblem`) and the pattern's own ``parameters`` (the materials are
        added to them for provenance)."""
        m = self.materials
        return OrigamiProblem(
            name=self.name,
            structure=structure,
            loads=check_loads(loads, structure.n_nodes),
            KF=m.KF,
            Kstar=m.Kstar,
            response=response,
            solver_options=self.solver_options,
            parameters={**dict(parameters or {}), **m.as_dict()},
        )
