"""An origami problem: structure, loads, materials and the response to report.

Patterns (:mod:`lasmp.origami.patterns`) return an :class:`OrigamiProblem`, built by
:class:`~lasmp.origami.builder.PatternBuilder`; users build their own the same way (or
from :func:`~lasmp.origami.structure.build_structure` and the load families of
:mod:`lasmp.origami.loads` directly).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from lasmp.origami.structure import Structure, check_supports, warn_prestressed


def fold_sign(structure: Structure, fold: int, node: int, direction) -> float:
    """σ = ±1 such that σ θ of ``fold`` grows when ``node`` moves along ``direction``
    from the structure's reference state (for :class:`FoldAngleOffset`)."""
    from lasmp.origami.dihedral import dihedral_gradient

    g = dihedral_gradient(structure.nodes[structure.folds[fold]])
    where = list(structure.folds[fold]).index(node)
    return 1.0 if np.dot(g[where], direction) >= 0 else -1.0


@dataclass(frozen=True)
class FoldAngleOffset:
    """Offset of fold ``fold`` from flat, σ(θ − π), in degrees (σ = ±1 fixed so the
    loading makes it positive)."""

    fold: int
    sign: float = 1.0
    name: str = "fold_angle_offset"
    long_name: str = "fold angle offset from flat"
    units: str = "degree"

    def __call__(self, x, fold_angles):
        return float(np.degrees(self.sign * (fold_angles[self.fold] - np.pi)))


@dataclass(frozen=True)
class ArmAngleOffset:
    """π minus the angle between arms ``joint→end1`` and ``joint→end2``, in degrees
    (0 when the two arms are opposite, i.e. flat)."""

    joint: int
    end1: int
    end2: int
    name: str = "arm_angle_offset"
    long_name: str = "angle between arms R1 and R2, offset from flat"
    units: str = "degree"

    def __call__(self, x, fold_angles):
        a, b = x[self.end1] - x[self.joint], x[self.end2] - x[self.joint]
        angle = np.arctan2(np.linalg.norm(np.cross(a, b)), np.dot(a, b))
        return float(np.degrees(np.pi - angle))


@dataclass(frozen=True)
class RelativeHeight:
    """η = H/H0 (3rd coordinate), H the mean height of ``top`` over ``bottom`` nodes."""

    top: tuple
    bottom: tuple
    reference_height: float
    name: str = "eta"
    long_name: str = "relative height H/H0"
    units: str = "1"

    def __call__(self, x, fold_angles):
        H = x[list(self.top), 2].mean() - x[list(self.bottom), 2].mean()
        return float(H / self.reference_height)


@dataclass(frozen=True)
class OrigamiProblem:
    """Everything a shape-memory cycle needs.

    Attributes
    ----------
    name : str
        Pattern name ("bird", "beelze", "beelze_n", "kresling", or a user's).
    structure : Structure
        Discretised bar-and-hinge model.
    loads : tuple
        Load families at load factor ε = 1.
    KF, Kstar : float
        Rotational modulus per length of the folds from the original and the
        light-made network (N).
    response : callable
        ``response(x, fold_angles)`` → the pattern's response measure, with
        ``name``, ``long_name`` and ``units`` attributes.
    solver_options : dict
        Defaults for :func:`lasmp.origami.mgdcm.follow_path` (``initial_step``, …).
    parameters : dict
        The pattern's own parameters (geometry, force, …) for provenance.
    """

    name: str
    structure: Structure
    loads: tuple
    KF: float
    Kstar: float
    response: object
    solver_options: dict = field(default_factory=dict)
    parameters: dict = field(default_factory=dict)

    def __post_init__(self):
        check_supports(self.structure)
        warn_prestressed(self.structure)

    @property
    def nodes(self) -> np.ndarray:
        """Initial node coordinates, shape (n_nodes, 3) (m)."""
        return self.structure.nodes

    @property
    def panels(self) -> tuple:
        """Panels as node-index tuples (for 3D drawing)."""
        return self.structure.panels

    @property
    def triangles(self) -> np.ndarray:
        """Triangulated panels, shape (n_triangles, 3)."""
        return self.structure.triangles

    @property
    def folds(self) -> np.ndarray:
        """Folding hinges (i, j, k, l), hinge j–k, shape (n_folds, 4)."""
        return self.structure.folds

    def model(self):
        """The assembled :class:`~lasmp.origami.assembly.Model`."""
        from lasmp.origami.assembly import Model  # (here: the patterns are listed without the solver)

        return Model(self.structure, self.loads)
